# `voxflow info` on colour DICOM and a DICOM SEG written by pydicom (a
# second writer beside the GDCM-written files of the unit tests,
# processors/medical_io/tests/unit/test_dicom_colour.cpp and
# test_dicom_seg.cpp): an RGB file in planar configuration 1 and a YBR_FULL
# one say "channels": 3 with the samples' range; a SEG of three segments
# says its grid (from the frames' positions, a gap included), the labels'
# names and colours; a SEG frame off the grid and a colour file with a wrong
# sample count are refused naming the file; a SEG of overlapping segments is
# read with all its layers (one per channel, each label in its layer), and
# --series N reads layer N alone.
source "$(dirname "$0")/lib.sh"
PY=""
for p in python3 /usr/bin/python3; do
  if command -v "$p" >/dev/null && "$p" -c "import pydicom, numpy" 2>/dev/null; then PY="$p"; break; fi
done
if [ -z "$PY" ]; then
  echo "SKIP: no python3 with pydicom (python3-pydicom)"
  finish
  exit 0
fi
mkdir "$TMP/rgb" "$TMP/ybr" "$TMP/seg" "$TMP/offgrid" "$TMP/wrong" "$TMP/layers"
"$PY" - "$TMP" <<'PY' || failures=$((failures + 1))
import sys
import numpy as np
from pydicom.dataset import Dataset, FileMetaDataset
from pydicom.sequence import Sequence
from pydicom.uid import ExplicitVRLittleEndian, generate_uid
from pydicom.pixel_data_handlers.numpy_handler import pack_bits

tmp = sys.argv[1]

def base(sop_class, modality):
    ds = Dataset()
    ds.file_meta = FileMetaDataset()
    ds.file_meta.MediaStorageSOPClassUID = sop_class
    ds.file_meta.MediaStorageSOPInstanceUID = generate_uid()
    ds.file_meta.TransferSyntaxUID = ExplicitVRLittleEndian
    ds.is_little_endian, ds.is_implicit_VR = True, False
    ds.SOPClassUID, ds.SOPInstanceUID = sop_class, ds.file_meta.MediaStorageSOPInstanceUID
    ds.Modality = modality
    ds.StudyInstanceUID, ds.SeriesInstanceUID = generate_uid(), generate_uid()
    return ds

def colour(path, photometric, planar, samples, pixels):
    ds = base("1.2.840.10008.5.1.4.1.1.7", "OT")
    ds.SamplesPerPixel, ds.PhotometricInterpretation, ds.PlanarConfiguration = samples, photometric, planar
    ds.Rows, ds.Columns = 2, 4
    ds.BitsAllocated, ds.BitsStored, ds.HighBit, ds.PixelRepresentation = 8, 8, 7, 0
    ds.ImagePositionPatient, ds.ImageOrientationPatient, ds.PixelSpacing = [0, 0, 0], [1, 0, 0, 0, 1, 0], [1, 1]
    ds.PixelData = bytes(pixels)
    ds.save_as(path, write_like_original=False)

# RGB, planar 1: the R plane 10..17, G 100..107, B 200..207.
colour(f"{tmp}/rgb/rgb.dcm", "RGB", 1, 3, list(range(10, 18)) + list(range(100, 108)) + list(range(200, 208)))
# YBR_FULL, planar 0: white, black and a red (76, 85, 255 -> 254, 0, 0) pixels.
colour(f"{tmp}/ybr/ybr.dcm", "YBR_FULL", 0, 3, [255, 128, 128, 0, 128, 128, 76, 85, 255] * 2 + [128] * 6)
colour(f"{tmp}/wrong/two_samples.dcm", "RGB", 0, 2, [1] * 16)

def seg(path, positions, spacing=None, overlap=False):
    ds = base("1.2.840.10008.5.1.4.1.1.66.4", "SEG")
    ds.SamplesPerPixel, ds.PhotometricInterpretation = 1, "MONOCHROME2"
    ds.Rows, ds.Columns = 3, 4
    ds.BitsAllocated, ds.BitsStored, ds.HighBit, ds.PixelRepresentation = 1, 1, 0, 0
    ds.SegmentationType = "BINARY"
    segments = []
    for number, label, lab in [(1, "Liver", [34891, 53480, 50167]), (2, "Spleen", [57497, 10747, 54273]),
                               (3, "Kidney", [65535, 32896, 32896])]:
        s = Dataset()
        s.SegmentNumber, s.SegmentLabel, s.SegmentAlgorithmType = number, label, "MANUAL"
        s.RecommendedDisplayCIELabValue = lab
        code = Dataset()
        code.CodeValue, code.CodingSchemeDesignator, code.CodeMeaning = str(number), "SCT", label
        s.SegmentedPropertyTypeCodeSequence = Sequence([code])
        segments.append(s)
    ds.SegmentSequence = Sequence(segments)
    measures = Dataset()
    measures.PixelSpacing, measures.SliceThickness = [0.8, 0.6], 2
    if spacing:
        measures.SpacingBetweenSlices = spacing
    orientation = Dataset()
    orientation.ImageOrientationPatient = [1, 0, 0, 0, 1, 0]
    shared = Dataset()
    shared.PixelMeasuresSequence, shared.PlaneOrientationSequence = Sequence([measures]), Sequence([orientation])
    ds.SharedFunctionalGroupsSequence = Sequence([shared])
    frames, masks = [], []
    for k, (number, z) in enumerate(positions):
        f = Dataset()
        p = Dataset()
        p.ImagePositionPatient = [-5, 7, z]
        f.PlanePositionSequence = Sequence([p])
        i = Dataset()
        i.ReferencedSegmentNumber = number
        f.SegmentIdentificationSequence = Sequence([i])
        frames.append(f)
        m = np.zeros((3, 4), np.uint8)
        m[:, number - 1] = 1  # segment n fills column n - 1: no overlaps
        if overlap and number == 2:
            m[:, 0] = 1  # ... unless the spleen covers the liver's column too
        masks.append(m)
    ds.PerFrameFunctionalGroupsSequence = Sequence(frames)
    ds.NumberOfFrames = len(frames)
    ds.PixelData = pack_bits(np.stack(masks))
    ds.save_as(path, write_like_original=False)

# z 20, 22 and 26 mm: a gap at 24.
seg(f"{tmp}/seg/seg.dcm", [(1, 20), (2, 22), (3, 26), (1, 26)])
seg(f"{tmp}/offgrid/offgrid.dcm", [(1, 20), (2, 22), (3, 23)], spacing=2)
# Spleen overlaps liver at z 20: two layers, kidney in the liver's.
seg(f"{tmp}/layers/layers.dcm", [(1, 20), (2, 20), (3, 20), (2, 22)], overlap=True)
PY

expect 0 "info on an RGB file of planar configuration 1" -- "$VOXFLOW" info --quiet "$TMP/rgb/rgb.dcm"
"$PY" -c 'import json,sys; j=json.load(open(sys.argv[1])); assert (j["channels"], j["dimensions"], j["min"], j["max"], j["planar_configuration"]) == (3, [4, 2, 1], 10, 207, 1), j' \
  "$TMP/out" && echo "ok: 3 channels, the samples' range" || failures=$((failures + 1))
expect 0 "info --header-only on a YBR_FULL file" -- "$VOXFLOW" info --quiet --header-only "$TMP/ybr/ybr.dcm"
contains "$TMP/out" '"channels": 3' "the header alone says 3 channels"
expect 0 "info on a YBR_FULL file" -- "$VOXFLOW" info --quiet "$TMP/ybr/ybr.dcm"
"$PY" -c 'import json,sys; j=json.load(open(sys.argv[1])); assert (j["channels"], j["min"], j["max"], j["photometric_interpretation"]) == (3, 0, 255, "YBR_FULL"), j' \
  "$TMP/out" && echo "ok: converted to RGB (0..255)" || failures=$((failures + 1))
expect 1 "a colour file of 2 samples per pixel" -- "$VOXFLOW" info --quiet "$TMP/wrong/two_samples.dcm"
contains "$TMP/err" "two_samples.dcm: Samples per Pixel is 2" "the message names the file and the count"

expect 0 "info on a DICOM SEG of three segments" -- "$VOXFLOW" info --quiet "$TMP/seg/seg.dcm"
"$PY" - "$TMP/out" <<'PY' || failures=$((failures + 1))
import json, sys
j = json.load(open(sys.argv[1]))
assert j["segmentation"] == "BINARY" and j["channels"] == 1, j
assert j["dimensions"] == [4, 3, 4] and j["spacing"] == [0.6, 0.8, 2.0], j  # z 20, 22, (24), 26
m = j["model_to_world"]
# The first voxel's corner: its centre (-5, 7, 20) less half a voxel.
assert abs(m[0][3] - (-5 - 0.3)) < 1e-4 and abs(m[1][3] - (7 - 0.4)) < 1e-4 and abs(m[2][3] - 19) < 1e-4, m
names = [(l["value"], l["name"]) for l in j["labels"]]
assert names == [(1, "Liver"), (2, "Spleen"), (3, "Kidney")], names
red, green, white = (l["color"] for l in j["labels"])
assert abs(red[0] - 1) < 0.005 and red[1] < 0.005 and green[1] > 0.995 and min(white[:3]) > 0.995, j["labels"]
assert j["segments"][0]["terminology"] == "SCT^1^Liver", j["segments"]
print("ok: the grid from the positions, the labels' names and colours")
PY
expect 1 "a SEG frame between the slices" -- "$VOXFLOW" info --quiet --header-only "$TMP/offgrid/offgrid.dcm"
contains "$TMP/err" "offgrid.dcm: frame 3 lies 1 mm off the grid of slices 2 mm apart" "the message names the file and the frame"

expect 0 "a SEG of overlapping segments without a layer reads every layer" -- "$VOXFLOW" info --quiet "$TMP/layers/layers.dcm"
"$PY" - "$TMP/out" <<'PY' || failures=$((failures + 1))
import json, sys
j = json.load(open(sys.argv[1]))
assert j["layers"] == 2 and j["layer"] == "layers" and j["channels"] == 2 and j["dimensions"] == [4, 3, 2], j
assert j["overlap"] == 'segment 1 ("Liver") and segment 2 ("Spleen") overlap at voxel 0, 0, 0 (frame 2)', j["overlap"]
labels = [(l["value"], l["name"], l["layer"]) for l in j["labels"]]
assert labels == [(1, "Liver", 0), (3, "Kidney", 0), (2, "Spleen", 1)], labels
print("ok: every layer of an overlapping SEG, each segment in its layer")
PY
expect 0 "info --series 1 reads the SEG's second layer" -- "$VOXFLOW" info --quiet --series 1 "$TMP/layers/layers.dcm"
"$PY" - "$TMP/out" <<'PY' || failures=$((failures + 1))
import json, sys
j = json.load(open(sys.argv[1]))
assert j["layers"] == 2 and j["layer"] == "layer 1" and j["dimensions"] == [4, 3, 2], j
assert [s["layer"] for s in j["segments"]] == [0, 1, 0], j["segments"]
assert [(l["value"], l["name"]) for l in j["labels"]] == [(2, "Spleen")], j["labels"]
assert j["min"] == 0 and j["max"] == 2, j
print("ok: one layer of an overlapping SEG")
PY
expect 0 "info --series 0 reads the SEG's first layer" -- "$VOXFLOW" info --quiet --series 0 "$TMP/layers/layers.dcm"
"$PY" -c 'import json,sys; j=json.load(open(sys.argv[1])); assert [(l["value"], l["name"]) for l in j["labels"]] == [(1, "Liver"), (3, "Kidney")], j' \
  "$TMP/out" && echo "ok: liver and kidney in layer 0" || failures=$((failures + 1))
finish
