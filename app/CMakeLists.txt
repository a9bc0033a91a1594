# app/: the headless `pdk` CLI (Qt-free) and, with PDK_BUILD_GUI, the shared Qt6 + VTK library.
add_subdirectory(cli)
