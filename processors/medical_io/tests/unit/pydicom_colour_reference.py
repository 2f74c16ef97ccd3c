"""The colour files of pydicom's test data as pydicom decodes them, for the
peer check in test_dicom_colour_peers.cpp: each file pydicom decodes whose
Samples per Pixel is 3, converted to RGB with pydicom's own
convert_color_space where it is YBR_FULL or YBR_FULL_422 (and where a lossy
JPEG labelled RGB holds YCbCr by its own markers, which pydicom 2.3 leaves
unconverted: see jpeg_is_ycbcr), written as raw
little-endian samples (frames, rows, columns, r g b) beside a manifest.

usage: pydicom_colour_reference.py OUTPUT_FOLDER
Exits 77 when pydicom (python3-pydicom) is not installed."""
import json
import pathlib
import sys
import warnings

try:
    import numpy as np
    import pydicom
    from pydicom.pixel_data_handlers.util import convert_color_space
except ImportError:
    sys.exit(77)

JPEG_LOSSY = ("1.2.840.10008.1.2.4.50", "1.2.840.10008.1.2.4.51")


def jpeg_is_ycbcr(frame):
    """libjpeg's rule for a 3-component stream: a JFIF marker, an Adobe
    marker with transform 1, or neither and component ids 1, 2, 3."""
    i, jfif, adobe = 2, False, None
    while i + 4 <= len(frame) and frame[i] == 0xFF:
        marker = frame[i + 1]
        length = int.from_bytes(frame[i + 2:i + 4], "big")
        seg = frame[i + 4:i + 2 + length]
        if marker == 0xE0 and seg[:5] == b"JFIF\0":
            jfif = True
        if marker == 0xEE and seg[:5] == b"Adobe" and len(seg) >= 12:
            adobe = seg[11]
        if marker in (0xC0, 0xC1, 0xC2):
            if len(seg) < 15 or seg[5] != 3:
                return False
            if jfif:
                return True
            if adobe is not None:
                return adobe == 1
            return list(seg[6:15:3]) == [1, 2, 3]
        i += 2 + length
    return False


out = pathlib.Path(sys.argv[1])
out.mkdir(parents=True, exist_ok=True)
data = pathlib.Path(pydicom.__file__).parent / "data" / "test_files"
warnings.simplefilter("ignore")
manifest = []
for path in sorted(data.glob("*.dcm")):
    try:
        ds = pydicom.dcmread(str(path))
        if int(getattr(ds, "SamplesPerPixel", 1) or 1) != 3:
            continue
        arr = ds.pixel_array
    except Exception:
        continue  # not an image, or no decoder here (JPEG-LS, JPEG 2000 without a plug-in)
    pi = str(ds.PhotometricInterpretation)
    syntax = str(ds.file_meta.TransferSyntaxUID)
    if pi in ("YBR_FULL", "YBR_FULL_422"):
        arr = convert_color_space(arr, pi, "RGB")
    elif pi == "RGB" and syntax in JPEG_LOSSY:
        from pydicom.encaps import generate_pixel_data_frame
        if jpeg_is_ycbcr(next(generate_pixel_data_frame(ds.PixelData))):
            arr = convert_color_space(arr, "YBR_FULL", "RGB")
    frames = int(getattr(ds, "NumberOfFrames", 1) or 1)
    arr = np.asarray(arr).reshape(frames, int(ds.Rows), int(ds.Columns), 3)
    raw = out / (path.stem + ".rgb")
    arr.astype(arr.dtype.newbyteorder("<")).tofile(raw)
    manifest.append({"name": path.name, "path": str(path), "frames": frames, "rows": int(ds.Rows),
                     "columns": int(ds.Columns), "bytes": int(arr.dtype.itemsize), "photometric": pi,
                     "transfer_syntax": str(ds.file_meta.TransferSyntaxUID), "raw": str(raw)})
(out / "manifest.json").write_text(json.dumps(manifest, indent=1))
