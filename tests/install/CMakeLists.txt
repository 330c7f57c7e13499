# tests/install — the one version.
#   version_test          DobVersion() (server/version.h) is CMake's project(VERSION) and the
#                         info.version of the OpenAPI document the server sends
dob_add_test(version_test SOURCES version_test.cc LIBS dob::server nlohmann_json::nlohmann_json)
target_compile_definitions(version_test PRIVATE DOB_PROJECT_VERSION="${PROJECT_VERSION}")
