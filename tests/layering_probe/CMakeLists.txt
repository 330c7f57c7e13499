# The layering, enforced by the compiler: each probe is a target left out of the build and built
# by its test, which expects it to fail (WILL_FAIL) — except the control, which must build, so
# that a failure means the include path and not a broken probe.
foreach(probe core_reaches_solvers core_reaches_polynomial)
  add_executable(layering_${probe} EXCLUDE_FROM_ALL ${probe}.cc)
  target_link_libraries(layering_${probe} PRIVATE dob::core)
endforeach()
add_executable(layering_proto_reaches_private EXCLUDE_FROM_ALL proto_reaches_private.cc)
target_link_libraries(layering_proto_reaches_private PRIVATE dob::proto)
foreach(probe core_reaches_solvers core_reaches_polynomial proto_reaches_private)
  add_test(NAME layering_probe_${probe}
           COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target layering_${probe})
  set_tests_properties(layering_probe_${probe} PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
endforeach()
set_tests_properties(layering_probe_core_reaches_solvers layering_probe_proto_reaches_private PROPERTIES WILL_FAIL TRUE)
