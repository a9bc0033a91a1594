# CLI test of `pdk validate` on cells with one mistake each (run with cmake -P).
#   -DPDK=<pdk executable> -DARCHIVE=<demo archive> -DPLUGIN_DIR=<plugins> -DWORK_DIR=<scratch>
# The demo validates "ok"; each broken copy fails with exit code 1 and names the field and the fix,
# and `pdk run` refuses a broken cell before its first cycle.

foreach(var PDK ARCHIVE PLUGIN_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "check_validate_cli.cmake needs -D${var}=...")
  endif()
endforeach()

include(${CMAKE_CURRENT_LIST_DIR}/cli_check.cmake)

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
execute_process(COMMAND "${PDK}" --plugin-dir "${PLUGIN_DIR}" validate "${ARCHIVE}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
check("the demo archive does not validate: ${err}" rc EQUAL 0)

# broken(<case> <json member path...> <new json value>): a copy of the demo with one cell.json
# value replaced (or, with the path "REMOVE", the data file named by the value deleted), packed
# and validated; the error must hold every fragment in the list <case>_expect.
function(broken name)
  set(dir "${WORK_DIR}/${name}")
  execute_process(COMMAND "${PDK}" unpack "${ARCHIVE}" --output "${dir}" RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    check("${name}: unpack failed: ${err}" FALSE)
    set(failures "${failures}" PARENT_SCOPE)
    return()
  endif()
  if(ARGV1 STREQUAL "REMOVE")
    file(REMOVE "${dir}/${ARGV2}")
  else()
    file(READ "${dir}/cell.json" cell)
    list(SUBLIST ARGN 0 -1 args)
    list(LENGTH args n)
    math(EXPR last "${n} - 1")
    list(GET args ${last} value)
    list(REMOVE_AT args ${last})
    string(JSON cell SET "${cell}" ${args} "${value}")
    file(WRITE "${dir}/cell.json" "${cell}")
  endif()
  execute_process(COMMAND "${PDK}" pack "${dir}" --output "${dir}.pdk" RESULT_VARIABLE rc ERROR_VARIABLE err)
  check("${name}: pack failed: ${err}" rc EQUAL 0)
  execute_process(COMMAND "${PDK}" --plugin-dir "${PLUGIN_DIR}" validate "${dir}.pdk"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  check("${name}: validate exit code ${rc}, expected 1" rc EQUAL 1)
  foreach(fragment IN LISTS ${name}_expect)
    string(FIND "${err}" "${fragment}" at)
    check("${name}: '${fragment}' not in: ${err}" NOT at EQUAL -1)
  endforeach()
  set(failures "${failures}" PARENT_SCOPE)
endfunction()

set(missing_robot_mesh_expect "cell.robot.urdf: " "link_4" "inside the archive")
broken(missing_robot_mesh REMOVE "models/robot/meshes/link_4.stl")
set(part_mm_as_m_expect "cell.part.mesh_scale: " "probably in millimetres; set mesh_scale to 0.001")
broken(part_mm_as_m part mesh_scale 1)
set(part_m_as_mm_expect "cell.part.mesh_scale: " "probably in metres; set mesh_scale to 0.001")
broken(part_m_as_mm part mesh_scale 0.000001)
set(grasp_off_part_expect "cell.part.grasp_points[0].pose: " "from the part's surface" "move it onto the surface")
broken(grasp_off_part part grasp_points 0 pose position 2 0.06)
set(part_bigger_than_bin_expect "cell.part.mesh: " "does not fit lying flat in the bin" "larger bin")
broken(part_bigger_than_bin bin inner_size 0 0.06)
set(home_out_of_limits_expect "cell.home_joints[1]: " "outside its limits" "teach it again")
broken(home_out_of_limits home_joints 1 3.0)
set(drop_in_collision_expect "cell.drop_joints: " "collides" "teach a pose clear")
broken(drop_in_collision drop_joints 1 1.2)

# `pdk run` checks the cell first: the wrong unit stops it before the first cycle, named.
execute_process(COMMAND "${PDK}" --plugin-dir "${PLUGIN_DIR}" run "${WORK_DIR}/part_mm_as_m.pdk"
                        --cycles 1
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
check("run of part_mm_as_m: exit code ${rc}, expected 1" rc EQUAL 1)
foreach(fragment "cell.part.mesh_scale: " "set mesh_scale to 0.001" "--no-check")
  string(FIND "${err}" "${fragment}" at)
  check("run of part_mm_as_m: '${fragment}' not in: ${err}" NOT at EQUAL -1)
endforeach()
string(FIND "${out}" "cycle 1" at)
check("run of part_mm_as_m ran a cycle: ${out}" at EQUAL -1)

if(failures)
  list(LENGTH failures n)
  message(FATAL_ERROR "${n} check(s) failed")
endif()
