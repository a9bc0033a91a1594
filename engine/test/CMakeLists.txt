# Unit tests of the engine, one executable per module.
function(pdk_engine_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE pdk_engine GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE PDK_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30)
endfunction()
include(GoogleTest)

pdk_engine_test(test_params params_test.cpp)
