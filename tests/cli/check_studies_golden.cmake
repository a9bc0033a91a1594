# The studies give the same answers for the same seeds, whatever code path runs them (run with
# cmake -P). Reruns one small `pdk dataset`, `pdk eval`, `pdk sweep` and `pdk reach` and compares
# their outputs with the references in studies_golden/:
#   dataset.sha256  the SHA-256 of every file the dataset holds: compared exactly
#   eval.csv        without its last column (`seconds`, a measured time)
#   sweep.csv       without its last two columns (`mean_seconds`, `median_seconds`, measured)
#   reach.csv       without its last column (`plan_ms`, a measured time)
# Everything else must be byte-identical. The references change only with the demo cell, the
# virtual plugins or the version (pdk_dataset.json names it): then rerun with -DUPDATE=ON, which
# rewrites them, and review the difference.
#   -DPDK=<pdk> -DARCHIVE=<demo.pdk> -DPLUGIN_DIR=<plugins> -DWORK_DIR=<scratch> [-DUPDATE=ON]

foreach(var PDK ARCHIVE PLUGIN_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "check_studies_golden.cmake needs -D${var}=...")
  endif()
endforeach()
set(GOLDEN "${CMAKE_CURRENT_LIST_DIR}/studies_golden")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
include(${CMAKE_CURRENT_LIST_DIR}/cli_check.cmake)

function(pdk)
  execute_process(COMMAND "${PDK}" -q --plugin-dir "${PLUGIN_DIR}" ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "pdk ${ARGN} failed (${rc}):\n${out}\n${err}")
  endif()
endfunction()

set(ds "${WORK_DIR}/dataset")
pdk(dataset "${ARCHIVE}" -o "${ds}" --frames 2 --seed 11 --parts-min 3 --parts-max 5
    --resolution-scale 0.25)
pdk(eval --dataset "${ds}" --archive "${ARCHIVE}" --plugin VirtualLocalization
    --params [[{"position_noise": 3, "rotation_noise": 2, "miss_rate": 0.2, "false_detections": 1, "seed": 4}]]
    --csv "${WORK_DIR}/eval.csv")
pdk(sweep --dataset "${ds}" --plugin VirtualLocalization --param position_noise --from 0 --to 20
    --step 10 --params [[{"false_detections": 0.5, "seed": 2}]] --csv "${WORK_DIR}/sweep.csv")
pdk(reach "${ARCHIVE}" --samples 6 --seed 5 --threads 2 --planner JointInterpolationPlanner
    --csv "${WORK_DIR}/reach.csv" --plot "${WORK_DIR}/reach.png")

# The dataset as "path hash" lines, sorted by path.
file(GLOB_RECURSE files RELATIVE "${ds}" "${ds}/*")
list(SORT files)
set(listing "")
foreach(f IN LISTS files)
  file(SHA256 "${ds}/${f}" hash)
  string(APPEND listing "${f} ${hash}\n")
endforeach()
file(WRITE "${WORK_DIR}/dataset.sha256" "${listing}")

# A CSV without its last `n` columns (the measured times); no field of these CSVs before the
# time columns holds a comma inside quotes at the end of a line.
function(without_times file n out)
  file(READ "${file}" text)
  foreach(i RANGE 1 ${n})
    string(REGEX REPLACE ",[^,\n]*\n" "\n" text "${text}")
  endforeach()
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

if(UPDATE)
  foreach(f dataset.sha256 eval.csv sweep.csv reach.csv)
    file(COPY "${WORK_DIR}/${f}" DESTINATION "${GOLDEN}")
  endforeach()
  message(STATUS "references written to ${GOLDEN}")
  return()
endif()

file(READ "${WORK_DIR}/dataset.sha256" got)
file(READ "${GOLDEN}/dataset.sha256" want)
check("the dataset's files are byte-identical to studies_golden/dataset.sha256:\n${got}" got STREQUAL want)
foreach(pair "eval.csv;1" "sweep.csv;2" "reach.csv;1")
  list(GET pair 0 f)
  list(GET pair 1 n)
  without_times("${WORK_DIR}/${f}" ${n} got)
  without_times("${GOLDEN}/${f}" ${n} want)
  check("${f} (less its ${n} time column(s)) equals studies_golden/${f}:\n${got}" got STREQUAL want)
  string(LENGTH "${got}" size)
  check("${f} is not empty" size GREATER 0)
endforeach()

if(failures)
  message(FATAL_ERROR "${failures}")
endif()
