#!/usr/bin/env python3
"""Line plot of CSV columns against one column (uwblast's time-series figures)."""
import argparse
import csv

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--csv", required=True)
    ap.add_argument("--x", required=True)
    ap.add_argument("--y", action="append", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--xscale", type=float, default=1.0)
    ap.add_argument("--yscale", type=float, default=1.0)
    ap.add_argument("--xlabel", default="")
    ap.add_argument("--ylabel", default="")
    ap.add_argument("--title", default="")
    a = ap.parse_args()
    with open(a.csv, newline="") as f:
        rows = list(csv.DictReader(f))
    fig, ax = plt.subplots(figsize=(7, 4.2), dpi=120)
    xs = [float(r[a.x]) * a.xscale for r in rows]
    for y in a.y:
        ax.plot(xs, [float(r[y]) * a.yscale for r in rows], label=y)
    ax.set_xlabel(a.xlabel or a.x)
    ax.set_ylabel(a.ylabel)
    ax.set_title(a.title)
    ax.grid(alpha=0.3)
    if len(a.y) > 1:
        ax.legend()
    fig.tight_layout()
    fig.savefig(a.out + ".tmp.png")
    import os
    os.replace(a.out + ".tmp.png", a.out)  # atomic, like every other output


if __name__ == "__main__":
    main()
