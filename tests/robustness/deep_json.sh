# Class 2: deeply nested JSON is refused at parse time with the file and the
# place, not a stack overflow: a 0.6 MB workspace whose "editor" object nests
# 100,000 levels, a million nested arrays, and a --set value nested as deep.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

python3 - "$TMP" <<'PY'
import sys
tmp = sys.argv[1]
deep = '{"a":' * 100000 + '1' + '}' * 100000
open(f"{tmp}/deep-editor.json", "w").write(
    '{"format": "voxflow-workspace", "version": 1,\n "processors": [{"id": "source", "type": "VolumeSource", '
    '"editor": ' + deep + '}]}\n')
open(f"{tmp}/deep-arrays.json", "w").write('[' * 1000000 + ']' * 1000000)
open(f"{tmp}/deep-set.txt", "w").write('[' * 60000 + ']' * 60000)
PY

refused 1 300 30 "validate: 'editor' nested 100,000 levels" -- "$VOXFLOW" validate "$TMP/deep-editor.json"
contains "$TMP/err" "deep-editor.json:line 2" "names the file and the line"
contains "$TMP/err" "nest deeper than" "says the nesting is too deep"

refused 1 300 30 "render: 'editor' nested 100,000 levels" -- "$VOXFLOW" render "$TMP/deep-editor.json" --out "$TMP/out"
contains "$TMP/err" "nest deeper than" "render says why too"

refused 1 300 30 "validate: a million nested arrays" -- "$VOXFLOW" validate "$TMP/deep-arrays.json"
contains "$TMP/err" "deep-arrays.json:line 1, column 513" "names where the limit is passed"

refused 2 300 30 "render --set with a value nested 60,000 levels" -- \
  "$VOXFLOW" render "$SRC/workspaces/mip.json" --out "$TMP/out" --set "canvas.size=$(cat "$TMP/deep-set.txt")"
contains "$TMP/err" "--set canvas.size=" "names the --set"
finish
