# cmake -DBUILD_DIR=... -DEXAMPLE_DIR=... -DWORK_DIR=... -DGENERATOR=... -DMAKE_PROGRAM=...
#       -DCXX_COMPILER=... -DLIBDIR=... -P sdk_install_test.cmake
# Installs the SDK components of BUILD_DIR into WORK_DIR/prefix, builds the example plugin
# against that prefix and checks the installed pdk loads it, from its build folder and, once the
# plugin is installed into the prefix, from the folder the installed engine finds by itself.
cmake_minimum_required(VERSION 3.25)

set(prefix ${WORK_DIR}/prefix)
set(example_build ${WORK_DIR}/example_build)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
  set(run_error "${err}" PARENT_SCOPE)
endfunction()

# 1. Install only the SDK and the CLI.
foreach(component sdk cli)
  run("cmake --install --component ${component}"
      ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix} --component ${component})
endforeach()
foreach(file
    bin/pdk
    ${LIBDIR}/libpdk_engine.so
    ${LIBDIR}/cmake/PickingDK/PickingDKConfig.cmake
    ${LIBDIR}/cmake/PickingDK/PickingDKConfigVersion.cmake
    ${LIBDIR}/cmake/PickingDK/PickingDKTargets.cmake
    ${LIBDIR}/cmake/PickingDK/PdkPlugin.cmake
    include/pickingdk/engine/plugin/plugin_api.hpp
    include/pickingdk/engine/services/grasping.hpp
    include/pickingdk/engine/version.hpp
    include/pickingdk/engine/plugin/plugin_dirs_config.hpp)
  if(NOT EXISTS ${prefix}/${file})
    message(FATAL_ERROR "the SDK install lacks ${file}")
  endif()
endforeach()
file(GLOB_RECURSE test_sources ${prefix}/include/pickingdk/engine/*_test.cpp
                               ${prefix}/include/pickingdk/engine/*.cpp)
if(test_sources)
  message(FATAL_ERROR "sources were installed as headers: ${test_sources}")
endif()
file(GLOB installed_plugins ${prefix}/${LIBDIR}/pickingdk/plugins/*)
if(installed_plugins)
  message(FATAL_ERROR "the SDK components must not install plugins: ${installed_plugins}")
endif()
file(READ ${prefix}/${LIBDIR}/cmake/PickingDK/PickingDKTargets.cmake targets)
if(targets MATCHES "libzip|OpenSSL")
  message(FATAL_ERROR "PickingDK::engine exports its private dependencies (libzip, OpenSSL)")
endif()

# 2. Build the example plugin out of tree against the prefix.
run("configuring examples/plugin_example"
    ${CMAKE_COMMAND} -S ${EXAMPLE_DIR} -B ${example_build} -G ${GENERATOR}
    -DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM} -DCMAKE_CXX_COMPILER=${CXX_COMPILER}
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_INSTALL_PREFIX=${prefix}
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
file(STRINGS ${example_build}/CMakeCache.txt found REGEX "^PickingDK_DIR:")
if(NOT found STREQUAL "PickingDK_DIR:PATH=${prefix}/${LIBDIR}/cmake/PickingDK")
  message(FATAL_ERROR "the example found another PickingDK: ${found}")
endif()
run("building examples/plugin_example" ${CMAKE_COMMAND} --build ${example_build})

# The installed pdk must run on its own: no build tree library path, no extra plugin folders.
set(clean_env ${CMAKE_COMMAND} -E env --unset=LD_LIBRARY_PATH --unset=PDK_PLUGIN_PATH)

# Checks that `manifest` lists ExampleTopDownGrasping from a library in `dir`.
function(expect_example manifest dir)
  string(JSON count LENGTH "${manifest}" implementations)
  if(count EQUAL 0)
    message(FATAL_ERROR "no implementation listed:\n${manifest}")
  endif()
  math(EXPR last "${count} - 1")
  foreach(i RANGE ${last})
    string(JSON name GET "${manifest}" implementations ${i} name)
    if(NOT name STREQUAL "ExampleTopDownGrasping")
      continue()
    endif()
    string(JSON service GET "${manifest}" implementations ${i} service)
    string(JSON plugin GET "${manifest}" implementations ${i} plugin)
    string(JSON library GET "${manifest}" implementations ${i} library)
    string(JSON params GET "${manifest}" implementations ${i} parameters)
    string(JSON param_count LENGTH "${params}")
    string(JSON first_unit GET "${params}" 0 unit)
    if(NOT "${service}|${plugin}|${param_count}|${first_unit}" STREQUAL
       "grasping|example_top_down_grasping|5|mm")
      message(FATAL_ERROR "unexpected entry for ExampleTopDownGrasping: ${service}|${plugin}|"
                          "${param_count}|${first_unit}")
    endif()
    cmake_path(GET library PARENT_PATH library_dir)
    file(REAL_PATH "${library_dir}" library_dir)
    file(REAL_PATH "${dir}" dir)
    if(NOT library_dir STREQUAL dir)
      message(FATAL_ERROR "ExampleTopDownGrasping came from ${library}, expected a library in ${dir}")
    endif()
    return()
  endforeach()
  message(FATAL_ERROR "ExampleTopDownGrasping is not listed:\n${manifest}")
endfunction()

# 3. The installed pdk loads the freshly built plugin from its build folder.
run("installed pdk on the example's build folder"
    ${clean_env} ${prefix}/bin/pdk --plugin-dir ${example_build}/plugins plugins --json --strict)
expect_example("${run_output}" ${example_build}/plugins)

# 4. Installed into the prefix, the installed engine finds it relative to itself.
run("installing the example" ${CMAKE_COMMAND} --install ${example_build})
set(plugin_dir ${prefix}/${LIBDIR}/pickingdk/plugins)
if(NOT EXISTS ${plugin_dir}/libexample_top_down_grasping.so)
  message(FATAL_ERROR "the example was not installed into ${plugin_dir}")
endif()
run("installed pdk with its default plugin folders" ${clean_env} ${prefix}/bin/pdk plugins --json)
expect_example("${run_output}" ${plugin_dir})
string(JSON plugin_count LENGTH "${run_output}" plugins)
if(NOT plugin_count EQUAL 1)
  message(FATAL_ERROR "the installed pdk loaded ${plugin_count} plugins, expected only the "
                      "example (did it search the build tree?):\n${run_output}")
endif()
message(STATUS "SDK installed to ${prefix}; example plugin built and loaded")
