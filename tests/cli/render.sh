# `voxflow render` writes one PNG per canvas, names bad --set values, and
# fails cleanly without GL.
source "$(dirname "$0")/lib.sh"
WS="$SRC/workspaces/mip.json"
expect 0 "render mip.json" -- "$VOXFLOW" render "$WS" --out "$TMP/out1" --size 96x80
contains "$TMP/out" "$TMP/out1/canvas.png" "prints the path it wrote"
python3 - "$TMP/out1/canvas.png" <<'PY' || failures=$((failures + 1))
import struct, sys, zlib
data = open(sys.argv[1], "rb").read()
assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
w, h = struct.unpack(">II", data[16:24])
assert (w, h) == (96, 80), (w, h)
print("ok: the PNG has the --size")
PY
expect 0 "render with --set" -- "$VOXFLOW" render "$WS" --out "$TMP/out2" --size 64x64 --set source.phantom=vessels --set raycaster.mode=mip
expect 2 "unknown processor in --set" -- "$VOXFLOW" render "$WS" --out "$TMP/x" --set nosuch.mode=mip
contains "$TMP/err" "no processor 'nosuch'" "names the unknown processor"
expect 2 "unknown property in --set" -- "$VOXFLOW" render "$WS" --out "$TMP/x" --set raycaster.colour=red
contains "$TMP/err" "has no property 'colour'" "names the unknown property"
expect 2 "bad value in --set" -- "$VOXFLOW" render "$WS" --out "$TMP/x" --set raycaster.mode=fancy
contains "$TMP/err" "'fancy' is not an option" "names the bad value"
expect 1 "a workspace that does not load" -- "$VOXFLOW" render "$SRC/tests/cli/workspaces/broken.json" --out "$TMP/x"
if ls "$TMP/x"/*.png >/dev/null 2>&1; then
  echo "FAIL: wrote output for a broken workspace"
  failures=$((failures + 1))
else
  echo "ok: nothing written for a broken workspace"
fi
expect 1 "no GL context" -- env __EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/none.json "$VOXFLOW" render "$WS" --out "$TMP/nogl"
contains "$TMP/err" "no OpenGL" "says there is no OpenGL"
finish
