# tests/server — handlers without sockets, the HTTP server over 127.0.0.1, the dob-analyze CLI.
dob_add_test(server_handlers_test SOURCES handlers_test.cc problem_test.cc LIBS dob::server nlohmann_json::nlohmann_json)
dob_add_test(server_http_test SOURCES http_test.cc
             LIBS dob::server PkgConfig::HTTPLIB nlohmann_json::nlohmann_json Threads::Threads)
# The door (server/http_routes.h) and the request parser (server/src/detail/request_parser.h,
# white-box) without sockets; the HTTP layer against slow, idle, malicious and departing clients
# over 127.0.0.1 (server/http_server.h).
dob_add_test(server_http_routes_test SOURCES http_routes_test.cc request_parser_test.cc
             LIBS dob::server Boost::headers nlohmann_json::nlohmann_json PRIVATE_OF server)
dob_add_test(server_http_robustness_test SOURCES http_robustness_test.cc
             LIBS dob::server nlohmann_json::nlohmann_json Threads::Threads)

# The CLI: exit codes and stdout of the built dob-analyze (docs/api.md "CLI").
add_test(NAME server_cli_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:dob-analyze> ${PROJECT_SOURCE_DIR})
set_tests_properties(server_cli_test PROPERTIES TIMEOUT 120)

# POST /v1/family: the handler without sockets, the route over 127.0.0.1, dob-analyze --family.
dob_add_test(server_family_test SOURCES family_handler_test.cc family_http_test.cc
             LIBS dob::server PkgConfig::HTTPLIB nlohmann_json::nlohmann_json Threads::Threads)
add_test(NAME server_family_cli_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/family_cli_test.sh $<TARGET_FILE:dob-analyze> ${PROJECT_SOURCE_DIR})
set_tests_properties(server_family_cli_test PROPERTIES TIMEOUT 120)

# POST /v1/window: the handler without sockets, the route over 127.0.0.1, dob-analyze --window
# (tests/server/family_cli_test.sh).
dob_add_test(server_window_test SOURCES window_handler_test.cc window_http_test.cc
             LIBS dob::server PkgConfig::HTTPLIB nlohmann_json::nlohmann_json Threads::Threads)

# GET / and GET /openapi.json: the handlers, and the OpenAPI document checked against the routes,
# the decoders' accepted fields and real answers (tests/server/static_handler_test.cc).
dob_add_test(server_static_test SOURCES static_handler_test.cc LIBS dob::server nlohmann_json::nlohmann_json)
# The dashboard end to end in headless Chromium against dob-server (tests/dashboard).
add_test(NAME dashboard_test
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/dashboard/dashboard_test.sh $<TARGET_FILE:dob-server>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(dashboard_test PROPERTIES TIMEOUT 300)

# POST /v1/batch, POST /v1/sweep and operations (server/batch_handler.h, sweep_handler.h,
# ordered_runner.h, operations.h): handlers without sockets, then over 127.0.0.1, then the CLI.
dob_add_test(server_ops_test SOURCES ordered_runner_test.cc batch_sweep_handler_test.cc operations_test.cc
             LIBS dob::server nlohmann_json::nlohmann_json Threads::Threads)
dob_add_test(server_ops_http_test SOURCES ops_http_test.cc segments_http_test.cc
             LIBS dob::server PkgConfig::HTTPLIB nlohmann_json::nlohmann_json Threads::Threads)
add_test(NAME server_batch_cli_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/batch_cli_test.sh $<TARGET_FILE:dob-analyze> ${PROJECT_SOURCE_DIR})
set_tests_properties(server_batch_cli_test PROPERTIES TIMEOUT 120)

# docs/reverse-proxy.md's nginx recipe, run as the doc writes it: a private nginx on loopback
# terminates TLS (throwaway certificate) in front of dob-server (nginx-light, openssl, curl).
add_test(NAME server_reverse_proxy_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/reverse_proxy_test.sh $<TARGET_FILE:dob-server> ${PROJECT_SOURCE_DIR})
set_tests_properties(server_reverse_proxy_test PROPERTIES TIMEOUT 60)
