# A scripted session builds a rendering network from an empty workspace in
# the real editor window, is refused a wrong connection, sets properties,
# moves the mouse over the canvas (the cross-hair follows, the trackball
# turns the camera), saves, and exports the canvas; the saved workspace then
# renders with `voxflow render` to the same picture (within a tolerance).
source "$(dirname "$0")/lib.sh"

# The renderer: the RayCaster when it is registered, else the slice renderer.
camera=""
if registered RayCaster; then
  renderer=RayCaster
  r=raycaster
  camera=$("$VOXFLOW" processors | python3 -c '
import json, sys
for p in json.load(sys.stdin):
    if p["type"] == "RayCaster":
        print(next((q["id"] for q in p["properties"] if q["type"] == "camera"), ""))')
elif registered SliceRenderer; then
  renderer=SliceRenderer
  r=slice
else
  echo "SKIP: neither RayCaster nor SliceRenderer is registered: nothing turns a volume into an image"
  exit 77
fi
echo "renderer: $renderer${camera:+ (camera property '$camera')}"

{
  echo "expect-processors 0"
  echo "add VolumeSource source 40 40"
  echo "set source.phantom vessels"
  echo "set source.phantom_size 64"
  echo "add $renderer $r 40 160"
  echo "add Canvas canvas 40 400"
  echo "set canvas.size [200,160]"
  echo "connect source.volume $r.volume"
  echo "fail connect source.volume canvas.image   # Volume into an Image inport: refused"
  echo "fail connect $r.image source.volume       # no such inport"
  if registered DepthCrosshair; then
    echo "add DepthCrosshair crosshair 40 280"
    echo "connect $r.image crosshair.image"
    echo "connect crosshair.image canvas.image"
    echo "fail connect canvas.image crosshair.image  # a canvas has no outport"
    echo "set crosshair.thickness 2"
  else
    echo "connect $r.image canvas.image"
  fi
  [ "$renderer" = SliceRenderer ] && echo "set slice.axis coronal"
  echo "expect-status canvas ready"
  if registered DepthCrosshair; then
    echo "remember crosshair.position"
    echo "mouse canvas move 50 120"
    echo "expect-changed crosshair.position"
    echo "expect crosshair.position [0.25, 0.75]"
  fi
  if [ -n "$camera" ]; then
    echo "remember $r.$camera"
    echo "drag canvas 100 80 130 90 left"
    echo "expect-changed $r.$camera"
    echo "wheel canvas 100 80 1"
  fi
  echo "expect-no-errors"
  echo "save $TMP/session.json"
  echo "expect-clean"
  echo "export canvas $TMP/export.png"
  echo "export canvas $TMP/export-big.png 400x320"
  echo "export canvas $TMP/new/folders/export.png   # folders that do not exist yet are made"
  echo "expect canvas.size [200,160]   # the export restored the canvas size"
  echo "expect-clean"
  echo "screenshot $TMP/window.png"
  echo "quit"
} >"$TMP/session.txt"

session 0 "scripted session builds, connects, interacts, saves and exports" "$TMP/session.txt" || { finish; exit 1; }
contains "$TMP/log" "refused as expected: cannot connect source.volume (Volume) to canvas.image (Image)" \
  "the wrong connection was refused with the framework's reason"
check "the workspace was saved" test -s "$TMP/session.json"
check "the export has the canvas size" bash -c "[ \"\$('$COMPARE' --size '$TMP/export.png')\" = '200 160' ]"
check "the large export has the chosen size" bash -c "[ \"\$('$COMPARE' --size '$TMP/export-big.png')\" = '400 320' ]"
check "the export into new folders made them" test -s "$TMP/new/folders/export.png"
check "the window screenshot is 1600x1000" bash -c "[ \"\$('$COMPARE' --size '$TMP/window.png')\" = '1600 1000' ]"

if "$VOXFLOW" render "$TMP/session.json" --out "$TMP/render" >"$TMP/render.log" 2>&1; then
  echo "ok: voxflow render renders the saved workspace"
  check "voxflow render gives the editor's canvas picture" "$COMPARE" "$TMP/render/canvas.png" "$TMP/export.png"
  "$VOXFLOW" render "$TMP/session.json" --size 400x320 --out "$TMP/render-big" >/dev/null 2>&1
  check "... and at the export size too" "$COMPARE" "$TMP/render-big/canvas.png" "$TMP/export-big.png"
else
  echo "FAIL: voxflow render of the saved workspace"
  sed 's/^/  | /' "$TMP/render.log" | tail -20
  failures=$((failures + 1))
fi
finish
