# dob::proto — the wire: JSON reader, request decoders, response/problem encoders, NDJSON batch
# lines and sweeps. nlohmann::json is private: no public header (include/proto/) includes it;
# src/detail/ holds the private helpers (exact number forms, typed field readers).
add_library(dob_proto src/json_reader.cc src/json_fields.cc src/request.cc src/response.cc
            src/family_request.cc src/family_response.cc src/batch.cc src/sweep.cc src/wire_pointer.cc
            src/polynomial_fields.cc src/window_request.cc src/window_response.cc)
add_library(dob::proto ALIAS dob_proto)
target_include_directories(dob_proto PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(dob_proto PUBLIC dob::solvers PRIVATE nlohmann_json::nlohmann_json)
