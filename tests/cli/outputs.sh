#!/usr/bin/env bash
# The happy path end to end: predict prints a table and JSON with provenance; a 1-D and a 2-D
# sweep write CSV, PNG and SVG; the same sweep twice gives the same numbers; a campaign's
# dataset remade from the same runs is left as it was; --version names the commit.
# Usage: outputs.sh <vibcon executable>
set -eu
. "$(dirname "$0")/test_helpers.sh"
cd "$work"

"$vibcon" --version | grep -Eq '^vibcon [0-9]+\.[0-9]+\.[0-9]+ \(commit [0-9a-f]{7,}|unknown' \
  || fail "--version"
"$vibcon" predict | grep -q "v_c" || fail "predict table"
json=$("$vibcon" predict --json --amplitude-mm 0.9 --frequency-hz 50)
for key in conveying_velocity_mm_s flow_state conveying_rate_per_s provenance scenario_hash commit; do
  grep -q "\"$key\"" <<<"$json" || fail "predict --json lacks $key"
done
# The default model and compare run every model as predict does: the same v_c, the same
# calibration.
predict_vc=$("$vibcon" predict -m layered | awk '/^  v_c /{print $2}')
"$vibcon" predict | awk '/^  v_c /{print $2}' | grep -qx -- "$predict_vc" || fail "default predict is not the record's best (layered)"
[ "$("$vibcon" compare | awk '$1 == "layered" {print $2}')" = "$predict_vc" ] || fail "compare's layered v_c is not predict's $predict_vc"
"$vibcon" compare | grep -q "layered: shipped calibrations/layered.json" || fail "compare does not name the calibration"
"$vibcon" predict --amplitude-mm 0.0004 2>&1 >/dev/null | grep -q "warning: drive.amplitude_mm" \
  || fail "no plausibility warning for an amplitude typed in metres"
# A corrected v_c whose error band spans a state threshold does not claim a state: at 0.02 mm
# the shipped correction gives +0.26 +- 1.42 mm/s, which is no evidence of conveying.
"$vibcon" predict -m layered --dem-correction shipped --amplitude-mm 0.02 --frequency-hz 40 \
  | grep -q "state uncertain: v_c +- 2 sd spans states 2 to 3" || fail "corrected state claimed inside its error band"
"$vibcon" predict -m layered --dem-correction shipped --amplitude-mm 0.4 --frequency-hz 40 \
  | grep -q "DEM-corrected v_c.*state 3" || fail "corrected state not given where the band is clear of the thresholds"
# The shipped layered calibration says whether a point lies inside the DEM range it was fitted on.
"$vibcon" predict -m layered --amplitude-mm 0.4 --frequency-hz 40 | grep -q "range     inside" \
  || fail "predict inside the calibrated range"
"$vibcon" predict -m layered --amplitude-mm 1.0 --frequency-hz 40 \
  | grep -q "OUTSIDE.*amplitude_mm = 1 is above" || fail "predict outside the calibrated range"
"$vibcon" predict -m layered --json --amplitude-mm 1.0 | grep -q '"inside": false' \
  || fail "predict --json calibrated_range"
"$vibcon" predict --amplitude-mm 0.9 --frequency-hz 50 --trajectory traj.csv >/dev/null
head -1 traj.csv | grep -q '^# ' || fail "trajectory provenance"
grep -q '^time_s,' traj.csv || fail "trajectory header"

# A dataset remade from the same runs keeps its file, provenance stamp and all.
printf 'name = "one"\n[dem]\nduration_s = 0.1\n[[group]]\nname = "a"\npoints = [{amplitude_mm = 0.4}]\n' > one.toml
"$vibcon" campaign one.toml --cache cache -o d.json --cached-only -q
cp d.json d0.json
sleep 1  # the stamp has whole seconds
"$vibcon" campaign one.toml --cache cache -o d.json --cached-only | grep -q "(unchanged" \
  || fail "campaign remade from the same runs: not reported unchanged"
cmp -s d.json d0.json || fail "campaign remade from the same runs rewrote its dataset"

"$vibcon" sweep --preset table1-no1 -o a.csv -q >/dev/null
"$vibcon" sweep -m layered --amplitudes-mm 0.4,1.0 --no-plot -o range.csv -q | grep -q "1 of 2 points inside" \
  || fail "sweep calibrated-range count"
grep -v '^#' range.csv | head -1 | grep -q ',in_calibrated_range$' || fail "sweep in_calibrated_range column"
[ "$(grep -v '^#' range.csv | tail -n +2 | cut -d, -f11 | tr '\n' ' ')" = "1 0 " ] \
  || fail "sweep in_calibrated_range values"
for f in a.csv a.png a.svg; do [ -s "$f" ] || fail "sweep did not write $f"; done
"$vibcon" sweep --amplitudes-mm 0.3:0.9:0.3 --frequencies-hz 40,60 -o map.csv -q -j 1 >/dev/null
"$vibcon" sweep --amplitudes-mm 0.3:0.9:0.3 --frequencies-hz 40,60 -o map2.csv -q -j 2 >/dev/null
for f in map.png map.svg; do [ -s "$f" ] || fail "map sweep did not write $f"; done
diff <(grep -v '^#' map.csv) <(grep -v '^#' map2.csv) >/dev/null || fail "sweep not reproducible"
[ "$(grep -vc '^#' map.csv)" -eq 7 ] || fail "map sweep row count"
# The map pair: a state map, and a v_c map clipped at the fastest steady State 3 of the CSV,
# the fixed values in the title, the paper's states marked where they fall.
for t in "flow state" "clipped at" "theta = 5 deg, tan alpha = 2, tan beta = 0.5, h_F = 0.4 mm" "the paper's experiment"; do
  grep -qF "$t" map.svg || fail "map plot lacks '$t'"
done
# columns: A, f, gamma, v_c (4), se, spread, state (7), R_c, tips, steady (10)
fastest=$(grep -v '^#' map.csv | tail -n +2 | awk -F, '$7 == 3 && $10 == 1 && (m == "" || $4 > m) { m = $4 } END { printf "%.3g", m }')
grep -qF "clipped at +-$fastest (" map.svg || fail "map colour scale is not the fastest steady State 3 ($fastest mm/s)"
"$vibcon" sweep --amplitudes-mm 0.3,0.6 --frequencies-hz 40,60 --inclines-deg 1,5 -o map3.csv -q >/dev/null
for f in map3-incline_deg-1.png map3-incline_deg-5.svg; do [ -s "$f" ] || fail "3-axis sweep did not write $f"; done
grep -qF "theta = 1 deg" map3-incline_deg-1.svg || fail "3-axis map title lacks its theta"
"$vibcon" sweep --amplitudes-mm 0.3,0.6 --frequencies-hz 40,60 --inclines-deg 1,5 --tan-alphas 2,3 -o map4.csv \
  | grep -q "no plot: 4 axes vary" || fail "4-axis sweep does not say why it has no plot"
ls ./*.partial* 2>/dev/null && fail "partial files left behind"
echo "outputs: 1 passed, 0 failed"
