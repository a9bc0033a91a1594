# EdgeMatchingLocalization: thin plates from 2D edges of the grey image (OpenCV), back-projected
# through the organized cloud and fitted by PCA; ranked by pulling difficulty.
find_package(OpenCV REQUIRED COMPONENTS core imgproc)

add_library(pdk_localization_edge_core STATIC
  edge_candidates.cpp
  edge_localization.cpp
  edge_settings.cpp
  plate_fit.cpp
  plate_footprint.cpp
  pull_difficulty.cpp
)
set_target_properties(pdk_localization_edge_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(pdk_localization_edge_core PUBLIC pdk_engine PRIVATE opencv_core opencv_imgproc)
target_include_directories(pdk_localization_edge_core SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_options(pdk_localization_edge_core PRIVATE -Wall -Wextra)

pdk_add_plugin(pdk_localization_edge SOURCES plugin.cpp LIBRARIES pdk_localization_edge_core)

if(PDK_BUILD_TESTS AND TARGET pdk_capture_virtual_core)
  include(GoogleTest)
  add_executable(test_localization_edge test/edge_localization_test.cpp)
  target_link_libraries(test_localization_edge PRIVATE
    pdk_localization_edge_core pdk_capture_virtual_core GTest::gtest_main)
  target_compile_definitions(test_localization_edge PRIVATE
    PDK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PDK_EDGE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/test/data")
  gtest_discover_tests(test_localization_edge DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()
