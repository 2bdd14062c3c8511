#!/usr/bin/env python3
"""Shape of a heap of blocks, less noisy than the angle: radii holding 50 % and 90 % of the
blocks (around the cylinder axis), the highest block centre, blocks in the first layer.
usage: heap_profile.py heap.csv [heap2.csv ...]   (CSV with columns x,y,z, metres)
"""
import csv
import math
import sys

for path in sys.argv[1:]:
    with open(path) as f:
        c = [(float(r["x"]), float(r["y"]), float(r["z"])) for r in csv.DictReader(f)]
    rs = sorted(math.hypot(x, y) for x, y, _ in c)
    z = max(p[2] for p in c)
    first = sum(1 for p in c if p[2] < 0.012)
    print(f"{path}: blocks {len(c)}  r50 {rs[len(rs) // 2] * 1e3:.0f} mm  "
          f"r90 {rs[int(0.9 * len(rs))] * 1e3:.0f} mm  top centre {z * 1e3:.1f} mm  "
          f"first layer {first}")
