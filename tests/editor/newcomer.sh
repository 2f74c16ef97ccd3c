# What a newcomer meets, scripted (issue 22), one session per concern:
#  - choosing a file selects the source that reads it, logged; a raw
#    source stays raw; properties that do not apply are not shown;
#  - every shortcut the README, docs/editor.md and the menus show is bound,
#    and Ctrl+G groups;
#  - no property label is cut at the default panel width (a screenshot of
#    the panel is kept for the README: VOXFLOW_EDITOR_SCREENSHOT=FILE);
#  - the status line and the progress bar never move the widgets below;
#  - the splitters resize the regions, saved in the workspace and reopened;
#  - a time-step slider spans the steps there are;
#  - a new composite exposes its members' properties, its relays lie apart
#    inside, opening, leaving and ungrouping are logged;
#  - "unsaved changes" means "differs from the file": Play does not set it,
#    a cross-hair hover that moved a saved value does;
#  - the font has every glyph of the processors' texts;
#  - a node dropped on a wire goes into it.
source "$(dirname "$0")/lib.sh"
for type in RayCaster Background Canvas TimeStepSelector SliceRenderer DepthCrosshair MotionLegend; do
  registered "$type" || { echo "SKIP: $type is not registered"; exit 77; }
done

# --- choosing a file, visibility ---
printf 'x' >"$TMP/volume.raw"
cat >"$TMP/file.txt" <<SCRIPT
add VolumeSource source 40 40
frames 2
expect-shown source.phantom
expect-shown source.file
expect-not-shown source.raw_dimensions
expect-not-shown source.dicom_series
choose source.file $SRC/workspaces/dvr.json
expect source.source "file"
frames 2
expect-not-shown source.phantom
expect-not-shown source.phantom_size
expect-not-shown source.raw_voxel_type
expect-shown source.dicom_series
expect-shown source.placement
set source.source raw
choose source.file $TMP/volume.raw
expect source.source "raw"
frames 2
expect-shown source.raw_dimensions
expect-not-shown source.dicom_series
quit
SCRIPT
session 0 "a chosen file selects its reader; only what applies is shown" "$TMP/file.txt"
contains "$TMP/log" "source.file: chose $SRC/workspaces/dvr.json; source is now 'File'" "the choice and the source it selected are logged"

# --- shortcuts ---
{
  # Every key combination the README and docs/editor.md show.
  grep -ohE '\b(Ctrl\+(Shift\+)?[A-Z]|F12)\b' "$SRC/README.md" "$SRC/docs/editor.md" | sort -u | sed 's/^/expect-shortcut /'
  cat <<SCRIPT
expect-shortcut Del
add VolumeSource a 40 40
add RayCaster b 40 160
connect a.volume b.volume
ui-select a
ui-select b ctrl
ui-key ctrl+g
expect-processors 1
quit
SCRIPT
} >"$TMP/keys.txt"
check "the README and docs show shortcuts" grep -q "expect-shortcut Ctrl+G" "$TMP/keys.txt"
session 0 "every shortcut shown is bound; Ctrl+G groups" "$TMP/keys.txt"

# --- labels, status, layout ---
shot="${VOXFLOW_EDITOR_SCREENSHOT:-$TMP/panel.png}"
cat >"$TMP/panel.txt" <<SCRIPT
add VolumeSource source 40 40
set source.phantom vessels
set source.phantom_size 48
add RayCaster raycaster 40 160
add Background background 40 280
add Canvas canvas 40 400
set canvas.size [160,160]
connect source.volume raycaster.volume
connect raycaster.image background.image
connect background.image canvas.image
select raycaster
frames 3
expect-labels-whole
screenshot $shot
select source
frames 2
remember-item property:source.phantom
frame-budget 20
set source.phantom heart
set source.phantom_size 256
frames 2
expect-status source working heart
expect-item-unmoved property:source.phantom
cancel source
frame-budget none
ui-drag-item splitter:properties -120 0
expect-layout properties 510 4
layout bottom 240
save $TMP/layout.json
new
open $TMP/layout.json
expect-layout properties 510 4
expect-layout bottom 240
expect-clean
quit
SCRIPT
session 0 "labels whole at the default width; status fixed; splitters saved" "$TMP/panel.txt"
check "the layout is the workspace's editor data" python3 -c '
import json, sys
l = json.load(open(sys.argv[1]))["editor"]["layout"]
assert abs(l["properties"] - 510) <= 4 and l["bottom"] == 240, l' "$TMP/layout.json"

# --- a time-step slider spans the steps there are ---
cat >"$TMP/slider.txt" <<SCRIPT
add VolumeSource source 40 40
set source.phantom_size 16
add TimeStepSelector select 40 160
add SliceRenderer slice 40 280
add Canvas canvas 40 400
set canvas.size [32,32]
connect source.sequence select.sequence
connect select.volume slice.volume
connect slice.image canvas.image
evaluate
select select
frames 3
ui-drag-item property:select.current 120 0
expect-range select.current 0 6
quit
SCRIPT
session 0 "the time-step slider spans the sequence's steps" "$TMP/slider.txt"

# --- composites ---
cat >"$TMP/composite.txt" <<SCRIPT
add VolumeSource source 40 40
set source.phantom_size 16
add RayCaster raycaster 40 160
add Background background 40 280
add Canvas canvas 40 400
set canvas.size [32,32]
connect source.volume raycaster.volume
connect raycaster.image background.image
connect background.image canvas.image
group raycaster background as inner
set inner.mode mip
expect inner.mode "mip"
enter inner
frames 2
expect-apart in-volume out-image
expect-apart in-volume raycaster
leave
ungroup inner
expect raycaster.mode "mip"
quit
SCRIPT
session 0 "a composite exposes its members' properties; relays apart; logged" "$TMP/composite.txt"
contains "$TMP/log" "opened composite inner" "opening a composite is logged"
contains "$TMP/log" "left composite inner" "leaving it is logged"
contains "$TMP/log" "ungrouped inner into" "ungrouping is logged"

# --- modified means "differs from the file" ---
cat >"$TMP/modified.txt" <<SCRIPT
add VolumeSource source 40 40
set source.phantom heart
set source.phantom_size 32
add RayCaster raycaster 40 160
add DepthCrosshair crosshair 40 280
add Canvas canvas 40 400
set canvas.size [96,96]
connect source.volume raycaster.volume
connect raycaster.image crosshair.image
connect crosshair.image canvas.image
add TimeStepSelector select 300 40
connect source.sequence select.sequence
# The heart's steps: Play has steps to go through (the vessels have one).
evaluate
save $TMP/modified.json
expect-clean
remember select.current
speed 1000
play
frames 8
pause
expect-changed select.current
expect-clean
frames 2
ui-canvas-move canvas 30 60
frames 2
expect-dirty
quit
SCRIPT
session 0 "Play leaves the workspace clean; a cross-hair hover marks it" "$TMP/modified.txt"

# --- glyphs, insert on a wire ---
cat >"$TMP/wire.txt" <<SCRIPT
add VolumeSource source 40 40
set source.phantom_size 16
add RayCaster raycaster 40 160
add Canvas canvas 40 420
add MotionLegend legend 300 40
set canvas.size [32,32]
connect source.volume raycaster.volume
connect raycaster.image canvas.image
expect-glyphs
frames 2
ui-drop-on-wire Background raycaster.image canvas.image
frames 2
expect-connected raycaster.image background.image
expect-connected background.image canvas.image
expect-not-connected raycaster.image canvas.image
quit
SCRIPT
session 0 "the font has the texts' glyphs; a node dropped on a wire goes into it" "$TMP/wire.txt"
contains "$TMP/log" "inserted background into raycaster.image -> canvas.image" "the insertion is logged"
# --- Fit keeps node text readable (at least 11 px) ---
{
  echo "new"
  for i in $(seq 0 23); do echo "add Background n$i $(( (i % 6) * 700 )) $(( (i / 6) * 600 ))"; done
  cat <<SCRIPT
frames 2
ui-click-item network
ui-key f
frames 2
expect-node-text 11
quit
SCRIPT
} >"$TMP/fit.txt"
session 0 "Fit on a large network keeps the node text at least 11 px" "$TMP/fit.txt"
contains "$TMP/log" "node text" "the node text size is logged"

# --- the canvas lies beside the network, never over it ---
cat >"$TMP/beside.txt" <<SCRIPT
add VolumeSource source 40 40
set source.phantom_size 16
add RayCaster raycaster 40 160
add Canvas canvas 40 280
set canvas.size [256,256]
connect source.volume raycaster.volume
connect raycaster.image canvas.image
frames 3
expect-disjoint canvas:canvas region:network
expect-disjoint canvas:canvas region:processors
expect-disjoint canvas:canvas region:properties
expect-disjoint canvas:canvas region:bottom
quit
SCRIPT
session 0 "the canvas lies in a region of its own, over no other" "$TMP/beside.txt"

# --- the picker chooses a folder (a DICOM series) ---
if [ -f "$SRC/data-cache/dicom/brain_001.dcm" ]; then
  cat >"$TMP/folder.txt" <<SCRIPT
add VolumeSource source 40 40
set source.file $SRC/data-cache
select source
frames 2
ui-click-item pick:source.file
ui-click-item file:dicom double
ui-click-item dialog:Choose
frames 2
expect source.source "file"
expect-status source ready
quit
SCRIPT
  session 0 "the file picker chooses a folder: the DICOM series is read" "$TMP/folder.txt"
  contains "$TMP/log" "source.file: chose $SRC/data-cache/dicom; source is now 'File'" "the folder choice is logged"
else
  echo "SKIP (part): no DICOM folder at $SRC/data-cache/dicom (scripts/fetch-data.sh fetches it)"
fi

# --- the automatic threshold on the histogram; a region of interest drawn on the canvas ---
cat >"$TMP/threshold.txt" <<SCRIPT
add VolumeSource source 40 40
set source.phantom heart
set source.phantom_size 32
add SliceRenderer slice 40 160
set slice.opacity auto
add Canvas canvas 40 280
set canvas.size [128,128]
connect source.volume slice.volume
connect slice.image canvas.image
select slice
frames 3
expect-tf-mark slice.transfer_function 0.05 0.95
export canvas $TMP/whole.png
drag canvas 10 10 60 100 left ctrl
frames 3
expect slice.opacity_roi_min [0.078125, 0.21875, 0]
expect slice.opacity_roi_max [0.46875, 0.921875, 1]
expect-tf-mark slice.transfer_function 0.0 1.0
export canvas $TMP/region.png
quit
SCRIPT
session 0 "the threshold is marked on the histogram; Ctrl+drag on the canvas draws the region of interest" "$TMP/threshold.txt"
contains "$TMP/log" "threshold (Otsu)" "the whole series' threshold is marked"
contains "$TMP/log" "threshold (Otsu, region)" "the region's threshold is marked"
check "the region is outlined on the slice where it was drawn (x 10..60, y 10..100)" python3 -c '
import sys, zlib, struct
def rgba(path):
    data = open(path, "rb").read()
    w, h, depth, kind = struct.unpack(">IIBB", data[16:26])
    assert depth == 8 and kind in (2, 6), (depth, kind)
    n = 4 if kind == 6 else 3
    idat, pos = b"", 8
    while pos < len(data):
        size = struct.unpack(">I", data[pos:pos + 4])[0]
        if data[pos + 4:pos + 8] == b"IDAT": idat += data[pos + 8:pos + 8 + size]
        pos += 12 + size
    raw, rows, prev, i = zlib.decompress(idat), [], bytearray(w * n), 0
    for _ in range(h):
        f, line = raw[i], bytearray(raw[i + 1:i + 1 + w * n]); i += 1 + w * n
        for x in range(len(line)):
            a = line[x - n] if x >= n else 0
            b = prev[x]
            c = prev[x - n] if x >= n else 0
            p = a + b - c
            pred = [0, a, b, (a + b) // 2, a if abs(p - a) <= min(abs(p - b), abs(p - c)) else (b if abs(p - b) <= abs(p - c) else c)][f]
            line[x] = (line[x] + pred) & 255
        rows.append(line); prev = line
    return lambda x, y: tuple(rows[y][x * n:x * n + 3])
orange = lambda px: abs(px[0] - 255) <= 3 and abs(px[1] - 171) <= 3 and abs(px[2] - 61) <= 3
region, whole = rgba(sys.argv[2]), rgba(sys.argv[1])
edge = [(x, 10) for x in range(12, 59)] + [(x, 100) for x in range(12, 59)] + [(10, y) for y in range(12, 99)] + [(60, y) for y in range(12, 99)]
on = sum(orange(region(x, y)) for x, y in edge)
inside = sum(orange(region(x, y)) for x in range(20, 50) for y in range(20, 90))
before = sum(orange(whole(x, y)) for x, y in edge)
print(on, "of", len(edge), "edge pixels orange;", inside, "inside;", before, "before the region was drawn")
assert on == len(edge) and inside == 0 and before == 0
' "$TMP/whole.png" "$TMP/region.png"
finish
