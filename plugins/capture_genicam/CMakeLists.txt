# GenICamCapture: GigE Vision and USB3 Vision cameras through Aravis (Capture2D and Capture3D).
find_package(PkgConfig REQUIRED)
pkg_check_modules(ARAVIS REQUIRED IMPORTED_TARGET aravis-0.8)

# The 3D and grey decoding, pure functions on buffers, tested without a camera.
add_library(pdk_capture_genicam_decoding STATIC scan3d_decoding.cpp gray_decoding.cpp
  frame_intrinsics.cpp)
set_target_properties(pdk_capture_genicam_decoding PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(pdk_capture_genicam_decoding PUBLIC pdk_engine)
target_compile_options(pdk_capture_genicam_decoding PRIVATE -Wall -Wextra)

add_library(pdk_capture_genicam_core STATIC
  genicam_settings.cpp
  device_thread.cpp
  aravis_camera.cpp
  genicam_capture.cpp)
set_target_properties(pdk_capture_genicam_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(pdk_capture_genicam_core
  PUBLIC pdk_engine pdk_capture_genicam_decoding Threads::Threads
  PRIVATE PkgConfig::ARAVIS)
target_compile_options(pdk_capture_genicam_core PRIVATE -Wall -Wextra)

pdk_add_plugin(pdk_capture_genicam SOURCES plugin.cpp LIBRARIES pdk_capture_genicam_core)

if(PDK_BUILD_TESTS)
  add_subdirectory(test)
endif()
