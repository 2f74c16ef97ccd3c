"""Peers: the test data nibabel and pydicom ship (Debian's python3-nibabel,
python3-pydicom; scripts/install-deps.sh installs them) read by Voxflow and
by them, file by file: dimensions, values and the voxel-centre geometry must
agree. A file Voxflow refuses is listed with Voxflow's reason (printed, and
the reason must name the file); a file read differently fails the test:
never a silently different value. Skipped, saying so, where a peer is not
installed."""
import json
import pathlib
import shutil
import warnings

import numpy as np
import pytest

import voxflow
from conftest import run_voxflow

nibabel = pytest.importorskip("nibabel", reason="python3-nibabel is not installed (scripts/install-deps.sh)")
pydicom = pytest.importorskip("pydicom", reason="python3-pydicom is not installed (scripts/install-deps.sh)")

NIBABEL_DATA = pathlib.Path(nibabel.__file__).parent / "tests" / "data"
PYDICOM_DATA = pathlib.Path(pydicom.__file__).parent / "data" / "test_files"

def read_with_voxflow(path):
    """The steps of `path` as Voxflow reads it, placed as in the file; or the
    reason it is refused."""
    ws = {"format": "voxflow-workspace", "version": 1,
          "processors": [{"id": "source", "type": "VolumeSource",
                          "properties": {"source": "file", "file": str(path), "placement": "file"}},
                         {"id": "raycaster", "type": "RayCaster"},
                         {"id": "canvas", "type": "Canvas", "properties": {"size": [2, 2]}}],
          "connections": [["source.volume", "raycaster.volume"], ["raycaster.image", "canvas.image"]]}
    net = voxflow.loads(json.dumps(ws))
    try:
        net.render("canvas")
    except voxflow.RenderError:
        return None, net["source"].error or net["source"].status
    seq = net["source"].output("sequence")
    return [seq[i] for i in range(len(seq))], None


def index_to_world(volume):
    """Voxel index (i, j, k) -> world, from Voxflow's unit-cube model_to_world."""
    z, y, x = volume.shape
    m = np.asarray(volume.model_to_world, dtype=float)
    to_model = np.diag([1.0 / x, 1.0 / y, 1.0 / z, 1.0])
    to_model[:3, 3] = [0.5 / x, 0.5 / y, 0.5 / z]
    return m @ to_model


class Ledger:
    """What each file came to: same, refused (with why), or different."""

    def __init__(self, peer):
        self.peer, self.same, self.refused, self.different = peer, [], [], []

    def report(self):
        print(f"\n{self.peer}: {len(self.same)} read the same, {len(self.refused)} refused, "
              f"{len(self.different)} different")
        for name, why in self.refused:
            print(f"  refused {name}: {why}")
        for name, why in self.different:
            print(f"  DIFFERENT {name}: {why}")


def nifti_files():
    names = sorted(p for p in NIBABEL_DATA.iterdir()
                   if p.name.endswith((".nii", ".nii.gz", ".hdr", ".hdr.gz")))
    return names


def compare_nifti(path, ledger):
    warnings.simplefilter("ignore")
    try:
        img = nibabel.load(str(path))
    except Exception:
        return  # nibabel does not read it either
    if not isinstance(img, (nibabel.Nifti1Image, nibabel.Nifti2Image, nibabel.Nifti1Pair, nibabel.Nifti2Pair)):
        steps, why = read_with_voxflow(path)
        if steps is not None:
            ledger.different.append((path.name, f"read, though nibabel reads it as {type(img).__name__}"))
        else:
            ledger.refused.append((path.name, why))
        return
    try:
        data = np.asarray(img.get_fdata(dtype=np.float64))
    except Exception:
        return  # a pair's header without its .img: nibabel reads no voxels either
    steps, why = read_with_voxflow(path)
    if steps is None:
        ledger.refused.append((path.name, why))
        return
    if data.ndim == 3:
        data = data[..., np.newaxis]
    problems = []
    if len(steps) != data.shape[3]:
        problems.append(f"{len(steps)} steps, nibabel {data.shape[3]}")
    for t, step in enumerate(steps[: data.shape[3]]):
        ours = np.asarray(step.array, dtype=np.float64).transpose(2, 1, 0)
        theirs = data[..., t]
        if ours.shape != theirs.shape:
            problems.append(f"step {t}: shape {ours.shape}, nibabel {theirs.shape}")
            continue
        scale = max(1.0, float(np.nanmax(np.abs(theirs))))
        if not np.allclose(ours, theirs, rtol=1e-6, atol=1e-6 * scale, equal_nan=True):
            problems.append(f"step {t}: values differ by up to {np.nanmax(np.abs(ours - theirs))}")
    code = int(img.header["sform_code"]) or int(img.header["qform_code"])
    if code > 0 and not problems:
        ras = np.diag([-1.0, -1.0, 1.0, 1.0]) @ index_to_world(steps[0])
        # nibabel keeps the file's units; these files are all in mm.
        if not np.allclose(ras, img.affine, atol=1e-3 * max(1.0, np.abs(img.affine).max())):
            problems.append(f"voxel-centre affine\n{ras}\nnibabel\n{img.affine}")
    (ledger.different if problems else ledger.same).append((path.name, "; ".join(problems)) if problems else path.name)


def test_every_nifti_nibabel_reads_is_read_the_same():
    ledger = Ledger("nibabel")
    for path in nifti_files():
        compare_nifti(path, ledger)
    ledger.report()
    assert not ledger.different, ledger.different
    assert len(ledger.same) >= 7, ledger.same
    for name, why in ledger.refused:
        assert why and name.split(".")[0] in why, (name, why)


def dicom_expected(ds):
    """pydicom's frames (frames, rows, cols) with the modality rescale applied,
    and the index -> LPS affine the file states (None where it has no plane)."""
    arr = np.asarray(ds.pixel_array, dtype=np.float64)
    frames = int(getattr(ds, "NumberOfFrames", 1) or 1)
    if frames == 1:
        arr = arr[np.newaxis]
    slope = float(getattr(ds, "RescaleSlope", 1) or 1)
    intercept = float(getattr(ds, "RescaleIntercept", 0) or 0)
    arr = arr * slope + intercept
    affine = None
    if "ImagePositionPatient" in ds and "ImageOrientationPatient" in ds and "PixelSpacing" in ds:
        o = np.array([float(v) for v in ds.ImageOrientationPatient])
        row, col = o[:3], o[3:]
        normal = np.cross(row, col)
        ps = [float(v) for v in ds.PixelSpacing]
        affine = np.eye(4)
        affine[:3, 0] = row * ps[1]
        affine[:3, 1] = col * ps[0]
        affine[:3, 2] = normal
        affine[:3, 3] = [float(v) for v in ds.ImagePositionPatient]
        offsets = getattr(ds, "GridFrameOffsetVector", None)
        if offsets is not None and frames > 1:
            affine[:3, 2] = normal * (float(offsets[1]) - float(offsets[0]))
    return arr, affine


# JPEG baseline goes through two decoders (GDCM's IJG libjpeg, Pillow's
# libjpeg-turbo) whose inverse DCT and chroma upsampling differ by a few
# levels; every other colour file is the same to the level. Measured on
# every sample in processors/medical_io/tests/unit/test_dicom_colour_peers.cpp.
JPEG_BASELINE = "1.2.840.10008.1.2.4.50"
JPEG_TOLERANCE = 8


def colour_expected(ds):
    """pydicom's colour frames (frames, rows, cols, 3) as RGB: YBR converted
    with pydicom's own convert_color_space."""
    from pydicom.pixel_data_handlers.util import convert_color_space
    arr = np.asarray(ds.pixel_array)
    pi = str(ds.PhotometricInterpretation)
    if pi in ("YBR_FULL", "YBR_FULL_422"):
        arr = convert_color_space(arr, pi, "RGB")
    frames = int(getattr(ds, "NumberOfFrames", 1) or 1)
    return arr.reshape(frames, int(ds.Rows), int(ds.Columns), 3).astype(np.float64)


def compare_colour_dicom(path, ds, workdir, ledger):
    """A colour file through `voxflow info`: 3 channels, the frames, and the
    smallest and largest sample pydicom gives (the Python module does not
    show a volume's channels yet; the C++ peer test compares every sample)."""
    try:
        expected = colour_expected(ds)
    except Exception:
        return  # pydicom cannot decode it here (no handler)
    folder = workdir / path.stem
    folder.mkdir()
    shutil.copy(path, folder / path.name)
    info = run_voxflow("info", "--quiet", folder / path.name, check=False)
    if info.returncode != 0:
        ledger.refused.append((path.name, info.stderr.strip()))
        return
    j = json.loads(info.stdout)
    frames, rows, columns = expected.shape[:3]
    problems = []
    if j["channels"] != 3:
        problems.append(f"{j['channels']} channels, pydicom 3")
    if j["dimensions"] != [columns, rows, 1] or j["timesteps"] != frames:
        problems.append(f"{j['timesteps']} steps of {j['dimensions']}, pydicom {frames} of {[columns, rows, 1]}")
    tolerance = JPEG_TOLERANCE if str(ds.file_meta.TransferSyntaxUID) == JPEG_BASELINE else 0
    if abs(j["min"] - expected.min()) > tolerance or abs(j["max"] - expected.max()) > tolerance:
        problems.append(f"samples {j['min']}..{j['max']}, pydicom {expected.min()}..{expected.max()}")
    if problems:
        ledger.different.append((path.name, "; ".join(problems)))
    else:
        ledger.same.append(path.name)


def compare_dicom(path, workdir, ledger):
    try:
        ds = pydicom.dcmread(str(path))
        colour = int(getattr(ds, "SamplesPerPixel", 1) or 1) == 3
        if not colour:
            expected, affine = dicom_expected(ds)
    except Exception:
        return  # pydicom cannot decode it here (no handler, not an image)
    if colour:
        return compare_colour_dicom(path, ds, workdir, ledger)
    # One file alone in a folder: Voxflow reads a file's whole series.
    folder = workdir / path.stem
    folder.mkdir()
    shutil.copy(path, folder / path.name)
    steps, why = read_with_voxflow(folder / path.name)
    if steps is None:
        ledger.refused.append((path.name, why))
        return
    ours = np.concatenate([np.asarray(s.array, dtype=np.float64) for s in steps])
    problems = []
    if ours.shape != expected.shape:
        problems.append(f"{len(steps)} steps of {steps[0].shape}, pydicom {expected.shape}")
    elif not np.allclose(ours, expected, rtol=1e-6, atol=1e-6 * max(1.0, np.abs(expected).max())):
        problems.append(f"values differ: max {ours.max()}, pydicom {expected.max()}")
    if affine is not None and not problems and len(steps) == 1:
        mine = index_to_world(steps[0])
        columns = [0, 1, 3] + ([2] if expected.shape[0] > 1 else [])
        if not np.allclose(mine[:3, columns], affine[:3, columns], atol=1e-3):
            problems.append(f"voxel-centre affine\n{mine}\nfrom the file\n{affine}")
    if problems:
        ledger.different.append((path.name, "; ".join(problems)))
    else:
        ledger.same.append(path.name)


def test_every_dicom_pydicom_decodes_is_read_the_same(tmp_path):
    ledger = Ledger("pydicom")
    for path in sorted(PYDICOM_DATA.glob("*.dcm")):
        compare_dicom(path, tmp_path, ledger)
    ledger.report()
    assert not ledger.different, ledger.different
    # 11 greyscale files, and the 8 colour ones pydicom decodes without Pillow.
    assert len(ledger.same) >= 19, ledger.same
    for name, why in ledger.refused:
        assert why and path_named(name, why), (name, why)


def path_named(name, why):
    return name in why or pathlib.Path(name).stem in why
