# Man pages and the install tree (README "Install"). `cmake --install BUILD --prefix P` puts
#   P/bin/dob-server, P/bin/dob-analyze
#   P/share/man/man1/dob-server.1, P/share/man/man1/dob-analyze.1
#   P/share/dob-robust/examples/*.json, *.ndjson
# The pages are generated at build time from each binary's --help (cmake/help2man.cmake), so they
# cannot drift from the flags; tests/install/install_test.sh installs into a temporary prefix
# and checks the tree, the installed binaries and the rendered pages.
include(GNUInstallDirs)

set(DOB_MAN_SUMMARY_dob-analyze "exact robust-stability sets of disturbance-observer bandwidths, offline")
set(DOB_MAN_SUMMARY_dob-server "the dob-robust HTTP service: exact robust-stability sets of disturbance-observer bandwidths")
set(DOB_MAN_PAGES "")
foreach(program dob-analyze dob-server)
  set(page ${PROJECT_BINARY_DIR}/man/${program}.1)
  add_custom_command(OUTPUT ${page}
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:${program}> -DNAME=${program}
            -DSUMMARY=${DOB_MAN_SUMMARY_${program}} -DVERSION=${PROJECT_VERSION} -DOUTPUT=${page}
            -P ${PROJECT_SOURCE_DIR}/cmake/help2man.cmake
    DEPENDS ${program} ${PROJECT_SOURCE_DIR}/cmake/help2man.cmake
    COMMENT "Man page ${program}.1 from ${program} --help" VERBATIM)
  list(APPEND DOB_MAN_PAGES ${page})
endforeach()
add_custom_target(dob_man_pages ALL DEPENDS ${DOB_MAN_PAGES})

install(TARGETS dob-server dob-analyze RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${DOB_MAN_PAGES} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/ DESTINATION ${CMAKE_INSTALL_DATADIR}/dob-robust/examples
        FILES_MATCHING PATTERN "*.json" PATTERN "*.ndjson")
