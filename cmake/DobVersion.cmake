# The version, from one place: project(dob_robust VERSION ...) above. configure_file rewrites the
# generated header only when the version changes, so a reconfigure does not rebuild everything.
# dob::version holds server/src/version.cc (dob::DobVersion(), server/version.h); the top level links it
# into dob::server, so both binaries and every handler can print it.
configure_file(${PROJECT_SOURCE_DIR}/cmake/dob_version_config.h.in
               ${PROJECT_BINARY_DIR}/generated/dob_version_config.h @ONLY)
add_library(dob_version STATIC ${PROJECT_SOURCE_DIR}/server/src/version.cc)
add_library(dob::version ALIAS dob_version)
target_include_directories(dob_version PUBLIC ${PROJECT_SOURCE_DIR}/server/include PRIVATE ${PROJECT_BINARY_DIR}/generated)
