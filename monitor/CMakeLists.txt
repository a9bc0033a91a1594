# pdk-monitor: the operator's screen (Qt6 + VTK through app/view). The engine runs on a worker
# thread; see docs/architecture.md "Monitor".
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Concurrent)

# Everything but main(), so the Qt Test drives the same code.
add_library(pdk_monitor_core STATIC
  engine_session.cpp
  engine_worker.hpp
  fault_advice.cpp
  monitor_model.cpp
  twin_controller.cpp
  cycle_chart.cpp
  statistics_panel.cpp
  event_log_panel.cpp
  frame_image.cpp
  params_editor.cpp
  replay_session.cpp
  replay_panel.cpp
  script_trust_dialog.cpp
  script_process.cpp
  device_panel.cpp
  monitor_window.cpp)
set_target_properties(pdk_monitor_core PROPERTIES AUTOMOC ON)
target_link_libraries(pdk_monitor_core PUBLIC pdk_engine pdk_io pdk_gui_view Qt6::Widgets Qt6::Concurrent)
target_compile_options(pdk_monitor_core PRIVATE -Wall -Wextra)
if(TARGET pdk_gui_widgets)
  # The generated parameter form of app/widgets edits the replay's plugin parameters.
  target_link_libraries(pdk_monitor_core PUBLIC pdk_gui_widgets)
  target_compile_definitions(pdk_monitor_core PRIVATE PDK_HAVE_SCHEMA_FORM)
endif()

add_executable(pdk-monitor main.cpp)
target_link_libraries(pdk-monitor PRIVATE pdk_monitor_core)
set_target_properties(pdk-monitor PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS pdk-monitor RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT gui)

if(PDK_BUILD_TESTS)
  add_subdirectory(test)
endif()
