# The headless `pdk` command-line tool. One file per sub-command.
find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)

# Evaluation of localizers on BOP datasets (pdk eval, pdk sweep) and localizer creation.
add_library(pdk_evaluation STATIC
  evaluation/bop_dataset.cpp
  evaluation/evaluation.cpp
  evaluation/localizer_factory.cpp
)
target_link_libraries(pdk_evaluation PUBLIC pdk_engine pdk_io)
target_include_directories(pdk_evaluation PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(pdk_evaluation PRIVATE -Wall -Wextra)
# The reachability study of `pdk reach` (OpenCV draws its box plot, privately).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
add_library(pdk_reach STATIC reach/reach_study.cpp reach/box_plot.cpp)
target_link_libraries(pdk_reach PUBLIC pdk_engine pdk_io PRIVATE opencv_core opencv_imgproc
  opencv_imgcodecs)
target_include_directories(pdk_reach PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(pdk_reach PRIVATE -Wall -Wextra)

add_executable(pdk
  main.cpp
  cli_common.cpp
  cmd_plugins.cpp
  cmd_validate.cpp
  cmd_pack.cpp
  cmd_unpack.cpp
  cmd_run.cpp
  cmd_dataset.cpp
  cmd_eval.cpp
  cmd_localize.cpp
  localize/scene_units.cpp
  localize/scene_view.cpp
  cmd_reach.cpp
  cmd_sweep.cpp
  sweep_table.cpp
  sweep_plot.cpp
  progress.cpp
)
target_include_directories(pdk PRIVATE ${CLI11_INCLUDE_DIR})
target_link_libraries(pdk PRIVATE pdk_engine pdk_io pdk_evaluation pdk_reach)
# `pdk sweep` draws its chart with OpenCV (sweep_plot.cpp only).
target_link_libraries(pdk PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
# Installed, pdk finds the engine beside it in <prefix>/lib.
set_target_properties(pdk PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS pdk RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT cli)

if(PDK_BUILD_TESTS)
  include(GoogleTest)
  add_executable(test_evaluation evaluation/test/evaluation_test.cpp)
  target_link_libraries(test_evaluation PRIVATE pdk_evaluation GTest::gtest_main)
  target_compile_definitions(test_evaluation PRIVATE PDK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(test_evaluation)
endif()

if(PDK_BUILD_TESTS)
  add_executable(test_reach reach/test/reach_study_test.cpp)
  target_link_libraries(test_reach PRIVATE pdk_reach GTest::gtest_main)
  target_compile_definitions(test_reach PRIVATE PDK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(test_reach DISCOVERY_TIMEOUT 60)
endif()

if(PDK_BUILD_TESTS AND TARGET pdk_localization_ppf)
  add_executable(test_localize_cli evaluation/test/localize_cli_test.cpp)
  target_link_libraries(test_localize_cli PRIVATE pdk_engine pdk_io GTest::gtest_main)
  target_compile_definitions(test_localize_cli PRIVATE PDK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             PDK_CLI="$<TARGET_FILE:pdk>" PDK_PLUGIN_DIR="${PDK_BUILD_PLUGIN_DIR}")
  add_dependencies(test_localize_cli pdk pdk_localization_ppf)
  gtest_discover_tests(test_localize_cli PROPERTIES TIMEOUT 600)
  # Synthetic frames of the demo re-expressed in other frames, units and layouts.
  add_executable(test_localize_frames_cli evaluation/test/localize_frames_cli_test.cpp)
  target_link_libraries(test_localize_frames_cli PRIVATE pdk_evaluation GTest::gtest_main)
  target_compile_definitions(test_localize_frames_cli PRIVATE PDK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PDK_CLI="$<TARGET_FILE:pdk>" PDK_PLUGIN_DIR="${PDK_BUILD_PLUGIN_DIR}"
    PDK_DEMO_ARCHIVE="${CMAKE_BINARY_DIR}/resources/cells/demo.pdk")
  # `pdk dataset` renders its frames with the VirtualCapture plugin (built with the tree).
  add_dependencies(test_localize_frames_cli pdk pdk_localization_ppf pdk_demo_archive)
  gtest_discover_tests(test_localize_frames_cli DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endif()
