include(GoogleTest)

# Decoding, intrinsics and camera choice on known buffers; needs VirtualCapture for the cloud.
add_executable(test_capture_genicam_decoding decoding_test.cpp)
target_link_libraries(test_capture_genicam_decoding PRIVATE pdk_capture_genicam_core
  GTest::gtest_main)
target_compile_options(test_capture_genicam_decoding PRIVATE -Wall -Wextra)
target_compile_definitions(test_capture_genicam_decoding PRIVATE
  PDK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PDK_BUILD_PLUGIN_DIR="${PDK_BUILD_PLUGIN_DIR}")
add_dependencies(test_capture_genicam_decoding pdk_capture_virtual)
gtest_discover_tests(test_capture_genicam_decoding DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
