# The core model through the CLI: a composite's exposed inner property (the
# MotionEdges renderers' clipping plane) set by a workspace; a workspace that
# needs a plugin which is not loaded; a composite file used as a processor
# type through --plugin.
source "$(dirname "$0")/lib.sh"
export PYTHONPATH="$(dirname "$0")${PYTHONPATH:+:$PYTHONPATH}"

# 1. MotionEdges exposes the clip plane of its renderers: with the plane
#    x = 0 the left half of the picture (the preceding steps' edges and the
#    left of the current ball) is gone; without it, it is there.
expect 0 "render the clipped motion edges" -- "$VOXFLOW" render "$SRC/workspaces/fig1-motion-edges-clipped.json" \
  --out "$TMP/clipped" --size 128x128 --set legend.enabled=false
expect 0 "render the unclipped motion edges" -- "$VOXFLOW" render "$SRC/workspaces/fig1-motion-edges-node.json" \
  --out "$TMP/whole" --size 128x128 --set legend.enabled=false
python3 - "$TMP/clipped/canvas.png" "$TMP/whole/canvas.png" <<'PY' || failures=$((failures + 1))
import sys
from png_pixels import read_png
def lit_left(path):
    rows = read_png(path)
    width = len(rows[0])
    # Columns left of the plane (world x < 0 is the image's left half), a
    # margin off the middle (the legend is switched off).
    return sum(1 for row in rows for r, g, b, a in row[: int(width * 0.45)] if max(r, g, b) > 24)
clipped, whole = lit_left(sys.argv[1]), lit_left(sys.argv[2])
assert whole > 300, f"the unclipped picture shows little on the left ({whole} pixels)"
assert clipped == 0, f"{clipped} pixels are lit on the clipped side"
print(f"ok: nothing on the clipped side (unclipped: {whole} lit pixels there)")
PY

# 2. A workspace that needs a plugin which is not loaded: validate and
#    render say which plugin and exit 1; with the plugin it renders.
expect 1 "validate without the plugin" -- "$VOXFLOW" validate "$SRC/tests/cli/workspaces/plugin-invert.json"
contains "$TMP/err" "plugin 'example'" "names the missing plugin"
expect 1 "render without the plugin" -- "$VOXFLOW" render "$SRC/tests/cli/workspaces/plugin-invert.json" --out "$TMP/noplugin"
contains "$TMP/err" "ImageInvert" "names the missing type"

# 3. A composite file is a processor type: MipView = RayCaster (mip) -> Background.
cat >"$TMP/MipView.composite.json" <<'JSON'
{"format": "voxflow-composite", "version": 1, "type": "MipView", "display_name": "MIP view",
 "category": "Composite", "description": "A MIP over a dark background",
 "composite": {"network": {"processors": [{"id": "rc", "type": "RayCaster", "properties": {"mode": "mip"}},
                                          {"id": "bg", "type": "Background"}],
                           "connections": [["rc.image", "bg.image"]], "links": []},
               "inports": [{"name": "volume", "to": ["rc.volume"]}],
               "outports": [{"name": "image", "from": "bg.image"}],
               "properties": ["rc.camera", "rc.transfer_function"]},
 "properties": {}}
JSON
cat >"$TMP/uses-mipview.json" <<'JSON'
{"format": "voxflow-workspace", "version": 2,
 "processors": [{"id": "source", "type": "VolumeSource", "properties": {"phantom": "vessels", "phantom_size": 48}},
                {"id": "view", "type": "MipView"},
                {"id": "canvas", "type": "Canvas", "properties": {"size": [64, 64]}}],
 "connections": [["source.volume", "view.volume"], ["view.image", "canvas.image"]]}
JSON
expect 0 "processors lists a composite type" -- "$VOXFLOW" processors --plugin "$TMP/MipView.composite.json"
contains "$TMP/out" '"type": "MipView"' "MipView is listed"
expect 0 "render with a composite type" -- "$VOXFLOW" render "$TMP/uses-mipview.json" --out "$TMP/mip" \
  --plugin "$TMP/MipView.composite.json"
python3 - "$TMP/mip/canvas.png" <<'PY' || failures=$((failures + 1))
import sys
from png_pixels import read_png
rows = read_png(sys.argv[1])
bright = sum(1 for row in rows for r, g, b, a in row if max(r, g, b) > 80)
assert bright > 50, f"the MIP of the vessels shows {bright} bright pixels"
print(f"ok: the composite type renders the vessels ({bright} bright pixels)")
PY
expect 1 "a workspace using it without the file" -- "$VOXFLOW" render "$TMP/uses-mipview.json" --out "$TMP/x"
contains "$TMP/err" "MipView" "names the missing type"
finish
