# dob::solvers — how answers are found, by kind:
#   exact/    the exact stable sets in g0 (Kharitonov, Edge theorem), their evidence, witnesses;
#   numeric/  margins, Mikhailov curves, the NLopt/Ipopt adapters, the worst-case search, plots;
#   (top)     the seam (stable_set_method.h) and the orchestrators Analyze() and AnalyzeFamily().
# Private helpers of the exact path (the shared sweep over critical g0, linear substitution)
# live in src/detail/.
add_library(dob_solvers
  src/exact/stable_set.cc src/exact/kharitonov.cc src/exact/kharitonov_stable_set.cc src/exact/edge_stable_set.cc
  src/exact/witness.cc src/exact/gain_bound_set.cc src/detail/g0_sweep.cc src/detail/double_root.cc src/detail/linear_substitution.cc
  src/numeric/mikhailov.cc src/numeric/curve_sampling.cc src/numeric/margin.cc src/numeric/optimize.cc
  src/numeric/min_g0.cc src/numeric/worst_case.cc src/numeric/plots.cc
  src/stable_set_method.cc src/analyze.cc src/family_analysis.cc src/window.cc)
add_library(dob::solvers ALIAS dob_solvers)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(NLopt 2.7 REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)  # its cflags carry -DHAVE_CSTDDEF (docs/ARCHITECTURE.md)
target_include_directories(dob_solvers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(dob_solvers PUBLIC dob::core PRIVATE Eigen3::Eigen NLopt::nlopt PkgConfig::IPOPT)
