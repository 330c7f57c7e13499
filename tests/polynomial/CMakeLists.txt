dob_add_test(polynomial_test
  SOURCES rational_test.cc polynomial_test.cc multi_polynomial_test.cc expression_test.cc hurwitz_test.cc real_roots_test.cc
          bivariate_test.cc
  LIBS dob::polynomial)
