# SocketRobotControl: trajectories streamed over TCP to the robot program on the controller or to
# `pdk robot-sim`, by the robot link protocol (engine/robot_link).
add_library(pdk_robot_socket_core STATIC link_client.cpp socket_robot_control.cpp)
target_link_libraries(pdk_robot_socket_core PUBLIC pdk_engine pdk_robot_link)
set_target_properties(pdk_robot_socket_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(pdk_robot_socket_core PRIVATE -Wall -Wextra)

pdk_add_plugin(pdk_robot_socket SOURCES plugin.cpp LIBRARIES pdk_robot_socket_core)

if(PDK_BUILD_TESTS)
  include(GoogleTest)
  # Integration tests against `pdk robot-sim` on loopback: the RobotControl conformance suite and
  # one test per fault (robot not found, robot fault, link lost, garbage, oversized message,
  # unknown version, stalled state stream).
  add_executable(test_robot_socket test/socket_robot_test.cpp)
  target_link_libraries(test_robot_socket PRIVATE pdk_robot_socket_core GTest::gtest_main)
  target_include_directories(test_robot_socket PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(test_robot_socket PRIVATE
    PDK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PDK_BUILD_PLUGIN_DIR="${PDK_BUILD_PLUGIN_DIR}"
    PDK_CLI="$<TARGET_FILE:pdk>")
  add_dependencies(test_robot_socket pdk_robot_socket pdk_robot_virtual pdk)
  gtest_discover_tests(test_robot_socket DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
endif()
