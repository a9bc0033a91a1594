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
gtest_discover_tests(test_capture_genicam_decoding TEST_PREFIX "genicam." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

# Against Aravis's fake GigE Vision camera on 127.0.0.1. Only one fake camera can listen there,
# so every test of this executable holds the same resource lock.
find_program(PDK_ARV_FAKE_GV_CAMERA arv-fake-gv-camera-0.8)
if(NOT PDK_ARV_FAKE_GV_CAMERA)
  message(WARNING "arv-fake-gv-camera-0.8 (aravis-tools) not found: the GenICamCapture tests "
                  "against the fake camera will fail until it is installed")
endif()
add_executable(test_capture_genicam_fake_camera fake_camera_test.cpp)
target_link_libraries(test_capture_genicam_fake_camera PRIVATE pdk_capture_genicam_core
  PkgConfig::ARAVIS GTest::gtest_main)
target_compile_options(test_capture_genicam_fake_camera PRIVATE -Wall -Wextra)
target_compile_definitions(test_capture_genicam_fake_camera PRIVATE
  PDK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PDK_ARV_FAKE_GV_CAMERA="${PDK_ARV_FAKE_GV_CAMERA}"
  PDK_CAPTURE_GENICAM_PLUGIN="$<TARGET_FILE:pdk_capture_genicam>")
add_dependencies(test_capture_genicam_fake_camera pdk_capture_genicam)
gtest_discover_tests(test_capture_genicam_fake_camera TEST_PREFIX "genicam." DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 60 RESOURCE_LOCK arv_fake_gv_camera_127_0_0_1)
