# CLI test of `pdk validate`, `pdk pack` and `pdk unpack` (run with cmake -P).
#   -DPDK=<pdk executable> -DMAKE_CATALOGUE=<catalogue writer> -DWORK_DIR=<scratch folder>
# Every malformed archive must fail `pdk validate` with exit code 1 and one line
# "pdk: <code>: <message>" that holds the expected fragments (entry name and reason).

foreach(var PDK MAKE_CATALOGUE WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "check_archive_cli.cmake needs -D${var}=...")
  endif()
endforeach()

include(${CMAKE_CURRENT_LIST_DIR}/cli_check.cmake)

# Splits a file into lines without CMake list semantics (fragments hold '\' and '[').
function(read_lines file out_count prefix)
  file(READ "${file}" text)
  set(i 0)
  while(NOT text STREQUAL "")
    string(FIND "${text}" "\n" end)
    if(end EQUAL -1)
      string(LENGTH "${text}" end)
    endif()
    string(SUBSTRING "${text}" 0 ${end} line)
    math(EXPR next "${end} + 1")
    string(LENGTH "${text}" length)
    if(next GREATER length)
      set(text "")
    else()
      string(SUBSTRING "${text}" ${next} -1 text)
    endif()
    set(${prefix}_${i} "${line}" PARENT_SCOPE)
    math(EXPR i "${i} + 1")
  endwhile()
  set(${out_count} ${i} PARENT_SCOPE)
endfunction()

# An empty plugin folder: archive checks must not depend on which plugins are built.
set(no_plugins "${WORK_DIR}/no_plugins")
execute_process(COMMAND "${MAKE_CATALOGUE}" "${WORK_DIR}/catalogue" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "writing the catalogue failed (${rc})")
endif()
file(MAKE_DIRECTORY "${no_plugins}")
set(cat "${WORK_DIR}/catalogue")

read_lines("${cat}/cases.txt" case_count case)
check("the catalogue has only ${case_count} cases" case_count GREATER_EQUAL 15)
math(EXPR last "${case_count} - 1")
foreach(i RANGE ${last})
  set(id "${case_${i}}")
  execute_process(COMMAND "${PDK}" --plugin-dir "${no_plugins}" validate "${cat}/${id}.pdk"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  check("${id}: exit code ${rc}, expected 1 (stderr: ${err})" rc EQUAL 1)
  read_lines("${cat}/${id}.expect" expect_count expect)
  string(FIND "${err}" "pdk: ${expect_0}: " at)
  check("${id}: stderr does not start with 'pdk: ${expect_0}: ': ${err}" at EQUAL 0)
  string(REGEX MATCHALL "\n" newlines "${err}")
  list(LENGTH newlines lines)
  check("${id}: stderr is not one line: ${err}" lines EQUAL 1)
  math(EXPR last_fragment "${expect_count} - 1")
  foreach(j RANGE 1 ${last_fragment})
    string(FIND "${err}" "${expect_${j}}" at)
    check("${id}: stderr lacks '${expect_${j}}': ${err}" NOT at EQUAL -1)
  endforeach()
  string(LENGTH "${out}" out_length)
  check("${id}: printed on stdout: ${out}" out_length EQUAL 0)
endforeach()

# The good archive: valid as an archive; its plugins are not loaded from the empty folder.
execute_process(COMMAND "${PDK}" validate --archive-only "${cat}/good.pdk"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
check("good.pdk --archive-only: exit code ${rc}: ${err}" rc EQUAL 0)
check("good.pdk --archive-only printed '${out}'" out STREQUAL "ok: ${cat}/good.pdk (4 entries, cell test cell, pipeline test pipeline)\n")
execute_process(COMMAND "${PDK}" --plugin-dir "${no_plugins}" validate "${cat}/good.pdk"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
check("good.pdk without plugins: exit code ${rc}" rc EQUAL 1)
string(FIND "${err}" "pdk: invalid_parameter: " at)
check("good.pdk without plugins: ${err}" at EQUAL 0)
string(FIND "${err}" "services.capture3d.plugin: 'VirtualCapture' is not a loaded implementation" at)
check("good.pdk without plugins does not name the capture3d plugin: ${err}" NOT at EQUAL -1)

# unpack -> pack -> validate round trip, and the folder rules of unpack.
set(unpacked "${WORK_DIR}/unpacked")
file(REMOVE_RECURSE "${unpacked}" "${WORK_DIR}/repacked.pdk")
execute_process(COMMAND "${PDK}" unpack "${cat}/good.pdk" -o "${unpacked}" RESULT_VARIABLE rc
                OUTPUT_QUIET ERROR_VARIABLE err)
check("unpack good.pdk: ${err}" rc EQUAL 0)
check("unpack did not write models/part.stl" EXISTS "${unpacked}/models/part.stl")
execute_process(COMMAND "${PDK}" unpack "${cat}/good.pdk" -o "${unpacked}" RESULT_VARIABLE rc
                OUTPUT_QUIET ERROR_VARIABLE err)
check("unpack into a non-empty folder succeeded" rc EQUAL 1)
string(FIND "${err}" "is not empty" at)
check("unpack into a non-empty folder: ${err}" NOT at EQUAL -1)
execute_process(COMMAND "${PDK}" unpack --force "${cat}/good.pdk" -o "${unpacked}"
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
check("unpack --force: ${err}" rc EQUAL 0)
execute_process(COMMAND "${PDK}" unpack "${cat}/parent_traversal.pdk" -o "${WORK_DIR}/evil"
                RESULT_VARIABLE rc ERROR_VARIABLE err)
check("unpack of ../evil succeeded" rc EQUAL 1)
check("a rejected unpack left its folder behind" NOT EXISTS "${WORK_DIR}/evil")
check("unpack wrote outside its folder" NOT EXISTS "${cat}/../evil")

execute_process(COMMAND "${PDK}" --plugin-dir "${no_plugins}" pack "${unpacked}"
                        -o "${WORK_DIR}/repacked.pdk"
                RESULT_VARIABLE rc ERROR_VARIABLE err)
check("pack with unloaded plugins succeeded" rc EQUAL 1)
string(FIND "${err}" "--any-version" at)
check("pack with unloaded plugins gives no hint: ${err}" NOT at EQUAL -1)
check("a failed pack left a file" NOT EXISTS "${WORK_DIR}/repacked.pdk")
execute_process(COMMAND "${PDK}" pack "${unpacked}" -o "${WORK_DIR}/repacked.pdk" --any-version
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
check("pack --any-version: ${err}" rc EQUAL 0)
execute_process(COMMAND "${PDK}" validate --archive-only "${WORK_DIR}/repacked.pdk"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
check("validate repacked.pdk: ${err}" rc EQUAL 0)
string(FIND "${out}" "ok: " at)
check("validate repacked.pdk printed '${out}'" at EQUAL 0)

list(LENGTH failures failure_count)
if(failure_count GREATER 0)
  message(FATAL_ERROR "${failure_count} CLI archive checks failed")
endif()
message(STATUS "all CLI archive checks passed (${case_count} malformed archives)")
