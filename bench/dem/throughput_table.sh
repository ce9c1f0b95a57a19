#!/usr/bin/env bash
# The DEM throughput table in one run: the paper's scene (1500 spheres poured on the paper's
# fins, 5 deg) at three drives (dense: A = 0.2 mm, 40 Hz; thrown: 0.4 mm, 40 Hz; high Gamma:
# 0.6 mm, 70 Hz), both engines, under four conditions:
#   alone-1   each engine alone on the machine, one after the other, 1 thread / 1 MPI rank
#   alone-2   the same with 2 threads / 2 ranks
#   together  both engines at once, 1 core each
#   busy      alone-1 beside a fixed synthetic load: 2 busy loops at nice 19
# For every run: particle-steps per second, the engine's user and system time (from the run's
# process), and the machine's 1-minute load average when it ended. Each engine settles its heap
# once (a short run of the same design); every measured run starts from that heap, so wall
# times are the vibration's alone. Runs are cached per condition under <work-dir>: an
# interrupted table goes on where it stopped when run again with the same arguments.
# Usage: bench/dem/throughput_table.sh [vibcon] [work-dir] [duration-s]
set -euo pipefail
vibcon=$(realpath "${1:-build/cli/vibcon}")
work=${2:-/tmp/vibcon-throughput-table}
duration=${3:-0.06}
here=$(cd "$(dirname "$0")" && pwd)
command -v liggghts >/dev/null || { echo "throughput_table: needs liggghts and mpirun (VIBCON_WITH_LIGGGHTS=1 scripts/setup.sh)"; exit 1; }
mkdir -p "$work"

scene() {  # name amplitude_mm frequency_hz duration_s -> a campaign file of one point
  sed -e "s/^duration_s = .*/duration_s = $4/" -e "s/^frequency_hz = .*/frequency_hz = $3/" \
      -e "s/^points = .*/points = [{amplitude_mm = $2}]/" -e "s/^name = .*/name = \"throughput-$1\"/" \
      "$here/../liggghts/paper_scene.toml" > "$work/$1.toml"
}
scene heap 0.2 40 0.005
scene dense 0.2 40 "$duration"
scene thrown 0.4 40 "$duration"
scene high 0.6 70 "$duration"
core_option() { [ "$1" = embedded ] && echo --threads || echo --np; }

# The heaps, settled once per engine, then shared with every condition's cache.
for engine in embedded liggghts; do
  "$vibcon" campaign "$work/heap.toml" --engine "$engine" --cache "$work/heaps" "$(core_option "$engine")" 1 \
    -o "$work/heap-$engine.json" -q >/dev/null
done
for condition in alone-1 alone-2 together busy; do
  mkdir -p "$work/cache-$condition"
  cp -rn "$work/heaps/settled" "$work/cache-$condition/"
done

# One measured run: its campaign in the condition's cache, timed by the kernel.
measure() {  # condition engine scene cores
  local condition=$1 engine=$2 scene=$3 cores=$4
  local tag="$work/$condition-$engine-$scene"
  [ -f "$tag.done" ] && return 0
  /usr/bin/time -f "%U %S" -o "$tag.time" "$vibcon" campaign "$work/$scene.toml" --engine "$engine" \
    --cache "$work/cache-$condition" "$(core_option "$engine")" "$cores" -o "$tag.json" -q >"$tag.log" 2>&1
  "$vibcon" campaign "$work/$scene.toml" --engine "$engine" --cache "$work/cache-$condition" \
    "$(core_option "$engine")" "$cores" -o "$tag.json" --list > "$tag.keys"
  cut -d' ' -f1 /proc/loadavg > "$tag.load"
  touch "$tag.done"
}

busy_loops=()
stop_busy() { for p in "${busy_loops[@]}"; do kill "$p" 2>/dev/null || true; done; busy_loops=(); }
trap stop_busy EXIT
for scene in dense thrown high; do
  for engine in embedded liggghts; do
    measure alone-1 "$engine" "$scene" 1
    measure alone-2 "$engine" "$scene" 2
  done
  measure together embedded "$scene" 1 & a=$!
  measure together liggghts "$scene" 1 & b=$!
  wait "$a" "$b"
  for k in 1 2; do nice -n 19 bash -c 'while :; do :; done' & busy_loops+=($!); done
  for engine in embedded liggghts; do measure busy "$engine" "$scene" 1; done
  stop_busy
done

python3 - "$work" <<'PY'
import json, sys
work = sys.argv[1]
def run(condition, engine, scene):
    tag = f"{work}/{condition}-{engine}-{scene}"
    key = open(f"{tag}.keys").read().split()[2]
    r = json.load(open(f"{work}/cache-{condition}/{key}/result.json"))
    user, system = (float(x) for x in open(f"{tag}.time").read().split()[-2:])
    return r, user, system, float(open(f"{tag}.load").read())
scenes = {"dense": "A 0.2 mm, 40 Hz (dense)", "thrown": "A 0.4 mm, 40 Hz (thrown)", "high": "A 0.6 mm, 70 Hz (Gamma 11.8)"}
print("| scene | condition | embedded particle-steps/s | user / sys [s] | LIGGGHTS particle-steps/s | user / sys [s] | embedded / LIGGGHTS | load (1 min) |")
print("|---|---|---|---|---|---|---|---|")
for scene, label in scenes.items():
    for condition in ("alone-1", "alone-2", "together", "busy"):
        e, eu, es, el = run(condition, "embedded", scene)
        l, lu, ls, ll = run(condition, "liggghts", scene)
        ratio = e["particle_steps_per_s"] / l["particle_steps_per_s"]
        print(f"| {label} | {condition} | {e['particle_steps_per_s']:.3e} | {eu:.1f} / {es:.1f} ({100 * es / (eu + es):.0f} % sys) | "
              f"{l['particle_steps_per_s']:.3e} | {lu:.1f} / {ls:.1f} ({100 * ls / (lu + ls):.0f} % sys) | x{ratio:.2f} | {el:.2f} / {ll:.2f} |")
PY
