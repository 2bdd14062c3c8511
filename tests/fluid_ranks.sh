#!/bin/bash
# A distributed kind (fluid, coupled) on N MPI ranks against one (issue 17): the same case run
# on 1 rank and with `mpirun -np N`; every summary number and every series value are the same
# bits (scripts/compare-runs.py --rel 0: every sum is exact, so the rank count changes nothing),
# the distributed fluid frames are one .pvtr of N pieces a frame, and ParaView reads them as the
# one-rank grid, every cell value equal (tests/fluid_ranks.py; skipped without pvpython). PVD:
# the fluid series' index in the run folder.
# Usage: fluid_ranks.sh UWBLAST SOURCE_DIR OUT_DIR N PVD CASE [run options...]
set -euo pipefail
uwb=$1 src=$2 out=$3 n=$4 pvd=$5 case=$6
shift 6
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
rm -rf "$out" && mkdir -p "$out"
"$uwb" -q run "$case" --out "$out/one" --threads 1 "$@" > /dev/null
mpirun --allow-run-as-root -np "$n" "$uwb" -q run "$case" --out "$out/np$n" --threads 1 "$@" \
  > /dev/null
python3 -c "import json,sys; j=json.load(open(sys.argv[1])); sys.exit(j['mpi_ranks'] != int(sys.argv[2]))" \
  "$out/np$n/summary.json" "$n" || { echo "summary: mpi_ranks is not $n"; exit 1; }
python3 "$src/scripts/compare-runs.py" "$out/one" "$out/np$n" --rel 0 --series-rel 0
frames=$(ls "$out/np$n/vtk/"fluid_*.pvtr | wc -l)
pieces=$(ls "$out/np$n/vtk/"fluid_*_*.vtr | wc -l)
[ "$frames" -ge 2 ] && [ "$pieces" -eq $((frames * n)) ] ||
  { echo "vtk: $frames .pvtr frames and $pieces pieces, expected $n pieces a frame"; exit 1; }
if command -v pvpython > /dev/null; then
  cells=$(python3 -c "import re,sys; n=re.search(r'WholeExtent=\"0 (\d+) 0 (\d+) 0 (\d+)', open(sys.argv[1]).read()).groups(); print(int(n[0]) * int(n[1]) * int(n[2]))" \
    "$(ls "$out/np$n/vtk/"fluid_*.pvtr | head -1)")
  pvpython "$src/tests/fluid_ranks.py" "$out/one/$pvd" "$out/np$n/$pvd" "$cells"
else
  echo "pvpython not found (Debian: python3-paraview): the .pvtr frames were not opened"
fi
