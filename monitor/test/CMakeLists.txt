# The monitor's Qt Test: it renders with VTK, so it runs under xvfb-run (Mesa's software OpenGL).
find_package(Qt6 REQUIRED COMPONENTS Test)
add_executable(test_monitor monitor_test.cpp)
set_target_properties(test_monitor PROPERTIES AUTOMOC ON)
target_link_libraries(test_monitor PRIVATE pdk_monitor_core Qt6::Test)
target_compile_definitions(test_monitor PRIVATE
  PDK_DEMO_ARCHIVE="${CMAKE_BINARY_DIR}/resources/cells/demo.pdk")
# The demo archive and the plugins its pipeline names must exist before the test runs.
add_dependencies(test_monitor pdk_demo_archive pdk_capture_replay)
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_test(NAME test_monitor
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1920x1080x24" $<TARGET_FILE:test_monitor>)
else()
  add_test(NAME test_monitor COMMAND test_monitor)
endif()
set_tests_properties(test_monitor PROPERTIES TIMEOUT 900 LABELS gui)

# An archive's pipeline script in the monitor: the trust dialog, an untrusted script refused, a
# trusted one run by the pdk beside the test (python/CMakeLists.txt adds the module as a
# dependency: it is configured after the monitor).
add_executable(test_monitor_script script_trust_test.cpp)
set_target_properties(test_monitor_script PROPERTIES AUTOMOC ON)
target_link_libraries(test_monitor_script PRIVATE pdk_monitor_core Qt6::Test)
target_compile_definitions(test_monitor_script PRIVATE PDK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PDK_DEMO_GROUND_TRUTH_ARCHIVE="${CMAKE_BINARY_DIR}/resources/cells/demo_ground_truth.pdk")
add_dependencies(test_monitor_script pdk pdk_demo_archive)
if(XVFB_RUN)
  add_test(NAME test_monitor_script
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1920x1080x24" $<TARGET_FILE:test_monitor_script>)
else()
  add_test(NAME test_monitor_script COMMAND test_monitor_script)
endif()
set_tests_properties(test_monitor_script PROPERTIES TIMEOUT 600 LABELS "gui;python")

# The device strip against `pdk robot-sim` (tests/devices/robot_sim_process.hpp): connected, then
# a robot link lost mid-run.
add_executable(test_monitor_devices device_panel_test.cpp)
set_target_properties(test_monitor_devices PROPERTIES AUTOMOC ON)
target_link_libraries(test_monitor_devices PRIVATE pdk_monitor_core Qt6::Test)
target_include_directories(test_monitor_devices PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_monitor_devices PRIVATE PDK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PDK_CLI="$<TARGET_FILE:pdk>" PDK_BUILD_PLUGIN_DIR="${PDK_BUILD_PLUGIN_DIR}")
add_dependencies(test_monitor_devices pdk)
foreach(plugin pdk_robot_socket pdk_robot_virtual pdk_capture_virtual pdk_localization_virtual
               pdk_grasping_virtual pdk_planning_interpolation pdk_planning_ompl pdk_gripper_virtual)
  if(TARGET ${plugin})
    add_dependencies(test_monitor_devices ${plugin})
  endif()
endforeach()
if(XVFB_RUN)
  add_test(NAME test_monitor_devices
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1920x1080x24" $<TARGET_FILE:test_monitor_devices>)
else()
  add_test(NAME test_monitor_devices COMMAND test_monitor_devices)
endif()
set_tests_properties(test_monitor_devices PROPERTIES TIMEOUT 600 LABELS gui)
