# Interaction coarseness: a camera drag on a slow canvas (workspaces/dvr.json,
# a shaded DVR frame) renders coarser images while the button is held and the
# full picture after the release, and that picture equals what `voxflow
# render` makes of the workspace saved after the drag; a cheap drag (the
# same camera drag on a 32 x 32 canvas, a few milliseconds a frame, so that
# a loaded machine does not coarsen it either) is never coarsened. The frame rate is printed, not
# checked (scripts/bench.sh measures it on an idle machine).
source "$(dirname "$0")/lib.sh"

cat >"$TMP/dvr.txt" <<SCRIPT
open $SRC/workspaces/dvr.json
expect-no-errors
measure-drag canvas 256 256 330 300 20
expect-drag-coarsened
export canvas $TMP/editor.png
save $TMP/after.json
quit
SCRIPT
if session 0 "a camera drag on dvr.json" "$TMP/dvr.txt"; then
  contains "$TMP/log" "drag on 'canvas':" "the drag's frames and rate are printed"
  grep "drag on 'canvas'" "$TMP/log" | head -1
  check "the drag moved the camera" bash -c "! grep -q '\"eye\": \[0, 160, 700\]' '$TMP/after.json'"
  check "the CLI renders the saved workspace" "$VOXFLOW" render "$TMP/after.json" --out "$TMP/cli"
  check "after the release the editor's picture equals the CLI's" "$COMPARE" "$TMP/editor.png" "$TMP/cli/canvas.png" --max-diff 0
fi

cat >"$TMP/small.txt" <<SCRIPT
open $SRC/workspaces/dvr.json
set canvas.size [32,32]
expect-no-errors
measure-drag canvas 16 16 23 20 10
expect-drag-full-size
quit
SCRIPT
session 0 "a cheap drag (a 32 x 32 canvas) stays at full size" "$TMP/small.txt"
finish
