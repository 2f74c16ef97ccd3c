# The edge region drawn by hand, with real X input (xdotool, not --script):
# a MotionEdges node on the heart phantom's slices, Ctrl held and the mouse
# dragged across its canvas, the workspace saved with Ctrl+S. Checks: the
# saved edge_region is the dragged rectangle (fractions of the canvas, as
# the user saw it); the exported picture has edges only inside it and its
# grey frame around it; `voxflow render` of the saved workspace makes the
# same picture; a Ctrl+click clears the region again.
source "$(dirname "$0")/lib.sh"
if ! command -v xdotool >/dev/null 2>&1 || ! command -v Xvfb >/dev/null 2>&1; then
  echo "SKIP: xdotool or Xvfb is not installed (scripts/install-deps.sh installs both)"
  exit 77
fi
for type in VolumeSource MotionEdges Canvas; do
  registered "$type" || { echo "SKIP: $type is not registered"; exit 77; }
done
# Pillow reads the exported PNG: the system's Python has it (python3-pil).
PY=/usr/bin/python3
[ -x "$PY" ] || PY=python3
"$PY" -c "import PIL" 2>/dev/null || { echo "SKIP: Pillow is not installed (scripts/install-deps.sh installs python3-pil)"; exit 77; }
source "$(dirname "$0")/x_input.sh"
start_x_server

cat >"$TMP/edges.json" <<'JSON'
{
  "format": "voxflow-workspace",
  "version": 3,
  "processors": [
    {"id": "source", "type": "VolumeSource", "properties": {"phantom": "heart", "phantom_size": 48}, "editor": {"x": 20, "y": 60}},
    {"id": "edges", "type": "MotionEdges", "properties": {"renderer": "slice", "position": 0.4, "current": 2,
      "transfer_function": [{"pos": 0.0, "color": [0, 0, 0, 0]}, {"pos": 0.45, "color": [0, 0, 0, 0]},
                            {"pos": 0.55, "color": [0.9, 0.85, 0.8, 1]}, {"pos": 1.0, "color": [1, 1, 1, 1]}]},
     "editor": {"x": 20, "y": 200}},
    {"id": "canvas", "type": "Canvas", "properties": {"size": [240, 240]}, "editor": {"x": 20, "y": 340}}
  ],
  "connections": [["source.sequence", "edges.sequence"], ["edges.image", "canvas.image"]]
}
JSON

(cd "$TMP" && exec "$EDITOR" "$TMP/edges.json" --ui-map "$MAP") >"$TMP/log" 2>&1 &
editor_pid=$!
WIN=$(window)
wait_for "m['status'].get('canvas') == 'ready' and 'canvas:canvas' in m['targets']" 90 || { tail "$TMP/log"; finish; }
read -r cx0 cy0 cx1 cy1 <<<"$(map "' '.join(str(int(v)) for v in m['targets']['canvas:canvas'])")"
# From a quarter across and a third down to three quarters across and two thirds down.
ax=$((cx0 + (cx1 - cx0) / 4)); ay=$((cy0 + (cy1 - cy0) / 3))
bx=$((cx0 + (cx1 - cx0) * 3 / 4)); by=$((cy0 + (cy1 - cy0) * 2 / 3))
move "$ax" "$ay"
xdotool keydown ctrl
sleep 0.15
drag "$ax" "$ay" "$bx" "$by"
xdotool keyup ctrl
sleep 0.3
wait_for "m['status'].get('canvas') == 'ready'" 60
keys ctrl+s
wait_for "not m['dirty']"
sleep 0.3
check "the saved edge_region is the dragged rectangle" python3 -c '
import json, sys
ws = json.load(open(sys.argv[1]))
edges = next(p for p in ws["processors"] if p["id"] == "edges")
r = edges["properties"]["edge_region"]
x0, y0, x1, y1 = (float(v) for v in sys.argv[2:6])
ax, ay, bx, by = (float(v) for v in sys.argv[6:10])
want = [(ax - x0) / (x1 - x0), (ay - y0) / (y1 - y0), (bx - x0) / (x1 - x0), (by - y0) / (y1 - y0)]
tol = 1.5 / (x1 - x0)  # a pixel of the shown canvas, and rounding
assert all(abs(a - b) <= tol for a, b in zip(r, want)), (r, want)
' "$TMP/edges.json" "$cx0" "$cy0" "$cx1" "$cy1" "$ax" "$ay" "$bx" "$by"

export_canvas region.png
check "the editor's picture has edges only inside the region, framed in grey" "$PY" -c '
import json, sys
from PIL import Image
ws = json.load(open(sys.argv[1]))
r = next(p for p in ws["processors"] if p["id"] == "edges")["properties"]["edge_region"]
img = Image.open(sys.argv[2]).convert("RGBA")
w, h = img.size
px = img.load()
# The kept pixels: centres inside the region (EdgeDetect regionPixels).
import math
x0, y0 = math.ceil(r[0] * w - 0.5), math.ceil(r[1] * h - 0.5)
x1, y1 = math.floor(r[2] * w - 0.5) + 1, math.floor(r[3] * h - 0.5) + 1
def edge(p):  # the cold and warm edge colours, not the grey slice
    r_, g, b, a = p
    return b > r_ + 50 or g > b + 75
inside = outside = frame = 0
for y in range(h):
    for x in range(w):
        on_frame = (x in (x0 - 1, x1) and y0 - 1 <= y <= y1) or (y in (y0 - 1, y1) and x0 - 1 <= x <= x1)
        if on_frame:
            frame += abs(px[x, y][0] - 140) <= 1 and px[x, y][0] == px[x, y][1] == px[x, y][2]
        elif edge(px[x, y]):
            if x0 <= x < x1 and y0 <= y < y1: inside += 1
            else: outside += 1
assert outside == 0, ("edges outside the region", outside)
assert inside > 30, ("too few edges inside", inside)
perimeter = 2 * (x1 - x0 + 2) + 2 * (y1 - y0)
assert frame == perimeter, ("frame pixels", frame, perimeter)
print("inside", inside, "frame", frame)
' "$TMP/edges.json" "$TMP/region.png"
if "$VOXFLOW" render "$TMP/edges.json" --out "$TMP/render" >"$TMP/render.log" 2>&1; then
  check "voxflow render of the saved workspace gives the editor's picture" \
    "$COMPARE" "$TMP/render/canvas.png" "$TMP/region.png"
else
  echo "FAIL: voxflow render of the saved workspace"
  tail -5 "$TMP/render.log"
  failures=$((failures + 1))
fi

# A Ctrl+click clears it.
read -r x y <<<"$(centre canvas:canvas)"
move "$x" "$y"
xdotool keydown ctrl
sleep 0.15
xdotool click 1
sleep 0.2
xdotool keyup ctrl
sleep 0.3
keys ctrl+s
wait_for "not m['dirty']"
sleep 0.3
check "a Ctrl+click cleared the region" python3 -c '
import json, sys
ws = json.load(open(sys.argv[1]))
props = next(p for p in ws["processors"] if p["id"] == "edges")["properties"]
assert props.get("edge_region", [0, 0, 1, 1]) == [0, 0, 1, 1], props.get("edge_region")
' "$TMP/edges.json"
keys ctrl+q
for _ in $(seq 50); do kill -0 "$editor_pid" 2>/dev/null || break; sleep 0.1; done
editor_pid=""
finish
