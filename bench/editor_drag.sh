#!/usr/bin/env bash
# The editor's interactivity (issue 13, point 4): a 20-step camera drag on
# workspaces/dvr.json at 512 x 512 under Xvfb, frames per second while the
# button is held (target: at least 8 on the 2-core machine) and the longest
# frame (target: about 100 ms). Run on an idle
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
# The drag twice: under the interactive editor's frame budget (50 ms:
# the full-size picture after the release renders in bands over several
# frames) and without one (it renders in one frame, as before the budget).
# Reported: the best frames/s while held, and the longest frame of any
# round (drag and refinement), against the target of about 100 ms.
run_case() {  # BUDGET -> sets fps, longest
  cat >"$tmp/drag.txt" <<SCRIPT
open $PWD/workspaces/dvr.json
expect-no-errors
frame-budget $1
measure-drag canvas 256 256 330 300 20
expect-drag-coarsened
quit
SCRIPT
  fps=0 longest=0
  for r in $(seq "$rounds"); do
    line=$(VOXFLOW_EDITOR_STATE_DIR="$tmp/state" xvfb-run -a -s "-screen 0 1600x1000x24" \
           "$bin/voxflow-editor" --script "$tmp/drag.txt" 2>&1 | grep -m1 "^drag on" || true)
    [ -n "$line" ] || { echo "editor_drag: the editor printed no measurement" >&2; exit 1; }
    echo "budget $1, round $r: $line"
    f=$(sed -E 's/.* = ([0-9.]+) frames\/s.*/\1/' <<<"$line")
    l=$(sed -E 's/.*longest frame ([0-9.]+) ms.*/\1/' <<<"$line")
    fps=$(python3 -c "print(max($fps, $f))")
    longest=$(python3 -c "print(max($longest, $l))")
  done
}
run_case 50
echo "editor camera drag on dvr.json (512 x 512, 20 steps), 50 ms frame budget: best $fps frames/s (target >= 8), longest frame $longest ms (target about 100)"
[ -z "$tsv" ] || printf 'extra editor camera drag, dvr.json 512x512\t%s frames/s\t>= 8 frames/s\n' "$fps" >>"$tsv"
[ -z "$tsv" ] || printf 'extra editor longest frame, drag and refinement, 50 ms budget\t%s ms\t<= about 100 ms\n' "$longest" >>"$tsv"
run_case none
echo "the same without a frame budget: best $fps frames/s, longest frame $longest ms"
[ -z "$tsv" ] || printf 'extra editor longest frame, no budget (one-frame full render)\t%s ms\t(for comparison)\n' "$longest" >>"$tsv"
