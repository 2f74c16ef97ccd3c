#!/usr/bin/env bash
# Batches and sort-last compositing (docs/scale.md, docs/performance.md):
#
#   bench/batch_scale.sh [BUILD_DIR]        (default build)
#
# 1. batch: 8 jobs of workspaces/dvr.json (512x512, each job its own phantom
#    size, so no two are alike) with `voxflow batch --jobs 2`, against the
#    same 8 as `voxflow render` runs one after another. Target: at most 0.6x.
# 2. compositing over MPI (sortlast_mpi_check --bench): binary-swap "over" of
#    full 1024x1024 layers with 1, 2 and 4 ranks: seconds on rank 0 and bytes
#    sent per rank against the image size (target: at most 2x). On a machine
#    with fewer cores than ranks this is oversubscribed: say so with the figure.
# 3. the share of compositing in a 4-rank 1024x1024 frame (target: at most
#    10 %), modelled from the full layers and measured in a real frame, and strong and weak scaling of `voxflow render --distributed`
#    over 1, 2 and 4 ranks.
# Prints the date and load average before and after; figures for
# docs/performance.md must come from an idle machine (load below 0.5).
set -euo pipefail
BUILD="${1:-build}"
SRC="$(cd "$(dirname "$0")/.." && pwd)"
VOXFLOW="$BUILD/bin/voxflow"
CHECK="$BUILD/bin/sortlast_mpi_check"
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
echo "start: $(date -u '+%F %T') UTC, load average $(cut -d' ' -f1-3 /proc/loadavg), $(nproc) cores"

now() { date +%s.%N; }
jobs_json=""
for k in 0 1 2 3 4 5 6 7; do
  jobs_json+="${jobs_json:+,}{\"name\": \"j$k\", \"workspace\": \"$SRC/workspaces/dvr.json\", \"set\": {\"source.phantom_size\": $((144 + 4 * k))}}"
done
echo "{\"format\": \"voxflow-batch\", \"version\": 1, \"jobs\": [$jobs_json]}" >"$TMP/m.json"

t0=$(now)
for k in 0 1 2 3 4 5 6 7; do
  "$VOXFLOW" render "$SRC/workspaces/dvr.json" --out "$TMP/seq/j$k" --set source.phantom_size=$((144 + 4 * k)) >/dev/null
done
t1=$(now)
"$VOXFLOW" batch "$TMP/m.json" --out "$TMP/batch" --jobs 2 >/dev/null
t2=$(now)
python3 - "$t0" "$t1" "$t2" <<'PY'
import sys
t0, t1, t2 = map(float, sys.argv[1:])
seq, batch = t1 - t0, t2 - t1
print(f"batch: 8 renders one after another {seq:.2f} s; voxflow batch --jobs 2 {batch:.2f} s; "
      f"ratio {batch / seq:.2f} (target <= 0.60)")
PY

if [ -x "$CHECK" ] && command -v mpirun >/dev/null; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,vader OMPI_MCA_plm=isolated
  export LP_NUM_THREADS=1
  for n in 1 2 4; do
    echo "composite $n rank(s), 1024x1024 (oversubscribed when $n > $(nproc) cores): $(mpirun --oversubscribe -np $n "$CHECK" --bench 1024x1024)"
  done
  # The share of compositing in a 4-rank frame, modelled as a quarter of the
  # one-process render (the bricks rendered at once) plus the composite.
  r0=$(now)
  "$VOXFLOW" render "$SRC/workspaces/dvr.json" --out "$TMP/big" --size 1024x1024 >/dev/null
  r1=$(now)
  four=$(mpirun --oversubscribe -np 4 "$CHECK" --bench 1024x1024)
  python3 - "$r0" "$r1" "$four" <<'PY'
import json, sys
render = float(sys.argv[2]) - float(sys.argv[1])
c = json.loads(sys.argv[3])["seconds"]
print(f"1024x1024 DVR: one process {render:.2f} s (process start included); 4 ranks: render/4 {render / 4:.2f} s + "
      f"composite {c:.3f} s: compositing {100 * c / (render / 4 + c):.0f} % of the frame (target <= 10 %)")
PY
  # The same share measured in a real 4-rank 1024x1024 frame of dvr.json:
  # rank 0's own report (distributed_render.cpp) of its brick's render, its
  # wait for the slowest rank and the composite of the bricks' pictures,
  # whose visible rectangles are smaller than the full layers above. Ranks
  # share cores here, so every figure in it is oversubscribed.
  mpirun --oversubscribe -np 4 "$VOXFLOW" render "$SRC/workspaces/dvr.json" --distributed --out "$TMP/frame4" \
    --size 1024x1024 --set raycaster.early_termination=1 2>"$TMP/frame4.err" >/dev/null
  python3 - "$TMP/frame4.err" <<'PY'
import re, sys
for line in open(sys.argv[1]):
    m = re.match(r"rank 0 of 4: rendered its brick in ([\d.]+) s, waited ([\d.]+) s for the others, composited in ([\d.]+) s", line)
    if m:
        render, wait, comp = map(float, m.groups())
        frame = render + wait + comp
        print(f"4-rank 1024x1024 dvr.json frame on rank 0 (oversubscribed): render {render:.3f} s, wait {wait:.3f} s, "
              f"composite {comp:.3f} s: compositing {100 * comp / frame:.1f} % of {frame:.3f} s (target <= 10 %)")
PY
  # Strong scaling: one 256x256 DVR frame of the 160^3 heart over 1, 2, 4
  # ranks; weak scaling: the phantom grows with the ranks (voxels per rank
  # about 100^3). Whole runs, process start and volume making included.
  for n in 1 2 4; do
    s0=$(now)
    mpirun --oversubscribe -np $n "$VOXFLOW" render "$SRC/workspaces/dvr.json" --distributed --out "$TMP/strong$n" \
      --size 256x256 >/dev/null 2>&1
    s1=$(now)
    size=$(python3 -c "print(round(100 * $n ** (1 / 3)))")
    mpirun --oversubscribe -np $n "$VOXFLOW" render "$SRC/workspaces/dvr.json" --distributed --out "$TMP/weak$n" \
      --size 256x256 --set source.phantom_size=$size >/dev/null 2>&1
    s2=$(now)
    python3 -c "print(f'render --distributed, {$n} rank(s) on $(nproc) cores: strong (160^3) {$s1 - $s0:.2f} s, weak ({$size}^3) {$s2 - $s1:.2f} s')"
  done
else
  echo "compositing: skipped (no $CHECK or no mpirun; configure with libopenmpi-dev installed)"
fi
echo "end: $(date -u '+%F %T') UTC, load average $(cut -d' ' -f1-3 /proc/loadavg)"
