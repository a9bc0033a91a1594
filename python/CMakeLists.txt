# The `pickingdk` Python module (pybind11, for the interpreter given as Python3_EXECUTABLE,
# /usr/bin/python3 on Debian). Built into <build>/python; use it with
#   PYTHONPATH=<build>/python /usr/bin/python3 -c "import pickingdk"
# No PCL or VTK headers here: the module reaches the engine and its plugins through the
# engine's own types.
# Debian's interpreter unless one is given: python3 on PATH may be another build without the
# Debian packages (numpy, pytest) the module and its tests use.
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the pickingdk module")
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
find_package(pybind11 CONFIG)
if(NOT Python3_FOUND OR NOT Python3_NumPy_FOUND OR NOT pybind11_FOUND)
  message(WARNING "The pickingdk Python module is not built: it needs pybind11-dev, python3-dev "
                  "and python3-numpy for ${Python3_EXECUTABLE} (scripts/install-deps.sh), or "
                  "-DPython3_EXECUTABLE=/usr/bin/python3")
  return()
endif()

pybind11_add_module(pickingdk MODULE
  src/module.cpp
  src/convert.cpp
  src/bind_core.cpp
  src/bind_motion.cpp
  src/bind_archive.cpp
  src/bind_runner.cpp
  src/bind_studies.cpp
  src/bind_python_services.cpp
  src/script_cell.cpp
  src/bind_script.cpp
)
target_link_libraries(pickingdk PRIVATE pdk_engine pdk_io pdk_studies)
target_include_directories(pickingdk PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(pickingdk PRIVATE -Wall -Wextra)
set_target_properties(pickingdk PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
# The monitor's script test runs a pipeline script through pdk and this module.
if(TARGET test_monitor_script)
  add_dependencies(test_monitor_script pickingdk)
endif()
# Type stubs beside the module, for editors and type checkers.
configure_file(pickingdk.pyi ${CMAKE_BINARY_DIR}/python/pickingdk.pyi COPYONLY)

# Installed beside the interpreter's own site folder (/usr/local/lib/python3.11/dist-packages for
# the default prefix on Debian), finding the engine and its plugins two folders up in <libdir>.
set(PDK_PYTHON_INSTALL_DIR
    ${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages
    CACHE STRING "Where `cmake --install` puts the pickingdk module, relative to the prefix")
file(RELATIVE_PATH pdk_module_to_libdir /${PDK_PYTHON_INSTALL_DIR} /${CMAKE_INSTALL_LIBDIR})
set_target_properties(pickingdk PROPERTIES INSTALL_RPATH "$ORIGIN/${pdk_module_to_libdir}")
install(TARGETS pickingdk LIBRARY DESTINATION ${PDK_PYTHON_INSTALL_DIR} COMPONENT python)
install(FILES pickingdk.pyi DESTINATION ${PDK_PYTHON_INSTALL_DIR} COMPONENT python)

# Where `pdk run` finds the interpreter and this module for an archive's pipeline script
# (app/cli/script_run.cpp): the build tree's module beside a pdk of the build tree, else the
# installed one relative to the prefix.
file(WRITE ${CMAKE_BINARY_DIR}/generated/python/pickingdk_location.hpp.in
  "#pragma once\n"
  "// Written by python/CMakeLists.txt: where pdk finds the pickingdk module.\n"
  "#define PDK_PYTHON_EXECUTABLE \"@Python3_EXECUTABLE@\"\n"
  "#define PDK_BUILD_BIN_DIR \"@CMAKE_RUNTIME_OUTPUT_DIRECTORY@\"\n"
  "#define PDK_BUILD_PYTHON_DIR \"@CMAKE_BINARY_DIR@/python\"\n"
  "#define PDK_INSTALL_PYTHON_DIR \"@PDK_PYTHON_INSTALL_DIR@\"\n")
configure_file(${CMAKE_BINARY_DIR}/generated/python/pickingdk_location.hpp.in
               ${CMAKE_BINARY_DIR}/generated/python/pickingdk_location.hpp @ONLY)

if(PDK_BUILD_TESTS)
  # pytest through ctest, against the module of this build tree and its plugins: one ctest test
  # per test file (python_test_archive, ...), so they run in parallel and each stays short.
  file(GLOB python_test_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(test_file IN LISTS python_test_files)
    get_filename_component(test_name ${test_file} NAME_WE)
    add_test(NAME python_${test_name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file})
    set_tests_properties(python_${test_name} PROPERTIES
      TIMEOUT 300
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PDK_DEMO_ARCHIVE=${PDK_DEMO_ARCHIVE};PDK_DEMO_GROUND_TRUTH_ARCHIVE=${PDK_DEMO_GROUND_TRUTH_ARCHIVE};PDK_CLI=$<TARGET_FILE:pdk>")
  endforeach()
  # `cmake --install` to a prefix, then `import pickingdk` from there alone (plugins listed).
  add_test(NAME python_module_installs_and_imports
    COMMAND ${CMAKE_COMMAND}
            -DBUILD_DIR=${CMAKE_BINARY_DIR}
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
            -DPYTHON=${Python3_EXECUTABLE}
            -DPYTHON_DIR=${PDK_PYTHON_INSTALL_DIR}
            -DARCHIVE=${PDK_DEMO_GROUND_TRUTH_ARCHIVE}
            -DSCRIPT=${PROJECT_SOURCE_DIR}/examples/python/pipeline_script/pipeline.py
            -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/install_test.cmake)
  set_tests_properties(python_module_installs_and_imports PROPERTIES LABELS "python;install"
                       TIMEOUT 300)
endif()
