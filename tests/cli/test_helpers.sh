# Sourced by the CLI test scripts: the vibcon executable (the script's first argument), a
# scratch folder removed when the script exits, and fail() for the scripts that stop at their
# first failure.
vibcon=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# Runs vibcon with the arguments in a fresh $work/out and counts the case in $passed or
# $failures (the caller sets both to 0): it must exit 2,
# name the field and leave the folder empty.
expect_refused() {
  local name=$1 field=$2
  shift 2
  local out="$work/out"
  rm -rf "$out" && mkdir "$out"
  local err
  err=$(cd "$out" && "$vibcon" "$@" 2>&1 >/dev/null </dev/null)
  local rc=$?
  local files
  files=$(ls -A "$out")
  if [ "$rc" -ne 2 ] || [ -n "$files" ] || ! grep -q -- "$field" <<<"$err"; then
    echo "FAIL: $name: rc=$rc files=[$files] message=[$err]"
    failures=$((failures + 1))
  else
    passed=$((passed + 1))
  fi
}
