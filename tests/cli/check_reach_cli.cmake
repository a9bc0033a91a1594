# CLI test of `pdk reach` on the demo archive (run with cmake -P).
#   -DPDK=<pdk executable> -DARCHIVE=<demo.pdk> -DWORK_DIR=<scratch folder>
# A small study prints the four-variant table, writes the CSV and the PNG box plot, gives the
# same outcomes for the same seed, and refuses an unknown planner and a bad scenario file with a
# one-line typed error.

foreach(var PDK ARCHIVE WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "check_reach_cli.cmake needs -D${var}=...")
  endif()
endforeach()
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

include(${CMAKE_CURRENT_LIST_DIR}/cli_check.cmake)

function(run_reach name seed)
  execute_process(
    COMMAND "${PDK}" reach "${ARCHIVE}" --samples 24 --seed ${seed} --threads 2
            --csv "${WORK_DIR}/${name}.csv" --plot "${WORK_DIR}/${name}.png" -q
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(${name}_rc "${rc}" PARENT_SCOPE)
  set(${name}_out "${out}" PARENT_SCOPE)
  set(${name}_err "${err}" PARENT_SCOPE)
endfunction()

# CSV without its last column (the planning time, which varies between runs).
function(outcomes file out)
  file(READ "${file}" text)
  string(REGEX REPLACE ",[0-9.]+\n" "\n" text "${text}")
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

run_reach(a 7)
check("pdk reach exits 0 (${a_rc}: ${a_err})" a_rc EQUAL 0)
foreach(row "floor, straight tool" "floor, tool angled 45 deg" "ceiling, straight tool"
            "ceiling, tool angled 45 deg")
  string(FIND "${a_out}" "${row}" at)
  check("the table has the row '${row}':\n${a_out}" NOT at EQUAL -1)
endforeach()
string(FIND "${a_out}" "success" header)
check("the table has a success column" NOT header EQUAL -1)
string(REGEX MATCHALL "[0-9]+\\.[0-9] %" ratios "${a_out}")
list(LENGTH ratios ratio_count)
check("every row shows four ratios (${ratio_count})" ratio_count EQUAL 16)
check("the CSV is written" EXISTS "${WORK_DIR}/a.csv")
check("the PNG is written" EXISTS "${WORK_DIR}/a.png")
if(EXISTS "${WORK_DIR}/a.png")
  file(READ "${WORK_DIR}/a.png" magic LIMIT 4 HEX)
  check("the plot is a PNG (${magic})" magic STREQUAL "89504e47")
endif()
if(EXISTS "${WORK_DIR}/a.csv")
  file(STRINGS "${WORK_DIR}/a.csv" lines)
  list(LENGTH lines line_count)
  check("the CSV has a header and 4 x 24 rows (${line_count})" line_count EQUAL 97)
  file(READ "${WORK_DIR}/a.csv" csv)
  string(REGEX MATCHALL ",success,," successes "${csv}")
  list(LENGTH successes success_count)
  check("some plans succeed in the demo cell (${success_count})" success_count GREATER 0)
endif()

# Same seed, same outcomes; another seed, other poses.
run_reach(b 7)
run_reach(c 8)
check("second run exits 0" b_rc EQUAL 0)
if(EXISTS "${WORK_DIR}/a.csv" AND EXISTS "${WORK_DIR}/b.csv" AND EXISTS "${WORK_DIR}/c.csv")
  outcomes("${WORK_DIR}/a.csv" oa)
  outcomes("${WORK_DIR}/b.csv" ob)
  outcomes("${WORK_DIR}/c.csv" oc)
  check("the same seed gives the same samples and outcomes" oa STREQUAL ob)
  check("another seed gives other samples" NOT oa STREQUAL oc)
endif()

# Typed errors: an unknown planner, a scenario file with a bad field.
execute_process(COMMAND "${PDK}" reach "${ARCHIVE}" --samples 2 --planner NoSuchPlanner --csv ""
                        --plot ""
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
check("an unknown planner fails" rc EQUAL 1)
string(FIND "${err}" "no path planner named 'NoSuchPlanner'" at)
check("the error names the planner: ${err}" NOT at EQUAL -1)
file(WRITE "${WORK_DIR}/bad.json"
     "{\"scenarios\": [{\"name\": \"x\", \"mounting\": \"roof\", \"base_pose\": {}}]}")
execute_process(COMMAND "${PDK}" reach "${ARCHIVE}" --samples 2 --scenarios "${WORK_DIR}/bad.json"
                        --csv "" --plot ""
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
check("a bad scenario file fails" rc EQUAL 1)
string(FIND "${err}" "scenarios[0].mounting: 'roof' is not one of" at)
check("the error names the field: ${err}" NOT at EQUAL -1)

# A scenario file with one variant: one row.
file(WRITE "${WORK_DIR}/one.json"
     "{\"scenarios\": [{\"name\": \"floor only\", \"mounting\": \"floor\", \"base_pose\": {}}]}")
execute_process(COMMAND "${PDK}" reach "${ARCHIVE}" --samples 6 --scenarios "${WORK_DIR}/one.json"
                        --csv "${WORK_DIR}/one.csv" --plot "" -q
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
check("one scenario runs (${err})" rc EQUAL 0)
string(FIND "${out}" "floor only" at)
check("its row is printed" NOT at EQUAL -1)

if(failures)
  list(LENGTH failures n)
  message(FATAL_ERROR "${n} pdk reach check(s) failed")
endif()
