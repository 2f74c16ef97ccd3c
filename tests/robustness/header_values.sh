# Classes C and D of the third round: what places a volume and decides its
# values, taken from a header, is checked once on every path
# (data/volume_checks.h for placement and range; each reader for what only it
# knows), and DICOM slices are checked against each other for every
# attribute that decides values or placement. Before, each of these read
# "successfully": a blank image with exit 0, or values silently different.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
export PYTHONPATH="$(dirname "${BASH_SOURCE[0]}")${PYTHONPATH:+:$PYTHONPATH}"

render_volume() {  # render_volume FILE DESCRIPTION: a MIP of FILE must fail (exit 1)
  cat >"$TMP/show.json" <<JSON
{"format": "voxflow-workspace", "version": 1,
 "processors": [
   {"id": "source", "type": "VolumeSource", "properties": {"source": "file", "file": "$1", "placement": "file"}},
   {"id": "raycaster", "type": "RayCaster", "properties": {"mode": "mip"}},
   {"id": "canvas", "type": "Canvas", "properties": {"size": [16, 16]}}],
 "connections": [["source.volume", "raycaster.volume"], ["raycaster.image", "canvas.image"]]}
JSON
  refused 1 300 30 "$2" -- "$VOXFLOW" render "$TMP/show.json" --out "$TMP/render"
}

python3 - "$TMP" <<'PY'
import struct, sys
tmp = sys.argv[1]

def nifti1(path, slope=1.0, inter=0.0, sform=None, qform=False, values=range(8)):
    h = bytearray(348)
    struct.pack_into("<i", h, 0, 348)
    struct.pack_into("<8h", h, 40, 3, 2, 2, 2, 1, 1, 1, 1)
    struct.pack_into("<hh", h, 70, 4, 16)                      # int16
    struct.pack_into("<8f", h, 76, 1, 1, 1, 1, 0, 0, 0, 0)
    struct.pack_into("<f", h, 108, 352.0)
    struct.pack_into("<ff", h, 112, slope, inter)
    if qform:   # identity rotation, offset (10, 20, 30)
        struct.pack_into("<h", h, 252, 1)
        struct.pack_into("<6f", h, 256, 0, 0, 0, 10, 20, 30)
    if sform is not None:
        struct.pack_into("<h", h, 254, 1)
        struct.pack_into("<12f", h, 280, *sform)
    h[344:348] = b"n+1\0"
    open(path, "wb").write(bytes(h) + b"\0" * 4 + b"".join(struct.pack("<h", v) for v in values))

nifti1(f"{tmp}/huge-sform.nii", sform=[1e30, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0])
nifti1(f"{tmp}/slope.nii", slope=1e38, values=[100] * 8)
nifti1(f"{tmp}/inter-nan.nii", slope=2.0, inter=float("nan"))
nifti1(f"{tmp}/zero-sform.nii", sform=[0] * 12, qform=True)

# NIfTI-2 with a negative vox_offset.
h = bytearray(540)
struct.pack_into("<i", h, 0, 540)
h[4:12] = b"n+2\0\r\n\x1a\n"
struct.pack_into("<hh", h, 12, 2, 8)
struct.pack_into("<8q", h, 16, 3, 2, 2, 2, 1, 1, 1, 1)
struct.pack_into("<8d", h, 104, 1, 1, 1, 1, 0, 0, 0, 0)
struct.pack_into("<q", h, 168, -8)
open(f"{tmp}/negative-offset.nii", "wb").write(bytes(h) + b"\0" * 4 + bytes(range(8)))

open(f"{tmp}/voxels.raw", "wb").write(bytes(range(8)))
for name, line in [("offset-nan", "Offset = nan 0 0"), ("offset-inf", "Offset = 0 inf 0"),
                   ("offset-far", "Offset = 1e300 0 0"), ("headersize-huge", "HeaderSize = 1e30"),
                   ("headersize-2p64", "HeaderSize = 18446744073709551616")]:
    open(f"{tmp}/{name}.mhd", "w").write(
        f"NDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\n{line}\nElementDataFile = voxels.raw\n")
PY

render_volume "$TMP/huge-sform.nii" "a NIfTI whose sform scales by 1e30"
contains "$TMP/err" "more than the 1e9 mm a view can frame" "says the placement is out of reach"
render_volume "$TMP/slope.nii" "a NIfTI whose scl_slope 1e38 overflows float32"
contains "$TMP/err" "slope.nii: the stored value 100" "names the file and the value"
contains "$TMP/err" "beyond what float32 holds" "says why"
refused 1 100 10 "a NIfTI with a valid slope and scl_inter NaN" -- "$VOXFLOW" info "$TMP/inter-nan.nii"
contains "$TMP/err" "inter-nan.nii: has a valid scl_slope 2.000000 but scl_inter is not a finite number" "refused, not unscaled"
refused 0 100 10 "a NIfTI whose all-zero sform would hide its qform" -- "$VOXFLOW" info "$TMP/zero-sform.nii"
contains "$TMP/out" '"orientation": "qform"' "the qform places it"
refused 1 100 10 "a NIfTI-2 with a negative vox_offset" -- "$VOXFLOW" info "$TMP/negative-offset.nii"
contains "$TMP/err" "negative-offset.nii: header has an impossible vox_offset -8" "refused, not zeros"
for name in offset-nan offset-inf offset-far; do
  refused 1 100 10 "a MetaImage with $name" -- "$VOXFLOW" info "$TMP/$name.mhd"
  contains "$TMP/err" "$name.mhd: Offset" "names the file and the key"
done
for name in headersize-huge headersize-2p64; do
  refused 1 100 10 "a MetaImage with $name" -- "$VOXFLOW" info "$TMP/$name.mhd"
  contains "$TMP/err" "$name.mhd: HeaderSize" "names the file and the key"
done

# Class H: a number beyond double's range is called that, not "a string".
refused 2 300 30 "--set with 1e400" -- \
  "$VOXFLOW" render "$SRC/workspaces/mip.json" --out "$TMP/out" --set raycaster.sampling_rate=1e400
contains "$TMP/err" "'1e400' is a number beyond what a double holds" "says what the value is"

# --- DICOM slices against each other ----------------------------------------
python3 - "$TMP" <<'PY'
import os, sys
from write_dicom import write, RT_DOSE
tmp = sys.argv[1]
def series(name, n, **per):  # per: callable k -> dict of attributes of slice k
    os.makedirs(f"{tmp}/{name}", exist_ok=True)
    for k in range(n):
        extra = per.get("each", lambda k: {})(k)
        z = extra.pop("z", 2.0 * k)
        write(f"{tmp}/{name}/s{k:02d}.dcm", 4, 4, extra.pop("pixels", [40000] * 16), instance=k + 1,
              position=(0, 0, z), **extra)
series("representation", 4, each=lambda k: {"signed": k == 2, "pixels": [40000 if k != 2 else -25536] * 16})
series("bits-stored", 4, each=lambda k: {"bits_stored": 12 if k == 3 else 16})
series("slope", 3, each=lambda k: {"slope": "1e38"})
series("far", 1, each=lambda k: {"z": 1e30})
# Ten gaps of 5 mm, then nine of 5.24: each within 5 % of the first gap,
# yet the last slice lies 2.2 mm off a 5 mm grid.
zs = [5.0 * k for k in range(11)] + [50 + 5.24 * k for k in range(1, 10)]
series("drift", len(zs), each=lambda k: {"z": zs[k]})
# Gaps of 5 mm and one of 5.225 mm first: read with the mean gap.
zs2 = [0, 5.0] + [5.0 + 5.225 * k for k in range(1, 19)]
series("mean", len(zs2), each=lambda k: {"z": zs2[k]})
# Twenty slices, the last one cut off in its pixel data.
series("damaged", 20, each=lambda k: {})
data = open(f"{tmp}/damaged/s19.dcm", "rb").read()
open(f"{tmp}/damaged/s19.dcm", "wb").write(data[:-10])
# One file holding 16 frames whose Number of Frames says 0, or -1.
for frames in ("0", "-1"):
    os.makedirs(f"{tmp}/frames{frames}")
    write(f"{tmp}/frames{frames}/frames.dcm", 2, 2, list(range(64)), frames=frames, series="1.2.3.5")
# An RT Dose grid: 3 frames of 4x4 at offsets 0, 2.5, 5 mm from (10, 20, 30).
os.makedirs(f"{tmp}/dose")
write(f"{tmp}/dose/dose.dcm", 4, 4, [k // 16 * 100 + k % 16 for k in range(48)], frames=3, modality="RTDOSE",
      sop_class=RT_DOSE, position=(10, 20, 30), grid_offsets=[0, 2.5, 5], spacing=(2, 2), series="1.2.3.6")
PY
refused 1 100 20 "slices that differ in Pixel Representation" -- "$VOXFLOW" info "$TMP/representation"
contains "$TMP/err" "slices differ in Pixel Representation: s00.dcm has 0, s02.dcm has 1" "names both slices"
refused 1 100 20 "slices that differ in Bits Stored" -- "$VOXFLOW" info "$TMP/bits-stored"
contains "$TMP/err" "slices differ in Bits Stored: s00.dcm has 16, s03.dcm has 12" "names both slices"
refused 1 100 20 "a Rescale Slope of 1e38" -- "$VOXFLOW" info "$TMP/slope"
contains "$TMP/err" "would pass what float32 holds" "says why"
render_volume "$TMP/far" "slices at 1e30 mm"
contains "$TMP/err" "beyond 1e9 mm" "says the placement is out of reach"
refused 1 100 20 "gaps that drift" -- "$VOXFLOW" info "$TMP/drift"
contains "$TMP/err" "non-uniform slice spacing" "says the spacing is not uniform"
contains "$TMP/err" "from its place on a grid of the mean gap" "names the slice that is off"
refused 0 100 20 "gaps within the tolerance of their mean" -- "$VOXFLOW" info --header-only "$TMP/mean"
python3 -c 'import json,sys; z=json.load(open(sys.argv[1]))["spacing"][2]; assert abs(z - 99.05/19) < 1e-6, z' "$TMP/out" \
  && echo "ok: the spacing is the mean gap (the last slice where the grid ends)" || failures=$((failures + 1))
refused 1 100 20 "a series whose last slice is damaged" -- "$VOXFLOW" info "$TMP/damaged"
contains "$TMP/err" "a damaged DICOM file lies among the slices" "refused, not 19 of 20"
for frames in 0 -1; do
  refused 1 100 20 "Number of Frames $frames" -- "$VOXFLOW" info "$TMP/frames$frames/frames.dcm"
  contains "$TMP/err" "has Number of Frames '$frames'; it must be a whole number of at least 1" "says why"
done
refused 0 100 20 "an RT Dose grid" -- "$VOXFLOW" info --header-only "$TMP/dose/dose.dcm"
python3 - "$TMP/out" <<'PY' || failures=$((failures + 1))
import json, sys
j = json.load(open(sys.argv[1]))
assert j["dimensions"] == [4, 4, 3] and j["timesteps"] == 1, j
assert abs(j["spacing"][2] - 2.5) < 1e-9, j["spacing"]
print("ok: one 3D grid of 3 frames, 2.5 mm apart, not 3 time steps")
PY
finish
