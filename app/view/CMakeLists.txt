# pdk_gui_view: the 3D view both GUIs share (VTK rendered into a Qt6 QOpenGLWidget, never VTK's
# Qt5 module, see PLATFORM-NOTES trap 1) and the adapters that turn a cell into VTK actors.
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets)
find_package(MPI QUIET COMPONENTS C)
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonTransforms FiltersCore FiltersSources
  RenderingCore RenderingOpenGL2 RenderingFreeType InteractionStyle InteractionWidgets)

add_library(pdk_gui_view SHARED
  scene_view.cpp
  vtk_geometry.cpp
  cloud_layer.cpp
  cell_scene.cpp
  tcp_handle.cpp
  scene_view.hpp
  cell_scene.hpp
  tcp_handle.hpp)
add_library(PickingDK::gui_view ALIAS pdk_gui_view)
set_target_properties(pdk_gui_view PROPERTIES AUTOMOC ON OUTPUT_NAME pdk_gui_view)
target_link_libraries(pdk_gui_view
  PUBLIC pdk_engine Qt6::Widgets Qt6::OpenGLWidgets
  PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::CommonTransforms VTK::FiltersCore
          VTK::FiltersSources VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingFreeType
          VTK::InteractionStyle VTK::InteractionWidgets)
target_compile_options(pdk_gui_view PRIVATE -Wall -Wextra)
# VTK's object factories (OpenGL2 overrides, FreeType text) register in this library's init.
vtk_module_autoinit(TARGETS pdk_gui_view
  MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)
set_target_properties(pdk_gui_view PROPERTIES INSTALL_RPATH "$ORIGIN")
install(TARGETS pdk_gui_view LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT gui)

if(PDK_BUILD_TESTS)
  find_package(Qt6 REQUIRED COMPONENTS Test)
  add_executable(test_gui_view test/scene_view_test.cpp)
  set_target_properties(test_gui_view PROPERTIES AUTOMOC ON)
  target_link_libraries(test_gui_view PRIVATE pdk_gui_view Qt6::Test)
  target_compile_definitions(test_gui_view PRIVATE
    PDK_DEMO_ARCHIVE="${CMAKE_BINARY_DIR}/resources/cells/demo.pdk")
  add_dependencies(test_gui_view pdk_demo_archive)
  find_program(XVFB_RUN xvfb-run)
  if(XVFB_RUN)
    add_test(NAME test_gui_view COMMAND ${XVFB_RUN} -a -s "-screen 0 1920x1080x24" $<TARGET_FILE:test_gui_view>)
  else()
    add_test(NAME test_gui_view COMMAND test_gui_view)
  endif()
  set_tests_properties(test_gui_view PROPERTIES TIMEOUT 300 LABELS gui)
endif()
