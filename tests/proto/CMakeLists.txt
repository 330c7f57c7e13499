# tests/proto — the wire: JSON reader, request decoder, response/problem encoders.
dob_add_test(proto_json_reader_test SOURCES json_reader_test.cc LIBS dob::proto)
dob_add_test(proto_request_test SOURCES request_test.cc wire_pointer_test.cc LIBS dob::proto)
dob_add_test(proto_response_test SOURCES response_test.cc LIBS dob::proto nlohmann_json::nlohmann_json)
dob_add_test(proto_family_test SOURCES family_request_test.cc family_response_test.cc
             LIBS dob::proto nlohmann_json::nlohmann_json)
# POST /v1/batch lines and POST /v1/sweep requests (proto/batch.h, proto/sweep.h).
dob_add_test(proto_batch_sweep_test SOURCES batch_sweep_test.cc LIBS dob::proto nlohmann_json::nlohmann_json)
# POST /v1/window (proto/window_request.h, proto/window_response.h).
dob_add_test(proto_window_test SOURCES window_test.cc LIBS dob::proto nlohmann_json::nlohmann_json)
