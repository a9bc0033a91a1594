# LCCPLocalization: supervoxels + LCCP segmentation (PCL), ICP of the part model per segment,
# verification against the scene. PCL through pkg-config only (PLATFORM-NOTES trap 2).
find_package(PkgConfig REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
pkg_check_modules(PCL_LCCP REQUIRED IMPORTED_TARGET
  pcl_segmentation pcl_features pcl_filters pcl_kdtree pcl_search pcl_common)

add_library(pdk_localization_lccp_core STATIC
  lccp_localization.cpp
  lccp_segmenter.cpp
  lccp_settings.cpp
  model_fitter.cpp
)
set_target_properties(pdk_localization_lccp_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(pdk_localization_lccp_core
  PUBLIC pdk_engine pdk_localization_common
  PRIVATE PkgConfig::PCL_LCCP OpenMP::OpenMP_CXX)
target_compile_options(pdk_localization_lccp_core PRIVATE -Wall -Wextra)

pdk_add_plugin(pdk_localization_lccp SOURCES plugin.cpp LIBRARIES pdk_localization_lccp_core)

if(PDK_BUILD_TESTS AND TARGET pdk_capture_virtual_core)
  include(GoogleTest)
  add_executable(test_localization_lccp test/lccp_localization_test.cpp)
  target_link_libraries(test_localization_lccp PRIVATE
    pdk_localization_lccp_core pdk_capture_virtual_core GTest::gtest_main)
  target_compile_definitions(test_localization_lccp PRIVATE PDK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(test_localization_lccp DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()

# The Localization conformance suite on a VirtualCapture pile of the demo cell.
if(PDK_BUILD_TESTS AND TARGET pdk_capture_virtual)
  add_executable(test_localization_lccp_conformance test/lccp_conformance_test.cpp)
  target_link_libraries(test_localization_lccp_conformance PRIVATE pdk_engine pdk_io GTest::gtest_main)
  target_compile_definitions(test_localization_lccp_conformance PRIVATE
    PDK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PDK_BUILD_PLUGIN_DIR="${PDK_BUILD_PLUGIN_DIR}")
  add_dependencies(test_localization_lccp_conformance pdk_localization_lccp pdk_capture_virtual)
  gtest_discover_tests(test_localization_lccp_conformance DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 600)
endif()
