#!/usr/bin/env bash
# Which unstated choices of the paper's DEM move v_c at A = 0.2 mm (the paper's State 2,
# -1.225 mm/s; f = 40 Hz, theta = 5 deg, 1500 spheres): the drive's start, the rolling-
# resistance variant and the heap's shape, each from the same settled heap where it can be.
# Every run checkpoints; running the script again resumes unfinished runs and skips finished
# ones. Usage: bench/dem/paper_sensitivity.sh [vibcon] [work-dir] [duration-s] [amplitude-mm]
set -euo pipefail
vibcon=${1:-build/cli/vibcon}
work=${2:-out/paper-sensitivity}
duration=${3:-0.5}
amplitude=${4:-0.2}
mkdir -p "$work"
common=(--amplitude-mm "$amplitude" --frequency-hz 40 --incline-deg 5 --duration-s "$duration"
        --checkpoint-interval-s 0.02 --threads 1 --transient-periods 4 --quiet)

# One run: skipped when its result exists, resumed when it has a checkpoint.
run() {
  local name=$1; shift
  local dir="$work/$name"
  if [[ -f "$dir/result.json" ]]; then return; fi
  if [[ -f "$dir/checkpoint.bin" ]]; then
    "$vibcon" dem "${common[@]}" "$@" -o "$dir" --resume
  else
    rm -rf "$dir"
    "$vibcon" dem "${common[@]}" "$@" -o "$dir"
  fi
}

# The heaps: the default one (hopper radius 1 mm) and a wider, flatter one.
[[ -f "$work/heap/settled.bin" ]] || "$vibcon" dem -o "$work/heap" --duration-s 0.0005 --threads 1 --quiet
[[ -f "$work/heap-wide/settled.bin" ]] ||
  "$vibcon" dem -o "$work/heap-wide" --duration-s 0.0005 --threads 1 --quiet --hopper-radius-mm 1.5
heap=(--settled "$work/heap/settled.bin")
run baseline "${heap[@]}"
run ramp-10-periods "${heap[@]}" --drive-ramp-periods 10
run own-spin --rolling-model own_spin  # the rolling variant changes the settled heap too
run wide-heap --settled "$work/heap-wide/settled.bin" --hopper-radius-mm 1.5

python3 - "$work" <<'PY'
import json, statistics, sys
work = sys.argv[1]
print(f"{'variant':18} {'v_c_mm_s':>9} {'sd_periods':>10} {'periods':>7} {'first_4_periods_mm_s':>28} {'repose_deg':>10}")
for name in ("baseline", "ramp-10-periods", "own-spin", "wide-heap"):
    try:
        r = json.load(open(f"{work}/{name}/result.json"))
    except OSError:
        continue
    first = ", ".join(f"{v:+.2f}" for v in r.get("period_conveying_velocity_mm_s", [])[:4])
    print(f"{name:18} {r['conveying_velocity_mm_s']:+9.3f} {r['conveying_velocity_stddev_mm_s']:10.3f} "
          f"{r['measured_periods']:7d} {first:>28} {r.get('repose_angle_deg', float('nan')):10.1f}")
PY
