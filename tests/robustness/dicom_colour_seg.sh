# Hostile colour DICOM and DICOM SEG files (dicom_colour.h, dicom_seg.h):
# small files whose headers claim what their bytes do not hold, each refused
# with the file and the reason, within bounds of memory and time. Written
# with pydicom (python3-pydicom, in scripts/install-deps.sh): sequences and
# encapsulated pixel data are its to lay out; skipped without it.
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
"$PY" - "$TMP" <<'PY' || failures=$((failures + 1))
import os, struct, sys
from pydicom.dataset import Dataset, FileMetaDataset
from pydicom.encaps import encapsulate
from pydicom.sequence import Sequence
from pydicom.uid import ExplicitVRLittleEndian, RLELossless, generate_uid

tmp = sys.argv[1]

def base(name, sop_class, syntax=ExplicitVRLittleEndian):
    os.makedirs(f"{tmp}/{name}")
    ds = Dataset()
    ds.file_meta = FileMetaDataset()
    ds.file_meta.MediaStorageSOPClassUID = sop_class
    ds.file_meta.MediaStorageSOPInstanceUID = generate_uid()
    ds.file_meta.TransferSyntaxUID = syntax
    ds.is_little_endian, ds.is_implicit_VR = True, False
    ds.SOPClassUID, ds.SOPInstanceUID = sop_class, ds.file_meta.MediaStorageSOPInstanceUID
    ds.StudyInstanceUID, ds.SeriesInstanceUID = generate_uid(), generate_uid()
    return ds

def colour(name, rows, cols, pixels, samples=3, photometric="RGB", syntax=ExplicitVRLittleEndian):
    ds = base(name, "1.2.840.10008.5.1.4.1.1.7", syntax)
    ds.Modality, ds.SamplesPerPixel, ds.PhotometricInterpretation, ds.PlanarConfiguration = "OT", samples, photometric, 0
    ds.Rows, ds.Columns = rows, cols
    ds.BitsAllocated, ds.BitsStored, ds.HighBit, ds.PixelRepresentation = 8, 8, 7, 0
    ds.PixelData = pixels
    if syntax == RLELossless:
        ds["PixelData"].is_undefined_length = True
    ds.save_as(f"{tmp}/{name}/{name}.dcm", write_like_original=False)

def seg(name, rows, cols, positions, pixels, spacing=None):
    ds = base(name, "1.2.840.10008.5.1.4.1.1.66.4")
    ds.Modality, ds.SamplesPerPixel, ds.PhotometricInterpretation = "SEG", 1, "MONOCHROME2"
    ds.Rows, ds.Columns = rows, cols
    ds.BitsAllocated, ds.BitsStored, ds.HighBit, ds.PixelRepresentation = 1, 1, 0, 0
    ds.SegmentationType = "BINARY"
    s = Dataset()
    s.SegmentNumber, s.SegmentLabel, s.SegmentAlgorithmType = 1, "Organ", "MANUAL"
    ds.SegmentSequence = Sequence([s])
    measures = Dataset()
    measures.PixelSpacing = [1, 1]
    if spacing:
        measures.SpacingBetweenSlices = spacing
    orientation = Dataset()
    orientation.ImageOrientationPatient = [1, 0, 0, 0, 1, 0]
    shared = Dataset()
    shared.PixelMeasuresSequence, shared.PlaneOrientationSequence = Sequence([measures]), Sequence([orientation])
    ds.SharedFunctionalGroupsSequence = Sequence([shared])
    frames = []
    for z in positions:
        f, p, i = Dataset(), Dataset(), Dataset()
        p.ImagePositionPatient = [0, 0, z]
        i.ReferencedSegmentNumber = 1
        f.PlanePositionSequence, f.SegmentIdentificationSequence = Sequence([p]), Sequence([i])
        frames.append(f)
    ds.PerFrameFunctionalGroupsSequence = Sequence(frames)
    ds.NumberOfFrames = len(frames)
    ds.PixelData = pixels
    ds.save_as(f"{tmp}/{name}/{name}.dcm", write_like_original=False)

# Two frames 5 m apart on a 0.01 mm grid: half a million empty slices of
# 256 x 256 (32 GB) claimed by 16 kB of pixels.
seg("seg_far", 256, 256, [0, 5000], bytes(2 * 256 * 256 // 8), spacing=0.01)
# 400 frames of 512 x 512 claimed, 16 bytes of pixels.
seg("seg_short", 512, 512, [float(k) for k in range(400)], bytes(16))
# A frame between the slices of a 2 mm grid.
seg("seg_offgrid", 4, 4, [0, 2, 3], bytes(6), spacing=2)
# 65535 x 65535 RGB pixels (12 GB) claimed, 12 bytes held.
colour("rgb_short", 65535, 65535, bytes(12))
# Three samples per pixel called MONOCHROME2.
colour("rgb_mono", 2, 2, bytes(12), photometric="MONOCHROME2")
# An RLE frame whose header claims 65538 segments (a colour frame has 3).
colour("rgb_rle_segments", 2, 2, encapsulate([struct.pack("<16I", 65538, 64, *([0] * 14)) + bytes(16)]),
       syntax=RLELossless)
PY
refused 1 100 10 "a SEG whose two frames lie 5 m apart on a 0.01 mm grid" -- "$VOXFLOW" info "$TMP/seg_far/seg_far.dcm"
contains "$TMP/err" "seg_far.dcm: the frames span 5000 mm in steps of 0.01 mm: 500001 slices for 2 frames (at most 2048)" \
  "names the file and the claim"
refused 1 100 10 "a SEG of 400 frames of 512 x 512 with 16 bytes of pixels" -- "$VOXFLOW" info "$TMP/seg_short/seg_short.dcm"
contains "$TMP/err" "seg_short.dcm: holds 16 bytes of pixels, its 400 frames of 1 bit need 13107200" "names the file and the sizes"
refused 1 100 10 "a SEG frame between the slices" -- "$VOXFLOW" info "$TMP/seg_offgrid/seg_offgrid.dcm"
contains "$TMP/err" "seg_offgrid.dcm: frame 3 lies 1 mm off the grid of slices 2 mm apart from frame 1" "names the frame"
refused 1 200 10 "an RGB file claiming 65535 x 65535 pixels with 12 bytes" -- "$VOXFLOW" info "$TMP/rgb_short/rgb_short.dcm"
contains "$TMP/err" "rgb_short.dcm: holds 12 bytes of pixels, its header says 12884508675" "names the file, refused before allocating"
refused 1 100 10 "three samples per pixel called MONOCHROME2" -- "$VOXFLOW" info "$TMP/rgb_mono/rgb_mono.dcm"
contains "$TMP/err" "rgb_mono.dcm: Photometric Interpretation MONOCHROME2 has 1 sample per pixel, but Samples per Pixel is 3" \
  "names the file and the mismatch"
refused 1 100 10 "an RLE colour frame claiming 65538 segments" -- "$VOXFLOW" info "$TMP/rgb_rle_segments/rgb_rle_segments.dcm"
contains "$TMP/err" "rgb_rle_segments.dcm: RLE fragment 1 has 65538 segments, not 3" "names the file and the count"
finish
