dob_add_test(solvers_test SOURCES stable_set_test.cc stable_set_method_test.cc kharitonov_stable_set_test.cc edge_stable_set_test.cc witness_test.cc analyze_test.cc LIBS dob::solvers)
dob_add_test(solvers_family_test SOURCES linear_substitution_test.cc family_analysis_test.cc LIBS dob::solvers)
dob_add_test(solvers_numeric_test SOURCES mikhailov_test.cc curve_sampling_test.cc margin_test.cc optimize_test.cc min_g0_test.cc worst_case_test.cc plots_test.cc LIBS dob::solvers)
