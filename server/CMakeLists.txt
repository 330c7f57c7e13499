# dob::server — transport only: handlers, the HTTP server (Boost.Beast/Asio, private to
# src/http_server.cc and src/detail/request_parser.cc), the two binaries.
add_library(dob_server src/handlers.cc src/problem.cc src/family_handler.cc src/window_handler.cc src/config_flags.cc
            src/http_server.cc
            src/static_handler.cc ${CMAKE_CURRENT_BINARY_DIR}/embedded_dashboard.cc
            ${CMAKE_CURRENT_BINARY_DIR}/embedded_openapi.cc)
add_library(dob::server ALIAS dob_server)
target_include_directories(dob_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(dob_server PUBLIC dob::proto PRIVATE Boost::headers Threads::Threads)
# POST /v1/batch, POST /v1/sweep (ordered worker pool), operations (limits, metrics, CORS), the
# door (routes and the checks before a body is read) and the request parser.
target_sources(dob_server PRIVATE src/batch_handler.cc src/sweep_handler.cc src/ordered_runner.cc src/operations.cc
                                  src/http_routes.cc src/detail/request_parser.cc)

# GET / and GET /openapi.json serve files compiled in at build time (dashboard/embed.cmake turns
# each into a byte array; the dashboard gets the paper examples inlined): no run-time file reads.
set(DOB_EMBED ${CMAKE_CURRENT_SOURCE_DIR}/dashboard/embed.cmake)
set(DOB_EXAMPLES examples/paper-interval.json examples/paper-affine.json)
list(TRANSFORM DOB_EXAMPLES PREPEND ${PROJECT_SOURCE_DIR}/ OUTPUT_VARIABLE DOB_EXAMPLE_FILES)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/embedded_dashboard.cc
  COMMAND ${CMAKE_COMMAND} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/dashboard/index.html
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/embedded_dashboard.cc -DFUNCTION=DashboardHtml
          -DINLINE=examples/paper-interval.json|examples/paper-affine.json -DBASE=${PROJECT_SOURCE_DIR} -DCSP=ON
          -P ${DOB_EMBED}
  DEPENDS ${DOB_EMBED} ${CMAKE_CURRENT_SOURCE_DIR}/dashboard/index.html ${DOB_EXAMPLE_FILES}
  COMMENT "Embedding server/dashboard/index.html" VERBATIM)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/embedded_openapi.cc
  COMMAND ${CMAKE_COMMAND} -DINPUT=${PROJECT_SOURCE_DIR}/proto/schema/openapi.json
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/embedded_openapi.cc -DFUNCTION=OpenApiJson -P ${DOB_EMBED}
  DEPENDS ${DOB_EMBED} ${PROJECT_SOURCE_DIR}/proto/schema/openapi.json
  COMMENT "Embedding proto/schema/openapi.json" VERBATIM)

add_executable(dob-server src/server_main.cc)
target_link_libraries(dob-server PRIVATE dob::server Threads::Threads ${DOB_FAST_MALLOC})
add_executable(dob-analyze src/analyze_main.cc)
target_link_libraries(dob-analyze PRIVATE dob::server ${DOB_FAST_MALLOC})
