#!/usr/bin/env bash
# run.sh -- the repose rig in LIGGGHTS (repose.in) and the heap angle of its final state,
# measured with the same routine as uwblast's repose case (`uwblast repose-angle`).
#   UWB=build/app/uwblast SEED=1 bench/repose_liggghts/run.sh [extra liggghts -var pairs]
# Writes $DIR (default /tmp/repose_liggghts_s$SEED): log.liggghts, final.dump, heap.csv,
# angle.json. Needs Debian's liggghts (apt-get install liggghts).
set -eu
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
SEED="${SEED:-1}"
UWB="${UWB:-build/app/uwblast}"
UWB="$(cd "$(dirname "$UWB")" && pwd)/$(basename "$UWB")"
DIR="${DIR:-/tmp/repose_liggghts_s$SEED}"
rm -rf "$DIR"; mkdir -p "$DIR"
cp "$HERE/repose.in" "$DIR/"
python3 "$HERE/cylinder_stl.py" "$DIR/tube.stl" 0.04 0.8 64 0.1
t0=$(date +%s)
PRIMES=(0 49979687 67867967 86028121 49979693 67867979 86028157)  # primes, none used by the deck
(cd "$DIR" && liggghts -in repose.in -var seed "${PRIMES[$SEED]}" "$@" -log log.liggghts > screen.txt 2>&1)
t1=$(date +%s)
python3 "$HERE/block_centres.py" "$DIR/final.dump" 8 > "$DIR/heap.csv"
"$UWB" repose-angle "$DIR/heap.csv" > "$DIR/angle.json"
echo "liggghts repose seed=$SEED wall=$((t1 - t0)) s $(tr -d '\n ' < "$DIR/angle.json")"
