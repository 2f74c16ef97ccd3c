# The issue's promise, played as mouse input only: from an empty workspace
# drag VolumeSource, RayCaster and Canvas from the processor list onto the
# network, connect them by dragging ports, edit the transfer function (add,
# move, delete a key) and the render mode (combo), rotate the view in the
# canvas, save through File > Save as (the chooser's default name), start a
# new workspace and open the saved one again through File > Open.
source "$(dirname "$0")/lib.sh"
if ! registered RayCaster; then
  echo "SKIP: the RayCaster processor is not registered yet"
  exit 77
fi
cat >"$TMP/mouse.txt" <<'SCRIPT'
expect-processors 0
frames 2
ui-drop VolumeSource 40 40
ui-drop RayCaster 40 170
ui-drop Canvas 40 300
expect-processors 3
set volumesource.phantom_size 64      # (keyboard-free but faster: the only non-mouse step)
set canvas.size [256,256]
ui-connect volumesource.volume raycaster.volume
ui-connect raycaster.image canvas.image
expect-status canvas ready
ui-select raycaster
frames 2
remember raycaster.transfer_function
ui-tf-click raycaster.transfer_function 0.5 0.9
expect-changed raycaster.transfer_function
remember raycaster.transfer_function
ui-tf-drag raycaster.transfer_function 0.5 0.9 0.7 0.4
expect-changed raycaster.transfer_function
remember raycaster.transfer_function
ui-tf-click raycaster.transfer_function 0.7 0.4 right
expect-changed raycaster.transfer_function
ui-click-item property:raycaster.mode
ui-click-item "option:Maximum intensity projection"
expect raycaster.mode "mip"
ui-click-item property:raycaster.mode
ui-click-item "option:Direct volume rendering"
expect raycaster.mode "dvr"
frames 2
remember raycaster.camera
ui-canvas-drag canvas 100 100 180 130
expect-changed raycaster.camera
ui-click-item menu:File
ui-click-item "menu:Save as..."
frames 2
ui-click-item dialog:Save
expect-clean
ui-click-item menu:File
ui-click-item menu:New
expect-processors 0
ui-click-item menu:File
ui-click-item menu:Open...
frames 2
ui-click-item file:untitled.json
ui-click-item dialog:Open
expect-processors 3
expect-connected raycaster.image canvas.image
expect raycaster.mode "dvr"
expect-clean
expect-status canvas ready
quit
SCRIPT
session 0 "a DVR pipeline built, edited, turned, saved and reopened with the mouse" "$TMP/mouse.txt"
check "it was saved under the chooser's default name" test -s "$TMP/untitled.json"
finish
