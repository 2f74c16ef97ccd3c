#!/usr/bin/env bash
# The editor's interactivity (issue 13, point 4): a 20-step camera drag on
# workspaces/dvr.json at 512 x 512 under Xvfb, frames per second while the
# button is held (target: at least 8 on the 2-core machine). Run on an idle
# machine; prints the editor's line and, with --tsv FILE, appends an
# "extra" row for scripts/bench.sh.
#   bench/editor_drag.sh [BIN] [--tsv FILE] [--rounds N]
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/bin tsv="" rounds=3
while [ $# -gt 0 ]; do
  case "$1" in
    --tsv) tsv="$2"; shift 2 ;;
    --rounds) rounds="$2"; shift 2 ;;
    *) bin="$1"; shift ;;
  esac
done
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
cat >"$tmp/drag.txt" <<SCRIPT
open $PWD/workspaces/dvr.json
expect-no-errors
measure-drag canvas 256 256 330 300 20
expect-drag-coarsened
quit
SCRIPT
best=0
for r in $(seq "$rounds"); do
  line=$(VOXFLOW_EDITOR_STATE_DIR="$tmp/state" xvfb-run -a -s "-screen 0 1600x1000x24" \
         "$bin/voxflow-editor" --script "$tmp/drag.txt" 2>&1 | grep -m1 "^drag on" || true)
  [ -n "$line" ] || { echo "editor_drag: the editor printed no measurement" >&2; exit 1; }
  echo "round $r: $line"
  fps=$(sed -E 's/.* = ([0-9.]+) frames\/s.*/\1/' <<<"$line")
  best=$(python3 -c "print(max($best, $fps))")
done
echo "editor camera drag on dvr.json (512 x 512, 20 steps): best $best frames/s (target >= 8)"
[ -z "$tsv" ] || printf 'extra editor camera drag, dvr.json 512x512\t%s frames/s\t>= 8 frames/s\n' "$best" >>"$tsv"
