# app/: the headless `pdk` CLI (Qt-free) and, with PDK_BUILD_GUI, the shared Qt6 + VTK library.
add_subdirectory(cli)
if(PDK_BUILD_GUI)
  add_subdirectory(widgets)  # pdk_gui_widgets: schema forms, log view, translations
  add_subdirectory(view)     # pdk_gui_view: VTK-in-Qt6 3D view and scene adapters
endif()
