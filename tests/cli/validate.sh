# `voxflow validate` accepts good workspaces and lists every problem of bad ones.
source "$(dirname "$0")/lib.sh"
W="$SRC/tests/cli/workspaces"
for ws in "$SRC"/workspaces/*.json; do
  [ -e "$ws" ] || continue
  expect 0 "validate $(basename "$ws")" -- "$VOXFLOW" validate "$ws"
done
expect 0 "validate a plugin workspace" -- "$VOXFLOW" validate "$W/plugin-invert.json" --plugin "$PLUGIN"
expect 1 "plugin workspace without its plugin" -- "$VOXFLOW" validate "$W/plugin-invert.json"
contains "$TMP/err" "unknown processor type 'ImageInvert'" "names the unknown type"
contains "$TMP/err" "plugin 'example'" "says which plugin is missing"
expect 1 "broken workspace" -- "$VOXFLOW" validate "$W/broken.json" --plugin "$PLUGIN"
contains "$TMP/err" "unknown processor type 'VolumeWarper'" "unknown type"
contains "$TMP/err" "would close a cycle" "cycle"
contains "$TMP/err" "the data types differ" "type mismatch"
contains "$TMP/err" "(processor 'canvas', property 'size')" "out-of-range value, with where"
contains "$TMP/err" "4 problems" "counts every problem"
expect 1 "not JSON" -- "$VOXFLOW" validate "$W/not-json.json"
contains "$TMP/err" "line 2" "syntax error has a line"
expect 1 "missing file" -- "$VOXFLOW" validate "$W/does-not-exist.json"
finish
