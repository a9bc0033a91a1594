# pdk_robot_link: the robot link protocol (framing, messages), its TCP transport on POSIX sockets
# and the server that puts a RobotControl behind it. Qt-free; used by the SocketRobotControl
# plugin and by `pdk robot-sim`.
add_library(pdk_robot_link STATIC wire.cpp messages.cpp tcp_link.cpp robot_server.cpp)
target_link_libraries(pdk_robot_link PUBLIC pdk_engine Threads::Threads)
set_target_properties(pdk_robot_link PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(pdk_robot_link PRIVATE -Wall -Wextra)

if(PDK_BUILD_TESTS)
  include(GoogleTest)
  add_executable(test_robot_link_protocol test/protocol_test.cpp)
  target_link_libraries(test_robot_link_protocol PRIVATE pdk_robot_link GTest::gtest_main)
  gtest_discover_tests(test_robot_link_protocol DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60)
endif()
