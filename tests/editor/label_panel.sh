# The property panel's per-label rows (label_settings_widget.h) with real X
# input (xdotool through x_input.sh, as real_input.sh): open
# workspaces/labels-heart.json (a copy), select the crisp LabelRenderer,
# untick the myocardium's visibility box with a click where the editor
# reports it, export the canvas, save with Ctrl+S and quit. Checks: the saved workspace has the one new entry
# {"label": 7, "visible": false} after the two it had, in the renderer and
# (linked) in its legend, and nowhere else; in the crisp view (the canvas's
# left third) the myocardium's colour is gone, measured as pixels of its hue
# (voxflow_image_compare --count), while the blood it hid shows more; and
# `voxflow render` of the saved workspace draws the editor's picture.
#
# Then a scripted session (played mouse input, ui-click-item) checks that the
# untick is one undoable edit, that Hide all / Show all change every label,
# and that the same rows come back on redo.
source "$(dirname "$0")/lib.sh"
if ! command -v xdotool >/dev/null 2>&1 || ! command -v Xvfb >/dev/null 2>&1; then
  echo "SKIP: xdotool or Xvfb is not installed (scripts/install-deps.sh installs both)"
  exit 77
fi
for type in LabelRenderer LabelLegend VolumeSource; do
  registered "$type" || { echo "SKIP: $type is not registered"; exit 77; }
done
WS="$TMP/labels-heart.json"
cp "$SRC/workspaces/labels-heart.json" "$WS"
# The heart phantom's table (processors/phantoms/heart_labels.cpp) in 0..255.
MYOCARDIUM="128 174 230"
BLOOD="216 30 30"
CRISP_VIEW="--region 0 0 400 400"  # the mosaic's first cell of 1200 x 400
count() { "$COMPARE" --count "$1" $2 $CRISP_VIEW; }

source "$(dirname "$0")/x_input.sh"
untick_label_and_save "$WS" crisp label-visible:crisp.label_settings:7 label-opacity:crisp.label_settings:2

check "the saved workspace hides the myocardium in the renderer and its legend, and changes nothing else" python3 -c '
import json, sys
ws = json.load(open(sys.argv[1]))
props = {p["id"]: p.get("properties", {}) for p in ws["processors"]}
old = [{"label": "body", "visible": False}, {"label": "lung", "opacity": 0.35}]
new = old + [{"label": 7, "visible": False}]
assert props["crisp"]["label_settings"] == new, props["crisp"]["label_settings"]
assert props["key"]["label_settings"] == new, props["key"]["label_settings"]
assert props["surfaces"]["label_settings"] == old, props["surfaces"]["label_settings"]
assert "label_settings" not in props["overlay"], props["overlay"]
' "$WS"

before=$(count "$TMP/before.png" "$MYOCARDIUM")
after=$(count "$TMP/after.png" "$MYOCARDIUM")
blood_before=$(count "$TMP/before.png" "$BLOOD")
blood_after=$(count "$TMP/after.png" "$BLOOD")
echo "myocardium-coloured pixels in the crisp view: $before before, $after after; blood: $blood_before, $blood_after"
check "the myocardium's colour was in the crisp view" test "${before:-0}" -gt 1000
check "the myocardium's colour is gone from the crisp view" test "${after:-1}" -le $((before / 200))
check "the blood it covered shows more" test "${blood_after:-0}" -gt "${blood_before:-0}"
if "$VOXFLOW" render "$WS" --out "$TMP/render" >"$TMP/render.log" 2>&1; then
  check "voxflow render of the saved workspace gives the editor's picture" "$COMPARE" "$TMP/render/canvas.png" "$TMP/after.png"
else
  echo "FAIL: voxflow render of the saved workspace"
  tail -5 "$TMP/render.log"
  failures=$((failures + 1))
fi

# One undoable edit per click; Hide all and Show all change every label.
settings='[{"label": "body", "visible": false}, {"label": "lung", "opacity": 0.35}]'
cat >"$TMP/undo.txt" <<SCRIPT
open $SRC/workspaces/labels-heart.json
select crisp
wait-finished 600
frames 3
ui-click-item label-visible:crisp.label_settings:6
frames 3
expect crisp.label_settings [{"label": "body", "visible": false}, {"label": "lung", "opacity": 0.35}, {"label": 6, "visible": false}]
expect key.label_settings [{"label": "body", "visible": false}, {"label": "lung", "opacity": 0.35}, {"label": 6, "visible": false}]
expect-dirty
undo
expect crisp.label_settings $settings
expect-clean
redo
expect crisp.label_settings [{"label": "body", "visible": false}, {"label": "lung", "opacity": 0.35}, {"label": 6, "visible": false}]
ui-click-item label-visible:crisp.label_settings:6
frames 3
expect crisp.label_settings $settings
ui-click-item label-hide-all:crisp.label_settings
frames 3
expect crisp.label_settings [{"label": "body", "visible": false}, {"label": "lung", "opacity": 0.35, "visible": false}, {"label": 3, "visible": false}, {"label": 4, "visible": false}, {"label": 5, "visible": false}, {"label": 6, "visible": false}, {"label": 7, "visible": false}]
ui-click-item label-show-all:crisp.label_settings
frames 3
expect crisp.label_settings [{"label": "lung", "opacity": 0.35}]
undo
undo
expect crisp.label_settings $settings
expect-clean
quit
SCRIPT
session 0 "a click on a visibility box is one undoable edit; Hide all and Show all change every label" "$TMP/undo.txt"
finish
