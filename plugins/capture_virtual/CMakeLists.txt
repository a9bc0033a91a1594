# VirtualCapture: simulated structured-light camera over a physics-settled pile of parts.
find_package(Bullet REQUIRED)
find_package(embree 3 REQUIRED)

# The implementation as a static library, so tests and benchmarks can drive its parts directly.
add_library(pdk_capture_virtual_core STATIC
  triangle_mesh.cpp
  mesh_loader.cpp
  box_decomposition.cpp
  part_collision_model.cpp
  bin_geometry.cpp
  bin_physics.cpp
  pile_generator.cpp
  structured_light_renderer.cpp
  virtual_capture_settings.cpp
  virtual_pile.cpp
  virtual_capture.cpp
)
set_target_properties(pdk_capture_virtual_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(pdk_capture_virtual_core SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS})
target_link_libraries(pdk_capture_virtual_core
  PUBLIC pdk_engine
  PRIVATE embree ${BULLET_LIBRARIES})
target_compile_options(pdk_capture_virtual_core PRIVATE -Wall -Wextra)

pdk_add_plugin(pdk_capture_virtual
  SOURCES plugin.cpp
  LIBRARIES pdk_capture_virtual_core)

if(PDK_BUILD_TESTS)
  include(GoogleTest)
  function(pdk_capture_virtual_test name)
    add_executable(${name} ${ARGN})
    target_link_libraries(${name} PRIVATE pdk_capture_virtual_core GTest::gtest_main)
    target_compile_definitions(${name} PRIVATE
      PDK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      PDK_CAPTURE_VIRTUAL_PLUGIN="$<TARGET_FILE:pdk_capture_virtual>")
    add_dependencies(${name} pdk_capture_virtual)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endfunction()

  pdk_capture_virtual_test(test_capture_virtual_physics
    test/mesh_test.cpp test/physics_test.cpp)
  pdk_capture_virtual_test(test_capture_virtual_renderer test/renderer_test.cpp)
  pdk_capture_virtual_test(test_capture_virtual_service test/service_test.cpp)
endif()
