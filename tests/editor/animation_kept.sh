# The editor has no timeline yet, but it must not lose a workspace's
# "animation" section: opening does not make the document dirty, and saving
# (after an edit and its undo) writes the section back unchanged.
source "$(dirname "$0")/lib.sh"
WS="$SRC/tests/cli/workspaces/animated-mip.json"
cat >"$TMP/kept.txt" <<SCRIPT
open $WS
expect-clean
set background.color [0.5,0.5,0.5,1]
expect-dirty
undo
expect-clean
save $TMP/saved.json
quit
SCRIPT
session 0 "open, edit, undo and save an animated workspace" "$TMP/kept.txt"
python3 - "$WS" "$TMP/saved.json" <<'PY' || failures=$((failures + 1))
import json, sys
before, after = (json.load(open(p)) for p in sys.argv[1:])
def canonical(a):  # the saved form spells defaults out
    for t in a["tracks"]:
        for k in t["keys"]:
            k.setdefault("interpolation", "linear")
            k.setdefault("easing", "none")
    return a
assert "animation" in after, "the saved workspace has no animation"
assert canonical(before["animation"]) == after["animation"], (before["animation"], after["animation"])
print("ok: the saved workspace has the animation it was opened with")
PY
finish
