#!/usr/bin/env python3
"""The field bench's blocks as pictures (kind = "field"): a side view (x, z) of every fragment
before the shot and at the run's end, and a plan view (x, y) at the end, each fragment drawn as
the outline of its cuboid seen along the view's third axis (turned as it lies at the end; before
the shot, as cut, in the bench's axes) and coloured by its starting layer. Reads DIR/blocks.csv;
writes
DIR/figures/blocks_side.png and DIR/figures/blocks_plan.png.

    python3 scripts/plots/field_figures.py RUN_DIR
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import PatchCollection  # noqa: E402
from matplotlib.patches import Polygon  # noqa: E402

COLOURS = ["#8c510a", "#d8b365", "#5ab4ac"]  # lower, middle, upper third of the bench


def rotate(q, v):
    """v turned by the unit quaternion q = (w, x, y, z)."""
    w, x, y, z = q
    # v + 2 w (u x v) + 2 u x (u x v), u = (x, y, z)
    c = (y * v[2] - z * v[1], z * v[0] - x * v[2], x * v[1] - y * v[0])
    cc = (y * c[2] - z * c[1], z * c[0] - x * c[2], x * c[1] - y * c[0])
    return tuple(v[i] + 2 * w * c[i] + 2 * cc[i] for i in range(3))


def hull(points):
    """Convex hull of 2-D points, counter-clockwise (Andrew's monotone chain)."""
    pts = sorted(set(points))
    if len(pts) < 3:
        return pts

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return lower[:-1] + upper[:-1]


def outline(r, centre, turned, a, b):
    """The cuboid's outline in the view plane (axes a, b: 0 x, 1 y, 2 z)."""
    q = (r["qw"], r["qx"], r["qy"], r["qz"]) if turned else (1.0, 0.0, 0.0, 0.0)
    half = (r["edge_x"] / 2, r["edge_y"] / 2, r["edge_z"] / 2)
    axes = [rotate(q, tuple(half[k] if i == k else 0.0 for i in range(3))) for k in range(3)]
    corners = []
    for sx in (-1, 1):
        for sy in (-1, 1):
            for sz in (-1, 1):
                p = [centre[i] + sx * axes[0][i] + sy * axes[1][i] + sz * axes[2][i] for i in range(3)]
                corners.append((p[a], p[b]))
    return hull(corners)


def draw(ax, blocks, end, a, b, title):
    keys = ("x", "y", "z") if end else ("x0", "y0", "z0")
    patches = [Polygon(outline(r, [r[k] for k in keys], end, a, b)) for r in blocks]
    colours = [COLOURS[int(r["layer"])] for r in blocks]
    ax.add_collection(PatchCollection(patches, facecolor=colours, edgecolor="k", linewidth=0.1))
    ax.set_title(title)
    ax.set_aspect("equal")
    ax.autoscale_view()


def main(run):
    with open(os.path.join(run, "blocks.csv"), newline="") as f:
        rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
    if not rows:
        raise SystemExit(f"{run}/blocks.csv: no blocks")
    os.makedirs(os.path.join(run, "figures"), exist_ok=True)
    fig, axes = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    draw(axes[0], rows, False, 0, 2, "Before the shot (side view)")
    draw(axes[1], rows, True, 0, 2, "At the end of the run (side view)")
    for ax in axes:
        ax.set_ylabel("z (m)")
    axes[1].set_xlabel("x along the channel (m)")
    fig.tight_layout()
    fig.savefig(os.path.join(run, "figures", "blocks_side.png"), dpi=130)
    fig, ax = plt.subplots(figsize=(9, 6))
    draw(ax, rows, True, 0, 1, "At the end of the run (plan view)")
    ax.set_xlabel("x along the channel (m)")
    ax.set_ylabel("y along the row (m)")
    fig.tight_layout()
    fig.savefig(os.path.join(run, "figures", "blocks_plan.png"), dpi=130)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        raise SystemExit(__doc__)
    main(sys.argv[1])
