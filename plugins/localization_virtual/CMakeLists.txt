# VirtualLocalization: ground-truth poses of a simulated frame, with noise, misses and false
# detections, so the rest of a pipeline can be judged before a real localizer is tuned.
add_library(pdk_localization_virtual_core STATIC virtual_localization.cpp)
target_link_libraries(pdk_localization_virtual_core PUBLIC pdk_engine)
set_target_properties(pdk_localization_virtual_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

pdk_add_plugin(pdk_localization_virtual SOURCES plugin.cpp LIBRARIES pdk_localization_virtual_core)

if(PDK_BUILD_TESTS)
  include(GoogleTest)
  add_executable(test_localization_virtual test/virtual_localization_test.cpp)
  target_link_libraries(test_localization_virtual PRIVATE pdk_localization_virtual_core GTest::gtest_main)
  gtest_discover_tests(test_localization_virtual)
endif()
