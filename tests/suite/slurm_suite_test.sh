#!/bin/sh
# End-to-end: runs SUITE locally (`clearance suite -j 2`) and as a Slurm job array
# (`clearance suite --slurm --tasks 2`) on a one-machine Slurm cluster this script starts
# itself (the recipe of SLURM_NOTES.md: MUNGE, slurmctld, slurmd with a private config), then
# checks that the merged result is byte-identical to the local run. Stops what it started.
# Needs root, slurm-wlm and munge; exits 77 (CTest: skipped) when they are not installed.
#
# usage: slurm_suite_test.sh CLEARANCE SUITE WORK
set -eu
CLEARANCE=$1
SUITE=$2
WORK=$3

for tool in slurmctld slurmd sbatch sinfo munged munge unmunge; do
  command -v "$tool" >/dev/null 2>&1 || { echo "SKIP: $tool not installed (apt-get install slurm-wlm munge)"; exit 77; }
done
[ "$(id -u)" = 0 ] || { echo "SKIP: needs root to start munged/slurmd"; exit 77; }

rm -rf "$WORK"
D=$WORK/cluster
mkdir -p "$D/state" "$D/spool"
MUNGE_STARTED=""
cleanup() {
  for f in "$D/slurmd.pid" "$D/slurmctld.pid"; do
    [ -f "$f" ] && kill "$(cat "$f")" 2>/dev/null || true
  done
  if [ -n "$MUNGE_STARTED" ] && [ -f /run/munge/munged.pid ]; then
    kill "$(cat /run/munge/munged.pid)" 2>/dev/null || true
  fi
}
trap cleanup EXIT INT TERM

# MUNGE: reuse a running daemon, else start one.
if ! munge -n 2>/dev/null | unmunge >/dev/null 2>&1; then
  mkdir -p /run/munge && chown munge:munge /run/munge
  runuser -u munge -- /usr/sbin/munged
  MUNGE_STARTED=1
  sleep 1
  munge -n | unmunge >/dev/null
fi

HOST=$(hostname -s)
PORT=$((16817 + 2 * ($$ % 400)))
cat > "$D/slurm.conf" <<CONF
ClusterName=clearance-test
SlurmctldHost=$HOST
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
StateSaveLocation=$D/state
SlurmdSpoolDir=$D/spool
SlurmctldPidFile=$D/slurmctld.pid
SlurmdPidFile=$D/slurmd.pid
SlurmctldLogFile=$D/slurmctld.log
SlurmdLogFile=$D/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
SlurmctldPort=$PORT
SlurmdPort=$((PORT + 1))
NodeName=$HOST CPUs=$(nproc) State=UNKNOWN
PartitionName=main Nodes=$HOST Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$D/slurm.conf"
setsid slurmctld -D -f "$SLURM_CONF" >"$D/slurmctld.out" 2>&1 &
sleep 2
setsid slurmd -D -f "$SLURM_CONF" >"$D/slurmd.out" 2>&1 &
i=0
until sinfo -h -o %t 2>/dev/null | grep -q idle; do
  i=$((i + 1))
  [ $i -lt 60 ] || { echo "FAIL: the Slurm node did not come up"; cat "$D/slurmctld.log" "$D/slurmd.log" || true; exit 1; }
  sleep 0.5
done
echo "slurm up: $(sinfo -h)"

fail() { echo "FAIL: $*"; exit 1; }

# The same suite, locally and on Slurm. Runs may fail (recorded, exit 1); compare either way.
set +e
"$CLEARANCE" suite "$SUITE" --out "$WORK/local" -j 2 --no-progress
local_rc=$?
"$CLEARANCE" suite "$SUITE" --out "$WORK/slurm" --slurm --tasks 2 -j 1 --no-progress
slurm_rc=$?
set -e
[ $local_rc -le 1 ] || fail "local suite exited $local_rc"
[ $slurm_rc = $local_rc ] || fail "slurm suite exited $slurm_rc, local $local_rc"
[ -f "$WORK/slurm/shards/0_of_2.json" ] && [ -f "$WORK/slurm/shards/1_of_2.json" ] || fail "shard manifests missing"
[ -f "$WORK/slurm/slurm/task_0.log" ] && [ -f "$WORK/slurm/slurm/task_1.log" ] || fail "array task logs missing"
for f in summary.json clearance_nominal.csv clearance_biasing.csv histogram.svg; do
  cmp "$WORK/local/$f" "$WORK/slurm/$f" || fail "$f differs between the local and the Slurm run"
done
n=0
for d in "$WORK"/local/runs/*/nominal "$WORK"/local/runs/*/biasing; do
  [ -d "$d" ] || continue
  rel=${d#"$WORK"/local/}
  for f in summary.json timeseries.csv; do
    cmp "$d/$f" "$WORK/slurm/$rel/$f" || fail "$rel/$f differs"
  done
  n=$((n + 1))
done
[ $n -gt 0 ] || fail "no run directories to compare"
[ "$(wc -l < "$WORK/local/clearance_nominal.csv")" -gt 0 ] || fail "no passes in the nominal runs"
echo "PASS: $n run directories and the merged report byte-identical (local exit $local_rc)"
