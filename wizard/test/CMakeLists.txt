# The wizard's tests: the document model on its own, and the whole wizard driven end to end
# (the saved archive must pass `pdk validate` and `pdk run --cycles 0` must empty its bin).
# They render with VTK, so they run under xvfb-run (PLATFORM-NOTES trap 6).
find_package(Qt6 REQUIRED COMPONENTS Test)
find_program(XVFB_RUN xvfb-run)

function(pdk_wizard_test name source)
  add_executable(${name} ${source})
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE pdk_wizard_lib Qt6::Test)
  target_compile_definitions(${name} PRIVATE
    PDK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PDK_CLI="$<TARGET_FILE:pdk>"
    PDK_PLUGIN_DIR="${PDK_BUILD_PLUGIN_DIR}")
  add_dependencies(${name} pdk)
  # The plugins of the virtual demo cell, which the test builds again.
  foreach(plugin pdk_capture_virtual pdk_localization_virtual pdk_grasping_virtual
                 pdk_planning_interpolation pdk_planning_ompl pdk_robot_virtual pdk_gripper_virtual)
    if(TARGET ${plugin})
      add_dependencies(${name} ${plugin})
    endif()
  endforeach()
  if(XVFB_RUN)
    add_test(NAME ${name}
             COMMAND ${XVFB_RUN} -a -s "-screen 0 1920x1080x24" $<TARGET_FILE:${name}>)
  else()
    add_test(NAME ${name} COMMAND ${name})
  endif()
  set_tests_properties(${name} PROPERTIES TIMEOUT 600)
endfunction()

pdk_wizard_test(test_wizard_document document_test.cpp)
pdk_wizard_test(test_wizard_e2e wizard_e2e_test.cpp)
pdk_wizard_test(test_wizard_features wizard_features_test.cpp)
# "Test connection" against `pdk robot-sim` and the PLC emulator (tests/devices/) on loopback.
pdk_wizard_test(test_wizard_device_test device_test_test.cpp)
target_compile_definitions(test_wizard_device_test PRIVATE PDK_BUILD_PLUGIN_DIR="${PDK_BUILD_PLUGIN_DIR}"
  PDK_PLC_EMULATOR="${PROJECT_SOURCE_DIR}/tests/devices/plc_emulator.py" PDK_PYTHON3="/usr/bin/python3")
target_include_directories(test_wizard_device_test PRIVATE ${PROJECT_SOURCE_DIR})
if(TARGET pdk_modbus_common)  # the PLC emulator's fixture writes its test bench registers
  target_link_libraries(test_wizard_device_test PRIVATE pdk_modbus_common)
  target_compile_definitions(test_wizard_device_test PRIVATE PDK_HAVE_MODBUS)
endif()
foreach(plugin pdk_robot_socket pdk_robot_plc pdk_gripper_modbus)
  if(TARGET ${plugin})
    add_dependencies(test_wizard_device_test ${plugin})
  endif()
endforeach()
