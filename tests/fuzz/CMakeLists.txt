# tests/fuzz — libFuzzer harnesses (issue 5 "Assurance"), their seed corpus and dictionary.
#   fuzz_decode_g_lower  DecodeGLowerRequest (proto/request.h) under small limits
#   fuzz_decode_family   DecodeFamilyRequest (proto/family_request.h) under small limits
#   fuzz_decode_batch_sweep  SplitBatchLines + DecodeBatchLine (proto/batch.h) or
#                        DecodeSweepRequest + DecodeSweepPoint (proto/sweep.h), as the first input
#                        byte picks, under small limits
#   fuzz_handle          HandleGLower + HandleFamily (server/) with a small ServiceConfig:
#                        status and JSON invariants of every reply
#   fuzz_http_bytes      raw request bytes on one connection (pipelined, split into reads as the
#                        first byte picks) through the server's RequestParser, the door
#                        (CheckRequestHead) and the handlers, as Connection::Parse() drives them
# Small limits and the invariants live in fuzz_common.h; seeds in corpus/<harness>/, JSON tokens
# and field names in dob.dict.
#
# Two ways this folder is built:
# - DOB_FUZZ=ON (clang only; scripts/fuzz.sh, build dir build-fuzz): the top level compiles every
#   library with -fsanitize=fuzzer-no-link,address,undefined and adds this folder; each harness
#   links libFuzzer's main (-fsanitize=fuzzer). CTest `<harness>_seeds` runs it once over
#   its committed seeds.
# - otherwise (added by tests/CMakeLists.txt, any compiler): `<harness>_replay` links
#   replay_main.cc instead and CTest `<harness>_replay` replays the committed seeds — a
#   regression test in the Release build and, under scripts/sanitize.sh, with ASan/UBSan.
set(DOB_FUZZ_HARNESSES fuzz_decode_g_lower fuzz_decode_family fuzz_decode_batch_sweep fuzz_handle fuzz_http_bytes)
foreach(h IN LISTS DOB_FUZZ_HARNESSES)
  if(DOB_FUZZ)
    set(target ${h})
    add_executable(${target} ${h}.cc)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    set(test ${h}_seeds)
    add_test(NAME ${test} COMMAND ${target} -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${h})
  else()
    set(target ${h}_replay)
    add_executable(${target} ${h}.cc replay_main.cc)
    set(test ${h}_replay)
    add_test(NAME ${test} COMMAND ${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${h})
  endif()
  target_link_libraries(${target} PRIVATE dob::server nlohmann_json::nlohmann_json)
  # The harnesses drive private parts of the modules on purpose (white-box).
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/server/src
                                               ${PROJECT_SOURCE_DIR}/proto/src)
  if(h STREQUAL "fuzz_http_bytes")
    target_link_libraries(${target} PRIVATE Boost::headers)  # Beast: server/src/detail/request_parser.h
  endif()
  set_tests_properties(${test} PROPERTIES TIMEOUT 300)
endforeach()
