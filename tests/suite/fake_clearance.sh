#!/bin/sh
# A stand-in for `clearance run SCENARIO --biasing on|off --out DIR` in the suite-runner unit
# tests (tests/suite/test_suite_runner.cpp): writes a minimal run directory without SUMO, and fails on
# demand so the runner's failure handling can be checked:
#   scenario name containing "crash"  -> the biasing run makes its temporary output directory
#                                        (as the real one does) and kills itself with SIGSEGV
#   scenario name containing "broken" -> the nominal run prints an error and exits 2
#   scenario name containing "hang"   -> sleeps (for the timeout)
#   FAKE_CLEARANCE_FAIL set           -> every run prints an error and exits 1
# A run that succeeds marks its directory as clearance's (.clearance-run), as the real one does.
set -e
[ "$1" = run ] || { echo "error: expected 'run'" >&2; exit 2; }
scenario=$2; biasing=$4; out=$6
name=$(sed -n 's/^name: //p' "$scenario")
case "$name" in *crash*) [ "$biasing" = on ] && mktemp -d "$out.tmp-XXXXXX" >/dev/null && kill -SEGV $$ ;; esac
case "$name" in *broken*) [ "$biasing" = off ] && { echo "error: $scenario: agents[0].at.lane: no lane 'XX_9'" >&2; exit 2; } ;; esac
case "$name" in *hang*) exec sleep 30 ;; esac
[ -z "${FAKE_CLEARANCE_FAIL:-}" ] || { echo "error: $scenario: the run failed (FAKE_CLEARANCE_FAIL)" >&2; exit 1; }
mkdir -p "$out"
if [ "$biasing" = on ]; then c=1.500000; b=true; else c=1.000000; b=false; fi
comfort='{"max_abs_lateral_accel": 0.5, "max_abs_lateral_jerk": 1.0, "max_abs_yaw_rate": 0.1, "max_abs_yaw_accel": 0.2,
  "min_longitudinal_accel": 0.0, "max_longitudinal_accel": 0.0, "max_abs_longitudinal_jerk": 0.0}'
cat > "$out/summary.json" <<JSON
{"scenario": "$name", "biasing": $b, "seed": 1, "steps": 2, "collisions": 0, "collision_agents": [],
 "min_clearance": $c, "passes": [{"agent": "p", "class": "pedestrian", "side": "left", "clearance": $c, "time": 1.0,
   "ego_speed": 8.0, "max_abs_lateral_accel": 0.4, "max_abs_lateral_jerk": 0.8, "max_abs_yaw_rate": 0.05, "max_abs_yaw_accel": 0.1}],
 "max_tube_violation": 0.0, "max_abs_yaw_rate": 0.1, "max_abs_lateral_accel": 0.5, "max_abs_lateral_jerk": 1.0,
 "rms_lateral_error": 0.1, "max_abs_longitudinal_accel": 0.0, "max_abs_longitudinal_jerk": 0.0,
 "oscillation": {"e_sign_changes_per_10s": 0.0, "u_sign_changes_per_10s": 0.0, "max_abs_e": 0.0},
 "solver": {"name": "fake", "failures": 0, "mean_iterations": 3.0},
 "comfort": {"run": $comfort, "passes": $comfort},
 "road_compliance": {"centre_line_time": 0.0, "centre_line_max_distance": 0.0, "outside_drivable_time": 0.0,
   "outside_drivable_max_distance": 0.0, "min_road_edge_distance": 0.8, "max_speed_over_limit": 0.0, "time_over_speed_limit": 0.0},
 "time_to_collision": {"min": null, "agent": "", "time": 0.0, "agents": []},
 "progress": {"route_length": 100.0, "distance": 0.8, "fraction": 0.008, "route_completed": false, "ratio": 1.0, "time_stopped": 0.0},
 "checks": {"collisions": {"value": 0.0, "limit": 0.0, "ok": true}}}
JSON
printf 't,solve_time_ms,iterations,fallback\n0.000000,1.000000,3,0\n0.050000,2.000000,3,0\n' > "$out/timing.csv"
printf '{"scenario": "%s", "biasing": %s, "seed": 1, "solver": {"name": "fake"}, "solve_times_ms": [1.0, 2.0]}\n' \
  "$name" "$b" > "$out/timing.json"
printf '{"written_by": "clearance", "kind": "run", "files": ["summary.json", "timing.csv", "timing.json"]}\n' \
  > "$out/.clearance-run"
echo "$name: fake run done"
