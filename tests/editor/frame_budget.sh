# The editor's frame budget (docs/editor.md, `frame-budget`): a frame's
# evaluation hands back to the window after the budget, and the work goes on
# over the next frames. A ray caster renders in bands: after a camera drag on
# workspaces/dvr.json the full-size picture takes several frames and then
# equals `voxflow render`'s. A VolumeSource reads on a thread: the node shows
# "working" with its progress, the Cancel button stops the read (the previous
# volume stays), and a new choice reads again. Frame times are printed, not
# checked (bench/editor_drag.sh measures them on an idle machine).
source "$(dirname "$0")/lib.sh"

cat >"$TMP/drag.txt" <<SCRIPT
open $SRC/workspaces/dvr.json
expect-no-errors
frame-budget 50
measure-drag canvas 256 256 330 300 20
expect-drag-coarsened
export canvas $TMP/editor.png
save $TMP/after.json
quit
SCRIPT
if session 0 "a camera drag on dvr.json under a 50 ms frame budget" "$TMP/drag.txt"; then
  line="$(grep "drag on 'canvas'" "$TMP/log" | head -1)"
  echo "$line"
  later="$(echo "$line" | sed -n 's/.*finished \([0-9]*\) frame(s) later.*/\1/p')"
  check "the full-size picture after the release took more than one frame (bands)" test "${later:-0}" -gt 1
  check "the CLI renders the saved workspace" "$VOXFLOW" render "$TMP/after.json" --out "$TMP/cli"
  check "the banded picture equals the CLI's" "$COMPARE" "$TMP/editor.png" "$TMP/cli/canvas.png" --max-diff 0
fi

# A 256^3 phantom takes far longer than a frame to make, so the read is
# still under way when the button is clicked.
cat >"$TMP/cancel.txt" <<SCRIPT
open $SRC/workspaces/dvr.json
set canvas.size [64,64]
expect-no-errors
export canvas $TMP/before.png
frame-budget 50
set source.phantom_size 256
select source
frames 2
expect-status source working heart
ui-click-item cancel:source
frames 1
expect-status source error cancelled
export canvas $TMP/kept.png
set source.phantom_size 96
wait-finished
expect-status source ready
expect-status raycaster ready
export canvas $TMP/after.png
save $TMP/after.json
quit
SCRIPT
if session 0 "a read on a thread shows progress and is cancelled by the node's button" "$TMP/cancel.txt"; then
  check "the cancelled read left the previous picture" "$COMPARE" "$TMP/kept.png" "$TMP/before.png" --max-diff 0
  check "the CLI renders the saved workspace" "$VOXFLOW" render "$TMP/after.json" --out "$TMP/cli2"
  check "the picture after the new read equals the CLI's" "$COMPARE" "$TMP/after.png" "$TMP/cli2/canvas.png" --max-diff 0
fi
# Playback holds while a step's picture is still being rendered: at 1000
# steps/s, four frames advance the time by one step per finished picture,
# not by four (a 256 x 256 ray cast of the heart, 8 samples per voxel and no
# skipping, takes many 5 ms frames).
cat >"$TMP/play.txt" <<SCRIPT
add VolumeSource source 40 40
set source.phantom heart
set source.phantom_size 48
add RayCaster raycaster 40 160
set raycaster.skip_empty_space false
set raycaster.sampling_rate 8
add Canvas canvas 40 280
set canvas.size [256,256]
connect source.volume raycaster.volume
connect raycaster.image canvas.image
expect-status canvas ready
frame-budget 5
time 0
speed 1000
play
frames 4
pause
fail expect source.timestep 4
fail expect source.timestep 3
fail expect source.timestep 2
wait-finished
expect-status raycaster ready
SCRIPT
session 0 "playback under a frame budget waits for each step's picture" "$TMP/play.txt"
finish
