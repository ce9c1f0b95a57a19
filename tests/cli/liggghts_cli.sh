#!/usr/bin/env bash
# `vibcon dem --engine liggghts` and `vibcon campaign --engine liggghts` at the command line,
# without needing LIGGGHTS itself: bad input exits 2 writing nothing; a missing LIGGGHTS names
# the Debian packages; a run that exits non-zero shows the end of its output (and in a campaign
# is recorded as failed, with that output, and not retried); a case that never ran cannot be
# collected; a case-only call writes the case folder. Usage: liggghts_cli.sh <vibcon executable>
set -u
. "$(dirname "$0")/test_helpers.sh"
failures=0
check() {  # name, expected rc, actual rc, pattern, text, [must-not-exist path]
  local name=$1 want=$2 rc=$3 pattern=$4 text=$5 absent=${6:-}
  if [ "$rc" -ne "$want" ] || ! grep -q -- "$pattern" <<<"$text" || { [ -n "$absent" ] && [ -e "$absent" ]; }; then
    echo "FAIL: $name: rc=$rc (want $want) message=[$text]"
    failures=$((failures + 1))
  fi
}
fast=(--particles 200 --duration-s 0.01 -q)

err=$("$vibcon" dem --engine lammps -o "$work/a" "${fast[@]}" 2>&1); rc=$?
check "unknown engine" 2 $rc "--engine" "$err" "$work/a"
err=$("$vibcon" dem --engine liggghts --periodic --bed-depth-mm 1 -o "$work/b" "${fast[@]}" 2>&1); rc=$?
check "periodic cell" 2 $rc "--periodic" "$err" "$work/b"
err=$("$vibcon" dem --engine liggghts --rolling-model own_spin -o "$work/c" "${fast[@]}" 2>&1); rc=$?
check "own-spin rolling" 2 $rc "relative_spin" "$err" "$work/c"
err=$("$vibcon" dem --engine liggghts --drive-ramp-periods 2 -o "$work/c2" "${fast[@]}" 2>&1); rc=$?
check "soft start" 2 $rc "--drive-ramp-periods" "$err" "$work/c2"
err=$("$vibcon" dem --run -o "$work/d" "${fast[@]}" 2>&1); rc=$?
check "--run without liggghts" 2 $rc "--engine liggghts" "$err" "$work/d"
err=$("$vibcon" dem --engine liggghts --particles 100000 -o "$work/e" --duration-s 0.01 -q 2>&1); rc=$?
check "heap too big for the hopper" 2 $rc "hopper" "$err" "$work/e"

err=$(VIBCON_LIGGGHTS=/nonexistent/liggghts "$vibcon" dem --engine liggghts --run -o "$work/f" "${fast[@]}" 2>&1); rc=$?
check "liggghts missing" 1 $rc "liggghts and openmpi-bin" "$err" "$work/f"

# A LIGGGHTS that fails: its last words must reach the user.
printf '#!/bin/sh\necho "ERROR: Lost atoms: original 200 current 3"\nexit 1\n' > "$work/fake-liggghts"
chmod +x "$work/fake-liggghts"
printf '#!/bin/sh\n# stands in for mpirun: drop the options up to the program\nwhile [ "$1" != "-np" ]; do shift; done\nshift 2\nexec "$@"\n' > "$work/fake-mpirun"
chmod +x "$work/fake-mpirun"
err=$(VIBCON_LIGGGHTS="$work/fake-liggghts" VIBCON_MPIRUN="$work/fake-mpirun" "$vibcon" dem --engine liggghts --run \
  -o "$work/g" "${fast[@]}" 2>&1); rc=$?
check "failing run shows its output" 1 $rc "Lost atoms: original 200" "$err"
check "failing run names the exit code" 1 $rc "exited with code 1" "$err"

out=$("$vibcon" dem --engine liggghts -o "$work/h" "${fast[@]}" 2>&1); rc=$?
check "case only" 0 $rc "" "$out"
for f in in.vibcon case.json scenario.toml meshes/floor.stl meshes/side_walls.stl meshes/end_walls.stl; do
  [ -s "$work/h/$f" ] || { echo "FAIL: case only: $f missing"; failures=$((failures + 1)); }
done
grep -q "hard_particles yes" "$work/h/in.vibcon" || { echo "FAIL: case only: no hard_particles for the stiff trough"; failures=$((failures + 1)); }
err=$("$vibcon" dem --engine liggghts -o "$work/h" "${fast[@]}" 2>&1); rc=$?
check "case written twice" 2 $rc "already holds" "$err"
err=$("$vibcon" dem --engine liggghts --collect -o "$work/h" "${fast[@]}" 2>&1); rc=$?
check "collect before running" 1 $rc "has not run" "$err"

# The same failing LIGGGHTS in a campaign: recorded like a DEM blow-up, the campaign goes on.
printf '#!/bin/sh\n# answers the version query, fails every run\ncase "$*" in *"-in /dev/null"*) echo "LIGGGHTS (Version LIGGGHTS-PUBLIC 3.8.0, fake)"; exit 0;; esac\necho "ERROR: Lost atoms: original 200 current 3"\nexit 1\n' > "$work/fake-liggghts"
printf 'name = "two"\n[dem]\nduration_s = 0.01\n[defaults]\nparticle_count = 200\n[[group]]\nname = "a"\npoints = [{amplitude_mm = 0.3}, {amplitude_mm = 0.4}]\n' > "$work/two.toml"
lig_campaign=(campaign "$work/two.toml" --engine liggghts --cache "$work/cache")
out=$(VIBCON_LIGGGHTS="$work/fake-liggghts" VIBCON_MPIRUN="$work/fake-mpirun" "$vibcon" "${lig_campaign[@]}" -o "$work/two.json" 2>&1); rc=$?
check "campaign with a failing LIGGGHTS goes on" 0 $rc "2 runs, 0 measured, 2 failed" "$out"
check "campaign failure shows LIGGGHTS' output" 0 $rc "  | ERROR: Lost atoms: original 200" "$out"
[ "$(grep -l "Lost atoms" "$work"/cache/*/failed.json | wc -l)" = 2 ] || { echo "FAIL: the failed LIGGGHTS runs have no failed.json with their output"; failures=$((failures + 1)); }
grep -q "Lost atoms" "$work/two.json" || { echo "FAIL: the dataset does not list the failed LIGGGHTS runs"; failures=$((failures + 1)); }
out=$(VIBCON_LIGGGHTS="$work/fake-liggghts" VIBCON_MPIRUN="$work/fake-mpirun" "$vibcon" "${lig_campaign[@]}" -o "$work/two.json" 2>&1); rc=$?
check "failed LIGGGHTS runs are not retried" 0 $rc "a-01 .*failed before" "$out"
out=$(VIBCON_LIGGGHTS=/nonexistent/liggghts "$vibcon" "${lig_campaign[@]}" -o "$work/none.json" 2>&1); rc=$?
check "campaign: liggghts missing" 1 $rc "liggghts and openmpi-bin" "$out" "$work/none.json"

if [ "$failures" -ne 0 ]; then exit 1; fi
echo "liggghts cli: all checks passed"
