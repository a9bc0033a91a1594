# cmake -DBUILD_DIR=... -DWORK_DIR=... -DPYTHON=... -DPYTHON_DIR=... -DARCHIVE=... -DSCRIPT=...
#       -P install_test.cmake
# Installs the engine, the plugins, pdk and the pickingdk module of BUILD_DIR into
# WORK_DIR/prefix and imports the module from there with nothing of the build tree on the paths:
# the module finds the installed engine by its RPATH and the engine the installed plugins beside
# it. Then the installed pdk runs a pipeline script (ARCHIVE with SCRIPT added), finding the
# installed module by itself.
cmake_minimum_required(VERSION 3.25)

set(prefix ${WORK_DIR}/prefix)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

# "Unspecified" holds the plugins (pdk_add_plugin installs them without a component).
foreach(component sdk cli python Unspecified)
  execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix}
                          --component ${component}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "cmake --install --component ${component} failed (${rc}):\n${out}\n${err}")
  endif()
endforeach()
file(GLOB module ${prefix}/${PYTHON_DIR}/pickingdk*.so)
if(NOT module OR NOT EXISTS ${prefix}/${PYTHON_DIR}/pickingdk.pyi)
  message(FATAL_ERROR "the install lacks the pickingdk module or its stubs in ${prefix}/${PYTHON_DIR}")
endif()

set(check [=[
import sys
import pickingdk
prefix = sys.argv[1]
assert pickingdk.__file__.startswith(prefix), f"imported {pickingdk.__file__}, not the installed module"
plugins = pickingdk.plugins()
assert plugins, f"no plugin loaded: {pickingdk.load_errors()}"
outside = [p["library"] for p in plugins if not p["library"].startswith(prefix)]
assert not outside, f"plugins loaded from outside the prefix: {outside}"
names = {i["name"] for i in pickingdk.implementations()}
assert "VirtualCapture" in names and "PPFLocalization" in names, names
print(f"{len(plugins)} plugins from {prefix}")
]=])
execute_process(
  COMMAND ${CMAKE_COMMAND} -E env --unset=PDK_PLUGIN_PATH --unset=LD_LIBRARY_PATH
          PYTHONPATH=${prefix}/${PYTHON_DIR}
          ${PYTHON} -c "${check}" ${prefix}
  WORKING_DIRECTORY ${WORK_DIR}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "importing the installed pickingdk failed (${rc}):\n${out}\n${err}")
endif()
message(STATUS "${out}")

# The installed pdk runs an archive's pipeline script with the installed module.
set(make_archive [=[
import pathlib, sys, tempfile, zipfile
import pickingdk
archive, script, output = sys.argv[1:4]
with tempfile.TemporaryDirectory() as folder:
    zipfile.ZipFile(archive).extractall(folder)
    (pathlib.Path(folder) / "pipeline.py").write_text(pathlib.Path(script).read_text())
    pickingdk.pack(folder, output)
print(pickingdk.open_archive(output).script_sha256, end="")
]=])
execute_process(
  COMMAND ${CMAKE_COMMAND} -E env --unset=PDK_PLUGIN_PATH PYTHONPATH=${prefix}/${PYTHON_DIR}
          ${PYTHON} -c "${make_archive}" ${ARCHIVE} ${SCRIPT} ${WORK_DIR}/script.pdk
  RESULT_VARIABLE rc OUTPUT_VARIABLE sha ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "packing an archive with a pipeline script failed (${rc}):\n${err}")
endif()
execute_process(
  COMMAND ${CMAKE_COMMAND} -E env --unset=PDK_PLUGIN_PATH --unset=PYTHONPATH --unset=LD_LIBRARY_PATH
          ${prefix}/bin/pdk run ${WORK_DIR}/script.pdk --trust-script ${sha} --cycles 1
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "summary: 1 picked, 1 cycles \\(pipeline script\\)")
  message(FATAL_ERROR "the installed pdk did not run the pipeline script (${rc}):\n${out}\n${err}")
endif()
