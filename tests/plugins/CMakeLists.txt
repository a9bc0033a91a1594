# Test plugins for the plugin loader: good ones, and one broken library per way a plugin can be
# wrong. They go to build/test_plugins/{good,broken}, never to the production plugin folder.
set(PDK_TEST_PLUGIN_GOOD_DIR ${CMAKE_BINARY_DIR}/test_plugins/good)
set(PDK_TEST_PLUGIN_BROKEN_DIR ${CMAKE_BINARY_DIR}/test_plugins/broken)

pdk_add_plugin(test_services
  SOURCES good/plugin.cpp good/test_capture.cpp good/test_localization.cpp good/test_grasping.cpp
  OUTPUT_DIR ${PDK_TEST_PLUGIN_GOOD_DIR} NO_INSTALL)
pdk_add_plugin(test_services_extra
  SOURCES good2/extra_services.cpp
  OUTPUT_DIR ${PDK_TEST_PLUGIN_GOOD_DIR} NO_INSTALL)

set(broken_plugins abi_mismatch struct_size no_entry throws duplicate_name self_duplicate
                   plugin_name_clash)
set(test_plugin_targets test_services test_services_extra)
foreach(broken IN LISTS broken_plugins)
  pdk_add_plugin(test_broken_${broken}
    SOURCES broken/${broken}.cpp
    OUTPUT_DIR ${PDK_TEST_PLUGIN_BROKEN_DIR} NO_INSTALL)
  list(APPEND test_plugin_targets test_broken_${broken})
endforeach()

# A file named like a library that holds no ELF image.
set(garbage_library ${PDK_TEST_PLUGIN_BROKEN_DIR}/libtest_broken_garbage.so)
add_custom_command(OUTPUT ${garbage_library}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${PDK_TEST_PLUGIN_BROKEN_DIR}
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/broken/not_a_library.bin
          ${garbage_library}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/broken/not_a_library.bin
  COMMENT "Copying a garbage file named like a plugin library")

# Everything the loader tests need; test_plugin_registry depends on it.
add_custom_target(pdk_test_plugins ALL DEPENDS ${test_plugin_targets} ${garbage_library})

# `pdk plugins --json` lists both good plugins with their schemas.
add_test(NAME pdk_plugins_json_lists_test_plugins
  COMMAND ${CMAKE_COMMAND} -DPDK=$<TARGET_FILE:pdk> -DPLUGIN_DIR=${PDK_TEST_PLUGIN_GOOD_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_plugins_json.cmake)
# `pdk plugins --strict` fails on the broken folder and names a broken library; without
# --strict it warns about every broken library and succeeds.
add_test(NAME pdk_plugins_strict_fails_on_broken
  COMMAND ${CMAKE_COMMAND} -DPDK=$<TARGET_FILE:pdk> -DPLUGIN_DIR=${PDK_TEST_PLUGIN_BROKEN_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_plugins_strict.cmake)
set_tests_properties(pdk_plugins_json_lists_test_plugins pdk_plugins_strict_fails_on_broken
  PROPERTIES LABELS "plugin;cli" TIMEOUT 60)
