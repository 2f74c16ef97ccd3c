# Undo/redo round trip: every step of building a network (adding, a plugin's
# processor included, connecting, a property edit, moving a node, a property
# link) is undone back to the empty workspace and redone to exactly the
# saved state.
source "$(dirname "$0")/lib.sh"
cat >"$TMP/undo.txt" <<SCRIPT
plugin $PLUGIN
add VolumeSource source 40 40
add ImageInvert invert 40 160
add Canvas canvas 40 280
add Canvas canvas2 260 280
connect invert.image canvas.image
set source.phantom heart
move invert 220 150
link canvas.size canvas2.size both
expect-links 1
save $TMP/full.json
expect-clean
undo                      # the link
expect-links 0
expect-dirty
undo                      # the move
expect invert.amount 1.0
undo                      # the property edit
expect source.phantom "golfball"
undo                      # the connection
expect-not-connected invert.image canvas.image
undo
undo
undo
expect-processors 1
undo
expect-processors 0
fail undo                 # nothing left to undo
redo
redo
redo
redo
expect-processors 4
redo
expect-connected invert.image canvas.image
redo
expect source.phantom "heart"
redo
redo
expect-links 1
expect-clean              # back at the saved state
fail redo
save $TMP/redone.json
undo
set source.phantom vessels   # a new edit after an undo drops the redo branch
fail redo
quit
SCRIPT
session 0 "undo and redo step through every change" "$TMP/undo.txt" || { finish; exit 1; }
check "the redone workspace equals the saved one" cmp "$TMP/full.json" "$TMP/redone.json"
check "the node position was saved in editor data" grep -q '"x": 220' "$TMP/full.json"
finish
