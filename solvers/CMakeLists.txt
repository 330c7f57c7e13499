# dob::solvers — how answers are found; one entry point Analyze().
add_library(dob_solvers stable_set.cc stable_set_method.cc g0_sweep.cc kharitonov_stable_set.cc edge_stable_set.cc witness.cc analyze.cc)
add_library(dob::solvers ALIAS dob_solvers)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(NLopt 2.7 REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)  # its cflags carry -DHAVE_CSTDDEF (DESIGN.md §5)
target_link_libraries(dob_solvers PUBLIC dob::core PRIVATE Eigen3::Eigen NLopt::nlopt PkgConfig::IPOPT)
target_sources(dob_solvers PRIVATE linear_substitution.cc family_analysis.cc)  # POST /v1/family
# The numeric path (issue 4): Mikhailov sweep, robustness margins, NLopt/Ipopt adapters.
target_sources(dob_solvers PRIVATE mikhailov.cc curve_sampling.cc margin.cc optimize.cc min_g0.cc worst_case.cc plots.cc)
