#!/bin/bash
# The field bench with black powder (tests/data/field_small.toml, holes.explosive =
# black_powder) to 7 ms: each hole's grains burn from when it fires (the second at 5 ms), so
# the first has burnt more than the second and both more than their fill's products; the heat
# the fluid released is what their gas made brings, c_v T_flame a kilogram.
# Usage: field_black_powder.sh UWBLAST SOURCE_DIR OUT_DIR
set -euo pipefail
uwb=$1 src=$2 out=$3
rm -rf "$out"
"$uwb" -q run "$src/tests/data/field_small.toml" --out "$out" --threads 1 \
  --set holes.explosive=black_powder --set run.end_time=0.007 > /dev/null
python3 - "$out" <<'PY'
import json, sys
s = json.load(open(f"{sys.argv[1]}/summary.json"))
h = s["hole_charges"]
def fail(msg):
    sys.exit(msg)
if s["holes_fired"] != 2 or len(h) != 2:
    fail(f"holes_fired {s['holes_fired']}, expected 2")
start = [x["gas_at_fill_kg"] / x["gas_mass_kg"] for x in h]
burnt = [x["burnt_fraction"] for x in h]
if not (burnt[0] > burnt[1] > start[1] and burnt[0] <= 1):
    fail(f"burnt fractions {burnt} (fills {start}): the first hole should lead the second")
made = sum((b - z) * x["gas_mass_kg"] for b, z, x in zip(burnt, start, h))
heat = sum((b - z) * x["energy_J"] for b, z, x in zip(burnt, start, h))
if abs(s["charge_heat_released_J"] - heat) > 1e-9 * heat:
    fail(f"heat released {s['charge_heat_released_J']} J, the gas made brings {heat} J")
if not s["peak_block_speed_mps"] > 0.1:
    fail(f"the burning charges set no block moving ({s['peak_block_speed_mps']} m/s)")
print(f"field black powder: burnt {burnt[0]:.3f} and {burnt[1]:.3f} at 7 ms (fills {start[0]:.3f}, "
      f"{start[1]:.3f}), {made * 1e3:.3g} g of gas made, {heat:.4g} J, peak block speed "
      f"{s['peak_block_speed_mps']:.3g} m/s")
PY
