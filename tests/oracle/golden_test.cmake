# One golden test: solve PROBLEM with `clearance solve --solver SOLVER`, then check the solution
# with the independent oracle (check_solution.py: cost reproduced from u/s/slack, violation,
# optimality against EXPECTED).
# cmake -DCLEARANCE=... -DSOLVER=... -DPROBLEM=... -DEXPECTED=... -DPYTHON=... -DCHECK=... -DWORK=... -P golden_test.cmake
foreach(var CLEARANCE SOLVER PROBLEM EXPECTED PYTHON CHECK WORK)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "golden_test.cmake: -D${var}=... is required")
  endif()
endforeach()

get_filename_component(name "${PROBLEM}" NAME_WE)
file(MAKE_DIRECTORY "${WORK}")
set(solution "${WORK}/${name}.solution.json")
execute_process(COMMAND "${CLEARANCE}" solve --problem "${PROBLEM}" --solver "${SOLVER}"
  RESULT_VARIABLE rc OUTPUT_FILE "${solution}" ERROR_VARIABLE err)
message(STATUS "clearance solve --solver ${SOLVER}: ${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "clearance solve --problem ${PROBLEM} --solver ${SOLVER} exited with ${rc}:\n${err}")
endif()

execute_process(COMMAND "${PYTHON}" "${CHECK}" "${PROBLEM}" "${solution}" "${EXPECTED}"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}${err}")
if(NOT rc EQUAL 0)
  # check_solution.py exits 2 (with the reason above) when PYTHON lacks numpy/scipy.
  message(FATAL_ERROR "golden check failed for ${name} with solver ${SOLVER} (exit ${rc}; solution kept in ${solution})")
endif()
