#!/usr/bin/env bash
# Render into numpy against the CLI's path (issue 15, point 6): runs
# bench/python_render_bench.py on workspaces/mip.json at 512 x 512 and, with
# --tsv FILE, appends an "extra" row for scripts/bench.sh (target: at most 5 %).
#   bench/python_render.sh [--tsv FILE] [--rounds N]
set -euo pipefail
cd "$(dirname "$0")/.."
tsv="" rounds=20
while [ $# -gt 0 ]; do
  case "$1" in
    --tsv) tsv="$2"; shift 2 ;;
    --rounds) rounds="$2"; shift 2 ;;
    *) echo "usage: $0 [--tsv FILE] [--rounds N]" >&2; exit 2 ;;
  esac
done
out=$(PYTHONPATH=build/python /usr/bin/python3 bench/python_render_bench.py --rounds "$rounds" --bin build/bin)
echo "$out"
percent=$(python3 -c 'import json, sys; print(json.loads(sys.stdin.read())["python_overhead_percent"])' <<<"$out")
[ -z "$tsv" ] || printf 'extra Python render() into numpy vs the CLI path (mip.json 512x512)\t%s %%\t<= 5 %%\n' "$percent" >>"$tsv"
