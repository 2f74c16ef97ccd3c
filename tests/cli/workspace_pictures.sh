# Every workspace in workspaces/ renders the pictures it rendered before the
# processors became modules (issue 19): workspace_pictures/<workspace>/ holds
# what commit a43d58c (the last before the change; the two cine workspaces, added beside it, by the issue-21 branch before the merge) rendered at 128x128 on
# Mesa llvmpipe (workspace_pictures/make_pictures.sh); the two DICOM MR
# workspaces by the issue-20 branch before the merge (its mean slice gap
# moves their slices by up to 0.19 of a slice); multichannel-spheres by the
# commit that lit it from a packed gradient (issue 23). Identical on the machine that
# made them; compare_pictures.py allows 1 of 255 per channel so that another
# CPU's llvmpipe code generation cannot fail the check, and prints how many
# pixels differ at all. A workspace whose real data is not fetched is
# skipped, and says so.
source "$(dirname "$0")/lib.sh"
# The pictures are the normal build's to compare; the sanitizer run renders
# through the same code in cli.render already (and would take minutes here).
if [ "${VOXFLOW_SANITIZED:-0}" = 1 ]; then echo "skip: pictures are compared in the normal build"; exit 0; fi
REF="$SRC/tests/cli/workspace_pictures"
export XDG_DATA_HOME="$TMP/xdg"
unset VOXFLOW_PLUGIN_PATH
checked=0
for ws in "$SRC"/workspaces/*.json; do
  name=$(basename "$ws" .json)
  if [ ! -d "$REF/$name" ]; then
    echo "FAIL: $name has no reference pictures (run tests/cli/workspace_pictures/make_pictures.sh with the previous commit's voxflow)"
    failures=$((failures + 1))
    continue
  fi
  missing=""
  for f in $(grep -o '"[^"]*data-cache/[^"]*"' "$ws" | tr -d '"'); do
    [ -e "$SRC/workspaces/$f" ] || missing="$f"
  done
  if [ -n "$missing" ]; then
    echo "skip: $name needs $missing (scripts/fetch-data.sh)"
    continue
  fi
  expect 0 "render $name" -- "$VOXFLOW" render "$ws" --size 128x128 --out "$TMP/$name"
  for ref in "$REF/$name"/*.png; do
    got="$TMP/$name/$(basename "$ref")"
    if python3 "$SRC/tests/cli/compare_pictures.py" "$ref" "$got"; then
      echo "ok: $name/$(basename "$ref") as before"
    else
      echo "FAIL: $name/$(basename "$ref") differs from before"
      failures=$((failures + 1))
    fi
    checked=$((checked + 1))
  done
done
echo "compared $checked pictures"
finish
