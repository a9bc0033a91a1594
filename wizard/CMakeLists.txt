# pdk-wizard: the integrator's GUI that builds a cell and writes the pipeline archive.
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets Xml Concurrent)

# The wizard's logic without main(): the tests link it too.
add_library(pdk_wizard_lib STATIC
  document.cpp
  model_import.cpp
  bundled_models.cpp
  scene_panel.cpp
  wizard_window.cpp
  pages/page.cpp
  pages/section_page.cpp
  pages/environment_page.cpp
  pages/robot_page.cpp
  pages/poses_page.cpp
  pages/grasp_page.cpp
  pages/services_page.cpp
  pages/steps_page.cpp
  pages/tool_page.cpp
  pages/reach_panel.cpp
  pages/device_test_panel.cpp
  device_check.cpp
)
set_target_properties(pdk_wizard_lib PROPERTIES AUTOMOC ON)
target_link_libraries(pdk_wizard_lib PUBLIC pdk_gui_widgets pdk_gui_view pdk_engine pdk_io Qt6::Widgets Qt6::Xml Qt6::Concurrent)
target_compile_definitions(pdk_wizard_lib PRIVATE PDK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(pdk_wizard_lib PRIVATE -Wall -Wextra)

add_executable(pdk-wizard main.cpp)
target_link_libraries(pdk-wizard PRIVATE pdk_wizard_lib)
set_target_properties(pdk-wizard PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS pdk-wizard RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT gui)
# Bundled robot, tool and part models the wizard offers.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/cells/demo/models/
        DESTINATION ${CMAKE_INSTALL_DATADIR}/pickingdk/models COMPONENT gui)
# Bundled end-effectors: <id>.json (the cell's "tool" section) with its mesh.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/tools/
        DESTINATION ${CMAKE_INSTALL_DATADIR}/pickingdk/tools COMPONENT gui
        FILES_MATCHING PATTERN "*.json" PATTERN "*.stl")

if(PDK_BUILD_TESTS)
  add_subdirectory(test)
endif()
