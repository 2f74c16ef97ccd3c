# Helpers for the editor tests: run scripted sessions of voxflow-editor in a
# real window under Xvfb. Each test gets BIN (build/bin) and SRC (the
# repository) as $1 and $2. Exit 77 means skipped (no xvfb-run).
set -uo pipefail
BIN="$(cd "$1" && pwd)"
SRC="$(cd "$2" && pwd)"
EDITOR="$BIN/voxflow-editor"
VOXFLOW="$BIN/voxflow"
COMPARE="$BIN/voxflow_image_compare"
PLUGIN="$BIN/../lib/libvoxflow-example-plugin.so"
if ! command -v xvfb-run >/dev/null 2>&1; then
  echo "SKIP: xvfb-run is not installed (Debian: apt-get install xvfb); the editor tests need an X server"
  exit 77
fi
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
# Autosaves and recent files of test sessions stay in the test's folder.
export VOXFLOW_EDITOR_STATE_DIR="$TMP/state"
failures=0

# run_editor ARGS...: voxflow-editor in a fresh Xvfb server; stdout+stderr in $TMP/log.
# Display numbers start at a random point so that tests run in parallel do
# not race for the same one, a server that fails to start is tried again,
# and the X authority file is our own (xvfb-run then has no temporary folder
# of its own to clean up, which fails now and then when servers run in parallel).
run_editor() {
  local attempt rc
  for attempt in 1 2 3; do
    (cd "$TMP" && xvfb-run -a -n $((100 + RANDOM % 3000)) -f "$TMP/Xauthority" -s "-screen 0 1600x1000x24" "$EDITOR" "$@") >"$TMP/log" 2>&1
    rc=$?
    grep -q "Xvfb failed to start" "$TMP/log" || return $rc
  done
  return $rc
}

# session CODE DESCRIPTION SCRIPTFILE [ARGS...]: runs a script, checks the exit status.
session() {
  local code="$1" what="$2" script="$3"
  shift 3
  run_editor --script "$script" "$@"
  local rc=$?
  if [ "$rc" -ne "$code" ]; then
    echo "FAIL: $what: exit $rc, expected $code"
    sed 's/^/  | /' "$TMP/log" | tail -30
    failures=$((failures + 1))
    return 1
  fi
  if grep -q "OpenGL error" "$TMP/log"; then
    echo "FAIL: $what: an OpenGL error was left behind"
    grep "OpenGL error" "$TMP/log" | sed 's/^/  | /' | head -5
    failures=$((failures + 1))
    return 1
  fi
  echo "ok: $what"
  return 0
}

# check CONDITION_COMMAND... -- DESCRIPTION is spelled: check "description" command...
check() {
  local what="$1"
  shift
  if "$@" >"$TMP/check" 2>&1; then
    echo "ok: $what"
  else
    echo "FAIL: $what"
    sed 's/^/  | /' "$TMP/check" | tail -20
    failures=$((failures + 1))
  fi
}

# contains FILE TEXT DESCRIPTION
contains() {
  if grep -qF -- "$2" "$1"; then
    echo "ok: $3"
  else
    echo "FAIL: $3: '$2' not in $(basename "$1")"
    sed 's/^/  | /' "$1" | tail -20
    failures=$((failures + 1))
  fi
}

# registered TYPE: whether the processor type is registered (standard set).
registered() {
  [ -s "$TMP/processors.json" ] || "$VOXFLOW" processors >"$TMP/processors.json"
  grep -q "\"type\": \"$1\"" "$TMP/processors.json"
}

finish() {
  if [ "$failures" -ne 0 ]; then
    echo "$failures check(s) failed"
    exit 1
  fi
  echo "all checks passed"
}
