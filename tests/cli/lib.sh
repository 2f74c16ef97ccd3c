# Helpers for the CLI tests: run a command, check its exit code and output.
# Each test script gets BIN (build/bin) and SRC (the repository) as $1 and $2.
set -uo pipefail
BIN="$1"
SRC="$2"
VOXFLOW="$BIN/voxflow"
PLUGIN="$BIN/../lib/libvoxflow-example-plugin.so"
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
failures=0

# expect CODE DESCRIPTION -- COMMAND...: runs COMMAND, keeps stdout in $TMP/out
# and stderr in $TMP/err, and checks the exit code.
expect() {
  local code="$1" what="$2"
  shift 3
  "$@" >"$TMP/out" 2>"$TMP/err"
  local rc=$?
  if [ "$rc" -ne "$code" ]; then
    echo "FAIL: $what: exit $rc, expected $code"
    sed 's/^/  stderr: /' "$TMP/err" | head -20
    failures=$((failures + 1))
  else
    echo "ok: $what"
  fi
}

# contains FILE TEXT DESCRIPTION
contains() {
  if grep -qF -- "$2" "$1"; then
    echo "ok: $3"
  else
    echo "FAIL: $3: '$2' not in $(basename "$1")"
    sed 's/^/  | /' "$1" | head -20
    failures=$((failures + 1))
  fi
}

finish() {
  if [ "$failures" -ne 0 ]; then
    echo "$failures check(s) failed"
    exit 1
  fi
  echo "all checks passed"
}
