# The mouse and keyboard paths of the real widgets, driven by input played
# into Dear ImGui frame by frame (ui-* script steps): drag from an outport to
# an inport connects, onto a refusing inport changes nothing and logs why,
# dragging a connection off its inport disconnects, Ctrl+Z / Ctrl+Shift+Z
# undo and redo, a node is dragged, a click selects and Delete removes,
# hovering the canvas moves the cross-hair, dragging it turns the camera,
# File > Quit with unsaved changes asks, and Discard quits.
source "$(dirname "$0")/lib.sh"
if registered RayCaster; then renderer=RayCaster; r=raycaster
elif registered SliceRenderer; then renderer=SliceRenderer; r=slice
else
  echo "SKIP: neither RayCaster nor SliceRenderer is registered"
  exit 77
fi
if ! registered DepthCrosshair; then
  echo "SKIP: the DepthCrosshair processor is not registered"
  exit 77
fi
{
  cat <<SCRIPT
add VolumeSource source 40 40
set source.phantom vessels
set source.phantom_size 64
add $renderer $r 40 160
add DepthCrosshair crosshair 40 280
add Canvas canvas 40 400
set canvas.size [256,256]
frames 2
ui-connect source.volume $r.volume
expect-connected source.volume $r.volume
ui-connect $r.image crosshair.image
ui-connect crosshair.image canvas.image
expect-connected crosshair.image canvas.image
ui-connect source.volume canvas.image
expect-not-connected source.volume canvas.image
expect-connected crosshair.image canvas.image
ui-disconnect crosshair.image canvas.image
expect-not-connected crosshair.image canvas.image
ui-key ctrl+z
expect-connected crosshair.image canvas.image
ui-key ctrl+shift+z
expect-not-connected crosshair.image canvas.image
ui-key ctrl+z
expect-connected crosshair.image canvas.image
expect-status canvas ready
frames 2
ui-canvas-move canvas 64 128
expect crosshair.position [0.25, 0.5]
SCRIPT
  if [ "$renderer" = RayCaster ]; then
    echo "remember raycaster.camera"
    echo "ui-canvas-drag canvas 100 100 160 120"
    echo "expect-changed raycaster.camera"
  fi
  cat <<SCRIPT
ui-move $r 200 0
fail expect-position $r 40 160
ui-key ctrl+z
expect-position $r 40 160
ui-select crosshair
ui-key delete
expect-processors 3
ui-key ctrl+z
expect-processors 4
expect-connected crosshair.image canvas.image
ui-click-item menu:File
ui-click-item menu:Quit
expect-processors 4       # still running: unsaved changes, so it asks first
ui-click-item "dialog:Discard changes"
frames 5
quit 9                    # not reached: discarding quits
SCRIPT
} >"$TMP/ui.txt"
session 0 "the widgets do what the mouse and keys ask" "$TMP/ui.txt"
contains "$TMP/log" "error: cannot connect source.volume (Volume) to canvas.image (Image): the data types differ" \
  "the refused drag logged the framework's reason"
finish
