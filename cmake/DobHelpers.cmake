# dob_add_test(NAME SOURCES... [LIBS libs...] [PRIVATE_OF modules...]): one GoogleTest executable
# registered with CTest.
function(dob_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;PRIVATE_OF" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  # Tests reach their shared helpers as "tests/..." and, white-box, their module's private
  # headers as "detail/..." (PRIVATE_OF: the modules whose src/ they may read).
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  foreach(module IN LISTS T_PRIVATE_OF)
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/${module}/src)
  endforeach()
  target_compile_definitions(${name} PRIVATE DOB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             DOB_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 600)
endfunction()
