#!/usr/bin/env bash
# Bad input to campaign, calibrate, verify and the DEM correction (correct, and predict, verify and
# optimize with it): one error line naming the problem, exit code 2,
# no file written. Usage: calibrate_bad_input.sh <vibcon executable>
set -u
. "$(dirname "$0")/test_helpers.sh"
failures=0
passed=0

cat > "$work/missing.json" <<'JSON'
{"format": "vibcon-dataset", "version": 1, "points": [
  {"id": "a", "source": "dem", "overrides": {"amplitude_mm": 0.4}, "v_c_mm_s": 5.0}]}
JSON
cat > "$work/good.json" <<'JSON'
{"format": "vibcon-dataset", "version": 1, "points": [
  {"id": "a", "source": "dem", "overrides": {"amplitude_mm": 0.4}, "v_c_mm_s": 3.0, "v_c_spread_mm_s": 0.3}]}
JSON
printf '{"format": "vibcon-calibration", "version": 1, "model": "single-body", "parameters": {}}' > "$work/wrong-model.json"
printf 'name = "empty"\n[dem]\nduration_s = 0.1\n' > "$work/empty.toml"

expect_refused "dataset missing its spread" "v_c_spread_mm_s: missing" \
  calibrate -m layered -d "$work/missing.json" -o "$work/out/cal.json"
expect_refused "only a whole-number parameter named" "cannot be fitted" \
  calibrate -m layered -d "$work/good.json" --free layers -o "$work/out/cal.json"
expect_refused "every parameter fixed" "no free parameter" \
  calibrate -m single-body -d "$work/good.json" --fix friction_factor=1 --fix restitution=0 -o "$work/out/cal.json"
expect_refused "bounds excluding the default" "must hold the default" \
  calibrate -m layered -d "$work/good.json" --free bulk_friction --bounds bulk_friction=1:2 -o "$work/out/cal.json"
expect_refused "stages from a calibration of another model" "--fix-from: .*not \"layered\"" \
  calibrate -m layered -d "$work/good.json" --free bulk_friction --fix-from "$work/wrong-model.json" -o "$work/out/cal.json"
expect_refused "stages from a missing calibration" "--fix-from" \
  calibrate -m layered -d "$work/good.json" --free bulk_friction --fix-from "$work/none.json" -o "$work/out/cal.json"
expect_refused "unknown model" "must be one of" \
  calibrate -m no-such -d "$work/good.json" -o "$work/out/cal.json"
expect_refused "empty design" "the design is empty" \
  campaign "$work/empty.toml" --cache "$work/out/cache" -o "$work/out/d.json"
printf 'name = "one"\n[dem]\nduration_s = 0.1\n[[group]]\nname = "a"\npoints = [{amplitude_mm = 0.4}]\n' > "$work/one.toml"
printf 'name = "cell"\n[dem]\nperiodic = true\nduration_s = 0.1\n[defaults]\nbed_depth_mm = 0.6\n[[group]]\nname = "a"\npoints = [{amplitude_mm = 0.4}]\n' > "$work/cell.toml"
expect_refused "unknown DEM engine" "--engine = lammps: must be embedded or liggghts" \
  campaign "$work/one.toml" --engine lammps --cache "$work/out/cache" -o "$work/out/d.json"
expect_refused "no MPI rank" "--np = 0: must be in \[1, 4096\]" \
  campaign "$work/one.toml" --engine liggghts --np 0 --cache "$work/out/cache" -o "$work/out/d.json"
expect_refused "MPI ranks for the embedded engine" "--np: MPI ranks belong to --engine liggghts" \
  campaign "$work/one.toml" --np 2 --cache "$work/out/cache" -o "$work/out/d.json"
expect_refused "campaign: negative --jobs" "--jobs" \
  campaign "$work/one.toml" --jobs -1 --cache "$work/out/cache" -o "$work/out/d.json"
expect_refused "campaign: --jobs with LIGGGHTS" "--jobs" \
  campaign "$work/one.toml" --engine liggghts --jobs 2 --cache "$work/out/cache" -o "$work/out/d.json"
expect_refused "OpenMP threads for LIGGGHTS" "--threads: OpenMP threads belong to the embedded engine" \
  campaign "$work/one.toml" --engine liggghts --threads 2 --cache "$work/out/cache" -o "$work/out/d.json"
expect_refused "a periodic cell for LIGGGHTS" "point a-01, --engine liggghts: \[dem\] periodic = true" \
  campaign "$work/cell.toml" --engine liggghts --cache "$work/out/cache" -o "$work/out/d.json"
printf 'name = "two"\n[dem]\nduration_s = 0.1\n[[group]]\nname = "a"\npoints = [{amplitude_mm = 0.4}, {amplitude_mm = 0.2}]\n' > "$work/two.toml"
for shard in 0/2 3/2 1/3 1/0 2 a/2 1/2/3 " 1/2"; do
  expect_refused "shard $shard" "--shard: \"$shard\" must be I/N with N in \[1, 2\] (the campaign's points) and I in \[1, N\]" \
    campaign "$work/two.toml" --shard "$shard" --cache "$work/out/cache"
done
expect_refused "a shard given a dataset to write" "--output: a shard writes no dataset" \
  campaign "$work/two.toml" --shard 1/2 --cache "$work/out/cache" -o "$work/out/d.json"
expect_refused "a shard given a manifest to write" "--output: a shard writes no dataset or manifest" \
  campaign "$work/two.toml" --shard 1/2 --cache "$work/out/cache" --manifest "$work/out/m.json"
expect_refused "a merge of one shard" "--merge: builds the dataset of all shards" \
  campaign "$work/two.toml" --merge --shard 1/2 --cache "$work/out/cache" -o "$work/out/d.json"
expect_refused "a merge asked to retry failures" "--merge: runs nothing" \
  campaign "$work/two.toml" --merge --retry-failed --cache "$work/out/cache" -o "$work/out/d.json"
expect_refused "a campaign with no dataset to write" "--output: required" \
  campaign "$work/two.toml" --cache "$work/out/cache"
expect_refused "calibration of another model" "not \"layered\"" \
  verify -d "$work/good.json" --all -m layered --calibration "layered=$work/wrong-model.json" --json "$work/out/v.json"
expect_refused "Gamma bands out of order" "--gamma-bands: edges must be finite, > 0 and increasing" \
  verify -d "$work/good.json" --all -m layered --gamma-bands 4,3 --json "$work/out/v.json"
expect_refused "a Gamma band edge of zero" "--gamma-bands" \
  verify -d "$work/good.json" --all -m layered --gamma-bands 0 --json "$work/out/v.json"
expect_refused "a DEM correction from one point" "at least 10 are needed" \
  correct -m layered -d "$work/good.json" -o "$work/out/c.json"
expect_refused "a calibration given as a DEM correction" "format: must be \"vibcon-dem-correction\"" \
  verify -d "$work/good.json" --all -m layered --dem-correction "layered=$work/wrong-model.json" --json "$work/out/v.json"
expect_refused "a DEM correction with other parameters" "--dem-correction: runs the model with the parameters it was trained with" \
  predict -m layered --dem-correction shipped --param bulk_friction=1 --json
expect_refused "a DEM correction outside its box" "answers only inside the box of its training points: amplitude_mm = 1.5" \
  predict -m layered --dem-correction shipped --amplitude-mm 1.5 --trajectory "$work/out/t.csv"
expect_refused "a DEM correction on the Moon at an Earth drive (its image at 98 Hz)" "frequency_hz = 98.38 is above the calibrated 30..70 (at gravity_m_s2 = 1.62" \
  predict -m layered --dem-correction shipped --planet moon --json
expect_refused "an optimum by a DEM correction below its lowest gravity" "--dem-correction: gravity_m_s2 = 1 is outside" \
  optimize -m layered --dem-correction shipped --gravity-m-s2 1 --history "$work/out/h.csv" --no-plot
expect_refused "an optimum by a DEM correction with other parameters" "leave out --param and --calibration" \
  optimize -m layered --dem-correction shipped --calibration none --history "$work/out/h.csv" --no-plot

echo "$passed passed, $failures failed"
[ "$failures" -eq 0 ]
