# End-to-end: the bundled demo archive validates and its virtual cell runs through the CLI.
add_test(NAME demo_archive_validates
  COMMAND pdk --plugin-dir ${PDK_BUILD_PLUGIN_DIR} validate ${PDK_DEMO_ARCHIVE})
set_tests_properties(demo_archive_validates PROPERTIES PASS_REGULAR_EXPRESSION "^ok: ")

add_test(NAME demo_run_clears_the_bin
  COMMAND ${CMAKE_COMMAND}
    -DPDK=$<TARGET_FILE:pdk> -DPLUGINS=${PDK_BUILD_PLUGIN_DIR} -DARCHIVE=${PDK_DEMO_ARCHIVE}
    -DREPORT=${CMAKE_CURRENT_BINARY_DIR}/demo_report.json
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_demo_run.cmake)
set_tests_properties(demo_run_clears_the_bin PROPERTIES TIMEOUT 600)
