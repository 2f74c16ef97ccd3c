# The newcomer's path with real X input (xdotool, not --script): drag
# VolumeSource, RayCaster, Background and Canvas from the processor list
# into the network, wire them by dragging port to port, export the canvas
# (the phantom), select the source and type the DICOM folder into its file
# field, export again (the scan), save with Ctrl+S through the Save dialog,
# quit with Ctrl+Q, and reopen the saved workspace. Checks: choosing the
# file selected the file source and hid the phantom's and the raw reader's
# properties; the scan's picture is not the phantom's; it is what `voxflow
# render` makes of the saved workspace; the saved workspace reads the file
# (source "file", the path relative to the workspace) with the three
# connections; the reopened workspace shows the same picture. Then, in a
# new session, the file picker chooses the series' folder ("Choose this
# folder") and the source reads it.
#
# Where to point comes from --ui-map (ui_map.h), as a user looks before
# clicking. Skipped, saying why, without xdotool or the DICOM folder
# (scripts/fetch-data.sh fetches it into data-cache/dicom).
source "$(dirname "$0")/lib.sh"
DICOM="$SRC/data-cache/dicom"
if ! command -v xdotool >/dev/null 2>&1 || ! command -v Xvfb >/dev/null 2>&1; then
  echo "SKIP: xdotool or Xvfb is not installed (scripts/install-deps.sh installs both)"
  exit 77
fi
if [ ! -f "$DICOM/brain_001.dcm" ]; then
  echo "SKIP: no DICOM folder at $DICOM (scripts/fetch-data.sh fetches it)"
  exit 77
fi
for type in VolumeSource RayCaster Background Canvas; do
  registered "$type" || { echo "SKIP: $type is not registered"; exit 77; }
done

source "$(dirname "$0")/x_input.sh"
start_x_server

(cd "$TMP" && exec "$EDITOR" --ui-map "$MAP") >"$TMP/log" 2>&1 &
editor_pid=$!
WIN=$(window)
wait_for "'processor:VolumeSource' in m['targets'] and 'network' in m['targets']" 60 || { cat "$TMP/log" | tail; finish; }

# The four nodes, dropped in a column of the network view.
read -r nx0 ny0 nx1 ny1 <<<"$(map "' '.join(str(int(v)) for v in m['targets']['network'])")"
y=$((ny0 + 40))
for type in VolumeSource RayCaster Background Canvas; do
  read -r px py <<<"$(centre "processor:$type")"
  drag "$px" "$py" $((nx0 + 160)) "$y"
  y=$((y + 130))
done
wait_for "sorted(m['nodes']) == ['background', 'canvas', 'raycaster', 'volumesource']" || { tail "$TMP/log"; finish; }
for wire in "volumesource.volume raycaster.volume" "raycaster.image background.image" "background.image canvas.image"; do
  set -- $wire
  read -r ax ay <<<"$(point outports "$1")"
  read -r bx by <<<"$(point inports "$2")"
  drag "$ax" "$ay" "$bx" "$by"
done
contains "$TMP/log" "connected background.image -> canvas.image" "the wires were drawn port to port"
wait_for "m['status'].get('canvas') == 'ready' and 'canvas-export:canvas' in m['targets']" 60

export_canvas phantom.png
check "the phantom's picture was exported" test -s "$TMP/phantom.png"

# Select the source and type the DICOM folder into its file field.
read -r x y <<<"$(point nodes volumesource)"
click "$x" "$y"
wait_for "m['selected'] == 'volumesource' and 'field:volumesource.file' in m['targets']"
check "the phantom's properties are shown for a phantom source" \
  test "$(map "'property:volumesource.phantom' in m['targets']")" = True
read -r x y <<<"$(centre field:volumesource.file)"
click "$x" "$y"
keys ctrl+a
type_text "$DICOM"
keys Return
for _ in $(seq 50); do grep -q "source is now" "$TMP/log" && break; sleep 0.1; done
wait_for "m['status'].get('volumesource') == 'ready' and m['status'].get('canvas') == 'ready'" 60
contains "$TMP/log" "volumesource.file: chose $DICOM; source is now 'File'" "choosing the file selected the file source (logged)"
check "the phantom's properties are hidden for a file source" \
  test "$(map "[k for k in m['targets'] if k.startswith('property:volumesource.') and k.split('.')[-1] in ('phantom', 'phantom_size', 'raw_dimensions', 'raw_voxel_type', 'raw_spacing', 'raw_big_endian', 'raw_header_offset', 'raw_timesteps')]")" = "[]"
check "the DICOM series property is shown for a file source" \
  test "$(map "'property:volumesource.dicom_series' in m['targets']")" = True
sleep 0.5
export_canvas scan.png
check "the scan's picture was exported" test -s "$TMP/scan.png"
if "$COMPARE" "$TMP/scan.png" "$TMP/phantom.png" >"$TMP/differ.txt" 2>&1; then
  echo "FAIL: the canvas still shows the phantom after the file was chosen"
  cat "$TMP/differ.txt"
  failures=$((failures + 1))
else
  echo "ok: the canvas shows the scan, not the phantom ($(tail -1 "$TMP/differ.txt"))"
fi

# Save with Ctrl+S: the Save dialog, a typed name, Enter; quit with Ctrl+Q.
keys ctrl+s
wait_for "'dialog:name' in m['targets']" && {
  read -r x y <<<"$(centre dialog:name)"
  click "$x" "$y"
  keys ctrl+a
  type_text newcomer.json
  keys Return
}
wait_for "m['path'].endswith('newcomer.json') and not m['dirty']"
keys ctrl+q
for _ in $(seq 50); do kill -0 "$editor_pid" 2>/dev/null || break; sleep 0.1; done
check "Ctrl+Q quit the saved workspace without asking" bash -c "! kill -0 $editor_pid 2>/dev/null"
editor_pid=""

check "the saved workspace reads the DICOM folder with three connections" python3 -c '
import json, os, sys
ws = json.load(open(sys.argv[1]))
src = next(p for p in ws["processors"] if p["type"] == "VolumeSource")
props = src.get("properties", {})
assert props.get("source") == "file", props
assert not os.path.isabs(props["file"]), props["file"]
assert os.path.samefile(os.path.join(os.path.dirname(sys.argv[1]), props["file"]), sys.argv[2]), props["file"]
assert len(ws["connections"]) == 3, ws["connections"]
' "$TMP/newcomer.json" "$DICOM"
if "$VOXFLOW" render "$TMP/newcomer.json" --out "$TMP/render" >"$TMP/render.log" 2>&1; then
  check "voxflow render of the saved workspace gives the editor's picture of the scan" \
    "$COMPARE" "$TMP/render/canvas.png" "$TMP/scan.png"
else
  echo "FAIL: voxflow render of the saved workspace"
  tail -5 "$TMP/render.log"
  failures=$((failures + 1))
fi

# Reopen it: the same picture, the file source kept.
cat >"$TMP/reopen.txt" <<SCRIPT
expect volumesource.source "file"
expect-no-errors
export canvas $TMP/reopened.png
expect-clean
SCRIPT
(cd "$TMP" && "$EDITOR" "$TMP/newcomer.json" --script "$TMP/reopen.txt") >"$TMP/reopen.log" 2>&1
check "the reopened workspace loads without problems" test $? -eq 0
check "the reopened workspace shows the scan's picture" "$COMPARE" "$TMP/reopened.png" "$TMP/scan.png"
# The picker chooses a folder: a second session, a VolumeSource dragged in,
# its file's "..." clicked, the series' folder (a link to it beside the
# editor's start folder) double-clicked open and "Choose this folder".
ln -s "$DICOM" "$TMP/series"
rm -f "$MAP"
(cd "$TMP" && exec "$EDITOR" --ui-map "$MAP") >"$TMP/log" 2>&1 &
editor_pid=$!
WIN=$(window)
if wait_for "'processor:VolumeSource' in m['targets'] and 'network' in m['targets']" 60; then
  read -r nx0 ny0 nx1 ny1 <<<"$(map "' '.join(str(int(v)) for v in m['targets']['network'])")"
  read -r px py <<<"$(centre processor:VolumeSource)"
  drag "$px" "$py" $((nx0 + 160)) $((ny0 + 40))
  wait_for "'volumesource' in m['nodes']" && { read -r x y <<<"$(point nodes volumesource)"; click "$x" "$y"; }
  wait_for "'pick:volumesource.file' in m['targets']" && { read -r x y <<<"$(centre pick:volumesource.file)"; click "$x" "$y"; }
  wait_for "'file:series' in m['targets']" && {
    read -r x y <<<"$(centre file:series)"
    move "$x" "$y"
    xdotool click --repeat 2 --delay 120 1
    sleep 0.3
  }
  wait_for "'dialog:Choose' in m['targets'] and 'file:brain_001.dcm' in m['targets']" && {
    read -r x y <<<"$(centre dialog:Choose)"
    click "$x" "$y"
  }
  wait_for "m['status'].get('volumesource') == 'ready'" 60
  contains "$TMP/log" "volumesource.file: chose $TMP/series; source is now 'File'" "the picker chose the series' folder (logged)"
  keys ctrl+q
  sleep 0.5
  wait_for "'dialog:Discard changes' in m['targets']" && { read -r x y <<<"$(centre 'dialog:Discard changes')"; click "$x" "$y"; }
  for _ in $(seq 50); do kill -0 "$editor_pid" 2>/dev/null || break; sleep 0.1; done
fi
editor_pid=""
finish
