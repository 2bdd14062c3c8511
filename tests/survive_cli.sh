#!/usr/bin/env bash
# Runs that survive, through the CLI: tests/survive_cli.sh UWB SOURCE_DIR WORK_DIR GROUP
#   folders  a rerun into a run folder is refused, --force clears it
#   signal   SIGTERM (and SIGINT) during a run: exit 143 (130), a message, status "stopped"
#   blowup   the DEM probe of issue 18 fails loud; a failed run's summary says "failed"
#   fluid    a 1 s fluid step cap still resolves the charge bubble
#   mpi      more than one MPI rank is refused by the kinds that run on one (all but fluid), and
#            by the fluid kind when its grid has fewer tiles than ranks
#   check    `uwblast check` catches the geometry probes of issue 18
set -uo pipefail
UWB="$1"; SRC="$2"; WORK="$3"; GROUP="$4"
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK"
fail() { echo "FAIL: $*" >&2; exit 1; }
status_of() { python3 -c "import json,sys; j=json.load(open(sys.argv[1])); print(j['status'], '|', j['status_reason'])" "$1"; }

case "$GROUP" in
folders)
  "$UWB" -q run "$SRC/cases/bubble.toml" --out r >/dev/null || fail "first run"
  [ "$(status_of r/summary.json | cut -d' ' -f1)" = complete ] || fail "status not complete"
  "$UWB" -q run "$SRC/cases/bubble.toml" --out r >/dev/null 2>err.txt && fail "rerun into r accepted"
  grep -q "exists and is not empty.*--force" err.txt || fail "no clear refusal: $(cat err.txt)"
  touch r/stale_from_old_run.csv
  "$UWB" -q run "$SRC/cases/bubble.toml" --out r --force >/dev/null || fail "--force run"
  [ -e r/stale_from_old_run.csv ] && fail "--force kept an old file"
  mkdir keep && touch keep/notes.txt
  "$UWB" -q run "$SRC/cases/bubble.toml" --out keep --force >/dev/null 2>err.txt && fail "cleared a non-run folder"
  [ -e keep/notes.txt ] || fail "deleted a file of a non-run folder"
  ;;
signal)
  for sig in TERM INT; do
    want=$([ $sig = TERM ] && echo 143 || echo 130)
    "$UWB" run "$SRC/cases/dem_throw_short.toml" --set dem.end_time=100 --out "s_$sig" --threads 1 \
      >"out_$sig.txt" 2>"err_$sig.txt" &
    pid=$!
    for _ in $(seq 1 100); do grep -q "\[dem\]" "err_$sig.txt" 2>/dev/null && break; sleep 0.2; done
    kill -$sig $pid
    wait $pid; rc=$?
    cat "err_$sig.txt" | tail -3
    [ $rc = $want ] || fail "SIG$sig: exit $rc, expected $want"
    grep -q "SIG$sig received: stopping at t = " "err_$sig.txt" || fail "SIG$sig: no message"
    s=$(status_of "s_$sig/summary.json")
    echo "SIG$sig: exit $rc, summary: $s"
    [[ "$s" == "stopped | SIG$sig at t = "* ]] || fail "SIG$sig: summary status '$s'"
    [ -s "s_$sig/series/dem_energy.csv" ] || fail "SIG$sig: no series written"
    [ -s "s_$sig/checkpoint.h5" ] || fail "SIG$sig: no checkpoint written"
    grep -q "continue it with \`uwblast resume s_$sig\`" "err_$sig.txt" || fail "SIG$sig: no resume hint"
  done
  # A sweep stopped by a signal exits as the signal says, keeping the runs before it.
  "$UWB" sweep "$SRC/cases/dem_throw_short.toml" --vary dem.end_time=0.001,100 --metric steps \
    --out sw --threads 1 >out_sw.txt 2>err_sw.txt &
  pid=$!
  for _ in $(seq 1 200); do grep -q "run 2 of 2" err_sw.txt 2>/dev/null && break; sleep 0.2; done
  sleep 1
  kill -TERM $pid
  wait $pid; rc=$?
  tail -2 err_sw.txt
  [ $rc = 143 ] || fail "sweep stopped by SIGTERM: exit $rc, expected 143"
  grep -q "sweep: stopped by SIGTERM in run 2 of 2" err_sw.txt || fail "sweep: no stop message"
  [ "$(wc -l < sw/sweep.csv)" = 2 ] || fail "sweep: sweep.csv should hold the first run: $(cat sw/sweep.csv)"
  ;;
blowup)
  "$UWB" run "$SRC/cases/dem_throw_short.toml" --set dem.dt=1e-4 --set dem.end_time=0.0006 \
    --out b --threads 1 >/dev/null 2>err.txt && fail "the blown-up DEM run exited 0"
  cat err.txt | tail -2
  grep -q "DEM blow-up at t = .*block [0-9]*.*lower dem.dt" err.txt || fail "no diagnostic naming the block and dem.dt"
  s=$(status_of b/summary.json)
  [[ "$s" == "failed | "*"DEM blow-up"* ]] || fail "summary status '$s'"
  grep -q null b/summary.json && fail "null in summary.json"
  ;;
fluid)
  "$UWB" -q run "$SRC/cases/fluid_charge_tank.toml" --set fluid.dt_max=1 \
    --set fluid.end_time=0.0005 --set output.vtk_interval=0 --out f --threads 1 >/dev/null || fail "fluid run"
  n=$(python3 -c "import json; print(json.load(open('f/summary.json'))['fluid_steps'])")
  echo "0.5 ms with fluid.dt_max = 1: $n steps"
  [ "$n" -ge 10 ] || fail "only $n steps through 0.5 ms of a 0.63 ms bubble acceleration time"
  ;;
mpi)
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
  mpirun --allow-run-as-root -np 2 "$UWB" run "$SRC/cases/bubble.toml" --out m >out.txt 2>err.txt \
    && fail "2 ranks accepted"
  grep -q "kind 'bubble' runs on one MPI rank .* this run has 2 ranks" err.txt ||
    fail "no clear message: $(cat err.txt)"
  [ -e m/summary.json ] && fail "a rank ran the case"
  # The dem kind runs distributed with flat-faced blocks; sphere clumps say so.
  mpirun --allow-run-as-root -np 2 "$UWB" -q run "$SRC/cases/dem_throw_short.toml" --out d \
    >out.txt 2>err.txt && fail "sphere clumps on 2 ranks accepted"
  grep -q "DEM over ranks: flat-faced blocks only" err.txt || fail "no clear message: $(cat err.txt)"
  # The fluid kind runs distributed, but not on more ranks than its grid has cells to share.
  printf 'kind = "fluid"\n[tank]\nsize = [0.04, 0.02, 0.02]\nwater_level = 0.01\n[grid]\ncell_size = 0.02\n[fluid]\nend_time = 0.001\n' > two_cells.toml
  mpirun --allow-run-as-root -np 3 "$UWB" -q run two_cells.toml --out t >out.txt 2>err.txt \
    && fail "3 ranks on 2 cells accepted"
  grep -q "3 ranks cannot share a grid of 2 x 1 x 1 cells.*run with at most 2 ranks" err.txt ||
    fail "no clear message: $(cat err.txt)"
  [ "$(status_of t/summary.json | cut -d' ' -f1)" = failed ] || fail "status not failed"
  mpirun --allow-run-as-root -np 2 "$UWB" -q run two_cells.toml --out t2 >/dev/null 2>err.txt ||
    fail "2 ranks on 2 cells: $(cat err.txt)"
  ;;
check)
  # Each probe: the --set, then the diagnostic it must give (key and what is allowed).
  probes=(
    "$SRC/cases/paper_0.8g.toml|bench.tank=[0.5,0.6,0.6]|key 'bench.tank': the bench .* is not inside the tank"
    "$SRC/cases/paper_0.8g.toml|bench.cavity=[0.4,0.11,0.11]|key 'bench.cavity': .* larger than the bench"
    "$SRC/cases/paper_0.8g.toml|bench.blocks_per_edge=12|key 'bench.blocks_per_edge': 12 blocks .* does not fit the cavity"
    "$SRC/cases/paper_0.8g.toml|bench.water_level=0.7|key 'bench.water_level': 0.7 m is above the tank's top; allowed: <= bench.tank z = 0.6 m"
    "$SRC/cases/paper_0.8g.toml|bench.charge_radius=0.06|key 'bench.charge_radius': the charge region .* not inside the cavity"
    "$SRC/cases/paper_0.8g.toml|fluid.fine_hi=[0.5,0.395,0.2]|key 'fluid.fine_hi': .* is not above fluid.fine_lo"
    "$SRC/cases/fluid_charge_tank.toml|grid.refine_hi=[0.5,0.38,0.2]|key 'grid.refine_hi': .* is not above refine_lo"
    "$SRC/cases/fluid_charge_tank.toml|tank.size=[0,0.6,0.6]|key 'tank.size': value .* out of range"
    "$SRC/cases/fluid_charge_tank.toml|tank.water_level=0.9|key 'tank.water_level': .* out of range|outside the tank"
    "$SRC/cases/coupling_settling.toml|tank.size=[0,0.2,0.3]|key 'tank.size': value .* out of range"
    "$SRC/cases/coupling_settling.toml|blocks.count=[1.5,1,1]|key 'blocks.count': component 1 is 1.5; allowed: a whole number >= 1"
    "$SRC/cases/coupling_settling.toml|blocks.count=[1e9,1,1]|key 'blocks.count': the case needs about .* GB of memory"
    "$SRC/cases/dem_throw_short.toml|dem.end_time=-1|key 'dem.end_time': value -1 out of range"
    "$SRC/cases/repose.toml|repose.cylinder_diameter=0.025|key 'repose.cylinder_diameter': a cylinder of 0.025 m cannot hold a block"
    "$SRC/cases/repose.toml|repose.blocks=5000|key 'repose.blocks': 5000 blocks cannot be filled at random into the cylinder"
    "$SRC/cases/repose.toml|repose.lift_height=0.1|key 'repose.lift_height': a lift of 0.1 m does not free a fill 0.15 m high"
  )
  for p in "${probes[@]}"; do
    IFS='|' read -r case set pat alt <<<"$p"
    "$UWB" check "$case" --set "$set" >/dev/null 2>err.txt && fail "check accepted --set $set"
    grep -Eq -- "$pat${alt:+|$alt}" err.txt || fail "--set $set: expected '$pat', got: $(cat err.txt)"
    grep -Eq -- ":[0-9]+: key |--set( [a-z_.]+)?: key " err.txt || fail "--set $set: no file:line or --set: $(cat err.txt)"
    echo "ok: --set $set: $(head -1 err.txt)"
  done
  "$UWB" check "$SRC/cases/paper_0.8g.toml" >out.txt || fail "check of the shipped 0.8 g case"
  grep -q "needs about .* MB of memory and roughly" out.txt || fail "no estimate: $(cat out.txt)"
  cat out.txt
  ;;
*) fail "unknown group $GROUP" ;;
esac
echo "PASS $GROUP"
