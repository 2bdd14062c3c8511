#!/usr/bin/env python3
"""Side and top views of the final repose heap (DIR/heap.csv), with the measured angle."""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    run, angle, spread = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
    with open(os.path.join(run, "heap.csv"), newline="") as f:
        pts = [(float(r["x"]), float(r["y"]), float(r["z"])) for r in csv.DictReader(f)]
    os.makedirs(os.path.join(run, "figures"), exist_ok=True)
    for view in ("side", "top"):
        fig, ax = plt.subplots(figsize=(7, 4.5 if view == "side" else 6.5), dpi=110)
        if view == "side":
            ax.scatter([p[0] * 1e3 for p in pts], [p[2] * 1e3 for p in pts], c=[p[1] for p in pts],
                       cmap="viridis", s=14, marker="s", linewidths=0)
            top = max(p[2] for p in pts) * 1e3 + 5
            if math.isfinite(angle) and angle > 0.5:  # a flat heap (or none) has no flank line
                for sgn in (-1, 1):  # lines of the measured angle through the peak
                    r = top / math.tan(math.radians(angle))
                    ax.plot([0, sgn * r], [top, 0], "r--", lw=1)
            ax.set_ylabel("z (mm)")
        else:
            ax.scatter([p[0] * 1e3 for p in pts], [p[1] * 1e3 for p in pts], c=[p[2] for p in pts],
                       cmap="viridis", s=14, marker="s", linewidths=0)
            ax.set_ylabel("y (mm)")
        ax.set_xlabel("x (mm)")
        ax.set_aspect("equal")
        ax.set_title(f"Heap, {view} view: angle of repose {angle:.1f}° ± {spread:.1f}°")
        fig.tight_layout()
        out = os.path.join(run, "figures", f"heap_{view}.png")
        fig.savefig(out + ".tmp.png")
        plt.close(fig)
        os.replace(out + ".tmp.png", out)


if __name__ == "__main__":
    main()
