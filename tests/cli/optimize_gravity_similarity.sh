#!/usr/bin/env bash
# The similarity law through the optimiser: with the shipped DEM correction, which learnt from
# Earth, lunar and Martian runs, the optimum on the Moon is the Earth optimum's similar image
# (the same amplitude and fins, the frequency times k = sqrt(1.62 / 9.8)) and conveys k times
# as fast; a gravity below those it learnt from is refused (calibrate_bad_input.sh).
# Usage: optimize_gravity_similarity.sh <vibcon executable>
set -eu
. "$(dirname "$0")/test_helpers.sh"
cd "$work"
for planet in earth moon; do
  "$vibcon" optimize -m layered --dem-correction shipped --planet $planet --no-plot --json \
    --history h-$planet.csv > $planet.json || fail "optimize on $planet"
done
python3 - earth.json moon.json <<'PY' || fail "the lunar optimum is not the Earth optimum's similar image"
import json, math, sys
earth, moon = (json.load(open(p)) for p in sys.argv[1:3])
k = math.sqrt(1.62 / 9.8)
e, m = earth["optimum"]["values"], moon["optimum"]["values"]
for name in ("amplitude_mm", "tan_alpha", "tan_beta", "fin_height_mm", "incline_deg"):
    assert abs(m[name] - e[name]) <= 0.02 * abs(e[name]), (name, e[name], m[name])
assert abs(m["frequency_hz"] / k - e["frequency_hz"]) <= 0.01 * e["frequency_hz"], (e["frequency_hz"], m["frequency_hz"])
ve, vm = (r["optimum_dem_corrected"]["v_c_mm_s"] for r in (earth, moon))
assert abs(vm / k - ve) <= 0.03 * abs(ve), (ve, vm)
assert moon["optimum_calibrated_range"]["inside"], moon["optimum_calibrated_range"]
PY
echo "the lunar optimum is the Earth optimum's similar image"
