# The Qt-free engine: types, services, parameters, plugin loader, cell, pipeline, archive.
configure_file(version.hpp.in ${CMAKE_BINARY_DIR}/generated/engine/version.hpp @ONLY)
configure_file(plugin/plugin_dirs_config.hpp.in
               ${CMAKE_BINARY_DIR}/generated/engine/plugin/plugin_dirs_config.hpp @ONLY)

add_library(pdk_engine SHARED
  core/error.cpp
  core/pose.cpp
  core/point_cloud.cpp
  core/image.cpp
  core/joint.cpp
  core/json_io.cpp
  params/schema.cpp
  services/service.cpp
  plugin/registry.cpp
  plugin/plugin_paths.cpp
  cell/cell_json.cpp
  sim/simulated_cell.cpp
  pipeline/pipeline_spec.cpp
  pipeline/validation.cpp
  pipeline/events.cpp
  pipeline/reports.cpp
  pipeline/runner.cpp
)
add_library(PickingDK::engine ALIAS pdk_engine)
set_target_properties(pdk_engine PROPERTIES
  OUTPUT_NAME pdk_engine
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  EXPORT_NAME engine)
target_include_directories(pdk_engine PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/pickingdk>)
target_compile_features(pdk_engine PUBLIC cxx_std_23)
target_link_libraries(pdk_engine
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE libzip::zip OpenSSL::Crypto ${CMAKE_DL_LIBS})
target_compile_options(pdk_engine PRIVATE -Wall -Wextra)

# Unit tests live next to the module they test: engine/<module>/test/*_test.cpp.
if(PDK_BUILD_TESTS)
  include(GoogleTest)
  function(pdk_engine_test name)
    add_executable(${name} ${ARGN})
    target_link_libraries(${name} PRIVATE pdk_engine GTest::gtest_main GTest::gmock)
    target_compile_definitions(${name} PRIVATE PDK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endfunction()

  pdk_engine_test(test_params params/test/params_test.cpp)
  pdk_engine_test(test_cell cell/test/cell_json_test.cpp)
  pdk_engine_test(test_pipeline pipeline/test/runner_test.cpp)
  target_compile_definitions(test_pipeline PRIVATE PDK_STATIC_PLUGIN)
endif()
