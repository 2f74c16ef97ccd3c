# The legend of a motion still says the step the still shows, whatever set
# it: `--set` on the MotionEdges node the legend is linked from (the link's
# source is a property the composite exposes from inside), for fig4 and
# fig1 at several steps. Measured: the legend's panel (made opaque, so the
# picture under it cannot show through) must equal, pixel for pixel, the
# panel of a legend drawn alone with the expected step in its title, and
# differ from the one with the workspace's saved step.
source "$(dirname "$0")/lib.sh"
export PYTHONPATH="$(dirname "$0")${PYTHONPATH:+:$PYTHONPATH}"
OPAQUE='legend.panel_color=[0,0,0,1]'

# legend_alone OUT W H STEP PROPERTIES-JSON: a workspace of a black
# background and the legend with the given properties at STEP.
legend_alone() {
  python3 - "$@" <<'PY'
import json, sys
out, w, h, step, props = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4]), json.loads(sys.argv[5])
props = dict(props, current=step, panel_color=[0, 0, 0, 1])
ws = {"format": "voxflow-workspace", "version": 2,
      "processors": [{"id": "background", "type": "Background", "properties": {"color": [0, 0, 0, 1]}},
                     {"id": "legend", "type": "MotionLegend", "properties": props},
                     {"id": "canvas", "type": "Canvas", "properties": {"size": [w, h]}}],
      "connections": [["background.image", "legend.image"], ["legend.image", "canvas.image"]]}
json.dump(ws, open(out, "w"))
PY
}

# check_step NAME STILL.png EXPECTED.png SAVED.png STEP SAVEDSTEP
check_step() {
  python3 - "$@" <<'PY' || failures=$((failures + 1))
import sys
from png_pixels import read_png
name, still, expected, saved, step, savedstep = sys.argv[1:7]
s, e, o = read_png(still), read_png(expected), read_png(saved)
# The panel: the bounding box of what the lone legend draws, one pixel wider.
lit = [(x, y) for y, row in enumerate(e) for x, p in enumerate(row) if max(p[:3]) > 0]
assert lit, "the lone legend draws nothing"
x0, x1 = max(0, min(x for x, _ in lit) - 1), min(len(e[0]) - 1, max(x for x, _ in lit) + 1)
y0, y1 = max(0, min(y for _, y in lit) - 1), min(len(e) - 1, max(y for _, y in lit) + 1)
def box(img):
    return [img[y][x][:3] for y in range(y0, y1 + 1) for x in range(x0, x1 + 1)]
differs_saved = sum(1 for a, b in zip(box(e), box(o)) if a != b)
assert step == savedstep or differs_saved > 0, "the measure cannot tell the steps apart"
wrong = sum(1 for a, b in zip(box(s), box(e)) if max(abs(p - q) for p, q in zip(a, b)) > 1)
assert wrong == 0, (f"{name} at step {step}: {wrong} of {(x1 - x0 + 1) * (y1 - y0 + 1)} legend pixels differ from "
                    f"a legend saying t = {step}")
print(f"ok: {name} at step {step}: its legend is the one of t = {step} "
      f"({(x1 - x0 + 1) * (y1 - y0 + 1)} pixels; t = {savedstep} would differ in {differs_saved})")
PY
}

# fig4: five MotionEdges slices, the legend linked from slice1.current.
FIG4_LEGEND='{"position": "bottom_right", "title": "heart, t = {t} of 8", "preceding": 2, "succeeding": 1, "thickness": 3.0, "thickness_falloff": 0.7}'
legend_alone "$TMP/fig4-saved.json" 520 346 3 "$FIG4_LEGEND"
expect 0 "render a lone fig4 legend at t = 3" -- "$VOXFLOW" render "$TMP/fig4-saved.json" --out "$TMP/fig4-saved"
for step in 0 5 7; do
  legend_alone "$TMP/fig4-$step.json" 520 346 "$step" "$FIG4_LEGEND"
  expect 0 "render a lone fig4 legend at t = $step" -- "$VOXFLOW" render "$TMP/fig4-$step.json" --out "$TMP/fig4-alone-$step"
  expect 0 "render fig4 with --set slice1.current=$step" -- "$VOXFLOW" render "$SRC/workspaces/fig4-heart-edges.json" \
    --out "$TMP/fig4-still-$step" --set "slice1.current=$step" --set "$OPAQUE"
  check_step fig4-heart-edges "$TMP/fig4-still-$step/canvas.png" "$TMP/fig4-alone-$step/canvas.png" \
    "$TMP/fig4-saved/canvas.png" "$step" 3
done

# The other slices follow slice1 too (links both ways between exposed
# properties): the mosaic at --set slice1.current=5 is the one at the time 5.
expect 0 "render fig4 with --set slice1.current=5 (no legend)" -- "$VOXFLOW" render "$SRC/workspaces/fig4-heart-edges.json" \
  --out "$TMP/fig4-set" --set slice1.current=5 --set legend.enabled=false
expect 0 "render fig4 with every slice at 5 (no legend)" -- "$VOXFLOW" render "$SRC/workspaces/fig4-heart-edges.json" \
  --out "$TMP/fig4-all" --set slice1.current=5 --set slice2.current=5 --set slice3.current=5 --set slice4.current=5 \
  --set slice5.current=5 --set legend.enabled=false
if cmp -s "$TMP/fig4-set/canvas.png" "$TMP/fig4-all/canvas.png"; then
  echo "ok: setting slice1.current moves every linked slice of the mosaic"
else
  echo "FAIL: slice1.current=5 left some linked slices at another step"
  failures=$((failures + 1))
fi

# fig1: the golf ball's MotionEdges node (a ray caster), smaller for speed.
# Two steps each way, so that steps 2 and 4 of the 7 (0..6) have every
# neighbour inside the series: past an end the still's legend also says
# which step it shows there (test_motion_edges.cpp), which a lone legend,
# without a series, cannot.
FIG1_LEGEND='{"position": "bottom_right", "title": "golf ball, current step t = {t}", "preceding": 2, "succeeding": 2}'
legend_alone "$TMP/fig1-saved.json" 256 256 3 "$FIG1_LEGEND"
expect 0 "render a lone fig1 legend at t = 3" -- "$VOXFLOW" render "$TMP/fig1-saved.json" --out "$TMP/fig1-saved"
for step in 2 4; do
  legend_alone "$TMP/fig1-$step.json" 256 256 "$step" "$FIG1_LEGEND"
  expect 0 "render a lone fig1 legend at t = $step" -- "$VOXFLOW" render "$TMP/fig1-$step.json" --out "$TMP/fig1-alone-$step"
  expect 0 "render fig1 (node) with --set motion.current=$step" -- "$VOXFLOW" render \
    "$SRC/workspaces/fig1-motion-edges-node.json" --out "$TMP/fig1-still-$step" --size 256x256 \
    --set "motion.current=$step" --set motion.preceding=2 --set motion.succeeding=2 --set "$OPAQUE"
  check_step fig1-motion-edges-node "$TMP/fig1-still-$step/canvas.png" "$TMP/fig1-alone-$step/canvas.png" \
    "$TMP/fig1-saved/canvas.png" "$step" 3
done
finish
