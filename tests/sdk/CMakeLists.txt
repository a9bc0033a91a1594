# The installable SDK: install the engine, headers and pdk into a temporary prefix, build
# examples/plugin_example against it out of tree, and load the result with the installed pdk.
add_test(NAME sdk_install_builds_and_loads_example_plugin
  COMMAND ${CMAKE_COMMAND}
          -DBUILD_DIR=${CMAKE_BINARY_DIR}
          -DEXAMPLE_DIR=${PROJECT_SOURCE_DIR}/examples/plugin_example
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/sdk_install_test
          -DGENERATOR=${CMAKE_GENERATOR}
          -DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}
          -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
          -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/sdk_install_test.cmake)
set_tests_properties(sdk_install_builds_and_loads_example_plugin PROPERTIES
  LABELS "sdk;plugin" TIMEOUT 300)
