#!/usr/bin/env bash
# The paper's scene (1500 particles, 40 Hz, 5 deg) through both DEM engines on the same cores:
# v_c and particle-steps per second side by side, for A = 0.2 and 0.4 mm.
# Usage: bench/liggghts/compare_engines.sh [vibcon] [work-dir] [duration-s] [settle-max-s] [settle-ke-ratio]
# Both engines get the same vibration time and the same settling limit; the embedded engine
# settles once and vibrates that heap at both amplitudes, LIGGGHTS settles in each case.
set -euo pipefail
vibcon=${1:-build/cli/vibcon}
work=${2:-/tmp/vibcon-compare-engines}
duration=${3:-0.05}
settle=${4:-0.1}
ke_ratio=${5:-0.05}
common=(--frequency-hz 40 --incline-deg 5 --particles 1500 --duration-s "$duration"
        --settle-max-time-s "$settle" --settle-ke-ratio "$ke_ratio" --transient-periods 0 --output-interval-s 0.001 -q)
rm -rf "$work" && mkdir -p "$work"
# Interleaved, so that each finished pair is already a side-by-side figure.
"$vibcon" dem "${common[@]}" --amplitude-mm 0.4 --threads 2 -o "$work/embedded-0.4"
"$vibcon" dem "${common[@]}" --amplitude-mm 0.4 --engine liggghts --run --np 2 -o "$work/liggghts-0.4"
"$vibcon" dem "${common[@]}" --amplitude-mm 0.2 --threads 2 -o "$work/embedded-0.2" \
  --settled "$work/embedded-0.4/settled.bin"
"$vibcon" dem "${common[@]}" --amplitude-mm 0.2 --engine liggghts --run --np 2 -o "$work/liggghts-0.2"
python3 - "$work" <<'PY'
import json, sys
work = sys.argv[1]
print(f"{'engine':10} {'A_mm':>5} {'v_c_mm_s':>9} {'periods':>7} {'vib_time_s':>10} {'steps':>7} {'wall_s':>8} {'particle_steps_per_s':>21} {'cores':>5}")
for engine in ("embedded", "liggghts"):
    for a in ("0.2", "0.4"):
        try:
            r = json.load(open(f"{work}/{engine}-{a}/result.json"))
        except OSError:
            continue
        print(f"{engine:10} {a:>5} {r['conveying_velocity_mm_s']:9.3f} {r['measured_periods']:7d} {r['vibrated_time_s']:10.4f} "
              f"{r['steps']:7d} {r['wall_time_s']:8.1f} {r['particle_steps_per_s']:21.3e} {r['threads']:5d}")
PY
