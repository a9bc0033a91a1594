# pdk_io: point clouds (PCD, PLY), images (PNG, float TIFF), recorded frames, run recordings and
# BOP datasets (written and read back). A separate library so that the engine itself carries no
# PCL or OpenCV; both stay private here and never appear in its headers.
find_package(PkgConfig REQUIRED)
pkg_check_modules(PCL_IO REQUIRED IMPORTED_TARGET pcl_io pcl_common)
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
find_package(assimp REQUIRED)

add_library(pdk_io SHARED
  atomic_file.cpp
  cloud_io.cpp
  pcd_header.cpp
  sensor_view.cpp
  image_io.cpp
  frame_json.cpp
  frame_recorder.cpp
  run_recorder.cpp
  bop_writer.cpp
  bop_reader.cpp
  mesh_export.cpp
)
add_library(PickingDK::io ALIAS pdk_io)
set_target_properties(pdk_io PROPERTIES
  OUTPUT_NAME pdk_io
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  EXPORT_NAME io)
target_link_libraries(pdk_io
  PUBLIC pdk_engine
  PRIVATE PkgConfig::PCL_IO opencv_core opencv_imgcodecs assimp::assimp)
target_compile_options(pdk_io PRIVATE -Wall -Wextra)

if(PDK_BUILD_TESTS)
  include(GoogleTest)
  add_executable(test_io
    test/cloud_io_test.cpp
    test/image_io_test.cpp
    test/frame_recorder_test.cpp
    test/run_recorder_test.cpp
    test/bop_writer_test.cpp
    test/sensor_view_test.cpp)
  target_link_libraries(test_io PRIVATE pdk_io GTest::gtest_main)
  gtest_discover_tests(test_io DISCOVERY_TIMEOUT 60)
endif()

install(TARGETS pdk_io EXPORT PickingDKTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT sdk)
