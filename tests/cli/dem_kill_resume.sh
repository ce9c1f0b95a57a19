#!/bin/bash
# A DEM run killed with SIGKILL at several moments (checkpoints are written every 2 ms of
# simulated time, so some kills land while one is being written) and resumed, once or twice,
# ends with the time series and v_c of the uninterrupted run, bit for bit; no temporary file is
# left behind; a torn checkpoint is refused by --resume, naming the file, and changes nothing.
set -u
here=$(cd "$(dirname "$0")" && pwd)
source "$here/test_helpers.sh"
cd "$work"

# The runs killed are the vibcon process itself (not a shell function's subshell, whose child
# would live on and race the resume).
base=(dem --particles 300 --hopper-radius-mm 0.8 --threads 1 --checkpoint-interval-s 0.002 -q)
run() { "$vibcon" "${base[@]}" "$@"; }
run --duration-s 0.001 -o settle >/dev/null || fail "settling run"
common=(--duration-s 0.04)
fresh=(--settled settle/settled.bin)
start=$(date +%s.%N)
run "${common[@]}" "${fresh[@]}" -o reference >/dev/null || fail "reference run"
wall=$(echo "$(date +%s.%N) - $start" | bc)

interrupted=0
for fraction in 0.15 0.35 0.55 0.75 0.9; do
  out="killed-$fraction"
  # The reference's wall time is only a guide (the machine may be busier then than now): a run
  # that finished before its kill is run again, killed at half the delay, up to three times.
  delay=$(echo "$wall * $fraction" | bc)
  for attempt in 1 2 3; do
    rm -rf "$out"
    "$vibcon" "${base[@]}" "${common[@]}" "${fresh[@]}" -o "$out" >/dev/null 2>&1 &
    pid=$!
    sleep "$delay"
    kill -9 "$pid" 2>/dev/null
    wait "$pid" 2>/dev/null
    [ -f "$out/result.json" ] || break
    delay=$(echo "$delay / 2" | bc -l)
  done
  [ -f "$out/result.json" ] || interrupted=$((interrupted + 1))
  if [ -f "$out/checkpoint.bin" ]; then
    # Half of them are killed a second time, early in the resumed run.
    if [ "$fraction" = 0.35 ] || [ "$fraction" = 0.75 ]; then
      "$vibcon" "${base[@]}" "${common[@]}" -o "$out" --resume >/dev/null 2>&1 &
      pid=$!
      sleep "$(echo "$wall * 0.1" | bc)"
      kill -9 "$pid" 2>/dev/null
      wait "$pid" 2>/dev/null
    fi
    run "${common[@]}" -o "$out" --resume >/dev/null || fail "resume after a kill at $fraction of the run"
  else
    run "${common[@]}" "${fresh[@]}" -o "$out" >/dev/null || fail "rerun after a kill before the first checkpoint ($fraction)"
  fi
  cmp -s reference/timeseries.csv "$out/timeseries.csv" || fail "kill at $fraction: the time series differs from the uninterrupted run"
  a=$(grep -o '"conveying_velocity_mm_s": [^,]*' reference/result.json)
  b=$(grep -o '"conveying_velocity_mm_s": [^,]*' "$out/result.json")
  [ "$a" = "$b" ] || fail "kill at $fraction: v_c $b, uninterrupted $a"
  ls "$out"/*.partial-* >/dev/null 2>&1 && fail "kill at $fraction left a temporary file behind"
done

# A run that finished before its kill (a machine much faster than the reference's run) proves
# nothing; most must have been cut short.
[ "$interrupted" -ge 3 ] || fail "only $interrupted of 5 runs were killed before they finished"

# A torn checkpoint: cut in half, --resume refuses it by name and leaves the folder as it was.
run "${fresh[@]}" -o torn --duration-s 0.01 >/dev/null || fail "run for the torn checkpoint"
size=$(stat -c %s torn/checkpoint.bin)
head -c $((size / 2)) torn/checkpoint.bin > torn/half && mv torn/half torn/checkpoint.bin
before=$(ls -l torn | md5sum)
msg=$(run -o torn --duration-s 0.01 --resume 2>&1 >/dev/null)
rc=$?
[ "$rc" -ne 0 ] || fail "a torn checkpoint was resumed from"
echo "$msg" | grep -q "checkpoint" || fail "the torn checkpoint's refusal does not name it: $msg"
[ "$(ls -l torn | md5sum)" = "$before" ] || fail "a refused resume changed the run folder"
echo "dem kill and resume: 1 passed, 0 failed"
