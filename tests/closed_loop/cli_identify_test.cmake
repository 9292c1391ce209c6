# `clearance identify` (docs/scenario_format.md, "Matching the controller to the car"): the
# dynamic bicycle at 13.9 m/s lags the command (63 % rise time 0.38 s against the MPC's 0.25 s)
# and understeers (gain 0.763), and the command prints the settings that match the controller
# to it; with them set, the gain is 1. The MPC's own car has nothing to match. Bad input exits 2.
# -DCLEARANCE=<binary> -DMAPS=<maps dir> -DWORK=<scratch dir>
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

set(base "version: 1\nmap: ${MAPS}/street.net.xml\nduration: 5\nego: {route: [WM, ME], start_pos: 30, start_speed: 13.9, target_speed: 13.9}\n")

function(identify name yaml expect_rc)
  file(WRITE ${WORK}/${name}.yaml "${yaml}")
  execute_process(COMMAND ${CLEARANCE} identify ${WORK}/${name}.yaml ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
  if(NOT rc EQUAL expect_rc)
    message(FATAL_ERROR "${name}: expected exit status ${expect_rc}, got ${rc}: ${out}${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
endfunction()

function(expect_in text)
  foreach(word IN LISTS ARGN)
    string(FIND "${text}" "${word}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "expected '${word}' in: ${text}")
    endif()
  endforeach()
endfunction()

identify(dynamic "${base}plant: {model: dynamic_bicycle}\n" 0)
expect_in("${out}" "gain 0.763" "63 % rise time 0.380 s" "the MPC's model: gain 1, vehicle.tau 0.250 s"
          "plant.actuator.understeer_gradient: 0.00416" "plant.actuator.tau: 0.250" "controller.vehicle.tau: 0.38")
message(STATUS "dynamic:\n${out}")

identify(matched "${base}plant: {model: dynamic_bicycle, actuator: {tau: 0.25, understeer_gradient: 0.00416, steer_delay: 0.1}}\ncontroller: {vehicle: {tau: 0.38}}\n" 0)
expect_in("${out}" "gain 1.000" "63 % rise time 0.380 s" "plus 0.100 s steering dead time" "controller.delay_compensation: 0.100")

identify(at_8 "${base}plant: {model: dynamic_bicycle}\n" 0 --speed 8)
expect_in("${out}" "at 8.00 m/s" "gain 0.907" "controller.vehicle.tau: 0.35")

identify(own_model "${base}" 0)
expect_in("${out}" "nothing to match")

identify(bad_speed "${base}" 2 --speed -3)
identify(bad_field "${base}plant: {model: dynamic_bicycle, actuator: {understeer_gradient: 0.5}}\n" 2)
expect_in("${err}" "${WORK}/bad_field.yaml" "understeer_gradient")
execute_process(COMMAND ${CLEARANCE} identify ${WORK}/missing.yaml RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "missing file: expected exit status 2, got ${rc}: ${err}")
endif()
