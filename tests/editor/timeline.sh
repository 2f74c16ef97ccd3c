# The timeline: keys set from the current value (undone like any edit),
# scrubbing shows the animation (the value at that time, a changed
# picture), an export in the editor's loop gives the frames `voxflow
# animate` renders for the saved workspace, and a cancelled export stops
# early without leaving a half-written file.
source "$(dirname "$0")/lib.sh"
# The small animated MIP of the CLI tests, without its animation: the
# editor makes it.
python3 - "$SRC/tests/cli/workspaces/animated-mip.json" "$TMP/plain.json" <<'PY'
import json, sys
ws = json.load(open(sys.argv[1]))
del ws["animation"]
json.dump(ws, open(sys.argv[2], "w"), indent=1)
PY
CAM='{"eye": [0, 0, 330], "center": [0, 0, 0], "up": [0, 1, 0], "fov": 30}'
CAM2='{"eye": [330, 0, 0], "center": [0, 0, 0], "up": [0, 1, 0], "fov": 30, "near": 1, "far": 5000}'
cat >"$TMP/keys.txt" <<SCRIPT
open $TMP/plain.json
animation-clock 1 8
set background.color [0,0,0,1]
key background.color 0
set background.color [1,1,1,1]
key background.color 1
expect-keys background.color 2
set raycaster.camera $CAM
key raycaster.camera 0
set raycaster.camera $CAM2
key raycaster.camera 0.5
key raycaster.camera 0.25
expect-keys raycaster.camera 3
undo
expect-keys raycaster.camera 2
move-key raycaster.camera 0.5 0.625
fail move-key raycaster.camera 0.5 0.75
move-key raycaster.camera 0.625 0.5
key background.color 0.375
delete-key background.color 0.375
expect-keys background.color 2
fail delete-key background.color 0.375
fail key nosuch.prop 0
key-style raycaster.camera 0 catmull-rom in-out
fail key-style raycaster.camera 0 cubic
key-style raycaster.camera 0 linear
scrub 0
export canvas $TMP/t0.png
remember background.color
scrub 0.5
expect-changed background.color
expect raycaster.camera $CAM2
export canvas $TMP/t50.png
save $TMP/at-half.json
export-animation $TMP/editor
wait-export
expect-export done 8
expect raycaster.camera $CAM2   # back at the time shown (0.5 s)
fail cancel-export
save $TMP/keyed.json
quit
SCRIPT
if session 0 "keys set, moved, deleted and undone; scrubbed; exported" "$TMP/keys.txt"; then
  check "scrubbing changed the picture" bash -c "! cmp -s '$TMP/t0.png' '$TMP/t50.png'"
  # Half-way from black to white in linear RGB is sRGB 0.735 (half the light).
  check "the colour at 0.5 s is the linear-RGB midpoint" python3 - "$TMP/at-half.json" <<'PY'
import json, sys
ws = json.load(open(sys.argv[1]))
bg = next(p for p in ws["processors"] if p["id"] == "background")
c = bg["properties"]["color"]
mid = 1.055 * 0.5 ** (1 / 2.4) - 0.055
assert all(abs(v - mid) < 1e-3 for v in c[:3]), (c, mid)
print(c, mid)
PY
  check "the saved workspace has the keys" python3 - "$TMP/keyed.json" <<'PY'
import json, sys
a = json.load(open(sys.argv[1]))["animation"]
assert a["duration"] == 1 and a["fps"] == 8, a
keys = {t["target"]: [k["time"] for k in t["keys"]] for t in a["tracks"]}
assert keys == {"background.color": [0, 1], "raycaster.camera": [0, 0.5]}, keys
PY
  "$VOXFLOW" animate "$TMP/keyed.json" --out "$TMP/cli" >"$TMP/animate.log" 2>&1
  check "voxflow animate renders the saved workspace" test -f "$TMP/cli/canvas-00007.png"
  count=$(ls "$TMP/editor" | grep -c '^canvas-0000[0-7]\.png$')
  check "the editor wrote 8 frames" test "$count" -eq 8
  for f in "$TMP"/cli/canvas-*.png; do
    n=$(basename "$f")
    check "$n equals voxflow animate's (within 1/255)" \
      "$COMPARE" "$TMP/editor/$n" "$f" --max-diff 1 --max-fraction 0 --mean 1
  done
fi

# The same with the mouse: the timeline's Key button keys the selected
# processor's property at the time shown, a key dragged along its row moves
# (snapped to frames), a right-click on it deletes it.
cat >"$TMP/mouse.txt" <<SCRIPT
open $TMP/plain.json
animation-clock 1 8
select background
set background.color [0.2,0.4,0.6,1]
scrub 0.5
frames 2
ui-click-item timeline:property
ui-click-item option:color
ui-click-item timeline:key
expect-keys background.color 1
frames 2
ui-drag-item track:background.color -400 0
frames 2
fail delete-key background.color 0.5
undo
expect-keys background.color 1
ui-click-item track:background.color right
ui-click-item menu:catmull-rom
ui-click-item track:background.color right
ui-click-item "menu:ease in-out"
ui-click-item track:background.color right
ui-click-item "menu:Delete key"
expect-keys background.color 0
undo
expect-keys background.color 1
save $TMP/styled.json
open $TMP/keyed.json
animation-clock 1 100
scrub 0
remember raycaster.camera
ui-click-item timeline:play
frames 100
pause-animation
expect-changed raycaster.camera
quit
SCRIPT
session 0 "keys with the mouse: Key button, drag along the row, right-click deletes; Play moves the camera" "$TMP/mouse.txt"

check "the key's menu set catmull-rom and in-out" python3 - "$TMP/styled.json" <<'PY'
import json, sys
k = json.load(open(sys.argv[1]))["animation"]["tracks"][0]["keys"][0]
assert k["interpolation"] == "catmull-rom" and k["easing"] == "in-out", k
PY

# Cancel: a long export stopped after a few frames.
cat >"$TMP/cancel.txt" <<SCRIPT
open $TMP/keyed.json
export-animation $TMP/cancelled fps=40
expect-export running 1
frames 3
cancel-export
expect-export cancelled
frames 2
animation-clock 5 8
ui-click-item timeline:export
frames 2
ui-click-item "dialog:Export animation"
frames 3
expect-export running
ui-click-item "dialog:Cancel export"
expect-export cancelled
quit
SCRIPT
if session 0 "an export cancelled (by the step, and by the dialog's Cancel)" "$TMP/cancel.txt"; then
  written=$(sed -n 's/^export cancelled: \([0-9]*\) of 40.*/\1/p' "$TMP/log" | head -1)
  dialog=$(ls "$TMP/frames" | grep -c '^canvas-.*\.png$')
  check "the dialog's export (to ./frames) stopped early ($dialog of 40 frames)" test "$dialog" -ge 1 -a "$dialog" -lt 40
  pngs=$(ls "$TMP/cancelled" | grep -c '^canvas-.*\.png$')
  check "the cancelled export stopped early ($written of 40 frames)" test -n "$written" -a "$written" -ge 1 -a "$written" -lt 40
  check "its PNGs are the frames it reported ($pngs)" test "$pngs" = "$written"
  check "no half-written file is left" bash -c "! ls -A '$TMP/cancelled' | grep -v '^canvas-[0-9]*\.png$'"
fi

# A video, where ffmpeg is installed: the frames go through the pipe.
if command -v ffmpeg >/dev/null && command -v ffprobe >/dev/null; then
  cat >"$TMP/video.txt" <<SCRIPT
open $TMP/keyed.json
export-animation $TMP/video mp4 frames=0:3 size=33x21
wait-export
expect-export done 4
quit
SCRIPT
  if session 0 "an MP4 export" "$TMP/video.txt"; then
    frames=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames,width,height \
      -of csv=p=0 "$TMP/video/canvas.mp4")
    check "the MP4 has 4 frames of 34x22 ($frames)" test "$frames" = "34,22,4"
  fi
  # An ffmpeg that dies at once: the export fails with a message, the
  # editor lives on, and no partial video is left.
  printf '#!/bin/sh\nexit 3\n' >"$TMP/bad-ffmpeg"
  chmod +x "$TMP/bad-ffmpeg"
  cat >"$TMP/bad.txt" <<SCRIPT
open $TMP/keyed.json
export-animation $TMP/bad webm
wait-export
expect-export failed
quit
SCRIPT
  VOXFLOW_FFMPEG="$TMP/bad-ffmpeg" session 0 "an export whose ffmpeg dies fails cleanly" "$TMP/bad.txt" &&
    check "no partial video is left" bash -c "! ls -A '$TMP/bad' | grep -v '^canvas-[0-9]*\.png$'"
else
  echo "note: no ffmpeg, the video export is not checked"
fi
finish
