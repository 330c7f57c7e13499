# dob::core — the domain: the DOb problem and its limits (model.h), polynomial families and their
# structure (family.h), a family given directly (family_problem.h), the DOb loop families (loop.h).
add_library(dob_core src/domain_path.cc src/model.cc src/loop_transfer.cc src/window_problem.cc src/family.cc src/family_problem.cc src/loop.cc src/reading.cc)
add_library(dob::core ALIAS dob_core)
target_include_directories(dob_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(dob_core PUBLIC dob::polynomial)
