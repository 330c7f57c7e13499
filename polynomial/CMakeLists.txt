# dob::polynomial — exact numbers and polynomials. CGAL is private to elimination.cc (its gcds;
# the only CGAL translation unit: it costs ~15 s and ~600 MB to compile). The root isolation
# (real_roots.cc) is our own, in steps that look at the request's deadline.
add_library(dob_polynomial
  status.cc deadline.cc rational.cc polynomial.cc multi_polynomial.cc expression.cc hurwitz.cc algebraic_number.cc real_roots.cc
  bivariate.cc elimination.cc)
add_library(dob::polynomial ALIAS dob_polynomial)
target_include_directories(dob_polynomial PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dob_polynomial PUBLIC PkgConfig::GMP Boost::headers PRIVATE CGAL::CGAL PkgConfig::MPFR ${MPFI_LIBRARY})
target_compile_definitions(dob_polynomial PRIVATE CGAL_USE_MPFI)
# CGAL headers trip GCC 12 use-after-free false positives in its handle classes.
set_source_files_properties(elimination.cc PROPERTIES COMPILE_OPTIONS "-Wno-use-after-free")
