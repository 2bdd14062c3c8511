#!/usr/bin/env python3
"""The field bench's blocks as pictures (kind = "field"): a side view (x, z) of every fragment
before the shot and at the run's end, and a plan view (x, y) at the end, each fragment drawn as
its rectangle (unrotated: a turned fragment is drawn in its body axes) and coloured by its
starting layer. Reads DIR/blocks.csv; writes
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
from matplotlib.patches import Rectangle  # noqa: E402

COLOURS = ["#8c510a", "#d8b365", "#5ab4ac"]  # lower, middle, upper third of the bench


def draw(ax, blocks, a, b, ea, eb, title):
    patches = [Rectangle((r[a] - r[ea] / 2, r[b] - r[eb] / 2), r[ea], r[eb]) for r in blocks]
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
    draw(axes[0], rows, "x0", "z0", "edge_x", "edge_z", "Before the shot (side view)")
    draw(axes[1], rows, "x", "z", "edge_x", "edge_z", "At the end of the run (side view)")
    for ax in axes:
        ax.set_ylabel("z (m)")
    axes[1].set_xlabel("x along the channel (m)")
    fig.tight_layout()
    fig.savefig(os.path.join(run, "figures", "blocks_side.png"), dpi=130)
    fig, ax = plt.subplots(figsize=(9, 6))
    draw(ax, rows, "x", "y", "edge_x", "edge_y", "At the end of the run (plan view)")
    ax.set_xlabel("x along the channel (m)")
    ax.set_ylabel("y along the row (m)")
    fig.tight_layout()
    fig.savefig(os.path.join(run, "figures", "blocks_plan.png"), dpi=130)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        raise SystemExit(__doc__)
    main(sys.argv[1])
