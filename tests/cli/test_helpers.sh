# Sourced by the CLI test scripts: the vibcon executable (the script's first argument), a
# scratch folder removed when the script exits, and fail() for the scripts that stop at their
# first failure.
vibcon=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
