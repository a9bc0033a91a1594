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
)
target_link_libraries(pickingdk PRIVATE pdk_engine pdk_io pdk_studies)
target_include_directories(pickingdk PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(pickingdk PRIVATE -Wall -Wextra)
set_target_properties(pickingdk PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
# Type stubs beside the module, for editors and type checkers.
configure_file(pickingdk.pyi ${CMAKE_BINARY_DIR}/python/pickingdk.pyi COPYONLY)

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
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PDK_DEMO_ARCHIVE=${PDK_DEMO_ARCHIVE};PDK_DEMO_GROUND_TRUTH_ARCHIVE=${PDK_DEMO_GROUND_TRUTH_ARCHIVE}")
  endforeach()
endif()
