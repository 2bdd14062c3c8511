#!/bin/bash
# The dem kind on N MPI ranks against one (issue 17): the flat-faced blocks split over the ranks
# give the bits of one rank, so every block VTK frame is byte-identical, the summary and the
# energy series too (the energies are exact sums over the ranks), and
# blocks really changed rank (MIN_MIGRATIONS).
# Usage: dem_ranks.sh UWBLAST SOURCE_DIR OUT_DIR N MIN_MIGRATIONS CASE [run options...]
set -euo pipefail
uwb=$1 src=$2 out=$3 n=$4 min_migrations=$5 case=$6
shift 6
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
rm -rf "$out" && mkdir -p "$out"
"$uwb" -q run "$case" --out "$out/one" --threads 1 "$@" > /dev/null
mpirun --allow-run-as-root -np "$n" "$uwb" -q run "$case" --out "$out/np$n" --threads 1 "$@" \
  > /dev/null
python3 "$src/scripts/compare-runs.py" "$out/one" "$out/np$n" --rel 0 --series-rel 0
frames=0
for f in "$out/one/particles/"*.vtu; do
  cmp -s "$f" "$out/np$n/particles/$(basename "$f")" || { echo "differs: $(basename "$f")"; exit 1; }
  frames=$((frames + 1))
done
[ "$frames" -ge 4 ] || { echo "only $frames VTK frames"; exit 1; }
python3 - "$out/np$n/summary.json" "$n" "$min_migrations" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
n, least = int(sys.argv[2]), int(sys.argv[3])
ok = j["mpi_ranks"] == n and j["mpi_dem_migrations"] >= least and j["mpi_dem_ghosts_max"] > 0
print(f"{n} ranks: {j['mpi_dem_migrations']} migrations, {j['mpi_dem_blocks_min']} to "
      f"{j['mpi_dem_blocks_max']} blocks a rank, at most {j['mpi_dem_ghosts_max']} ghosts")
sys.exit(0 if ok else 1)
PY
echo "the $frames block frames are byte-identical to one rank's"
