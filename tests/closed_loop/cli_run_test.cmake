# The command-line contract of `clearance run`, against the real binary and SUMO:
#  - a run writes summary.json, timeseries.csv, timing.json, timing.csv, scenario.yaml and
#    figure.svg, and nothing else is left beside the output directory;
#  - the same scenario and seed give byte-identical summary.json and timeseries.csv;
#  - --no-trajectories leaves out trajectories.csv and nothing else;
#  - the resolved scenario.yaml runs again to the same summary;
#  - --record-problems writes step files that `clearance solve` accepts;
#  - bad input: exit status 2, a message naming the file and field, no output directory.
# -DCLEARANCE=<binary> -DSCENARIOS=<scenarios dir> -DMAPS=<maps dir> -DWORK=<scratch dir>
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(ENV{SUMO_HOME} /usr/share/sumo)

function(run_clearance out_rc out_err)
  execute_process(COMMAND ${CLEARANCE} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(${out_rc} ${rc} PARENT_SCOPE)
  set(${out_err} "${err}" PARENT_SCOPE)
endfunction()

# A short copy of the two-pedestrian scenario (the first pedestrian is passed at t ≈ 8 s).
file(READ ${SCENARIOS}/two_pedestrians.yaml text)
string(REPLACE "duration: 30" "duration: 10" text "${text}")
string(REPLACE "../maps/" "${MAPS}/" text "${text}")
file(WRITE ${WORK}/short.yaml "${text}")

foreach(i 1 2)
  run_clearance(rc err run ${WORK}/short.yaml --biasing on --seed 3 --out ${WORK}/run${i})
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "run ${i} failed (${rc}): ${err}")
  endif()
endforeach()
foreach(f summary.json timeseries.csv timing.json timing.csv scenario.yaml figure.svg)
  if(NOT EXISTS ${WORK}/run1/${f})
    message(FATAL_ERROR "run1/${f} missing")
  endif()
endforeach()
foreach(f summary.json timeseries.csv)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/run1/${f} ${WORK}/run2/${f} RESULT_VARIABLE diff)
  if(NOT diff EQUAL 0)
    message(FATAL_ERROR "${f} differs between two runs of the same scenario and seed")
  endif()
endforeach()
# --no-trajectories: the same run without trajectories.csv, every other data file the same.
run_clearance(rc err run ${WORK}/short.yaml --biasing on --seed 3 --out ${WORK}/lean --no-trajectories)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "run with --no-trajectories failed (${rc}): ${err}")
endif()
if(EXISTS ${WORK}/lean/trajectories.csv OR NOT EXISTS ${WORK}/run1/trajectories.csv)
  message(FATAL_ERROR "trajectories.csv: written with --no-trajectories, or not without it")
endif()
foreach(f summary.json timeseries.csv measured.csv profile.json)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/run1/${f} ${WORK}/lean/${f} RESULT_VARIABLE diff)
  if(NOT diff EQUAL 0)
    message(FATAL_ERROR "${f} differs with --no-trajectories")
  endif()
endforeach()
file(GLOB leftovers ${WORK}/*.tmp-* ${WORK}/*.old-*)
if(leftovers)
  message(FATAL_ERROR "temporary directories left behind: ${leftovers}")
endif()
file(READ ${WORK}/run1/summary.json summary)
string(FIND "${summary}" "\"seed\": 3" at)
if(at EQUAL -1)
  message(FATAL_ERROR "--seed 3 not in summary.json: ${summary}")
endif()

# The resolved configuration reproduces the run (it carries biasing on; seed is overridden).
run_clearance(rc err run ${WORK}/run1/scenario.yaml --seed 3 --out ${WORK}/rerun)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "rerun of the resolved scenario failed (${rc}): ${err}")
endif()
file(READ ${WORK}/rerun/timeseries.csv rerun_csv)
file(READ ${WORK}/run1/timeseries.csv run1_csv)
if(NOT rerun_csv STREQUAL run1_csv)
  message(FATAL_ERROR "the resolved scenario.yaml does not reproduce the run")
endif()

# Problem recording, and the recorded problems solve.
string(REPLACE "duration: 10" "duration: 0.5" tiny "${text}")
file(WRITE ${WORK}/tiny.yaml "${tiny}")
run_clearance(rc err run ${WORK}/tiny.yaml --out ${WORK}/tiny --record-problems ${WORK}/problems)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "run with --record-problems failed (${rc}): ${err}")
endif()
file(GLOB problems ${WORK}/problems/step_*.json)
list(LENGTH problems n)
if(NOT n EQUAL 10 OR NOT EXISTS ${WORK}/problems/step_000009.json)
  message(FATAL_ERROR "expected step_000000.json .. step_000009.json, got ${n}: ${problems}")
endif()
execute_process(COMMAND ${CLEARANCE} solve --problem ${WORK}/problems/step_000009.json
                RESULT_VARIABLE rc OUTPUT_VARIABLE solution ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT solution MATCHES "\"status\"")
  message(FATAL_ERROR "clearance solve refused a recorded problem (${rc}): ${err}")
endif()

# Bad input.
function(expect_refusal name yaml expect)
  file(WRITE ${WORK}/${name}.yaml "${yaml}")
  run_clearance(rc err run ${WORK}/${name}.yaml --out ${WORK}/out_${name})
  if(NOT rc EQUAL 2)
    message(FATAL_ERROR "${name}: expected exit status 2, got ${rc}: ${err}")
  endif()
  string(FIND "${err}" "${WORK}/${name}.yaml" has_file)
  string(FIND "${err}" "${expect}" has_field)
  if(has_file EQUAL -1 OR has_field EQUAL -1)
    message(FATAL_ERROR "${name}: message should name the file and '${expect}', got: ${err}")
  endif()
  file(GLOB left ${WORK}/out_${name}*)
  if(left)
    message(FATAL_ERROR "${name}: output left behind: ${left}")
  endif()
endfunction()
set(head "version: 1\nmap: ${MAPS}/street.net.xml\nduration: 2\n")
expect_refusal(unknown_key "${head}ego: {route: [WM], colour: red}\n" "ego.colour: unknown key")
expect_refusal(missing_map "version: 1\nmap: nowhere.net.xml\nego: {route: [WM]}\n" "map: no such file")
expect_refusal(bad_route "${head}ego: {route: [WM, NOPE]}\n" "ego.route[1]: edge 'NOPE' is not in map")
expect_refusal(disconnected "${head}ego: {route: [WM, EM]}\n" "ego.route[1]: edge 'EM' does not follow 'WM'")
expect_refusal(off_network "${head}ego: {route: [WM], start_offset: 50}\n" "ego.start_offset")
expect_refusal(bad_agent_lane "${head}ego: {route: [WM]}\nagents: [{id: p, type: parked_car, at: {lane: ZZ_1, pos: 3}}]\n"
               "agents[0].at.lane")
# SUMO refusing to insert the ego (an unprioritised junction too close for its start speed).
expect_refusal(ego_not_inserted
  "version: 1\nmap: ${MAPS}/grid.net.xml\nduration: 2\nego: {route: [A0A1, A1A2], start_pos: 100, start_speed: 13}\n"
  "ego.start_pos: SUMO could not insert the ego")
# A lane change that does not fit between the ego's start and the turn that needs it.
expect_refusal(lane_change_no_room
  "version: 1\nmap: ${MAPS}/braunschweig.net.xml\nduration: 2\nego: {route: ['23209601#2', '-8034799#6'], start_pos: 245, start_speed: 0}\n"
  "ego.route[0]: edge '23209601#2' is too short for the lane change")
file(WRITE ${WORK}/broken.net.xml "<net version=\"1.9\"><edge id=\"x\"><lane id=\"x_0\" shape=\"bad\"/></edge></net>\n")
expect_refusal(sumo_refuses "version: 1\nmap: broken.net.xml\nego: {route: [x]}\n" "SUMO refused the configuration")

run_clearance(rc err run ${WORK}/does_not_exist.yaml --out ${WORK}/out_missing)
if(NOT rc EQUAL 2 OR NOT err MATCHES "does_not_exist.yaml")
  message(FATAL_ERROR "missing scenario file: expected exit 2 naming it, got ${rc}: ${err}")
endif()

# --thresholds and --fail-on: the short biasing run (lateral jerk ≈ 3.4 m/s³ as it swerves
# around the first pedestrian) passes nuPlan's limits; with a lateral-jerk limit of 1 m/s³ it
# fails the comfort group (exit 1, named on stderr) but not the collision group; bad input is 2.
run_clearance(rc err run ${WORK}/short.yaml --biasing on --out ${WORK}/gate --fail-on collision,tube,comfort)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "--fail-on collision,tube,comfort failed a clean run (${rc}): ${err}")
endif()
file(WRITE ${WORK}/strict.yaml "version: 1\nchecks:\n  lateral_jerk: 1.0\n")
run_clearance(rc err run ${WORK}/short.yaml --biasing on --out ${WORK}/strict --thresholds ${WORK}/strict.yaml
              --fail-on comfort)
if(NOT rc EQUAL 1 OR NOT err MATCHES "check failed: lateral_jerk \\(comfort\\) [0-9.]+ > 1.000 m/s³")
  message(FATAL_ERROR "--fail-on comfort with lateral_jerk 1.0: exit ${rc}, expected 1 naming lateral_jerk: ${err}")
endif()
file(READ ${WORK}/strict/summary.json strict_summary)
if(NOT strict_summary MATCHES "\"lateral_jerk\": {\n[ ]+\"value\": [0-9.]+,\n[ ]+\"limit\": 1.000000,\n[ ]+\"ok\": false")
  message(FATAL_ERROR "summary.json does not record the failed lateral_jerk check: ${strict_summary}")
endif()
run_clearance(rc err run ${WORK}/short.yaml --biasing on --out ${WORK}/strict2 --thresholds ${WORK}/strict.yaml
              --fail-on collision)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "--fail-on collision exited ${rc} for a comfort failure: ${err}")
endif()
run_clearance(rc err run ${WORK}/short.yaml --out ${WORK}/bad --fail-on comfort,bogus)
if(NOT rc EQUAL 2 OR NOT err MATCHES "--fail-on: unknown check group 'bogus'")
  message(FATAL_ERROR "--fail-on bogus: exit ${rc}: ${err}")
endif()
file(WRITE ${WORK}/typo.yaml "version: 1\nchecks:\n  lateral_jerkk: 1.0\n")
run_clearance(rc err run ${WORK}/short.yaml --out ${WORK}/bad --thresholds ${WORK}/typo.yaml)
if(NOT rc EQUAL 2 OR NOT err MATCHES "typo.yaml" OR NOT err MATCHES "lateral_jerkk")
  message(FATAL_ERROR "a thresholds file with an unknown key: exit ${rc}: ${err}")
endif()
if(EXISTS ${WORK}/bad)
  message(FATAL_ERROR "bad input left an output directory")
endif()
