#!/bin/bash
# One thing at a time on the heap slice at the paper's thrown point (A = 0.6 mm, 50 Hz, 5 deg),
# where the slice flows down and the experiment conveys: the material of the resin trough and
# of the grains, and the pore gas. 0.15 s each (5 measured periods; the slice's 0.3 s v_c there
# is -10.1 mm/s). Prints v_c and the three layers' v_p (bench/ground_truth/layers.py's columns).
#   bench/ground_truth/material_screen.sh [OUT_DIR]     (about 2 min of one core per variant)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
vibcon=${VIBCON:-$(command -v vibcon || echo "$root/build/cli/vibcon")}
out=${1:-runs/material-screen}
mkdir -p "$out"
base="$root/data/scenarios/paper.toml"

# name, then key=value pairs changed in the scenario, or "gas" for the pore gas of air.
variants=(
  "base"
  "restitution-0.3 restitution_pp=0.3 restitution_pw=0.3"
  "wall-restitution-0.3 restitution_pw=0.3"
  "wall-friction-0.9 friction_pw=0.9"
  "rolling-0.3 rolling_pp=0.3 rolling_pw=0.3"
  "air gas"
)
printf '| variant | v_c mm/s (sd) | bottom | middle | top | repose deg |\n|---|---|---|---|---|---|\n'
for v in "${variants[@]}"; do
  read -r name changes <<<"$v"
  scenario="$out/$name.toml"
  cp "$base" "$scenario"
  extra=()
  for kv in $changes; do
    if [ "$kv" = gas ]; then extra=(--gas-viscosity-pa-s 1.8e-5); continue; fi
    sed -i "s/^${kv%%=*} = .*/${kv%%=*} = ${kv#*=}/" "$scenario"
  done
  run="$out/$name"
  [ -f "$run/result.json" ] || "$vibcon" dem -s "$scenario" --amplitude-mm 0.6 --frequency-hz 50 --incline-deg 5 \
    --particles 3000 --slice-width-mm 0.5 --hopper-radius-mm 2 --settle-ke-ratio 1e-4 --settle-max-time-s 0.3 \
    --transient-periods 2 --duration-s 0.15 --threads 1 -q -o "$run" "${extra[@]}"
  python3 - "$run" "$name" <<'PY'
import csv, json, sys
run, name = sys.argv[1], sys.argv[2]
r = json.load(open(f"{run}/result.json"))
rows = list(csv.DictReader(open(f"{run}/timeseries.csv")))
T = 1.0 / r["scenario"]["drive"]["frequency_hz"]
t0 = r["transient_periods_skipped"] * T
n = int((float(rows[-1]["t_s"]) - t0) / T + 1e-9)
w = [x for x in rows if t0 - 1e-12 <= float(x["t_s"]) <= t0 + n * T + 1e-12]
def mean(c):
    s = sum(0.5 * (float(a[c]) + float(b[c])) * (float(b["t_s"]) - float(a["t_s"])) for a, b in zip(w, w[1:]))
    return 1e3 * s / (float(w[-1]["t_s"]) - float(w[0]["t_s"]))
print(f"| {name} | {r['conveying_velocity_mm_s']:+.2f} ({r['conveying_velocity_stddev_mm_s']:.2f}) | "
      + " | ".join(f"{mean(c):+.2f}" for c in ("v_p_bottom_m_s", "v_p_middle_m_s", "v_p_top_m_s"))
      + f" | {r['repose_angle_deg']:.1f} |")
PY
done
