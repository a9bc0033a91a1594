# An out-of-tree PickingDK plugin: build it against an installed SDK with
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<PickingDK prefix>
#   cmake --build build
#   pdk --plugin-dir build/plugins plugins
# `cmake --install build --prefix <PickingDK prefix>` puts it where the installed engine looks.
cmake_minimum_required(VERSION 3.25)
project(pdk_plugin_example VERSION 1.0.0 LANGUAGES CXX)

find_package(PickingDK 0.1 REQUIRED)

pdk_add_plugin(example_top_down_grasping SOURCES top_down_grasping.cpp)
