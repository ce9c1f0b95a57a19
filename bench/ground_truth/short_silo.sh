#!/bin/bash
# The silo in the scene: the heap slice (3000 spheres, 0.5 mm slice) in a 12 mm trough whose
# +x end is open, so the ridge's uphill foot stands about 3 mm from the hole, and the count of
# what falls out every 0.1 s. The control is the mirror image (fins reversed, theta = -5 deg):
# its open +x end is then the bottom end of the same scene, so the two counts compare what
# leaves uphill with what leaves downhill.
#   bench/ground_truth/short_silo.sh [OUT_DIR]   (about 25 min of one core per 1 s run)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
vibcon=${VIBCON:-$(command -v vibcon || echo "$root/build/cli/vibcon")}
out=${1:-runs/short-silo}
mkdir -p "$out"
sed 's/^length_mm = .*/length_mm = 12.0/' "$root/data/scenarios/paper.toml" > "$out/short.toml"
common=(-s "$out/short.toml" --particles 3000 --slice-width-mm 0.5 --hopper-radius-mm 2 --settle-ke-ratio 1e-4
        --settle-max-time-s 0.3 --transient-periods 2 --threads 1 --discharge-open --checkpoint-interval-s 0.05 -q)
# name, A mm, f Hz, duration s, then the mirror's options for the control
runs=(
  "uphill-0.6mm-50hz 0.6 50 1.0 --incline-deg 5"
  "downhill-0.6mm-50hz 0.6 50 0.6 --incline-deg -5 --tan-alpha 0.5 --tan-beta 2"
  "uphill-0.25mm-50hz 0.25 50 0.4 --incline-deg 5"
)
for r in "${runs[@]}"; do
  read -r name a f t rest <<<"$r"
  dir="$out/$name"
  [ -f "$dir/result.json" ] && continue
  again=()
  [ -f "$dir/checkpoint.bin" ] && again=(--resume)  # an interrupted run goes on from its checkpoint
  # shellcheck disable=SC2086
  "$vibcon" dem "${common[@]}" --amplitude-mm "$a" --frequency-hz "$f" --duration-s "$t" $rest -o "$dir" "${again[@]}"
done
python3 - "$out" "${runs[@]%% *}" <<'PY'
import csv, sys
out, names = sys.argv[1], sys.argv[2:]
series = {}
for n in names:
    rows = list(csv.DictReader(open(f"{out}/{n}/timeseries.csv")))
    first = int(rows[0]["particles"])
    series[n] = {round(float(r["t_s"]), 3): first - int(r["particles"]) for r in rows}
print("| t s | " + " | ".join(f"{n}: out (in the last 0.1 s)" for n in names) + " |")
print("|---" * (len(names) + 1) + "|")
for k in range(1, 11):
    t = round(0.1 * k - 0.001, 3)
    cells = []
    for n in names:
        s = series[n]
        if t not in s:
            cells.append("")
            continue
        before = s.get(round(t - 0.1, 3), 0)
        cells.append(f"{s[t]} (+{s[t] - before})")
    print(f"| {0.1 * k:.1f} | " + " | ".join(cells) + " |")
PY
