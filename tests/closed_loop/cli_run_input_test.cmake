# `clearance run` under careless input (issue 14), against the real binary and SUMO. Every case
# is bad input: exit status 2, one message naming the file and the field, no output directory,
# and nothing printed by SUMO itself ("Error: ..." lines are part of our message):
#  YAML: a non-scalar key, a duplicate key, a second document, a lone "," (yaml-cpp looped), nesting 100 deep, an alias bomb,
#  1e400; scenario: duration 1e10 and 0.01 (shorter than one control step), seed 2^31, speeds
#  beyond 100 m/s, agent ids that would break SUMO's XML; SUMO: an ego it cannot insert (named
#  ego.start_pos / ego.start_speed, SUMO's reason in the message), a map it refuses.
# And the largest seed the docs allow runs, as does a generated route from a seed whose walks
# mostly dead-end.
# -DCLEARANCE=<binary> -DMAPS=<maps dir> -DWORK=<scratch dir>
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(ENV{SUMO_HOME} /usr/share/sumo)

function(expect_refusal name yaml expect)
  set(file ${WORK}/${name}.yaml)
  file(WRITE ${file} "${yaml}")
  execute_process(COMMAND ${CLEARANCE} run ${file} --out ${WORK}/out_${name}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
  if(NOT rc EQUAL 2)
    message(FATAL_ERROR "${name}: expected exit status 2, got ${rc}: ${err}")
  endif()
  foreach(word IN LISTS expect file)
    if(word STREQUAL "file")
      set(word "${file}")
    endif()
    string(FIND "${err}" "${word}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "${name}: the message lacks '${word}': ${err}")
    endif()
  endforeach()
  if(err MATCHES "(^|\n)Error: ")
    message(FATAL_ERROR "${name}: SUMO printed its own error line: ${err}")
  endif()
  string(REGEX MATCHALL "\n" lines "${err}")
  list(LENGTH lines n)
  if(n GREATER 1)
    message(FATAL_ERROR "${name}: expected one line on stderr, got ${n}: ${err}")
  endif()
  file(GLOB left ${WORK}/out_${name}*)
  if(left)
    message(FATAL_ERROR "${name}: output left behind: ${left}")
  endif()
  message(STATUS "${name}: ${err}")
endfunction()

set(head "version: 1\nmap: ${MAPS}/street.net.xml\n")
set(ego "ego: {route: [WM, ME], start_pos: 30}\n")

# YAML.
expect_refusal(non_scalar_key "${head}duration: 2\n${ego}? [a, b]\n: 1\n" "keys must be plain scalars")
expect_refusal(duplicate_key "${head}duration: 2\n${ego}duration: -5\n" "duration: duplicate key")
expect_refusal(two_documents "${head}duration: 2\n${ego}---\nduration: -5\n" "2 YAML documents")
string(REPEAT "[" 100 open)
string(REPEAT "]" 100 close)
expect_refusal(deep "${head}duration: 2\n${ego}description: ${open}${close}\n" "nested deeper than 64 levels")
# Ten levels of ten aliases each (10^10 leaves if expanded): refused at once.
set(bomb "bomb:\n  a: &a [x, x, x, x, x, x, x, x, x, x]\n")
set(prev a)
foreach(level b c d e f g h i j)
  string(REPEAT "*${prev}, " 9 items)
  set(bomb "${bomb}  ${level}: &${level} [${items}*${prev}]\n")
  set(prev ${level})
endforeach()
expect_refusal(alias_bomb "${head}duration: 2\n${ego}${bomb}" "bomb: unknown key")
# yaml-cpp 0.7's LoadAll looped forever on this, allocating until memory ran out (found by fuzzing).
expect_refusal(lone_comma "," "not valid YAML: cannot parse at line 1, column 1")
expect_refusal(overflow "${head}duration: 1e400\n${ego}" "duration: expected a finite number")

# Scenario values.
expect_refusal(duration_1e10 "${head}duration: 1e10\n${ego}" "duration;86400")
expect_refusal(duration_below_step "${head}duration: 0.01\n${ego}" "duration: must be at least one control step (0.05 s)")
expect_refusal(seed_2_31 "${head}duration: 2\nseed: 2147483648\n${ego}" "seed;2147483647")
expect_refusal(start_speed_1e300 "${head}duration: 2\nego: {route: [WM, ME], start_speed: 1e300}\n" "ego.start_speed")
foreach(bad "p\\\"q" "p<q" "p&q" "p q")
  string(MAKE_C_IDENTIFIER "${bad}" tag)
  expect_refusal(agent_id_${tag} "${head}duration: 2\n${ego}agents: [{id: \"${bad}\", type: parked_car, at: {lane: WM_2, pos: 60}}]\n"
                 "agents[0].id: may hold only letters, digits and _ . : -")
endforeach()

# SUMO refusing.
expect_refusal(ego_not_inserted "${head}duration: 2\nego: {route: [WM, ME], start_pos: 190, start_speed: 40}\n"
               "ego.start_pos;ego.start_speed 40;SUMO: Vehicle 'ego' will not be able to depart")
expect_refusal(ego_start_pos_190 "${head}duration: 2\nego: {route: [WM, ME], start_pos: 190}\n"
               "ego.start_pos;ego.start_speed 8;unpriorised junction too close")
file(WRITE ${WORK}/broken.net.xml "<net version=\"1.9\"><edge id=\"x\"><lane id=\"x_0\" shape=\"bad\"/></edge></net>\n")
expect_refusal(sumo_refuses_map "version: 1\nmap: broken.net.xml\nego: {route: [x]}\n"
               "SUMO refused the configuration;Attribute 'to' is missing")

# The largest documented seed runs (one control step).
file(WRITE ${WORK}/seed_max.yaml "${head}duration: 0.05\nseed: 2147483647\n${ego}")
execute_process(COMMAND ${CLEARANCE} run ${WORK}/seed_max.yaml --out ${WORK}/seed_max
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "seed 2147483647: exit ${rc}: ${err}")
endif()
file(READ ${WORK}/seed_max/summary.json summary)
if(NOT summary MATCHES "\"seed\": 2147483647" OR NOT summary MATCHES "\"steps\": 1,")
  message(FATAL_ERROR "seed 2147483647: summary.json: ${summary}")
endif()

# A generated route on Braunschweig from a seed whose walks dead-end often (one in ten seeds
# found no 1000 m route in 500 draws; each draw is cheap, so 5000 are allowed): it runs.
file(WRITE ${WORK}/rare_route.yaml
     "version: 1\nmap: ${MAPS}/braunschweig.net.xml\nduration: 0.05\nseed: 43696\n"
     "ego: {random_route: {length: 1000}, start_pos: 10, start_speed: 0, target_speed: 8}\n")
execute_process(COMMAND ${CLEARANCE} run ${WORK}/rare_route.yaml --out ${WORK}/rare_route --no-trajectories
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "random route from seed 43696 on Braunschweig: exit ${rc}: ${err}")
endif()
