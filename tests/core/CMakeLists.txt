dob_add_test(core_test SOURCES model_test.cc family_test.cc family_problem_test.cc loop_test.cc loop_transfer_test.cc reading_test.cc
             LIBS dob::core)
