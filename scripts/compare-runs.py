#!/usr/bin/env python3
"""Compare two run folders for an exact restart: every summary.json physics key (the cost and
wall-clock keys left out) and every data file (series, snapshots, blocks, VTK) byte for byte.
Prints the comparison; exit 1 on any difference. Usage: compare-runs.py RUN_A RUN_B

With --rel TOL (the same case on another MPI rank count, whose sums add in another order): the
summary's numbers agree to TOL relative (absolute for the keys that are relative errors, *_rel*),
every value of the series CSVs to TOL (or --series-rel TOL2) of the largest magnitude of its unit
in the series; the other files (VTK pieces) are not compared.
Usage: compare-runs.py RUN_A RUN_B --rel TOL [--series-rel TOL2]"""
import json
import os
import sys

# Keys that measure the machine or the run's history, not the physics.
NOT_PHYSICS = {"wall_s", "threads", "mpi_ranks", "warnings", "status", "status_reason", "resumed_at_s",
               "case", "uwblast_version", "loop_s", "loop_cpu_s", "loop_wall_s",
               "sphere_steps_per_s", "clump_steps_per_s", "ms_per_step",
               "coupling_s_per_fluid_step", "fluid_s_per_step", "dem_s_per_fluid_step",
               "coupling_ms_per_fluid_step", "fluid_ms_per_fluid_step", "dem_ms_per_fluid_step"}
NOT_PHYSICS_PREFIX = ("wall_", "cpu_", "loop_", "mpi_", "fluid_ms_per_step_")
DATA_DIRS = ("series", "snapshots", "vtk", "particles")
DATA_FILES = ("blocks.csv",)


def physics(summary):
    return {k: v for k, v in summary.items()
            if k not in NOT_PHYSICS and not k.startswith(NOT_PHYSICS_PREFIX)}


def data_files(run):
    out = set(f for f in DATA_FILES if os.path.exists(os.path.join(run, f)))
    for d in DATA_DIRS:
        for root, _, files in os.walk(os.path.join(run, d)):
            for f in files:
                if not f.endswith(".tmp"):
                    out.add(os.path.relpath(os.path.join(root, f), run))
    return out


def close(x, y, tol):
    if isinstance(x, (int, float)) and isinstance(y, (int, float)):
        return abs(x - y) <= tol * max(abs(x), abs(y), 1e-300)
    if isinstance(x, dict) and isinstance(y, dict):
        return x.keys() == y.keys() and all(close(x[k], y[k], tol) for k in x)
    if isinstance(x, list) and isinstance(y, list):
        return len(x) == len(y) and all(close(u, v, tol) for u, v in zip(x, y))
    return x == y


def unit_of(column):
    return column.rsplit("_", 1)[-1] if "_" in column else column


def series_close(fa, fb, tol):
    """The first difference of two CSV series beyond tol, or None. A value is judged against the
    largest magnitude, over run A's series, of the columns of its unit (the name's last part:
    a mean of signed velocities that nearly cancel is judged against the blocks' speeds)."""
    la, lb = open(fa).read().splitlines(), open(fb).read().splitlines()
    if len(la) != len(lb) or la[:1] != lb[:1]:
        return f"{len(la)} vs {len(lb)} lines, header {la[:1]} vs {lb[:1]}"
    cols = la[0].split(",")
    ra = [[float(v) for v in r.split(",")] for r in la[1:]]
    rb = [[float(v) for v in r.split(",")] for r in lb[1:]]
    scale = {}
    for r in ra:
        for c, v in zip(cols, r):
            scale[unit_of(c)] = max(scale.get(unit_of(c), 0.0), abs(v))
    for n, (va, vb) in enumerate(zip(ra, rb), 2):
        for c, x, y in zip(cols, va, vb):
            if abs(x - y) > tol * max(abs(x), abs(y), scale[unit_of(c)], 1e-300):
                return f"line {n}, {c}: {x!r} vs {y!r}"
    return None


def main_rel(a, b, tol, series_tol):
    bad = 0
    sa = physics(json.load(open(os.path.join(a, "summary.json"))))
    sb = physics(json.load(open(os.path.join(b, "summary.json"))))
    for k in sorted(set(sa) | set(sb)):
        # A key that is itself a relative error (the water volume's drift, ~1e-9) is round-off:
        # it differs by TOL absolute, not relative.
        x, y = sa.get(k), sb.get(k)
        if (k.endswith("_rel") or "_rel_" in k) and isinstance(x, float) and isinstance(y, float):
            ok = abs(x - y) <= tol
        else:
            ok = close(x, y, tol)
        if not ok:
            bad += 1
            print(f"summary {k}: {sa.get(k)!r} vs {sb.get(k)!r}")
    print(f"summary.json: {len(sa)} physics keys, {bad} differ by more than {tol:g}")
    series = sorted(f for f in data_files(a) | data_files(b)
                    if f.startswith("series") and f.endswith(".csv"))
    for f in series:
        pa, pb = os.path.join(a, f), os.path.join(b, f)
        why = ("missing" if not (os.path.exists(pa) and os.path.exists(pb))
               else series_close(pa, pb, series_tol))
        if why:
            bad += 1
            print(f"series {f}: {why}")
    print(f"series: {len(series)} compared to {series_tol:g}")
    print("EQUAL TO %g" % tol if bad == 0 else "DIFFERENT")
    return 1 if bad else 0


def main(a, b):
    bad = 0
    sa = physics(json.load(open(os.path.join(a, "summary.json"))))
    sb = physics(json.load(open(os.path.join(b, "summary.json"))))
    for k in sorted(set(sa) | set(sb)):
        same = sa.get(k) == sb.get(k)
        bad += not same
        if not same:
            print(f"summary {k}: {sa.get(k)!r} vs {sb.get(k)!r}")
    print(f"summary.json: {len(sa)} physics keys, {sum(sa.get(k) != sb.get(k) for k in set(sa) | set(sb))} differ")
    fa, fb = data_files(a), data_files(b)
    for f in sorted(fa ^ fb):
        print(f"only in {'A' if f in fa else 'B'}: {f}")
        bad += 1
    differ = [f for f in sorted(fa & fb)
              if open(os.path.join(a, f), "rb").read() != open(os.path.join(b, f), "rb").read()]
    for f in differ:
        print(f"differs: {f}")
    bad += len(differ)
    print(f"data files: {len(fa & fb)} compared, {len(differ)} differ, {len(fa ^ fb)} in one only")
    print("IDENTICAL" if bad == 0 else "DIFFERENT")
    return 1 if bad else 0


if __name__ == "__main__":
    if len(sys.argv) in (5, 7) and sys.argv[3] == "--rel":
        series_tol = float(sys.argv[6]) if len(sys.argv) == 7 and sys.argv[5] == "--series-rel" \
            else float(sys.argv[4])
        sys.exit(main_rel(sys.argv[1], sys.argv[2], float(sys.argv[4]), series_tol))
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1], sys.argv[2]))
