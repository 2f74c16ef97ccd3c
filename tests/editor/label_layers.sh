# The label list of a label map of several layers (overlapping segments)
# with real X input (xdotool through x_input.sh, as label_panel.sh): open
# workspaces/labels-heart-infarct.json (a copy; layer 0 the heart phantom's
# tissues, layer 1 an infarct, value 1 in both: the body and the infarct),
# select the crisp LabelRenderer, untick the infarct's visibility box (the
# row of value 1 in layer 1) with a click where the editor reports it, export
# the canvas, save with Ctrl+S and quit. Checks: the saved workspace has the
# one new entry {"label": 1, "layer": 1, "visible": false} after the four it
# had, in the renderer and (linked) in its legend and mesh, and not in the
# slice overlay; the body (value 1 in layer 0) is still hidden by its own
# entry and nothing else changed; the infarct's colour (its legend swatch)
# is gone from the crisp view while the overlay still outlines it; and
# `voxflow render` of the saved workspace draws the editor's picture.
source "$(dirname "$0")/lib.sh"
if ! command -v xdotool >/dev/null 2>&1 || ! command -v Xvfb >/dev/null 2>&1; then
  echo "SKIP: xdotool or Xvfb is not installed (scripts/install-deps.sh installs both)"
  exit 77
fi
for type in LabelRenderer LabelLegend VolumeSource; do
  registered "$type" || { echo "SKIP: $type is not registered"; exit 77; }
done
WS="$TMP/labels-heart-infarct.json"
cp "$SRC/workspaces/labels-heart-infarct.json" "$WS"
# The infarct's colour (processors/phantoms/heart_labels.cpp) in 0..255.
INFARCT="250 217 26"
CRISP_VIEW="--region 0 0 400 400"     # the mosaic's first cell of 1200 x 400
OVERLAY_VIEW="--region 808 0 1200 400"  # its third
count() { "$COMPARE" --count "$1" $INFARCT $2; }

source "$(dirname "$0")/x_input.sh"
untick_label_and_save "$WS" crisp label-visible:crisp.label_settings:1@1 label-visible:crisp.label_settings:1

check "the saved workspace hides the infarct by its layer in the renderer, legend and mesh, and changes nothing else" python3 -c '
import json, sys
ws = json.load(open(sys.argv[1]))
props = {p["id"]: p.get("properties", {}) for p in ws["processors"]}
old = [{"label": "body", "visible": False}, {"label": "lung", "visible": False}, {"label": "liver", "visible": False},
       {"label": "myocardium", "opacity": 0.4}]
new = old + [{"label": 1, "layer": 1, "visible": False}]
for p in ("crisp", "key", "surfaces"):
    assert props[p]["label_settings"] == new, (p, props[p]["label_settings"])
assert props["overlay"]["label_settings"] == old[:3], props["overlay"]["label_settings"]
' "$WS"

before=$(count "$TMP/before.png" "$CRISP_VIEW")
after=$(count "$TMP/after.png" "$CRISP_VIEW")
outline_before=$(count "$TMP/before.png" "$OVERLAY_VIEW")
outline_after=$(count "$TMP/after.png" "$OVERLAY_VIEW")
echo "infarct-coloured pixels in the crisp view: $before before, $after after; in the overlay: $outline_before, $outline_after"
check "the infarct's colour was in the crisp view" test "${before:-0}" -gt 50
check "the infarct's colour is gone from the crisp view" test "${after:-1}" -le $((before / 20))
check "the overlay, not linked, still outlines the infarct" test "${outline_after:-0}" -gt 50
if "$VOXFLOW" render "$WS" --out "$TMP/render" >"$TMP/render.log" 2>&1; then
  check "voxflow render of the saved workspace gives the editor's picture" "$COMPARE" "$TMP/render/canvas.png" "$TMP/after.png"
else
  echo "FAIL: voxflow render of the saved workspace"
  tail -5 "$TMP/render.log"
  failures=$((failures + 1))
fi
finish
