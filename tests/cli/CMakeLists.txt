# End-to-end tests of the `pdk` archive sub-commands (validate, pack, unpack) on the
# malformed-archive catalogue shared with engine/archive/test.
add_executable(pdk_make_archive_catalogue make_archive_catalogue.cpp)
target_link_libraries(pdk_make_archive_catalogue PRIVATE pdk_engine libzip::zip)

add_test(NAME cli_archive
         COMMAND ${CMAKE_COMMAND}
                 -DPDK=$<TARGET_FILE:pdk>
                 -DMAKE_CATALOGUE=$<TARGET_FILE:pdk_make_archive_catalogue>
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli_archive
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_archive_cli.cmake)

# `pdk reach` on the demo archive: table, CSV, PNG, determinism, typed errors.
add_test(NAME cli_reach
         COMMAND ${CMAKE_COMMAND}
                 -DPDK=$<TARGET_FILE:pdk>
                 -DARCHIVE=${PDK_DEMO_ARCHIVE}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli_reach
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_reach_cli.cmake)

# `pdk validate` on copies of the demo cell with one mistake each.
add_test(NAME cli_validate
         COMMAND ${CMAKE_COMMAND}
                 -DPDK=$<TARGET_FILE:pdk>
                 -DARCHIVE=${PDK_DEMO_ARCHIVE}
                 -DPLUGIN_DIR=${PDK_BUILD_PLUGIN_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli_validate
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_validate_cli.cmake)

# `pdk sweep`: a parameter sweep over a small dataset made by `pdk dataset`.
add_executable(test_sweep_cli sweep_cli_test.cpp)
target_link_libraries(test_sweep_cli PRIVATE GTest::gtest_main)
target_compile_definitions(test_sweep_cli PRIVATE
  PDK_CLI="$<TARGET_FILE:pdk>"
  PDK_DEMO_ARCHIVE="${PDK_DEMO_ARCHIVE}"
  PDK_PLUGIN_DIR="${PDK_BUILD_PLUGIN_DIR}")
add_dependencies(test_sweep_cli pdk pdk_demo_archive)
foreach(plugin pdk_capture_virtual pdk_localization_virtual)
  if(TARGET ${plugin})
    add_dependencies(test_sweep_cli ${plugin})
  endif()
endforeach()
include(GoogleTest)
gtest_discover_tests(test_sweep_cli DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)

# The studies' outputs for fixed seeds stay what they were (studies_golden/; measured time
# columns left out of the comparison, everything else byte for byte).
add_test(NAME cli_studies_golden
         COMMAND ${CMAKE_COMMAND}
                 -DPDK=$<TARGET_FILE:pdk>
                 -DARCHIVE=${PDK_DEMO_ARCHIVE}
                 -DPLUGIN_DIR=${PDK_BUILD_PLUGIN_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli_studies_golden
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_studies_golden.cmake)
set_tests_properties(cli_studies_golden PROPERTIES TIMEOUT 300)
