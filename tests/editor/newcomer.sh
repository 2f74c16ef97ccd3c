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
set source.phantom vessels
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
save $TMP/modified.json
expect-clean
play
frames 8
pause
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
finish
