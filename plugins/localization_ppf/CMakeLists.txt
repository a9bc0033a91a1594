# PPFLocalization: point pair feature voting (Drost et al. 2010), pose clustering, ICP and
# verification, on the shared localization library.
find_package(OpenMP REQUIRED COMPONENTS CXX)
add_library(pdk_localization_ppf_core STATIC ppf_model.cpp ppf_voting.cpp ppf_refinement.cpp
            ppf_localization.cpp ppf_explanation.cpp)
target_link_libraries(pdk_localization_ppf_core PUBLIC pdk_localization_common
                      PRIVATE OpenMP::OpenMP_CXX)
target_compile_options(pdk_localization_ppf_core PRIVATE -Wall -Wextra)
set_target_properties(pdk_localization_ppf_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The peer baseline: OpenCV contrib's PPF3DDetector behind the same service interface.
find_package(OpenCV REQUIRED COMPONENTS core surface_matching)
add_library(pdk_localization_opencv_ppf_core STATIC opencv_ppf_localization.cpp ppf_explanation.cpp)
target_link_libraries(pdk_localization_opencv_ppf_core PUBLIC pdk_localization_common
                      PRIVATE opencv_core opencv_surface_matching)
target_include_directories(pdk_localization_opencv_ppf_core SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
set_target_properties(pdk_localization_opencv_ppf_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

pdk_add_plugin(pdk_localization_ppf SOURCES plugin.cpp
               LIBRARIES pdk_localization_ppf_core pdk_localization_opencv_ppf_core
                         OpenMP::OpenMP_CXX)

if(PDK_BUILD_TESTS AND TARGET pdk_capture_virtual_core)
  include(GoogleTest)
  add_executable(test_localization_ppf test/ppf_localization_test.cpp test/floor_cut_test.cpp
                 test/viewpoint_test.cpp)
  # The test renders its scenes with VirtualCapture's library (a test-only dependency).
  target_link_libraries(test_localization_ppf PRIVATE pdk_localization_ppf_core
                        pdk_capture_virtual_core GTest::gtest_main)
  target_compile_definitions(test_localization_ppf PRIVATE PDK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(test_localization_ppf)
  add_executable(test_localization_opencv_ppf test/opencv_ppf_test.cpp)
  target_link_libraries(test_localization_opencv_ppf PRIVATE pdk_localization_opencv_ppf_core
                        pdk_capture_virtual_core GTest::gtest_main)
  target_compile_definitions(test_localization_opencv_ppf
                             PRIVATE PDK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # One process for all its tests: they share one trained detector (training is the slow part).
  add_test(NAME test_localization_opencv_ppf COMMAND test_localization_opencv_ppf)
endif()
