# Composites in the editor: group a selection into one node (the picture
# stays the same), save it as a processor type, use that type, ungroup it,
# and undo (and, inside, what the composite's ports and properties are bound
# to cannot be removed); a workspace with a missing plugin opens with a placeholder that
# the plugin, loaded later, turns into the real processor.
source "$(dirname "$0")/lib.sh"
cat >"$TMP/group.txt" <<SCRIPT
open $SRC/workspaces/mip.json
set canvas.size [96,96]
export canvas $TMP/flat.png
group raycaster background as view
expect-processors 3
expect-connected source.volume view.volume
expect-connected view.image canvas.image
expect-no-errors
export canvas $TMP/grouped.png
save $TMP/grouped.json
enter view
expect-processors 4              # raycaster, background and the relays in-volume, out-image
fail remove in-volume            # a relay of the composite's inport: the port would point at nothing
fail remove raycaster            # what the composite's inport feeds
fail remove background           # what its outport publishes
fail group raycaster raycaster   # one id twice
expect-processors 4
set background.color [1,0,0,1]
leave
export canvas $TMP/red.png
fail leave                       # already at the top
fail enter source                # only a Composite opens
undo
save-composite view MipView $TMP/MipView.composite.json
add MipView second 300 300
expect-processors 4
undo
expect-processors 3
ungroup view
expect-processors 4
expect-connected source.volume raycaster.volume
expect-connected background.image canvas.image
export canvas $TMP/ungrouped.png
quit
SCRIPT
session 0 "group, save as a type, use it, ungroup" "$TMP/group.txt"
check "grouping keeps the picture" "$COMPARE" "$TMP/flat.png" "$TMP/grouped.png" --max-diff 0
check "ungrouping keeps the picture" "$COMPARE" "$TMP/flat.png" "$TMP/ungrouped.png" --max-diff 0
check "the saved workspace holds the nested network" grep -q '"type": "Composite"' "$TMP/grouped.json"
check "an edit inside the composite changes the picture" bash -c "! '$COMPARE' '$TMP/flat.png' '$TMP/red.png' --max-diff 0"
check "the composite file was written" grep -q '"format": "voxflow-composite"' "$TMP/MipView.composite.json"

# The saved grouped workspace renders from the CLI like the flat one.
check "the grouped workspace renders" "$VOXFLOW" render "$TMP/grouped.json" --out "$TMP/cli" --size 96x96
check "the CLI's picture equals the editor's" "$COMPARE" "$TMP/flat.png" "$TMP/cli/canvas.png" --max-diff 0

# A placeholder for a type whose plugin is not loaded, replaced when it is.
cat >"$TMP/missing.txt" <<SCRIPT
fail open $SRC/tests/cli/workspaces/plugin-invert.json   # reports the missing plugin, loads the rest
expect-status invert not-ready missing: ImageInvert
expect-connected invert.image canvas.image
plugin $PLUGIN
expect-status invert not-ready nothing is connected
expect invert.amount 0.5
expect-connected invert.image canvas.image
quit
SCRIPT
session 0 "a placeholder becomes the real processor when its plugin loads" "$TMP/missing.txt"
finish
