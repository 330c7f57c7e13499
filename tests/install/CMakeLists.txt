# tests/install — the one version, the install tree and the documented scale-out recipes and the README examples.
#   version_test          DobVersion() (server/version.h) is CMake's project(VERSION) and the
#                         info.version of the OpenAPI document the server sends
#   install_test          cmake --install into a temporary prefix: the tree, the installed
#                         binaries on an installed example, --version, the man pages rendered
#   readme_recipes_test   the README's "Install" and docs/api.md's "Running a big study" commands,
#                         extracted and run as written on a generated 3,000-line study
#   readme_examples_test  the README's examples, run as written, their answers checked
dob_add_test(version_test SOURCES version_test.cc LIBS dob::server nlohmann_json::nlohmann_json)
target_compile_definitions(version_test PRIVATE DOB_PROJECT_VERSION="${PROJECT_VERSION}")

add_test(NAME install_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} ${PROJECT_VERSION})
set_tests_properties(install_test PROPERTIES TIMEOUT 120)
add_test(NAME readme_recipes_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/readme_recipes_test.sh ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(readme_recipes_test PROPERTIES TIMEOUT 300)

# The README's examples, run as written against a dob-server on 127.0.0.1; their shown answers are
# checked field by field (readme_example_check).
add_executable(readme_example_check readme_example_check.cc)
target_link_libraries(readme_example_check PRIVATE nlohmann_json::nlohmann_json)
add_test(NAME readme_examples_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/readme_examples_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE:readme_example_check>)
set_tests_properties(readme_examples_test PROPERTIES TIMEOUT 120)
