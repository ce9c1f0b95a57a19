#!/usr/bin/env bash
# Campaign throughput on this machine: the same points run one at a time on one thread, one at
# a time on two threads, and two at a time in two one-thread processes (--jobs 2), each into a
# fresh cache; prints the wall time, runs per hour and the load average, and checks that the
# three datasets hold the same points.
# Usage: bench/dem/campaign_jobs.sh <vibcon> <work folder> [duration_s (0.1)] [points (4)]
set -eu
vibcon=$(realpath "$1")
work=$2
duration=${3:-0.1}
points=${4:-4}
mkdir -p "$work" && cd "$work"
{
  printf 'name = "jobs"\nseed = 1\n[dem]\nduration_s = %s\n' "$duration"
  printf 'periodic = true\nperiodic_pitches = 1\nperiodic_width_mm = 1\nthreads = 1\n'
  printf '[defaults]\nbed_depth_mm = 0.6\nfrequency_hz = 40\n[[group]]\nname = "a"\npoints = ['
  for k in $(seq 1 "$points"); do printf '%s{amplitude_mm = %s}' "$([ "$k" -gt 1 ] && echo ', ')" "$(awk -v k="$k" 'BEGIN { print 0.1 + 0.1 * k }')"; done
  printf ']\n'
} > jobs.toml
run() {
  local name=$1
  shift
  rm -rf "cache-$name"
  local t0 t1
  t0=$(date +%s.%N)
  "$vibcon" campaign jobs.toml --cache "cache-$name" -o "$name.json" --quiet "$@"
  t1=$(date +%s.%N)
  awk -v a="$t0" -v b="$t1" -v n="$points" -v name="$name" -v load="$(cut -d' ' -f1-3 /proc/loadavg)" \
    'BEGIN { printf "| %s | %.1f | %.0f | %s |\n", name, b - a, 3600 * n / (b - a), load }'
}
echo "| set-up | wall [s] | runs per hour | load average after |"
echo "|---|---|---|---|"
run one-job-one-thread --jobs 1 --threads 1
run one-job-two-threads --jobs 1 --threads 2
run two-jobs-one-thread --jobs 2 --threads 1
python3 - <<'PY'
import json
def body(path):
    d = json.load(open(path))
    return [(p["id"], p["v_c_mm_s"], p.get("v_c_spread_mm_s")) for p in d["points"]]
a, b, c = (body(n + ".json") for n in ("one-job-one-thread", "one-job-two-threads", "two-jobs-one-thread"))
assert a == b == c, "the datasets differ"
print("the three datasets hold the same points:", len(a))
PY
