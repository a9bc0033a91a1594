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
  core/text.cpp
  core/heap.cpp
  geometry/mesh_loader.cpp
  geometry/part_geometry.cpp
  geometry/pose_error.cpp
  geometry/part_surface.cpp
  perception/floor_estimate.cpp
  perception/bin_floor.cpp
  grasping/grasp_candidates.cpp
  grasping/pick_order.cpp
  grasping/scene_cloud.cpp
  grasping/tool_clearance.cpp
  grasping/contact_geometry.cpp
  params/schema.cpp
  services/service.cpp
  plugin/registry.cpp
  plugin/device_info.cpp
  plugin/plugin_paths.cpp
  cell/cell_json.cpp
  sim/simulated_cell.cpp
  pipeline/pipeline_spec.cpp
  pipeline/validation.cpp
  pipeline/events.cpp
  pipeline/reports.cpp
  pipeline/runner.cpp
  pipeline/step_planning.cpp
  pipeline/pick_truth.cpp
  checks/cell_check.cpp
  checks/file_check.cpp
  checks/part_check.cpp
  checks/reach_check.cpp
  checks/bin_reach.cpp
  archive/sha256.cpp
  archive/manifest.cpp
  archive/entry_rules.cpp
  archive/requirements.cpp
  archive/archive_scan.cpp
  archive/archive_reader.cpp
  archive/archive_writer.cpp
  archive/script_trust.cpp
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

# Mesh files (STL, OBJ, PLY, DAE) through assimp, private to the engine.
find_package(assimp REQUIRED)
target_link_libraries(pdk_engine PRIVATE assimp::assimp)

# Robot model: URDF parsing (urdfdom) and inverse kinematics (orocos KDL), both private.
find_package(PkgConfig REQUIRED)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom console_bridge)
find_package(orocos_kdl REQUIRED)
target_sources(pdk_engine PRIVATE
  robot/robot_model.cpp
  robot/inverse_kinematics.cpp
  robot/urdf_loader.cpp)
target_include_directories(pdk_engine PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(pdk_engine PRIVATE PkgConfig::URDFDOM ${orocos_kdl_LIBRARIES})

# Collision checking (FCL, built with octomap) and motion timing; FCL stays private.
find_package(fcl REQUIRED)
target_sources(pdk_engine PRIVATE
  collision/collision_world.cpp
  collision/self_collision_matrix.cpp
  motion/time_parameterization.cpp
  motion/linear_motion.cpp
  motion/motion_parameters.cpp)
target_link_libraries(pdk_engine PRIVATE fcl)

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
  pdk_engine_test(test_archive archive/test/archive_test.cpp)
  target_link_libraries(test_archive PRIVATE libzip::zip)
  target_compile_definitions(test_archive PRIVATE PDK_STATIC_PLUGIN)
  pdk_engine_test(test_cell cell/test/cell_json_test.cpp cell/test/grasp_point_json_test.cpp)
  pdk_engine_test(test_perception perception/test/floor_estimate_test.cpp
    perception/test/bin_floor_test.cpp)
  pdk_engine_test(test_pipeline pipeline/test/runner_test.cpp)
  target_compile_definitions(test_pipeline PRIVATE PDK_STATIC_PLUGIN)

  # The loader against real libraries built by tests/plugins; test_services_extra is compiled
  # into the test a second time as a statically linked plugin.
  set(pdk_static_test_plugin ${PROJECT_SOURCE_DIR}/tests/plugins/good2/extra_services.cpp)
  pdk_engine_test(test_plugin_registry plugin/test/registry_test.cpp ${pdk_static_test_plugin})
  set_source_files_properties(${pdk_static_test_plugin}
    PROPERTIES COMPILE_DEFINITIONS PDK_STATIC_PLUGIN)
  target_compile_definitions(test_plugin_registry PRIVATE
    PDK_TEST_PLUGIN_GOOD_DIR="${CMAKE_BINARY_DIR}/test_plugins/good"
    PDK_TEST_PLUGIN_BROKEN_DIR="${CMAKE_BINARY_DIR}/test_plugins/broken")
  add_dependencies(test_plugin_registry pdk_test_plugins)

  # Robot model tests; assimp only to check that the test meshes are valid files.
  pdk_engine_test(test_robot_model robot/test/robot_model_test.cpp robot/test/ik_test.cpp
    robot/test/link_meshes_test.cpp)
  target_link_libraries(test_robot_model PRIVATE assimp::assimp)

  pdk_engine_test(test_collision collision/test/collision_world_test.cpp)
  pdk_engine_test(test_grasping grasping/test/contact_geometry_test.cpp)
  pdk_engine_test(test_checks checks/test/cell_check_test.cpp)
  target_compile_definitions(test_checks PRIVATE PDK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  pdk_engine_test(test_motion motion/test/time_parameterization_test.cpp)
endif()

# pdk_io: clouds, images, recorded frames and datasets (PCL and OpenCV kept private there).
add_subdirectory(io)
# pdk_studies: datasets, evaluation, sweeps and the reach study, shared by the CLI, the Python
# module and the GUIs.
add_subdirectory(studies)
# pdk_robot_link: the robot link protocol and its TCP transport (SocketRobotControl, robot-sim).
add_subdirectory(robot_link)
