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
