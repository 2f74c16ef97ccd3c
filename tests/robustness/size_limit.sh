# Class 7: one image size limit, the OpenGL implementation's. `--size` and a
# canvas's own size agree with it: up to the limit the PNG has exactly the
# size asked for (the canvas used to clamp to 8192 without a word), beyond
# it render refuses with exit 2 and names the limit. The editor's --size
# refuses trailing junk and has an upper bound.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

cat >"$TMP/strip.json" <<'JSON'
{"format": "voxflow-workspace", "version": 1,
 "processors": [{"id": "background", "type": "Background"},
                {"id": "canvas", "type": "Canvas", "properties": {"size": [20000, 8]}}],
 "connections": [["background.image", "canvas.image"]]}
JSON
png_size() {  # png_size FILE WIDTH HEIGHT DESCRIPTION
  if python3 - "$@" <<'PY'; then echo "ok: $4"; else echo "FAIL: $4"; failures=$((failures + 1)); fi
import struct, sys
data = open(sys.argv[1], "rb").read(24)
assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
w, h = struct.unpack(">II", data[16:24])
assert (w, h) == (int(sys.argv[2]), int(sys.argv[3])), f"{w}x{h}"
PY
}

# llvmpipe allows 16384 per side (GL 4.5 guarantees at least that much).
refused 0 1500 120 "render --size 16384x8" -- "$VOXFLOW" render "$TMP/strip.json" --out "$TMP/a" --size 16384x8
png_size "$TMP/a/canvas.png" 16384 8 "the PNG is 16384x8, as asked"

refused 2 300 60 "a canvas of 20000x8 from the workspace" -- "$VOXFLOW" render "$TMP/strip.json" --out "$TMP/b"
contains "$TMP/err" "canvas 'canvas' is 20000x8 pixels; this OpenGL" "names the canvas and its size"
contains "$TMP/err" "renders at most" "and the limit"
if ls "$TMP/b"/*.png >/dev/null 2>&1; then
  echo "FAIL: wrote a smaller image instead"
  failures=$((failures + 1))
fi

refused 2 300 60 "render --size 20000x8" -- "$VOXFLOW" render "$TMP/strip.json" --out "$TMP/c" --size 20000x8
contains "$TMP/err" "renders at most" "names the limit"
refused 2 100 10 "render --size 99999999999x8 (beyond an int)" -- "$VOXFLOW" render "$TMP/strip.json" --out "$TMP/d" --size 99999999999x8
contains "$TMP/err" "each side must be between 1 and 32768 pixels" "says what is allowed"

EDITOR="$BIN/voxflow-editor"
if [ -x "$EDITOR" ]; then
  # Options are checked before any window exists: no display needed.
  refused 2 100 10 "voxflow-editor --size 800x600junk" -- env -u DISPLAY "$EDITOR" --size 800x600junk
  contains "$TMP/err" "--size expects WxH from 320x240 to 16384x16384, got '800x600junk'" "refuses the junk"
  refused 2 100 10 "voxflow-editor --size 100000x100000" -- env -u DISPLAY "$EDITOR" --size 100000x100000
  contains "$TMP/err" "got '100000x100000'" "refuses a window beyond the bound"
else
  echo "skip: no voxflow-editor in $BIN (built without the editor)"
fi
finish
