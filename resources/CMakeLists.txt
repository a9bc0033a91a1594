# Bundled cells, packed into pipeline archives by the build (archives are not committed).
#   demo.pdk               the demo cell with perception: PPFLocalization and PassiveGripperGrasping
#   demo_ground_truth.pdk  the same cell told where the parts are (VirtualLocalization and
#                          VirtualGrasping): for planning and cycle-time studies
#   ur10_ring.pdk          the second example cell: a UR10-class arm from a ROS-style description
#                          package (package:// meshes, visual and collision folders), counterbored
#                          rings, the same perception pipeline at the defaults
file(GLOB_RECURSE demo_cell_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cells/demo/*)
set(PDK_DEMO_ARCHIVE ${CMAKE_BINARY_DIR}/resources/cells/demo.pdk CACHE INTERNAL "The demo cell archive")
set(PDK_DEMO_GROUND_TRUTH_ARCHIVE ${CMAKE_BINARY_DIR}/resources/cells/demo_ground_truth.pdk
    CACHE INTERNAL "The demo cell with ground-truth localization")
set(demo_ground_truth_pipeline ${CMAKE_CURRENT_SOURCE_DIR}/cells/demo_ground_truth.pipeline.json)
# The manifest records the versions of the plugins the demo pipelines use, so they build first.
set(demo_plugins)
foreach(plugin pdk_capture_virtual pdk_localization_virtual pdk_grasping_virtual
               pdk_localization_ppf pdk_grasping_gripper
               pdk_planning_interpolation pdk_planning_ompl pdk_robot_virtual pdk_gripper_virtual)
  if(TARGET ${plugin})
    list(APPEND demo_plugins ${plugin})
  endif()
endforeach()
add_custom_command(
  OUTPUT ${PDK_DEMO_ARCHIVE}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/resources/cells
  COMMAND pdk --quiet --plugin-dir ${PDK_BUILD_PLUGIN_DIR} pack ${CMAKE_CURRENT_SOURCE_DIR}/cells/demo
          -o ${PDK_DEMO_ARCHIVE}
  DEPENDS pdk ${demo_plugins} ${demo_cell_files}
  COMMENT "Packing the demo cell into resources/cells/demo.pdk"
  VERBATIM)
add_custom_command(
  OUTPUT ${PDK_DEMO_GROUND_TRUTH_ARCHIVE}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/resources/cells
  COMMAND pdk --quiet --plugin-dir ${PDK_BUILD_PLUGIN_DIR} pack ${CMAKE_CURRENT_SOURCE_DIR}/cells/demo
          --pipeline ${demo_ground_truth_pipeline} -o ${PDK_DEMO_GROUND_TRUTH_ARCHIVE}
  DEPENDS pdk ${demo_plugins} ${demo_cell_files} ${demo_ground_truth_pipeline}
  COMMENT "Packing the demo cell with ground-truth localization into resources/cells/demo_ground_truth.pdk"
  VERBATIM)
add_custom_target(pdk_demo_archive ALL DEPENDS ${PDK_DEMO_ARCHIVE} ${PDK_DEMO_GROUND_TRUTH_ARCHIVE})

file(GLOB_RECURSE ur10_ring_cell_files CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/cells/ur10_ring/*)
set(PDK_UR10_RING_ARCHIVE ${CMAKE_BINARY_DIR}/resources/cells/ur10_ring.pdk
    CACHE INTERNAL "The second example cell archive (UR10-class arm, counterbored rings)")
add_custom_command(
  OUTPUT ${PDK_UR10_RING_ARCHIVE}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/resources/cells
  COMMAND pdk --quiet --plugin-dir ${PDK_BUILD_PLUGIN_DIR} pack
          ${CMAKE_CURRENT_SOURCE_DIR}/cells/ur10_ring -o ${PDK_UR10_RING_ARCHIVE}
  DEPENDS pdk ${demo_plugins} ${ur10_ring_cell_files}
  COMMENT "Packing the UR10 ring cell into resources/cells/ur10_ring.pdk"
  VERBATIM)
add_custom_target(pdk_ur10_ring_archive ALL DEPENDS ${PDK_UR10_RING_ARCHIVE})
install(FILES ${PDK_DEMO_ARCHIVE} ${PDK_DEMO_GROUND_TRUTH_ARCHIVE} ${PDK_UR10_RING_ARCHIVE}
        DESTINATION ${CMAKE_INSTALL_DATADIR}/pickingdk/cells COMPONENT data)
# The robot programs of the robot link (SocketRobotControl): URScript and KRL, copied to the
# robot controller by hand (docs/devices.md).
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/robot_programs/
        DESTINATION ${CMAKE_INSTALL_DATADIR}/pickingdk/robot_programs COMPONENT data)
