# ReplayCapture: plays recorded frames (engine/io's FrameRecorder layout) back as a camera.
add_library(pdk_capture_replay_core STATIC replay_capture.cpp)
set_target_properties(pdk_capture_replay_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(pdk_capture_replay_core PUBLIC pdk_engine PRIVATE pdk_io)
target_compile_options(pdk_capture_replay_core PRIVATE -Wall -Wextra)

pdk_add_plugin(pdk_capture_replay SOURCES plugin.cpp LIBRARIES pdk_capture_replay_core pdk_io)

if(PDK_BUILD_TESTS)
  include(GoogleTest)
  add_executable(test_capture_replay test/replay_capture_test.cpp)
  target_link_libraries(test_capture_replay PRIVATE pdk_capture_replay_core pdk_io GTest::gtest_main)
  target_compile_definitions(test_capture_replay PRIVATE
    PDK_CAPTURE_REPLAY_PLUGIN="$<TARGET_FILE:pdk_capture_replay>")
  add_dependencies(test_capture_replay pdk_capture_replay)
  gtest_discover_tests(test_capture_replay DISCOVERY_TIMEOUT 60)
endif()
