# Processors written in Python in the editor: `--python FILE.py` registers
# them, a network of them evaluates and exports the picture they compute, a
# Python exception is the node's error status with its message, and a
# missing file is a message in the log, not a crash.
source "$(dirname "$0")/lib.sh"
if ! "$EDITOR" --help 2>&1 | grep -q -- "--python"; then
  echo "SKIP: this editor was built without Python"
  exit 77
fi
cat >"$TMP/py.txt" <<SCRIPT
add TestPattern pattern
add TestGain gain
add Canvas canvas
connect pattern.image gain.image
connect gain.image canvas.image
set canvas.size [8,6]
set gain.gain 0.5
expect-no-errors
export canvas $TMP/py.png
set gain.fail raise
evaluate
expect-status gain error ValueError: boom
quit
SCRIPT
if session 0 "Python processors in an editor session" "$TMP/py.txt" --python "$SRC/tests/python/cli_processors.py"; then
  # TestPattern: red rises to 1 at the right edge; TestGain halves it.
  check "the exported picture is the Python processors' (red 0.5 at the right edge)" \
    env PYTHONPATH="$SRC/tests/cli" python3 - "$TMP/py.png" <<'PY'
import sys
from png_pixels import read_png
rows = read_png(sys.argv[1])
assert (len(rows[0]), len(rows)) == (8, 6), (len(rows[0]), len(rows))
red = rows[0][-1][0]
assert abs(red - 128) <= 1, red
assert rows[0][0][0] == 0 and rows[0][-1][3] == 255, rows[0]
PY
fi
cat >"$TMP/none.txt" <<SCRIPT
quit
SCRIPT
session 0 "a missing --python file is a message, and the editor still opens" "$TMP/none.txt" --python "$TMP/absent.py"
contains "$TMP/log" "absent.py" "the log names the file"
finish
