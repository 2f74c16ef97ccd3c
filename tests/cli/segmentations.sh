# `voxflow info` on segmentations and NRRD files the test writes itself: a
# Slicer .seg.nrrd with three segments, one with overlapping layers, a NIfTI
# label map with a colour table beside it (written by nibabel), and a plain
# NRRD with space directions whose geometry must match a hand computation
# and the NIfTI of the same data and affine; a uint32 label map (nibabel)
# whose labels go beyond 16 bits.
source "$(dirname "$0")/lib.sh"
PY="${VOXFLOW_PYTHON:-/usr/bin/python3}"
[ -x "$PY" ] || PY=python3

"$PY" - "$TMP" <<'PY' || { echo "FAIL: writing the test files"; exit 1; }
import gzip, struct, sys
out = sys.argv[1]

def segment(n, name, value, layer, color):
    p = "Segment%d_" % n
    return (f"{p}ID:=Segment_{n + 1}\n{p}Name:={name}\n{p}Color:={color}\n{p}LabelValue:={value}\n"
            f"{p}Layer:={layer}\n{p}Extent:=0 3 0 2 0 1\n{p}Tags:=TerminologyEntry:ctx~SCT^1^Cat~SCT^{100 + n}^{name}~^^~x~^^~^^|\n")

def seg(path, layers, segments, voxels):
    dims = (f"dimension: 4\nsizes: {layers} 4 3 2\nspace directions: none (-1,0,0) (0,-1,0) (0,0,2.5)\n"
            "kinds: list domain domain domain\n") if layers > 1 else \
           "dimension: 3\nsizes: 4 3 2\nspace directions: (-1,0,0) (0,-1,0) (0,0,2.5)\nkinds: domain domain domain\n"
    header = ("NRRD0004\n# Complete NRRD file format specification at:\ntype: unsigned char\n" + dims +
              "space: right-anterior-superior\nencoding: gzip\nspace origin: (5,6,7)\n" + segments + "\n")
    open(path, "wb").write(header.encode() + gzip.compress(bytes(voxels)))

three = [0] * 24
three[0], three[5], three[23] = 1, 2, 3
seg(f"{out}/three.seg.nrrd", 1, segment(0, "liver", 1, 0, "0.8 0.5 0.4") + segment(1, "vessels", 2, 0, "0 0.6 0.8") +
    segment(2, "tumour", 3, 0, "1 1 0"), three)
overlap = [0] * 48
for i in range(4): overlap[2 * i] = 1        # layer 0: liver at voxels 0..3
for i in range(2, 6): overlap[2 * i + 1] = 2  # layer 1: tumour at voxels 2..5
seg(f"{out}/overlap.seg.nrrd", 2, segment(0, "liver", 1, 0, "1 0 0") + segment(1, "tumour", 2, 1, "0 1 0"), overlap)

import numpy as np, nibabel as nib
labels = np.zeros((4, 3, 2), np.uint8)
labels[1, 1, 0], labels[2, 2, 1], labels[3, 0, 1] = 1, 3, 9
img = nib.Nifti1Image(labels, np.diag([2.0, 2.0, 3.0, 1.0]))
img.header.set_intent("label")
img.header["aux_file"] = b"labels.ctbl"
nib.save(img, f"{out}/labels.nii.gz")
open(f"{out}/labels.ctbl", "w").write("# Color table file labels.ctbl\n0 Background 0 0 0 0\n1 grey 128 128 128 255\n"
                                      "3 white 250 250 250 255\n")

# The same int16 data and RAS affine as NRRD and NIfTI: an oblique grid.
data = (np.arange(5 * 4 * 3, dtype=np.int16).reshape((5, 4, 3), order="F") * 3 - 50)
dirs = [(0.8, 0.6, 0.0), (-0.6, 0.8, 0.0), (0.0, 0.0, 1.5)]
origin = (-20.0, 10.0, 5.0)
vec = lambda v: "(" + ",".join(repr(x) for x in v) + ")"
header = ("NRRD0005\ntype: short\ndimension: 3\nsizes: 5 4 3\nspace: RAS\nspace directions: " +
          " ".join(vec(d) for d in dirs) + f"\nspace origin: {vec(origin)}\nendian: little\nencoding: raw\n\n")
open(f"{out}/plain.nrrd", "wb").write(header.encode() + data.tobytes(order="F"))
affine = np.eye(4)
for c in range(3): affine[:3, c] = dirs[c]
affine[:3, 3] = origin
nib.save(nib.Nifti1Image(data, affine), f"{out}/plain.nii")
# A label map saved without its table: uint8 values 0, 1, 3 in a plain NRRD.
ids = np.array([0, 1, 3, 1] * 6, dtype=np.uint8)
open(f"{out}/untabled.nrrd", "wb").write(b"NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 3 4\nencoding: raw\n\n" +
                                         ids.tobytes())
# Labels beyond 16 bits, as nibabel writes a uint32 label map (a parcellation's ids).
wide = np.zeros((4, 3, 2), np.uint32)
wide[0, 0, 0], wide[1, 2, 1], wide[3, 1, 0] = 70000, 3000000, 65536
img = nib.Nifti1Image(wide, np.diag([1.0, 1.0, 1.0, 1.0]))
img.header.set_intent("label")
nib.save(img, f"{out}/wide.nii.gz")
PY

expect 0 "info on a .seg.nrrd with three segments" -- "$VOXFLOW" info "$TMP/three.seg.nrrd"
"$PY" - "$TMP/out" <<'PY' || failures=$((failures + 1))
import json, sys
j = json.load(open(sys.argv[1]))
assert j["format"] == "nrrd" and j["segmentation"] == "3D Slicer", j
assert j["dimensions"] == [4, 3, 2] and j["channels"] == 1 and j["voxel_type"] == "uint8", j
assert j["spacing"] == [1, 1, 2.5], j["spacing"]
# RAS directions (-1,0,0), (0,-1,0), (0,0,2.5) from RAS (5,6,7) are LPS (1,0,0), (0,1,0), (0,0,2.5) from
# LPS (-5,-6,7); model space spans the grid's outer faces, half a voxel beyond the centres.
assert j["model_to_world"] == [[4, 0, 0, -5.5], [0, 3, 0, -6.5], [0, 0, 5, 5.75], [0, 0, 0, 1]], j["model_to_world"]
names = [(l["value"], l["name"]) for l in j["labels"]]
assert names == [(1, "liver"), (2, "vessels"), (3, "tumour")], names
assert [round(c, 3) for c in j["labels"][0]["color"]] == [0.8, 0.5, 0.4, 1.0], j["labels"][0]
assert j["segments"][1]["terminology"] == "SCT^101^vessels", j["segments"][1]
print("ok: three segments: dimensions, geometry, channels, labels")
PY

expect 0 "overlapping layers without a choice are read as a label map of two layers" -- "$VOXFLOW" info "$TMP/overlap.seg.nrrd"
"$PY" - "$TMP/out" <<'PY' || failures=$((failures + 1))
import json, sys
j = json.load(open(sys.argv[1]))
assert j["layers"] == 2 and j["layer"] == "layers" and j["dimensions"] == [4, 3, 2] and j["channels"] == 2, j
labels = [(l["value"], l["name"], l["layer"]) for l in j["labels"]]
assert labels == [(1, "liver", 0), (2, "tumour", 1)], labels
assert j["overlap"] == "voxel (2, 0, 0) is set in layers 0 and 1", j.get("overlap")
print("ok: both layers of an overlapping segmentation, each segment in its layer")
PY
expect 0 "info --series 1 reads the second layer" -- "$VOXFLOW" info --series 1 "$TMP/overlap.seg.nrrd"
"$PY" - "$TMP/out" <<'PY' || failures=$((failures + 1))
import json, sys
j = json.load(open(sys.argv[1]))
assert j["layers"] == 2 and j["layer"] == "layer 1" and j["dimensions"] == [4, 3, 2] and j["channels"] == 1, j
assert [(l["value"], l["name"]) for l in j["labels"]] == [(2, "tumour")], j["labels"]
assert len(j["segments"]) == 2, j["segments"]  # both are described; the chosen layer is read
print("ok: one layer of an overlapping segmentation")
PY

expect 0 "info on a NIfTI label map with a colour table" -- "$VOXFLOW" info "$TMP/labels.nii.gz"
"$PY" - "$TMP/out" <<'PY' || failures=$((failures + 1))
import json, sys
j = json.load(open(sys.argv[1]))
assert j["intent"] == "label" and j["label_table_format"] == "slicer-ctbl", j
assert j["dimensions"] == [4, 3, 2] and j["spacing"] == [2, 2, 3] and j["channels"] == 1, j
labels = [(l["value"], l["name"]) for l in j["labels"]]
assert labels == [(0, "Background"), (1, "grey"), (3, "white"), (9, "Label 9")], labels
assert j["labels"][2]["color"][:3] == [250 / 255] * 3 or abs(j["labels"][2]["color"][0] - 250 / 255) < 1e-6, j["labels"][2]
print("ok: NIfTI label map: names and colours from aux_file, the rest covered")
PY

expect 0 "info on a plain NRRD with space directions" -- "$VOXFLOW" info "$TMP/plain.nrrd"
cp "$TMP/out" "$TMP/plain-nrrd.json"
expect 0 "info on the NIfTI of the same data" -- "$VOXFLOW" info "$TMP/plain.nii"
"$PY" - "$TMP/plain-nrrd.json" "$TMP/out" <<'PY' || failures=$((failures + 1))
import json, sys
n, f = (json.load(open(p)) for p in sys.argv[1:3])
assert n["dimensions"] == f["dimensions"] == [5, 4, 3], (n, f)
assert n["voxel_type"] == f["voxel_type"] == "int16" and n["min"] == f["min"] == -50 and n["max"] == f["max"], (n, f)
assert n["coordinates"] == "LPS", n
# By hand: LPS = diag(-1,-1,1) * RAS; model -> index is index = model * dims - 0.5.
dirs = [(0.8, 0.6, 0.0), (-0.6, 0.8, 0.0), (0.0, 0.0, 1.5)]
origin = (-20.0, 10.0, 5.0)
flip = (-1, -1, 1)
dims = (5, 4, 3)
for r in range(3):
    for c in range(3):
        want = flip[r] * dirs[c][r] * dims[c]
        assert abs(n["model_to_world"][r][c] - want) < 1e-5, (r, c, n["model_to_world"])
    want = flip[r] * (origin[r] - 0.5 * sum(dirs[c][r] for c in range(3)))
    assert abs(n["model_to_world"][r][3] - want) < 1e-5, (r, n["model_to_world"])
for r in range(4):
    for c in range(4):
        assert abs(n["model_to_world"][r][c] - f["model_to_world"][r][c]) < 1e-4, (n["model_to_world"], f["model_to_world"])
assert all(abs(a - b) < 1e-6 for a, b in zip(n["spacing"], f["spacing"])), (n["spacing"], f["spacing"])
print("ok: NRRD geometry matches the hand computation and the NIfTI of the same affine")
PY

expect 0 "info --label-table on a label map saved without its table" -- "$VOXFLOW" info "$TMP/untabled.nrrd" --label-table "$TMP/labels.ctbl"
"$PY" - "$TMP/out" <<'PY' || failures=$((failures + 1))
import json, sys
j = json.load(open(sys.argv[1]))
names = {l["value"]: l["name"] for l in j["labels"]}
assert names.get(1) == "grey" and names.get(3) == "white", j["labels"]
assert [round(c * 255) for c in next(l for l in j["labels"] if l["value"] == 3)["color"][:3]] == [250, 250, 250], j["labels"]
print("ok: the table's names and colours for the values present")
PY
expect 0 "info without the table reads intensities" -- "$VOXFLOW" info "$TMP/untabled.nrrd"
"$PY" -c 'import json, sys; j = json.load(open(sys.argv[1])); assert "labels" not in j, j' "$TMP/out" || failures=$((failures + 1))
expect 2 "--label-table with --header-only is a usage error" -- "$VOXFLOW" info "$TMP/untabled.nrrd" --label-table "$TMP/labels.ctbl" --header-only
contains "$TMP/err" "drop --header-only" "the usage error says how to fix it"
expect 0 "info on a uint32 label map written by nibabel" -- "$VOXFLOW" info "$TMP/wide.nii.gz"
"$PY" - "$TMP/out" "$TMP/wide.nii.gz" <<'PY' || failures=$((failures + 1))
import json, sys
import nibabel as nib, numpy as np
j = json.load(open(sys.argv[1]))
peer = np.asarray(nib.load(sys.argv[2]).dataobj)
assert j["voxel_type"] == "uint32" and j["max"] == 3000000, j
assert [l["value"] for l in j["labels"]] == sorted(int(v) for v in np.unique(peer) if v != 0), (j["labels"], np.unique(peer))
print("ok: uint32 labels as nibabel reads them:", [l["value"] for l in j["labels"]])
PY
expect 0 "formats" -- "$VOXFLOW" formats
contains "$TMP/out" '"name": "nrrd"' "formats lists the NRRD reader"
finish
