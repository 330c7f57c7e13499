# Mirrors solvers/: exact/, numeric/, detail/ (white-box, PRIVATE_OF solvers) and the
# orchestration at the top.
dob_add_test(solvers_test
  SOURCES exact/stable_set_test.cc exact/kharitonov_test.cc exact/kharitonov_stable_set_test.cc exact/edge_stable_set_test.cc
          exact/gain_bound_set_test.cc
          exact/witness_test.cc stable_set_method_test.cc analyze_test.cc window_test.cc
  LIBS dob::solvers)
dob_add_test(solvers_family_test SOURCES detail/linear_substitution_test.cc family_analysis_test.cc LIBS dob::solvers
             PRIVATE_OF solvers)
dob_add_test(solvers_numeric_test
  SOURCES numeric/mikhailov_test.cc numeric/curve_sampling_test.cc numeric/margin_test.cc numeric/optimize_test.cc
          numeric/min_g0_test.cc numeric/worst_case_test.cc numeric/plots_test.cc
  LIBS dob::solvers)
