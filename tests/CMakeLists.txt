# Tests mirror the tree: tests/<module>/<file>_test.cc. Each folder owns its CMakeLists.txt.
# DOB_TEST_DIRS narrows a development build to some folders; CI builds them all.
set(DOB_TEST_DIRS polynomial core solvers proto server CACHE STRING "test folders to build")
foreach(dir IN LISTS DOB_TEST_DIRS)
  add_subdirectory(${dir})
endforeach()
# The fuzz harnesses' seed corpus, replayed without libFuzzer (tests/fuzz/CMakeLists.txt); a
# DOB_FUZZ build adds tests/fuzz itself, as libFuzzer programs.
if(NOT DOB_FUZZ)
  add_subdirectory(fuzz)
endif()
if(DOB_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

# Layering: the dependency direction of docs/ARCHITECTURE.md and no library headers in public headers.
add_test(NAME layering COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layering_test.sh ${PROJECT_SOURCE_DIR})
add_subdirectory(layering_probe)  # the same, by the compiler
