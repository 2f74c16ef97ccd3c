# A multi-channel file, end to end: a two-channel NRRD written here (channel
# 0 a block in the left half, channel 1 a block in the right half, peaks 200
# and 90) says "channels": 2 in `voxflow info`, renders through a
# MultiChannelRayCaster with the left block red and the right block green
# (measured in the PNG), and a RayCaster on the same file fails naming the
# multi-channel renderer instead of drawing the interleaved values.
source "$(dirname "$0")/lib.sh"
PY=python3
"$PY" - "$TMP/two.nrrd" <<'PYEOF'
import sys
n = 32
voxels = bytearray(2 * n * n * n)
for z in range(8, 24):
    for y in range(8, 24):
        for x in range(n):
            i = 2 * ((z * n + y) * n + x)
            if 3 <= x < 14:
                voxels[i] = 200       # channel 0: left block
            if 18 <= x < 29:
                voxels[i + 1] = 90    # channel 1: right block, a smaller peak
header = ("NRRD0004\ntype: uint8\ndimension: 4\nsizes: 2 %d %d %d\nkinds: vector domain domain domain\n"
          "encoding: raw\nspace: left-posterior-superior\nspace directions: none (2,0,0) (0,2,0) (0,0,2)\n\n") % (n, n, n)
open(sys.argv[1], "wb").write(header.encode() + bytes(voxels))
PYEOF

expect 0 "info of a two-channel NRRD" -- "$VOXFLOW" info "$TMP/two.nrrd"
"$PY" -c 'import json,sys; j=json.load(open(sys.argv[1])); assert j["channels"] == 2 and j["dimensions"] == [32, 32, 32], j' \
  "$TMP/out" && echo "ok: 2 channels, 32^3" || { echo "FAIL: info"; failures=$((failures + 1)); }

# Channel functions: transparent up to 0.5 of each channel's own range, then
# opaque (channel 1's block, 90 of the file's 0..200, passes only over its own).
cat >"$TMP/mc.json" <<JSON
{"format": "voxflow-workspace", "version": 2,
 "processors": [
  {"id": "source", "type": "VolumeSource", "properties": {"source": "file", "file": "$TMP/two.nrrd"}},
  {"id": "mc", "type": "MultiChannelRayCaster", "properties": {
     "combine": "over", "shading": "none",
     "transfer_function_0": [{"pos": 0, "color": [1, 0, 0, 0]}, {"pos": 0.45, "color": [1, 0, 0, 0]}, {"pos": 0.5, "color": [1, 0, 0, 1]}],
     "transfer_function_1": [{"pos": 0, "color": [0, 1, 0, 0]}, {"pos": 0.45, "color": [0, 1, 0, 0]}, {"pos": 0.5, "color": [0, 1, 0, 1]}],
     "camera": {"eye": [0, 0, 2000], "center": [0, 0, 0], "up": [0, 1, 0], "fov": 2.0}}},
  {"id": "canvas", "type": "Canvas", "properties": {"size": [64, 64]}}],
 "connections": [["source.volume", "mc.volume"], ["mc.image", "canvas.image"]]}
JSON
expect 0 "render the two channels" -- "$VOXFLOW" render "$TMP/mc.json" --out "$TMP/mc"
"$PY" - "$SRC/tests/cli" "$TMP/mc/canvas.png" <<'PYEOF' && echo "ok: left block red, right block green" || failures=$((failures + 1))
import sys
sys.path.insert(0, sys.argv[1])
from png_pixels import read_png
rows = read_png(sys.argv[2])
# The view spans 2000 * tan(1 degree) * 2 = 69.8 mm over 64 pixels; the
# volume is 64 mm, its blocks at x 6..28 mm and 36..58 mm, y 16..48 mm.
def pixel(mm_x, mm_y):
    px = int((mm_x - 32) / 69.8 * 64 + 32)
    py = int(32 - (mm_y - 32) / 69.8 * 64)
    return rows[py][px]
bad = []
for mm_y in range(20, 45, 4):
    for mm_x in range(10, 26, 3):
        r, g, b, a = pixel(mm_x, mm_y)
        if not (r > 240 and g < 3 and b < 3 and a > 240):
            bad.append(("left", mm_x, mm_y, (r, g, b, a)))
    for mm_x in range(40, 56, 3):
        r, g, b, a = pixel(mm_x, mm_y)
        if not (g > 240 and r < 3 and b < 3 and a > 240):
            bad.append(("right", mm_x, mm_y, (r, g, b, a)))
    r, g, b, a = pixel(32, mm_y)  # the gap between the blocks
    if a > 3:
        bad.append(("gap", 32, mm_y, (r, g, b, a)))
if bad:
    print("FAIL: colours", bad[:5])
    sys.exit(1)
PYEOF

# The same file in the scalar RayCaster: refused, naming the multi-channel renderer.
"$PY" - "$TMP/mc.json" "$TMP/rc.json" <<'PYEOF'
import json, sys
w = json.load(open(sys.argv[1]))
w["processors"][1] = {"id": "mc", "type": "RayCaster", "properties": {"mode": "mip"}}
json.dump(w, open(sys.argv[2], "w"))
PYEOF
expect 1 "a RayCaster on two channels fails" -- "$VOXFLOW" render "$TMP/rc.json" --out "$TMP/rc"
contains "$TMP/err" "2 channels" "the error names the channel count"
contains "$TMP/err" "MultiChannelRayCaster" "and the renderer to use"
finish
