#!/usr/bin/env bash
# `voxflow animate` against issue 24's targets (docs/performance.md,
# "Animation export"): an export's wall time against the sum of its frames'
# render times (from DIR/animation.json), the MP4 against its PNGs, how many
# frames a resume after a kill renders again, and how long a SIGINT takes to
# end an export. Run on an idle machine: bench/animate_export.sh [build/bin]
# [WORKSPACE] [WxH] [FPS].
set -euo pipefail
BIN="${1:-build/bin}"
WS="${2:-workspaces/anim-heart-beating.json}"
SIZE="${3:-384x384}"
FPS="${4:-12}"
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
A=("$BIN/voxflow" animate "$WS" --size "$SIZE" --fps "$FPS")
now() { date +%s.%N; }
manifest() { python3 -c "import json,sys; m=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))" "$1/animation.json" "$2"; }

echo "load average at the start: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "workspace $WS at $SIZE, $FPS fps"

t0=$(now); "${A[@]}" --out "$TMP/png" >/dev/null 2>&1; t1=$(now)
frames=$(manifest "$TMP/png" 'len(m["done"])')
sum=$(manifest "$TMP/png" 'sum(m["render_seconds"].values())')
python3 -c "w=$t1-$t0; s=$sum; print(f'PNG export: {$frames} frames, wall {w:.2f} s, frames {s:.2f} s, ratio {w/s:.3f} (process start, GL context and load included)')"

if command -v ffmpeg >/dev/null; then
  t0=$(now); "${A[@]}" --out "$TMP/mp4" --format mp4 >/dev/null 2>&1; t1=$(now)
  sum=$(manifest "$TMP/mp4" 'sum(m["render_seconds"].values())')
  python3 -c "w=$t1-$t0; s=$sum; print(f'MP4 export: wall {w:.2f} s, frames {s:.2f} s, ratio {w/s:.3f}')"
  mp4=$(stat -c %s "$TMP/mp4/canvas.mp4")
  png=$(cat "$TMP/mp4"/canvas-*.png | wc -c)
  python3 -c "print(f'MP4 {$mp4} bytes, PNGs {$png} bytes: {$mp4/$png:.3f}x')"
else
  echo "MP4: skipped (no ffmpeg)"
fi

# A kill after a third of the frames, then --resume.
"${A[@]}" --out "$TMP/k" >/dev/null 2>&1 &
pid=$!
while [ "$(manifest "$TMP/k" 'len(m["done"])' 2>/dev/null || echo 0)" -lt $((frames / 3)) ]; do sleep 0.05; done
kill -9 "$pid"; wait "$pid" 2>/dev/null || true
before=$(manifest "$TMP/k" 'len(m["done"])')
rendered=$("${A[@]}" --out "$TMP/k" --resume 2>&1 >/dev/null | sed -n 's/.*: \([0-9]*\) frame(s) rendered.*/\1/p')
echo "resume after a kill at $before of $frames frames: rendered $rendered, so $((rendered - (frames - before))) done frame(s) again"

# SIGINT latency: from the signal to the exit, against the frame time.
"${A[@]}" --out "$TMP/i" >/dev/null 2>&1 &
pid=$!
while [ "$(manifest "$TMP/i" 'len(m["done"])' 2>/dev/null || echo 0)" -lt 3 ]; do sleep 0.05; done
t0=$(now); kill -INT "$pid"; rc=0; wait "$pid" || rc=$?; t1=$(now)
frame=$(manifest "$TMP/i" 'max(m["render_seconds"].values())')
python3 -c "print(f'SIGINT: exit {$rc} after {$t1-$t0:.3f} s (longest frame {$frame:.3f} s; target frame + 0.5 s)')"
echo "load average at the end: $(cut -d' ' -f1-3 /proc/loadavg)"
