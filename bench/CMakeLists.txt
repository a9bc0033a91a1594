# Benchmarks: Google Benchmark executables, run by hand (never pass/fail timings in unit tests).
find_package(benchmark REQUIRED)

# pdk_benchmark(<name> <sources...>): a benchmark executable in build/bin.
function(pdk_benchmark name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE PDK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

if(TARGET pdk_capture_virtual_core)
  pdk_benchmark(bench_frame_generation frame_generation_bench.cpp)
  target_link_libraries(bench_frame_generation PRIVATE pdk_capture_virtual_core)
endif()

# The monitor's 3D twin: fps with a 300k-point cloud and the robot (plain executable: it needs a
# QApplication and OpenGL, run it under xvfb-run).
if(TARGET pdk_gui_view)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Gui Widgets OpenGLWidgets)
  add_executable(monitor_render_bench monitor_render_bench.cpp)
  target_link_libraries(monitor_render_bench PRIVATE pdk_gui_view Qt6::Gui)
  target_compile_definitions(monitor_render_bench PRIVATE
    PDK_DEMO_ARCHIVE="${CMAKE_BINARY_DIR}/resources/cells/demo.pdk")
endif()

if(TARGET pdk_localization_ppf_core AND TARGET pdk_studies)
  pdk_benchmark(bench_ppf_probe ppf_probe.cpp)
  target_link_libraries(bench_ppf_probe PRIVATE pdk_localization_ppf_core pdk_studies)
endif()

# Planning: OMPLPlanner against stock OMPL RRTConnect with the same FCL world (a timed CLI).
if(TARGET pdk_planning_ompl_core)
  find_package(ompl REQUIRED)
  find_package(orocos_kdl REQUIRED)
  add_executable(planning_bench planning_bench.cpp)
  target_include_directories(planning_bench SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
  # KDL before libompl: see plugins/planning_ompl/CMakeLists.txt (Eigen symbol interposition).
  target_link_libraries(planning_bench PRIVATE -Wl,--no-as-needed ${orocos_kdl_LIBRARIES}
    -Wl,--as-needed pdk_planning_ompl_core ${OMPL_LIBRARIES})
  target_compile_definitions(planning_bench PRIVATE PDK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# PPFLocalization against PCL's SHOT+GC and FPFH+prerejective pipelines (bench/pcl_baselines):
# PCL through pkg-config (PLATFORM-NOTES), only in the harness's .cpp files.
if(TARGET pdk_localization_ppf_core AND TARGET pdk_studies)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(PCL_BASELINES REQUIRED IMPORTED_TARGET pcl_recognition pcl_registration
                    pcl_features pcl_filters pcl_kdtree pcl_common)
  find_package(OpenMP REQUIRED COMPONENTS CXX)
  add_executable(bench_pcl_baselines pcl_baselines/main.cpp pcl_baselines/pcl_common.cpp
                 pcl_baselines/shot_gc.cpp pcl_baselines/fpfh_prerejective.cpp)
  target_link_libraries(bench_pcl_baselines PRIVATE pdk_localization_ppf_core pdk_studies
                        PkgConfig::PCL_BASELINES OpenMP::OpenMP_CXX)
  target_include_directories(bench_pcl_baselines PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(bench_pcl_baselines PRIVATE PDK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# GenICamCapture: frame rate and latency against a GigE Vision camera (a timed CLI).
if(TARGET pdk_capture_genicam_core)
  add_executable(genicam_bench genicam_bench.cpp)
  target_link_libraries(genicam_bench PRIVATE pdk_capture_genicam_core)
  target_compile_options(genicam_bench PRIVATE -Wall -Wextra)
endif()

# The robot link: state round trip and streaming rate against `pdk robot-sim` (a timed CLI).
if(TARGET pdk_robot_socket_core)
  add_executable(robot_link_bench robot_link_bench.cpp)
  target_link_libraries(robot_link_bench PRIVATE pdk_robot_socket_core)
  target_compile_options(robot_link_bench PRIVATE -Wall -Wextra)
endif()
