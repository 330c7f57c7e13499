# dob::polynomial — exact numbers and polynomials. CGAL is private to src/elimination.cc (its
# gcds; the only CGAL translation unit: it costs ~15 s and ~600 MB to compile). The root
# isolation (src/real_roots.cc) is our own, in steps that look at the request's deadline.
# Public headers: include/polynomial/; everything under src/ is private to the module.
add_library(dob_polynomial
  src/rational.cc src/polynomial.cc src/multi_polynomial.cc src/expression.cc src/hurwitz.cc src/algebraic_number.cc
  src/real_roots.cc src/bivariate.cc src/elimination.cc)
add_library(dob::polynomial ALIAS dob_polynomial)
target_include_directories(dob_polynomial PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(dob_polynomial PUBLIC dob::base PkgConfig::GMP Boost::headers PRIVATE CGAL::CGAL PkgConfig::MPFR ${MPFI_LIBRARY})
target_compile_definitions(dob_polynomial PRIVATE CGAL_USE_MPFI)
# CGAL headers trip GCC 12 use-after-free false positives in its handle classes.
set_source_files_properties(src/elimination.cc PROPERTIES COMPILE_OPTIONS "-Wno-use-after-free")
