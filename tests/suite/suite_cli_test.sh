#!/bin/sh
# End-to-end with the real binary (SUMO): `clearance suite` locally, the same suite as two
# shards in two directories merged by `clearance report` (and -j 1 against -j 2, one shard with
# --no-trajectories), byte-identical deterministic files; the CI-suite regression claims;
# and the bad-input contract (exit 2, message naming the problem).
#
# usage: suite_cli_test.sh CLEARANCE SUITE WORK
set -eu
CLEARANCE=$1
SUITE=$2
WORK=$3
rm -rf "$WORK"
mkdir -p "$WORK"
fail() { echo "FAIL: $*"; exit 1; }

set +e
"$CLEARANCE" suite "$SUITE" --out "$WORK/all" -j 1 --no-progress; rc_all=$?
"$CLEARANCE" suite "$SUITE" --out "$WORK/a" --shard 0/2 -j 2 --no-progress; rc_a=$?
"$CLEARANCE" suite "$SUITE" --out "$WORK/b" --shard 1/2 -j 2 --no-progress --no-trajectories; rc_b=$?
set -e
[ $rc_all -le 1 ] && [ $rc_a -le 1 ] && [ $rc_b -le 1 ] || fail "suite exit codes $rc_all $rc_a $rc_b"
[ ! -f "$WORK/a/summary.json" ] || fail "a shard wrote a report on its own"
# Shard b ran without trajectories.csv (--no-trajectories reaches every run), a with them.
ls "$WORK"/a/runs/*/nominal/trajectories.csv > /dev/null || fail "shard a wrote no trajectories.csv"
! ls "$WORK"/b/runs/*/*/trajectories.csv > /dev/null 2>&1 || fail "--no-trajectories: shard b wrote trajectories.csv"
"$CLEARANCE" report "$WORK/a" "$WORK/b" --out "$WORK/merged"
for f in summary.json clearance_nominal.csv clearance_biasing.csv passes.csv histogram.svg; do
  cmp "$WORK/all/$f" "$WORK/merged/$f" || fail "$f differs between the single and the merged shard run"
done
for f in report.md report.html timing.json histogram.png; do [ -s "$WORK/all/$f" ] || fail "$f missing"; done
# The overlaid profiles (one per scenario) are deterministic too.
n=0
for f in "$WORK"/all/runs/*/profile.svg; do
  u=$(basename "$(dirname "$f")")
  cmp "$f" "$WORK/merged/runs/$u/profile.svg" || fail "runs/$u/profile.svg differs between the single and the merged shard run"
  n=$((n + 1))
done
[ "$n" -ge 3 ] || fail "expected an overlaid profile.svg per scenario, found $n"
grep -q '| nominal | all |' "$WORK/all/report.md" || fail "report.md has no clearance table"
# The CI suite's regression claims: no collisions in either variant; every pass keeps a
# non-negative clearance (the tube's promise); biasing raises the median clearance of
# pedestrians and of parked cars (static) by >= 0.15 m, and the overall mean. Not the minimum:
# paired pass by pass some get worse (oncoming cars, as the car moves away from the kerb toward
# them; in ci_street_005 a parked car, 0.50 -> 0.19 m, squeezed between it and a centre-line
# pedestrian). The full gate is the comparison with the committed baseline (ci_baseline_test.sh).
python3 - "$WORK/all/summary.json" "$WORK/all/clearance_nominal.csv" "$WORK/all/clearance_biasing.csv" <<'PY' || fail "CI suite regression"
import json, sys
v = json.load(open(sys.argv[1]))["variants"]
n, b = v["nominal"]["clearance"], v["biasing"]["clearance"]
print(f"nominal median {n['median']:.3f} mean {n['mean']:.3f} min {n['min']:.3f}; "
      f"biasing median {b['median']:.3f} mean {b['mean']:.3f} min {b['min']:.3f}")
ok = n["passes"] > 0 and b["passes"] > 0
ok &= v["nominal"]["collisions"] == 0 and v["biasing"]["collisions"] == 0
for csv in sys.argv[2:]:
    lines = [line.strip() for line in open(csv) if line.strip()]
    ok &= lines[0] == "clearance"
    values = [float(line) for line in lines[1:]]
    ok &= len(values) > 0 and min(values) >= 0.0
for cls in ("pedestrian", "static"):
    nc, bc = v["nominal"]["clearance_by_class"][cls], v["biasing"]["clearance_by_class"][cls]
    print(f"{cls}: median {nc['median']:.3f} -> {bc['median']:.3f}")
    ok &= bc["median"] >= nc["median"] + 0.15
ok &= b["mean"] > n["mean"]
sys.exit(0 if ok else 1)
PY
# `clearance report` rebuilds the same deterministic files in place.
cp "$WORK/all/summary.json" "$WORK/summary.before"
"$CLEARANCE" report "$WORK/all"
cmp "$WORK/summary.before" "$WORK/all/summary.json" || fail "report rebuild changed summary.json"

expect2() {
  what=$1; shift
  set +e; "$@" >"$WORK/out.txt" 2>&1; rc=$?; set -e
  [ $rc = 2 ] || { cat "$WORK/out.txt"; fail "$what: exit $rc, expected 2"; }
  grep -q "$what" "$WORK/out.txt" || { cat "$WORK/out.txt"; fail "message does not say '$what'"; }
}
expect2 "cannot open suite file" "$CLEARANCE" suite "$WORK/nope.yaml" --out "$WORK/x"
expect2 "expected I/N" "$CLEARANCE" suite "$SUITE" --out "$WORK/x" --shard 2
expect2 "need 0 ≤ I < N" "$CLEARANCE" suite "$SUITE" --out "$WORK/x" --shard 2/2
expect2 "not a suite directory" "$CLEARANCE" report "$WORK/a/runs"
expect2 "shard 1 of 2" "$CLEARANCE" report "$WORK/a"
echo "PASS"
