cmake_minimum_required(VERSION 3.25)
project(PickingDK VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Open bin-picking framework for industrial robot cells")

option(PDK_BUILD_GUI "Build the Qt6 wizard and monitor (needs Qt6 and VTK)" ON)
option(PDK_BUILD_TESTS "Build the unit and end-to-end tests" ON)
option(PDK_BUILD_BENCH "Build the benchmarks" ON)

set(CMAKE_CXX_STANDARD 23)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

# Where plugins are installed and where the build tree puts them.
set(PDK_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/pickingdk/plugins)
set(PDK_BUILD_PLUGIN_DIR ${CMAKE_BINARY_DIR}/plugins)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(libzip REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_package(Threads REQUIRED)

if(PDK_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
endif()

include(PdkPlugin)

add_subdirectory(engine)
add_subdirectory(plugins)
add_subdirectory(app)
if(PDK_BUILD_GUI)
  add_subdirectory(wizard)
  add_subdirectory(monitor)
endif()
add_subdirectory(resources)
if(PDK_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(PDK_BUILD_BENCH)
  add_subdirectory(bench)
endif()

include(PdkInstall)
