#!/usr/bin/env bash
# Remakes the shipped calibration and its verification from the committed DEM datasets: the
# layered model's fit in two stages, its DEM correction (trained on every DEM set but the last
# held-out one) and every model's verification on the held-out DEM runs. optimum-check is the
# optimisers' optima and the paper's design in the same cell (docs/optimize.md); no fit
# uses it.
# With --campaigns it first remakes every dataset and its run manifest from the DEM, through
# the run cache (`vibcon cache path`): finished runs are read back, a run in progress resumes,
# and an empty cache reruns every campaign (360 runs, 5.4 h of DEM on 2 cores; `vibcon cache check
# data/manifests/*.json` says how much of it is there).
# Stage 1 fits the chains, the floor and the film to the 26 runs of data/campaigns/reference.toml
# (Gamma tan(beta) below 2.5, where the DEM hardly shows the gentle faces' throw, but at three
# points). Stage 2 holds those chain and floor values and fits the film, the throw and the fins'
# grip to all 46 reference runs (with data/campaigns/reference-fins.toml), without the thrown
# bed's fall down the slope; stage 2b adds the fall and refits the throw alone. One search over all
# the parameters at once ends at a higher cost, even with three times the effort (docs/calibration-and-verification.md,
# Calibration and verification).
# Stage 2 and the correction also learn from the twelve reference points repeated under lunar and
# Martian gravity (data/campaigns/similarity-moon.toml, -mars.toml), so both cover g from 1.62
# to 9.8 m/s2; verification-blind5-moon and -mars, eight of the held-out Earth points under
# those gravities, judge them there.
# Stage 3 fits the layered model's cohesion term to the cohesive cell runs of
# data/campaigns/cohesion-earth-2e5.toml, -3e5 and -6e5; cohesion-earth-held-out-2e5 and -4e5 judge it.
# The DEM replicates (data/campaigns/replicates.toml) are not part of it: bench/dem/replicates.sh.
# With --keep-chains it skips stage 1 and holds the committed data/calibrations/layered-chains.json,
# which is how the shipped files were made since the floor drag became a rate in the bed's own
# time scale: those chains were fitted as floor_drag_hz and converted, and a stage 1 refit in the
# new form ends at a higher cost (907 against 876, docs/calibration-and-verification.md).
# Usage: scripts/calibrate.sh [build-dir] [--campaigns] [--keep-chains]
set -euo pipefail
cd "$(dirname "$0")/.."
build=build campaigns=0 keep_chains=0
for a in "$@"; do
  case $a in
    --campaigns) campaigns=1 ;;
    --keep-chains) keep_chains=1 ;;
    *) build=$a ;;
  esac
done
vibcon=$build/cli/vibcon
if [ "$campaigns" = 1 ]; then
  for c in reference reference-fins verification verification-late verification-blind verification-blind2 \
    verification-blind3 verification-blind4 correction-train-a correction-train-b verification-blind5 optimum-check \
    similarity-moon similarity-mars verification-blind5-moon verification-blind5-mars \
    cohesion-earth-2e5 cohesion-earth-3e5 cohesion-earth-6e5 cohesion-earth-held-out-2e5 cohesion-earth-held-out-4e5; do
    "$vibcon" campaign data/campaigns/$c.toml -o data/datasets/$c-dem.json --manifest data/manifests/$c.json -q
  done
fi
mkdir -p data/calibrations
[ "$keep_chains" = 1 ] || "$vibcon" calibrate -m layered -d data/datasets/reference-dem.json \
  --free tip_shear_friction,wall_friction_factor,bulk_friction,floor_drag,film_fluidity,film_onset_lift,film_span_lift \
  --bounds tip_shear_friction=0.5:10 --bounds floor_drag=0:10 --bounds film_fluidity=0:20 \
  --bounds film_onset_lift=0:4 --bounds film_span_lift=0.1:5 \
  --starts 6 --global-evaluations 1000 --max-periods 100 -o data/calibrations/layered-chains.json
stage2=$(mktemp --suffix=.json)
trap 'rm -f "$stage2"' EXIT
"$vibcon" calibrate -m layered -d data/datasets/reference-dem.json -d data/datasets/reference-fins-dem.json \
  -d data/datasets/similarity-moon-dem.json -d data/datasets/similarity-mars-dem.json \
  --free film_fluidity,film_onset_lift,film_span_lift,throw_onset_lift,throw_span_lift,throw_drift,fin_grip_exponent \
  --fix-from data/calibrations/layered-chains.json --fix gentle_throw=1 --fix throw_gravity_share=0 \
  --fix bulk_static_ratio=2.75 \
  --bounds film_fluidity=0:20 --bounds film_onset_lift=0:4 --bounds film_span_lift=0.1:5 \
  --bounds throw_onset_lift=0:4 --bounds throw_span_lift=0.1:5 --bounds throw_drift=0:1 \
  --bounds fin_grip_exponent=0:3 --starts 4 --global-evaluations 600 --max-periods 100 -o "$stage2"
# From stage 2 on, intact chains break at tan 33 deg = 0.65, the sand's friction angle, and slide
# with the kept chains' bulk_friction 0.2366: bulk_static_ratio 2.75 (docs/models.md). Stage 1
# fitted the chains with the two equal; a stage 1 refit would need the ratio made again.
# Stage 2b turns on the thrown bed's ballistic fall down the slope (throw_gravity_share 1, not
# fitted: docs/models.md) and refits the throw's three parameters alone, holding stage 2's film
# and grip. The same seven refitted at once with the fall end at a higher cost (1739 with this
# budget, 1439 with 8 starts of 1000, against 1370 here): docs/calibration-and-verification.md.
"$vibcon" calibrate -m layered -d data/datasets/reference-dem.json -d data/datasets/reference-fins-dem.json \
  -d data/datasets/similarity-moon-dem.json -d data/datasets/similarity-mars-dem.json \
  --free throw_onset_lift,throw_span_lift,throw_drift --fix-from "$stage2" --fix throw_gravity_share=1 \
  --bounds throw_onset_lift=0:4 --bounds throw_span_lift=0.1:5 --bounds throw_drift=0:1 \
  --starts 3 --global-evaluations 300 --max-periods 100 -o data/calibrations/layered.json
# Stage 3 holds every dry value and fits the cohesion term to the cohesive cell runs (Bond 1.5,
# 5 and 40), with the dry runs beside them so that the range spans both; Bond 0 leaves the dry
# answers as stage 2 made them.
"$vibcon" calibrate -m layered -d data/datasets/reference-dem.json -d data/datasets/reference-fins-dem.json \
  -d data/datasets/similarity-moon-dem.json -d data/datasets/similarity-mars-dem.json \
  -d data/datasets/cohesion-earth-2e5-dem.json -d data/datasets/cohesion-earth-3e5-dem.json \
  -d data/datasets/cohesion-earth-6e5-dem.json --free cohesion_strength,cohesion_ratchet_bond \
  --fix-from data/calibrations/layered.json --bounds cohesion_strength=0:5 --bounds cohesion_ratchet_bond=0.01:100 \
  --starts 2 --global-evaluations 200 --max-periods 100 -o data/calibrations/layered.json
# The correction learns from every DEM run but those of verification-blind5, which judge it.
"$vibcon" correct -m layered -d data/datasets/reference-dem.json -d data/datasets/reference-fins-dem.json \
  -d data/datasets/verification-dem.json -d data/datasets/verification-late-dem.json \
  -d data/datasets/verification-blind-dem.json -d data/datasets/verification-blind2-dem.json \
  -d data/datasets/verification-blind3-dem.json -d data/datasets/verification-blind4-dem.json \
  -d data/datasets/correction-train-a-dem.json -d data/datasets/correction-train-b-dem.json \
  -d data/datasets/similarity-moon-dem.json -d data/datasets/similarity-mars-dem.json \
  -o data/calibrations/layered-dem-correction.json | tee data/calibrations/layered-dem-correction.txt
"$vibcon" verify -d data/datasets/verification-dem.json -d data/datasets/verification-late-dem.json \
  -d data/datasets/verification-blind-dem.json -d data/datasets/verification-blind2-dem.json \
  -d data/datasets/verification-blind3-dem.json -d data/datasets/verification-blind4-dem.json \
  -d data/datasets/verification-blind5-dem.json -d data/datasets/verification-blind5-moon-dem.json \
  -d data/datasets/verification-blind5-mars-dem.json --gamma-bands 4 --plot data/calibrations/verify-parity \
  --json data/calibrations/verify.json | tee data/calibrations/verify.txt
# The cohesion term on cohesive runs that no stage fitted (another frequency, another Bond number).
"$vibcon" verify -m layered -d data/datasets/cohesion-earth-held-out-2e5-dem.json \
  -d data/datasets/cohesion-earth-held-out-4e5-dem.json --json data/calibrations/verify-cohesion.json \
  | tee data/calibrations/verify-cohesion.txt
