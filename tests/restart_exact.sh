#!/usr/bin/env bash
# Exact restart (issue 18): run a case through; then for each stop point N (the N-th step
# boundary of the run, counted over all its loops and phases) run it again stopped there
# (UWBLAST_STOP_AT_BOUNDARY=N acts as SIGTERM at that boundary: a checkpoint, status "stopped",
# exit 143), resume it with `uwblast resume`, and compare every output with the run that never
# stopped (scripts/compare-runs.py prints the comparison).
#   restart_exact.sh UWB SOURCE_DIR OUT_DIR CASE "N1 N2 ..." [run options...]
# With UWB_RANKS=N every run and resume is `mpirun -np N` (a distributed run: one checkpoint file
# a rank).
set -euo pipefail
uwb=$1 src=$2 out=$3 case=$4 stops=$5
shift 5
stop_uwb=$uwb
if [ "${UWB_RANKS:-1}" -gt 1 ]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
  stop_uwb="mpirun --allow-run-as-root -np $UWB_RANKS -x UWBLAST_STOP_AT_BOUNDARY $uwb"
  uwb="mpirun --allow-run-as-root -np $UWB_RANKS $uwb"
fi
rm -rf "$out"
mkdir -p "$out"
$uwb -q run "$case" --out "$out/through" --threads 1 "$@" > /dev/null
for n in $stops; do
  run="$out/stop_$n"
  rc=0
  UWBLAST_STOP_AT_BOUNDARY=$n $stop_uwb -q run "$case" --out "$run" --threads 1 "$@" \
    > /dev/null 2> "$out/stop_$n.log" || rc=$?
  if [ "$rc" -ne 143 ]; then
    echo "stop at boundary $n: exit code $rc, expected 143"; cat "$out/stop_$n.log"; exit 1
  fi
  grep -q '"status": "stopped"' "$run/summary.json" || { echo "stop $n: status not stopped"; exit 1; }
  [ -f "$run/checkpoint.h5" ] || { echo "stop $n: no checkpoint written"; exit 1; }
  $uwb -q resume "$run" > /dev/null
  grep -q '"status": "complete"' "$run/summary.json" || { echo "stop $n: resumed run not complete"; exit 1; }
  echo "== stopped at step boundary $n, resumed from t = $(python3 -c "import json,sys;print(json.load(open(sys.argv[1]))['resumed_at_s'])" "$run/summary.json") s:"
  python3 "$src/scripts/compare-runs.py" "$out/through" "$run"
done
