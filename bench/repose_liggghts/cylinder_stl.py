#!/usr/bin/env python3
"""Write an open tube (the repose rig's cylinder) as an ASCII STL for LIGGGHTS.

The tube is a regular prism of N flat facets whose faces lie at the inner radius R (vertices at
R / cos(pi/N)), so a sphere touches it where it would touch uwblast's analytic cylinder (the
corners stick out by R (1/cos(pi/N) - 1): 0.05 mm for R = 40 mm, N = 96). It is cut into rings
of height dz so no triangle is long compared with LIGGGHTS's neighbour bins.

usage: cylinder_stl.py OUT.stl R LENGTH [N] [DZ]
"""
import math
import sys


def main():
    out, radius, length = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
    n = int(sys.argv[4]) if len(sys.argv) > 4 else 96
    dz = float(sys.argv[5]) if len(sys.argv) > 5 else 0.05
    rv = radius / math.cos(math.pi / n)
    rings = max(1, round(length / dz))
    with open(out, "w") as f:
        f.write("solid tube\n")
        for k in range(rings):
            z0, z1 = length * k / rings, length * (k + 1) / rings
            for i in range(n):
                a0, a1 = 2 * math.pi * i / n, 2 * math.pi * (i + 1) / n
                p = [(rv * math.cos(a0), rv * math.sin(a0)), (rv * math.cos(a1), rv * math.sin(a1))]
                am = 0.5 * (a0 + a1)
                nx, ny = -math.cos(am), -math.sin(am)  # towards the axis (the blocks' side)
                for tri in (((p[0], z0), (p[1], z0), (p[1], z1)), ((p[0], z0), (p[1], z1), (p[0], z1))):
                    f.write(f"  facet normal {nx:.9e} {ny:.9e} 0\n    outer loop\n")
                    for (x, y), z in tri:
                        f.write(f"      vertex {x:.9e} {y:.9e} {z:.9e}\n")
                    f.write("    endloop\n  endfacet\n")
        f.write("endsolid tube\n")


if __name__ == "__main__":
    main()
