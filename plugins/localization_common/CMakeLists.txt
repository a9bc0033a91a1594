# pdk_localization_common: what every localizer needs and no plugin should copy: part model
# sampling from CAD or a cloud, ROI cropping to the bin's inner volume, scene preparation
# (normals, voxel grids), a hash grid for neighbour queries, point-to-plane ICP, and hypothesis
# verification (support and free space). A static library linked into localization plugins.
add_library(pdk_localization_common STATIC
  point_grid.cpp
  model_cloud.cpp
  roi.cpp
  scene_cloud.cpp
  icp.cpp
  verification.cpp
  plausibility.cpp
)
find_package(OpenMP REQUIRED COMPONENTS CXX)
target_link_libraries(pdk_localization_common PUBLIC pdk_engine pdk_io PRIVATE OpenMP::OpenMP_CXX)
target_compile_options(pdk_localization_common PRIVATE -Wall -Wextra)
set_target_properties(pdk_localization_common PROPERTIES POSITION_INDEPENDENT_CODE ON)

if(PDK_BUILD_TESTS)
  include(GoogleTest)
  add_executable(test_localization_common test/localization_common_test.cpp)
  target_link_libraries(test_localization_common PRIVATE pdk_localization_common GTest::gtest_main)
  target_compile_definitions(test_localization_common PRIVATE PDK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(test_localization_common)
endif()
