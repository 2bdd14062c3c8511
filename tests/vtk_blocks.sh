#!/bin/bash
# Runs a DEM case of flat-faced blocks and the small blast with them, and reads their VTK block
# series back in ParaView (tests/vtk_blocks.py): the DEM recorder's particles/blocks.pvd and the
# blast's vtk/cubes.pvd. Exit 77 (CTest SKIP_RETURN_CODE) only when pvpython is missing.
# Usage: vtk_blocks.sh UWBLAST SOURCE_DIR OUT_DIR [BLAST_RUN]
# BLAST_RUN: a run folder of tests/data/blast_small.toml with the flat-faced blocks made by another
# test (a CTest fixture), read instead of running the small blast again.
set -euo pipefail
uwb=$1 src=$2 out=$3 blast=${4:-}
command -v pvpython >/dev/null || { echo "pvpython not found (Debian: python3-paraview)"; exit 77; }
"$uwb" -q run "$src/tests/data/blocks_vtk.toml" --out "$out/dem" --force --threads 1 >/dev/null
pvpython "$src/tests/vtk_blocks.py" "$out/dem/particles/blocks.pvd" 12 0.01
if [ -z "$blast" ]; then
  blast=$out/blast
  "$uwb" -q run "$src/tests/data/blast_small.toml" --set blocks.shape=rounded_box --out "$blast" \
    --force --threads 1 >/dev/null
fi
grep -q '^# blocks.shape = "rounded_box"$' "$blast/resolved-case.txt" ||
  { echo "$blast: not a run of the flat-faced blocks (blocks.shape)"; exit 1; }
pvpython "$src/tests/vtk_blocks.py" "$blast/vtk/cubes.pvd" 64 0.01
