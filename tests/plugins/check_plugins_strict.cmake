# cmake -DPDK=<pdk> -DPLUGIN_DIR=<broken test plugins> -P check_plugins_strict.cmake
# `pdk plugins --strict` must fail with exit code 1 and name the broken library; without --strict
# `pdk plugins` must warn once per broken library and still succeed.
cmake_minimum_required(VERSION 3.25)

execute_process(COMMAND ${PDK} plugins --strict --plugin-dir ${PLUGIN_DIR}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 1)
  message(FATAL_ERROR "pdk plugins --strict on broken plugins: expected exit code 1, got '${rc}'"
                      "\nstdout: ${out}\nstderr: ${err}")
endif()
if(NOT err MATCHES "^pdk: [a-z_]+: .*${PLUGIN_DIR}/libtest_broken_[a-z_]+\\.so")
  message(FATAL_ERROR "pdk plugins --strict did not name the broken library: ${err}")
endif()

execute_process(COMMAND ${PDK} --plugin-dir ${PLUGIN_DIR} plugins --json
  RESULT_VARIABLE rc OUTPUT_VARIABLE manifest ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "pdk plugins without --strict must succeed, got ${rc}: ${err}")
endif()
file(GLOB libraries ${PLUGIN_DIR}/*.so)
list(LENGTH libraries library_count)
string(REGEX MATCHALL "pdk: warning: " warnings "${err}")
list(LENGTH warnings warning_count)
# Alone (without the good plugins) the duplicate-name and name-clash libraries are valid.
math(EXPR expected "${library_count} - 2")
if(NOT warning_count EQUAL expected OR library_count LESS 8)
  message(FATAL_ERROR "expected ${expected} warnings for ${library_count} libraries, got "
                      "${warning_count}:\n${err}")
endif()
foreach(reason "ABI" "bytes" "exports no pdk_plugin_entry" "failed while registering"
               "twice" "libtest_broken_garbage.so")
  string(FIND "${err}" "${reason}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "no warning mentions '${reason}':\n${err}")
  endif()
endforeach()
