# `mpirun -np N voxflow render --distributed`: the picture of 2, 3 and 4
# ranks against the single-process render (MIP and MinIP identical, DVR and
# isosurface within 2/255), and the seam without ghost layers (so the check
# can fail). Skipped (77) without mpirun, in a voxflow built without MPI and
# under AddressSanitizer.
source "$(dirname "$0")/lib.sh"
command -v mpirun >/dev/null || { echo "SKIP: no mpirun (openmpi-bin: scripts/install-deps.sh)"; exit 77; }
if "$VOXFLOW" render --help | grep -q -- "--distributed" &&
   "$VOXFLOW" render "$SRC/workspaces/dvr.json" --distributed --out "$TMP/probe" --size 8x8 2>&1 | grep -q "without MPI"; then
  echo "SKIP: this voxflow was built without MPI"; exit 77
fi
# Open MPI's memory hooks and AddressSanitizer's interceptors have not been
# tried together here; the plain build runs this test.
# (The symbols are read whole: under pipefail, `nm | grep -q` fails when grep
# stops early and nm dies of SIGPIPE, which hid the sanitized build.)
symbols=$({ nm "$VOXFLOW" 2>/dev/null; nm -D "$VOXFLOW" 2>/dev/null; } || true)
if [ -n "${VOXFLOW_SANITIZED:-}" ] || [[ "$symbols" == *__asan_init* ]]; then
  echo "SKIP: an AddressSanitizer build (the plain build runs this test)"; exit 77
fi
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,vader OMPI_MCA_plm=isolated
export OMPI_MCA_rmaps_base_oversubscribe=1 LP_NUM_THREADS=1
mpi() { timeout 120 mpirun --oversubscribe "$@"; }

# within MAX REFERENCE PICTURE: every channel of every pixel within MAX/255.
within() {
  python3 - "$@" <<'PY'
import os, sys
sys.path.insert(0, os.path.join(os.environ["SRC"], "tests", "cli"))
from png_pixels import read_png
limit, a, b = int(sys.argv[1]), read_png(sys.argv[2]), read_png(sys.argv[3])
largest = max(abs(p - q) for ra, rb in zip(a, b) for pa, pb in zip(ra, rb) for p, q in zip(pa, pb))
lit = sum(1 for row in a for px in row if px[3] > 0 and max(px[:3]) > 40)
print(f"  largest difference {largest}/255, {lit} lit pixels")
sys.exit(0 if largest <= limit and lit > 100 else 1)
PY
}
export SRC
DVR=(--size 48x48 --set raycaster.early_termination=1)
expect 0 "single-process DVR" -- "$VOXFLOW" render "$SRC/workspaces/dvr.json" --out "$TMP/one" "${DVR[@]}"
for n in 2 3 4; do
  expect 0 "DVR over $n ranks" -- mpi -np "$n" "$VOXFLOW" render "$SRC/workspaces/dvr.json" --distributed --out "$TMP/dvr$n" "${DVR[@]}"
  if within 2 "$TMP/one/canvas.png" "$TMP/dvr$n/canvas.png"; then echo "ok: $n ranks: DVR within 2/255"
  else echo "FAIL: $n ranks: DVR differs by more than 2/255"; failures=$((failures + 1)); fi
done
# The other schedules: radix-k (4 ranks: one round of four) and direct send.
for m in radix-k direct-send; do
  expect 0 "DVR over 4 ranks, $m" -- mpi -np 4 "$VOXFLOW" render "$SRC/workspaces/dvr.json" --distributed --compositing "$m" --out "$TMP/dvr-$m" "${DVR[@]}"
  if within 2 "$TMP/one/canvas.png" "$TMP/dvr-$m/canvas.png"; then echo "ok: 4 ranks, $m: DVR within 2/255"
  else echo "FAIL: 4 ranks, $m: DVR differs by more than 2/255"; failures=$((failures + 1)); fi
done
expect 2 "an unknown --compositing" -- "$VOXFLOW" render "$SRC/workspaces/dvr.json" --distributed --compositing ring --out "$TMP/x"
# The seam: at 64x64 pixels the first cut (x = 80 of 160 voxels) crosses lit heart.
SEAM=(--size 64x64 --set raycaster.early_termination=1)
expect 0 "single-process DVR at 64x64" -- "$VOXFLOW" render "$SRC/workspaces/dvr.json" --out "$TMP/one64" "${SEAM[@]}"
expect 0 "DVR over 2 ranks without ghost layers" -- mpi -np 2 "$VOXFLOW" render "$SRC/workspaces/dvr.json" --distributed --ghost 0 --out "$TMP/seam" "${SEAM[@]}"
if within 8 "$TMP/one64/canvas.png" "$TMP/seam/canvas.png"; then echo "FAIL: no seam without ghost layers: the check cannot fail"; failures=$((failures + 1))
else echo "ok: without ghost layers the seam shows"; fi

expect 0 "single-process isosurface" -- "$VOXFLOW" render "$SRC/workspaces/isosurface.json" --out "$TMP/iso1" --size 48x48
expect 0 "isosurface over 3 ranks" -- mpi -np 3 "$VOXFLOW" render "$SRC/workspaces/isosurface.json" --distributed --out "$TMP/iso3" --size 48x48
if within 2 "$TMP/iso1/canvas.png" "$TMP/iso3/canvas.png"; then echo "ok: 3 ranks: isosurface within 2/255"
else echo "FAIL: 3 ranks: the isosurface differs by more than 2/255"; failures=$((failures + 1)); fi

# MIP composites by the ray's maximum: the same samples, so the same picture.
expect 0 "single-process MIP" -- "$VOXFLOW" render "$SRC/workspaces/mip.json" --out "$TMP/mip1" --size 40x40
for n in 2 3 4; do
  expect 0 "MIP over $n ranks" -- mpi -np "$n" "$VOXFLOW" render "$SRC/workspaces/mip.json" --distributed --out "$TMP/mip$n" --size 40x40
  if within 0 "$TMP/mip1/canvas.png" "$TMP/mip$n/canvas.png"; then echo "ok: $n ranks: MIP identical"
  else echo "FAIL: $n ranks: the MIP differs"; failures=$((failures + 1)); fi
done
expect 0 "MIP over 3 ranks, radix-k" -- mpi -np 3 "$VOXFLOW" render "$SRC/workspaces/mip.json" --distributed --compositing radix-k --out "$TMP/mip-radix" --size 40x40
if within 0 "$TMP/mip1/canvas.png" "$TMP/mip-radix/canvas.png"; then echo "ok: 3 ranks, radix-k: MIP identical"
else echo "FAIL: 3 ranks, radix-k: the MIP differs"; failures=$((failures + 1)); fi
# MinIP composites by the ray's minimum. Air around a phantom would make
# every minimum 0, so the volume is written here: bright tissue (200) with
# a darker tube (110) along z crossing the first cut (x = 24 of 48) and a
# dark sphere (60) in one half, and one voxel of 0 in a corner (the data
# range 0..200): through the white ramp the tissue shows at alpha 255, the
# tube at 140, the sphere at 76.
python3 - "$TMP/dark.nrrd" <<'PYEOF'
import sys
n = 48
voxels = bytearray([200]) * (n * n * n)
for z in range(n):
    for y in range(n):
        for x in range(n):
            tube = (x - 24) ** 2 + (y - 30) ** 2 < 25
            sphere = (x - 12) ** 2 + (y - 14) ** 2 + (z - 24) ** 2 < 49
            if tube or sphere:
                voxels[(z * n + y) * n + x] = 110 if tube else 60
voxels[0] = 0
header = ("NRRD0004\ntype: uint8\ndimension: 3\nsizes: %d %d %d\nencoding: raw\n"
          "space: left-posterior-superior\nspace directions: (1,0,0) (0,1,0) (0,0,1)\n\n") % (n, n, n)
open(sys.argv[1], "wb").write(header.encode() + bytes(voxels))
PYEOF
cat >"$TMP/minip.json" <<JSON
{"format": "voxflow-workspace", "version": 2,
 "processors": [
  {"id": "source", "type": "VolumeSource", "properties": {"source": "file", "file": "$TMP/dark.nrrd"}},
  {"id": "raycaster", "type": "RayCaster", "properties": {"mode": "minip",
     "transfer_function": [{"pos": 0, "color": [1, 1, 1, 0]}, {"pos": 1, "color": [1, 1, 1, 1]}],
     "camera": {"eye": [40, 60, 300], "center": [0, 0, 0], "up": [0, 1, 0], "fov": 20}}},
  {"id": "canvas", "type": "Canvas", "properties": {"size": [40, 40]}}],
 "connections": [["source.volume", "raycaster.volume"], ["raycaster.image", "canvas.image"]]}
JSON
expect 0 "single-process MinIP" -- "$VOXFLOW" render "$TMP/minip.json" --out "$TMP/minip1"
python3 - "$SRC/tests/cli" "$TMP/minip1/canvas.png" <<'PYEOF' && echo "ok: the MinIP shows the tissue, the tube and the sphere" || failures=$((failures + 1))
import sys
sys.path.insert(0, sys.argv[1])
from png_pixels import read_png
alphas = [px[3] for row in read_png(sys.argv[2]) for px in row]
tissue = sum(1 for a in alphas if a >= 253)
tube = sum(1 for a in alphas if 136 <= a <= 144)
sphere = sum(1 for a in alphas if 72 <= a <= 80)
print(f"  MinIP: {tissue} tissue, {tube} tube, {sphere} sphere pixels")
if tissue < 100 or tube < 10 or sphere < 10:
    print("FAIL: the MinIP does not show the tissue, the tube and the sphere")
    sys.exit(1)
PYEOF
# Each rank reads only its brick of the NRRD file (io/part_read.h), and the
# ranks agree on the whole's data range: the 0 in one corner is in one
# rank's part only, and without the agreement the others' 110 and 60 would
# map to other opacities.
for n in 2 3; do
  expect 0 "MinIP over $n ranks" -- mpi -np "$n" "$VOXFLOW" render "$TMP/minip.json" --distributed --out "$TMP/minip$n"
  if within 0 "$TMP/minip1/canvas.png" "$TMP/minip$n/canvas.png"; then echo "ok: $n ranks: MinIP identical"
  else echo "FAIL: $n ranks: the MinIP differs"; failures=$((failures + 1)); fi
  parts=$(grep -c "read only that part" "$TMP/err" || true)
  if [ "$parts" -eq "$n" ]; then echo "ok: $n ranks: each read only its part of the file"
  else echo "FAIL: $n ranks: $parts of them read only their part"; sed 's/^/  stderr: /' "$TMP/err" | head; failures=$((failures + 1)); fi
done
contains "$TMP/err" "rank 2 of 3 holds x " "the ranks say which voxels they hold"
# DVR of the same file gzip-compressed (a part is read by skipping through
# the stream), shaded, over 3 ranks, against one process.
python3 - "$TMP/dark.nrrd" "$TMP/dark-gz.nrrd" <<'PYEOF'
import sys, zlib
data = open(sys.argv[1], "rb").read()
head, voxels = data.split(b"\n\n", 1)
head = head.replace(b"encoding: raw", b"encoding: gzip")
open(sys.argv[2], "wb").write(head + b"\n\n" + zlib.compress(voxels, 6))
PYEOF
sed -e "s|dark.nrrd|dark-gz.nrrd|" -e 's|"mode": "minip"|"mode": "dvr", "shading": "phong"|' \
    -e 's|{"pos": 0, "color": \[1, 1, 1, 0\]}|{"pos": 0.45, "color": [1, 0.8, 0.6, 0]}|' "$TMP/minip.json" >"$TMP/dvr-gz.json"
expect 0 "single-process DVR of a gzip NRRD" -- "$VOXFLOW" render "$TMP/dvr-gz.json" --out "$TMP/gz1" --set raycaster.early_termination=1
expect 0 "DVR of a gzip NRRD over 3 ranks" -- mpi -np 3 "$VOXFLOW" render "$TMP/dvr-gz.json" --distributed --out "$TMP/gz3" --set raycaster.early_termination=1
parts=$(grep -c "read only that part" "$TMP/err" || true)
if [ "$parts" -eq 3 ]; then echo "ok: 3 ranks each read only their part of the gzip file"
else echo "FAIL: $parts of 3 ranks read only their part of the gzip file"; failures=$((failures + 1)); fi
if within 2 "$TMP/gz1/canvas.png" "$TMP/gz3/canvas.png"; then echo "ok: 3 ranks: DVR of the gzip NRRD within 2/255"
else echo "FAIL: 3 ranks: the DVR of the gzip NRRD differs"; failures=$((failures + 1)); fi
expect 2 "--distributed with automatic opacity" -- mpi -np 1 "$VOXFLOW" render "$TMP/dvr-gz.json" --distributed --set raycaster.opacity=auto --out "$TMP/x"
contains "$TMP/err" "raycaster.opacity=transfer_function" "automatic opacity is refused, saying how to fix it"
expect 2 "--ghost without --distributed" -- "$VOXFLOW" render "$SRC/workspaces/dvr.json" --ghost 1 --out "$TMP/x"
finish
