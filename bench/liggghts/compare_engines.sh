#!/usr/bin/env bash
# The paper's scene (1500 particles, 40 Hz, 5 deg) through both DEM engines on the same 2 cores,
# side by side: both run at the same time, one core each (embedded: 1 thread; LIGGGHTS: 1 MPI
# rank), so that both see the same machine, whatever else it is doing. Prints v_c with its
# period-to-period spread, the flow state and particle-steps per second for A = 0.2 and 0.4 mm.
# Every run is a point of a campaign cached in <work-dir>/cache, so an interrupted script loses
# at most the runs in progress: run it again with the same arguments and it goes on. Each engine
# settles its heap once, in a short run of the same design, and both measured runs start from
# that heap, so their wall time is the vibration's alone.
# Usage: bench/liggghts/compare_engines.sh [vibcon] [work-dir] [duration-s] [design.toml]
set -euo pipefail
vibcon=${1:-build/cli/vibcon}
work=${2:-/tmp/vibcon-compare-engines}
duration=${3:-0.2}
design=${4:-$(dirname "$0")/paper_scene.toml}
mkdir -p "$work"
sed "s/^duration_s = .*/duration_s = $duration/" "$design" > "$work/measure.toml"
sed "s/^duration_s = .*/duration_s = 0.005/" "$design" > "$work/heap.toml"
engine_runs() {  # engine, its option for one core
  local engine=$1 one_core=$2
  local opts=(--engine "$engine" --cache "$work/cache" "$one_core" 1)
  "$vibcon" campaign "$work/heap.toml" "${opts[@]}" -o "$work/heap-$engine.json" -q
  "$vibcon" campaign "$work/measure.toml" "${opts[@]}" -o "$work/$engine.json"
  "$vibcon" campaign "$work/measure.toml" "${opts[@]}" -o "$work/$engine.json" --list > "$work/$engine.keys"
}
engine_runs embedded --threads > "$work/embedded.out" 2>&1 &
embedded=$!
engine_runs liggghts --np > "$work/liggghts.out" 2>&1 &
liggghts=$!
status=0
wait "$embedded" || status=$?
wait "$liggghts" || status=$?
cat "$work/embedded.out" "$work/liggghts.out"
python3 - "$work" <<'PY'
import json, sys
work = sys.argv[1]
print("| engine | A [mm] | v_c [mm/s], mean +- sd of periods | v_c per period [mm/s] | state | vibrated [s] | steps | step [s] | wall [s] | particle-steps/s | cores |")
print("|---|---|---|---|---|---|---|---|---|---|---|")
for engine in ("embedded", "liggghts"):
    for line in open(f"{work}/{engine}.keys"):
        point, key = line.split()[0], line.split()[2]
        try:
            r = json.load(open(f"{work}/cache/{key}/result.json"))
        except OSError:
            try:
                why = json.load(open(f"{work}/cache/{key}/failed.json"))["message"].splitlines()[0]
            except OSError:
                why = "not run"
            print(f"| {engine} | {point} | {why} |")
            continue
        a = r["scenario"]["drive"]["amplitude_mm"]
        periods = ", ".join(f"{v:+.2f}" for v in r["period_conveying_velocity_mm_s"])
        print(f"| {engine} | {a:g} | {r['conveying_velocity_mm_s']:+.3f} +- {r['conveying_velocity_stddev_mm_s']:.3f} "
              f"({r['measured_periods']} periods, {r['transient_periods_skipped']} skipped) | {periods} | {r['flow_state']} | "
              f"{r['vibrated_time_s']:.4f} | {r['steps']} | {r['time_step_s']:.4e} | {r['wall_time_s']:.1f} | "
              f"{r['particle_steps_per_s']:.3e} | {r['threads']} |")
PY
exit "$status"
