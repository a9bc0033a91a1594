# pdk_studies: the studies the CLI, the Python module and the GUIs share: synthetic BOP datasets,
# localizer evaluation, parameter sweeps and the reachability study, with their CSV and PNG
# outputs. Qt-free; OpenCV (the charts) stays private.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)

add_library(pdk_studies SHARED
  dataset_render.cpp
  evaluation.cpp
  evaluation_run.cpp
  localizer_factory.cpp
  sweep.cpp
  sweep_plot.cpp
  reach_study.cpp
  reach_request.cpp
  box_plot.cpp
)
add_library(PickingDK::studies ALIAS pdk_studies)
set_target_properties(pdk_studies PROPERTIES
  OUTPUT_NAME pdk_studies
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_link_libraries(pdk_studies
  PUBLIC pdk_engine pdk_io
  PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
target_compile_options(pdk_studies PRIVATE -Wall -Wextra)

if(PDK_BUILD_TESTS)
  include(GoogleTest)
  add_executable(test_studies test/evaluation_test.cpp test/reach_study_test.cpp)
  target_link_libraries(test_studies PRIVATE pdk_studies GTest::gtest_main)
  target_compile_definitions(test_studies PRIVATE PDK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(test_studies DISCOVERY_TIMEOUT 60)
endif()

install(TARGETS pdk_studies LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT cli)
