#!/bin/bash
# The field bench's small case (tests/data/field_small.toml: 2 holes 5 ms apart): its outputs,
# the second hole's gas appearing at 5 ms and not before, the fragments' sizes against their
# Rosin-Rammler curve, and the blocks set moving by the charges.
# Usage: field_small.sh UWBLAST SOURCE_DIR OUT_DIR
set -euo pipefail
uwb=$1 src=$2 out=$3
rm -rf "$out"
"$uwb" -q run "$src/tests/data/field_small.toml" --out "$out" --threads 1 > /dev/null
for f in summary.json report.html blocks.csv pile_profile.csv series/field.csv vtk/blocks.pvd \
  figures/pile_profile.png figures/blocks_side.png figures/blocks_plan.png \
  vtk/fluid.pvd; do
  [ -s "$out/$f" ] || { echo "missing output $f"; exit 1; }
done
python3 - "$out" <<'PY'
import csv, json, math, sys
out = sys.argv[1]
s = json.load(open(f"{out}/summary.json"))
rows = list(csv.DictReader(open(f"{out}/series/field.csv")))
def fail(msg):
    sys.exit(msg)
if s["holes_fired"] != 2:
    fail(f"holes_fired {s['holes_fired']}, expected 2")
# The second hole: one hole's gas until 5 ms, two after; its gas adds to the bubble at once.
before = [r for r in rows if float(r["t_s"]) < 0.005 - 1e-9]
after = [r for r in rows if float(r["t_s"]) > 0.005 + 1e-9]
if any(float(r["holes_fired"]) != 1 for r in before) or any(float(r["holes_fired"]) != 2 for r in after):
    fail("the second hole did not fire at 5 ms")
v_before, v_after = float(before[-1]["charge_gas_volume_m3"]), float(after[0]["charge_gas_volume_m3"])
if not v_after > v_before + 0.5 * float(rows[0]["charge_gas_volume_m3"]):
    fail(f"the bubble did not take the second hole's gas: {v_before} -> {v_after} m^3")
blocks = sum(1 for _ in open(f"{out}/blocks.csv")) - 1
if blocks != s["blocks_total"] or blocks < 200:
    fail(f"blocks.csv has {blocks} blocks, the summary {s['blocks_total']}")
# The fragments' volume median against the truncated curve's (few fragments: within 25 %).
x50, n = s["rosin_rammler_x50_m"], s["rosin_rammler_n"]
P = lambda x: 1 - math.exp(-math.log(2) * (x / x50) ** n)
lo, hi = 0.1, 0.3
G = (P(s["fragments_x50_by_volume_m"]) - P(lo)) / (P(hi) - P(lo))
if abs(G - 0.5) > 0.25:
    fail(f"the fragments' volume median passes {G:.3f} of the truncated curve, not 0.5")
if not s["peak_block_speed_mps"] > 0.3:
    fail(f"the charges set no block moving ({s['peak_block_speed_mps']} m/s)")
print(f"field_small: {blocks} fragments, 2 holes, bubble {v_before:.3g} -> {v_after:.3g} m^3 at "
      f"5 ms, peak block speed {s['peak_block_speed_mps']:.3g} m/s, median passes {G:.3f}")
PY
