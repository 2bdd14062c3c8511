#!/usr/bin/env python3
"""Block centres from a LIGGGHTS dump of multisphere spheres (columns id x y z ...).

LIGGGHTS inserts the spheres of one body under consecutive ids, so block k holds ids
k*N+1 .. k*N+N; the script checks that (every sphere within the clump's reach of the centre)
and prints the centres as CSV x,y,z (the input of `uwblast repose-angle`).
usage: block_centres.py final.dump N
"""
import math
import sys


def main():
    path, n = sys.argv[1], int(sys.argv[2])
    rows, cols = [], None
    with open(path) as f:
        lines = f.read().splitlines()
    for i, line in enumerate(lines):
        if line.startswith("ITEM: ATOMS"):
            cols = line.split()[2:]
            rows = [list(map(float, l.split())) for l in lines[i + 1:] if l.strip()]
            break
    if cols is None:
        sys.exit(f"{path}: no ITEM: ATOMS section")
    ix, iy, iz, iid = (cols.index(k) for k in ("x", "y", "z", "id"))
    rows.sort(key=lambda r: r[iid])
    if len(rows) % n:
        sys.exit(f"{path}: {len(rows)} spheres is not a multiple of {n}")
    reach = 0.0
    print("x,y,z")
    for b in range(len(rows) // n):
        group = rows[b * n:(b + 1) * n]
        c = [sum(r[k] for r in group) / n for k in (ix, iy, iz)]
        reach = max(reach, max(math.dist(c, (r[ix], r[iy], r[iz])) for r in group))
        print(f"{c[0]:.9e},{c[1]:.9e},{c[2]:.9e}")
    # 2x2x2 block: spheres at sqrt(3) x 2.5 mm = 4.33 mm from the centre
    if reach > 0.0045:
        sys.exit(f"{path}: spheres up to {reach * 1e3:.2f} mm from their block's centre: "
                 "the ids are not grouped by body")


if __name__ == "__main__":
    main()
