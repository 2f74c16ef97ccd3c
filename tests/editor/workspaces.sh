# Every workspace in workspaces/ opens in the editor without a problem,
# evaluates without a processor error, and is not marked as changed.
source "$(dirname "$0")/lib.sh"
shopt -s nullglob
files=("$SRC"/workspaces/*.json)
if [ ${#files[@]} -eq 0 ]; then
  echo "no workspaces in $SRC/workspaces yet: nothing to check"
  finish
  exit 0
fi
for f in "${files[@]}"; do
  # Real data lives in the git-ignored data-cache/; without it the workspace
  # must still load, but its source cannot read the file.
  missing=""
  for data in $(grep -o '"[^"]*data-cache/[^"]*"' "$f" | tr -d '"'); do
    [ -e "$(dirname "$f")/$data" ] || missing="$missing $data"
  done
  evaluate="expect-no-errors"
  what="loads and evaluates without errors"
  if [ -n "$missing" ]; then
    echo "note: $(basename "$f") needs data that is not fetched ($missing); only loading is checked"
    evaluate="log data missing: evaluation not checked"
    what="loads without problems"
  fi
  cat >"$TMP/open.txt" <<SCRIPT
open $f
expect-clean
$evaluate
frames 2
expect-clean
quit
SCRIPT
  session 0 "$(basename "$f") $what" "$TMP/open.txt"
done
finish
