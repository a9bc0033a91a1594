# End-to-end: the bundled demo archives validate and their virtual cell runs through the CLI:
# demo.pdk with perception (PPFLocalization, PassiveGripperGrasping, capture ahead) and
# demo_ground_truth.pdk told where the parts are; and the second example cell, ur10_ring.pdk
# (a UR10-class arm from a ROS-style description package, 10 counterbored rings, the same
# perception pipeline at the defaults), one seed to an empty bin.
foreach(archive demo demo_ground_truth)
  if(archive STREQUAL "demo")
    set(file ${PDK_DEMO_ARCHIVE})
  else()
    set(file ${PDK_DEMO_GROUND_TRUTH_ARCHIVE})
  endif()
  add_test(NAME ${archive}_archive_validates
    COMMAND pdk --plugin-dir ${PDK_BUILD_PLUGIN_DIR} validate ${file})
  set_tests_properties(${archive}_archive_validates PROPERTIES PASS_REGULAR_EXPRESSION "^ok: ")
  add_test(NAME ${archive}_run_clears_the_bin
    COMMAND ${CMAKE_COMMAND}
      -DPDK=$<TARGET_FILE:pdk> -DPLUGINS=${PDK_BUILD_PLUGIN_DIR} -DARCHIVE=${file}
      -DREPORT=${CMAKE_CURRENT_BINARY_DIR}/${archive}_report.json
      -P ${CMAKE_CURRENT_SOURCE_DIR}/check_demo_run.cmake)
  set_tests_properties(${archive}_run_clears_the_bin PROPERTIES TIMEOUT 600)
endforeach()

add_test(NAME ur10_ring_archive_validates
  COMMAND pdk --plugin-dir ${PDK_BUILD_PLUGIN_DIR} validate ${PDK_UR10_RING_ARCHIVE})
set_tests_properties(ur10_ring_archive_validates PROPERTIES PASS_REGULAR_EXPRESSION "^ok: ")
add_test(NAME ur10_ring_run_clears_the_bin
  COMMAND ${CMAKE_COMMAND}
    -DPDK=$<TARGET_FILE:pdk> -DPLUGINS=${PDK_BUILD_PLUGIN_DIR} -DARCHIVE=${PDK_UR10_RING_ARCHIVE}
    -DPICKS=10 -DSEED=1 -DREPORT=${CMAKE_CURRENT_BINARY_DIR}/ur10_ring_report.json
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_demo_run.cmake)
set_tests_properties(ur10_ring_run_clears_the_bin PROPERTIES TIMEOUT 600)
