"""voxflow.read_volume / read_series: a volume read in one line, with its
geometry in the terms nibabel, SimpleITK and pydicom use (origin = the
first voxel's centre, direction, spacing, orientation codes) and checked
against what pydicom reads from the same DICOM series; Volume.like; and the
refusals of spacing and matrices that contradict each other."""
import os
import pathlib

import numpy as np
import pytest

import voxflow

SOURCE_DIR = pathlib.Path(os.environ.get("VOXFLOW_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
DATA = pathlib.Path(os.environ.get("VOXFLOW_DATA_DIR", SOURCE_DIR / "data-cache"))
DICOM = DATA / "dicom"


def dicom_series():
    if not (DICOM / "brain_020.dcm").is_file():
        pytest.skip(f"{DICOM}/brain_*.dcm is missing (run scripts/fetch-data.sh)")
    return DICOM


def test_read_volume_matches_the_dicom_positions_pydicom_reads():
    pydicom = pytest.importorskip("pydicom", reason="python3-pydicom is not installed (scripts/install-deps.sh)")
    folder = dicom_series()
    vol = voxflow.read_volume(folder)
    slices = [pydicom.dcmread(str(f)) for f in sorted(folder.glob("brain_*.dcm"))]
    row_dir = np.array(slices[0].ImageOrientationPatient[:3], float)  # along a row: increasing column index i
    col_dir = np.array(slices[0].ImageOrientationPatient[3:], float)  # down a column: increasing row index j
    normal = np.cross(row_dir, col_dir)
    slices.sort(key=lambda s: float(np.dot(normal, np.array(s.ImagePositionPatient, float))))
    positions = np.array([s.ImagePositionPatient for s in slices], float)
    row_spacing, col_spacing = (float(v) for v in slices[0].PixelSpacing)  # between rows, between columns

    assert vol.shape == (len(slices), slices[0].Rows, slices[0].Columns)
    # The first voxel's centre is the first slice's ImagePositionPatient (LPS mm: DICOM's own frame).
    assert np.allclose(vol.origin, positions[0], atol=1e-3)
    assert np.allclose(vol.direction[:, 0], row_dir, atol=1e-4)
    assert np.allclose(vol.direction[:, 1], col_dir, atol=1e-4)
    assert np.allclose(vol.spacing[:2], (col_spacing, row_spacing), rtol=1e-5)
    # Every voxel centre lies where pydicom's geometry puts it: corners of
    # every slice, through origin + direction @ (spacing * index) and
    # through index_to_world alike. The positions in the files are rounded
    # to 0.1 mm, the volume's slices evenly spaced: within 0.1 mm.
    m = vol.index_to_world
    for k, pos in enumerate(positions):
        for i, j in ((0, 0), (vol.shape[2] - 1, 0), (0, vol.shape[1] - 1), (vol.shape[2] - 1, vol.shape[1] - 1)):
            expected = pos + i * col_spacing * row_dir + j * row_spacing * col_dir
            by_geometry = np.array(vol.origin) + vol.direction @ (np.array(vol.spacing) * (i, j, k))
            by_matrix = (m @ np.array([i, j, k, 1.0]))[:3]
            assert np.allclose(by_geometry, expected, atol=0.1), (k, i, j, by_geometry, expected)
            assert np.allclose(by_matrix, by_geometry, atol=1e-3)
    # The slices are stacked along the measured step between positions.
    step = (positions[-1] - positions[0]) / (len(positions) - 1)
    assert np.allclose(vol.direction[:, 2] * vol.spacing[2], step, atol=0.01)
    # The values are the files' pixels (rescaled as pydicom does).
    for k in (0, len(slices) // 2, len(slices) - 1):
        s = slices[k]
        pixels = s.pixel_array.astype(float) * float(getattr(s, "RescaleSlope", 1)) + float(getattr(s, "RescaleIntercept", 0))
        assert np.array_equal(vol.array[k].astype(float), pixels), k
    # Rows along +x (left), columns tilted toward posterior, slices toward superior.
    assert vol.orientation == "LPS"
    assert vol.channels == 1 and vol.labels is None and not vol.is_label_map


def test_placement_centred_keeps_the_orientation_and_moves_the_centre():
    folder = dicom_series()
    placed = voxflow.read_volume(folder)
    centred = voxflow.read_volume(folder, placement="centred")
    assert np.allclose(centred.direction, placed.direction) and centred.spacing == placed.spacing
    centre = centred.index_to_world @ np.array([*(np.array(centred.shape[::-1]) - 1) / 2.0, 1.0])
    assert np.allclose(centre[:3], 0.0, atol=1e-3)
    with pytest.raises(ValueError, match=r"placement must be 'file' .* or 'centred' .*got 'centered' \(did you mean 'centred'\?\)"):
        voxflow.read_volume(folder, placement="centered")


def test_read_series_is_a_python_sequence_of_the_steps():
    folder = dicom_series()
    seq = voxflow.read_series(folder, series=0)
    assert len(seq) == 1 and seq[-1].shape == seq[0].shape
    assert isinstance(seq[0:1], voxflow.VolumeSequence)
    assert "1 step of 256x256x20 int16" in repr(seq)


def test_read_volume_of_a_time_series_names_read_series(tmp_path):
    steps = [np.full((2, 3, 4), v, np.uint8) for v in range(3)]
    path = tmp_path / "series.nii"
    write_nifti(path, np.stack(steps, axis=-1).transpose(2, 1, 0, 3))
    with pytest.raises(ValueError, match=r"holds 3 time steps: read it with voxflow.read_series"):
        voxflow.read_volume(path)
    seq = voxflow.read_series(path)
    assert [int(s.array.max()) for s in seq] == [0, 1, 2]
    assert [int(s.array.max()) for s in seq[::-1]] == [2, 1, 0]


def write_nifti(path, data_xyz_t, affine_ras=None):
    """A minimal NIfTI-1 (.nii) of uint8 data indexed (x, y, z[, t]), with an sform."""
    import struct

    dims = data_xyz_t.shape
    header = bytearray(348)
    struct.pack_into("<i", header, 0, 348)
    dim = [len(dims)] + list(dims) + [1] * (7 - len(dims))
    struct.pack_into("<8h", header, 40, *dim)
    struct.pack_into("<h", header, 70, 2)     # datatype uint8
    struct.pack_into("<h", header, 72, 8)     # bitpix
    a = np.eye(4) if affine_ras is None else affine_ras
    struct.pack_into("<8f", header, 76, 1, *np.linalg.norm(a[:3, :3], axis=0), 1, 0, 0, 0)
    struct.pack_into("<f", header, 108, 352)  # vox_offset
    struct.pack_into("<h", header, 254, 2)    # sform_code: aligned
    for r in range(3):
        struct.pack_into("<4f", header, 280 + 16 * r, *a[r])
    header[344:348] = b"n+1\0"
    with open(path, "wb") as f:
        f.write(bytes(header) + b"\0" * 4 + np.asfortranarray(data_xyz_t).tobytes(order="F"))


def test_nifti_geometry_is_lps_with_the_first_voxel_centre_as_origin(tmp_path):
    # An sform (RAS) of 2 x 3 x 4 mm voxels, the first voxel's centre at RAS (10, 20, 30).
    ras = np.array([[2.0, 0, 0, 10], [0, 3.0, 0, 20], [0, 0, 4.0, 30], [0, 0, 0, 1]])
    path = tmp_path / "ras.nii"
    write_nifti(path, np.arange(5 * 6 * 7, dtype=np.uint8).reshape(5, 6, 7), ras)
    vol = voxflow.read_volume(str(path))
    assert vol.shape == (7, 6, 5)
    assert np.allclose(vol.spacing, (2, 3, 4))
    assert np.allclose(vol.origin, (-10, -20, 30))  # RAS -> LPS flips x and y
    assert np.allclose(vol.direction, np.diag([-1, -1, 1]))
    assert vol.orientation == "RAS"  # i points right, j anterior: the letters name where axes point
    # The unit cube of model_to_world reaches half a voxel beyond the outer centres.
    corner = vol.model_to_world @ np.array([0, 0, 0, 1.0])
    assert np.allclose(corner[:3], np.array(vol.origin) - vol.direction @ (np.array(vol.spacing) / 2))


def test_reading_refuses_clearly(tmp_path):
    with pytest.raises(voxflow.ReadError, match="nothing-here.nii"):
        voxflow.read_volume(tmp_path / "nothing-here.nii")
    with pytest.raises(TypeError, match=r"path must be a file or folder name \(str or os.PathLike\), got 12 \(int\)"):
        voxflow.read_volume(12)
    with pytest.raises(TypeError, match=r"series must be a whole number|series \(an index"):
        voxflow.read_volume(tmp_path, series=1.5)
    with pytest.raises(TypeError, match=r"read_volume\(\) takes .*there is no argument 'placment' \(did you mean 'placement'\?\)"):
        voxflow.read_volume(tmp_path, placment="file")


def test_volume_geometry_from_origin_and_direction():
    direction = np.array([[0.0, -1, 0], [1, 0, 0], [0, 0, 1]])  # i along +y, j along -x
    vol = voxflow.Volume(np.zeros((4, 3, 2), np.int16), spacing=(0.5, 2, 3), origin=(1, 2, 3), direction=direction)
    assert vol.origin == (1.0, 2.0, 3.0) and vol.spacing == (0.5, 2.0, 3.0)
    assert np.allclose(vol.direction, direction)
    assert vol.orientation == "PRS"
    i, j, k = 1, 2, 3
    assert np.allclose((vol.index_to_world @ [i, j, k, 1])[:3], np.array([1, 2, 3]) + direction @ ([0.5, 2, 3] * np.array([i, j, k])))
    assert "origin (1, 2, 3) mm, PRS" in repr(vol)
    # Without an origin the volume is centred at the world origin, as by default.
    centred = voxflow.Volume(np.zeros((4, 3, 2), np.int16), spacing=(0.5, 2, 3), direction=direction)
    assert np.allclose(centred.model_to_world @ [0.5, 0.5, 0.5, 1], [0, 0, 0, 1])


def test_spacing_follows_the_matrix_and_contradictions_are_refused():
    m = np.diag([200.0, 300.0, 400.0, 1.0])  # 100 mm per voxel over a 2 x 3 x 4 grid... in x only
    array = np.zeros((4, 3, 2), np.uint8)
    # Left out, spacing is what the matrix implies.
    assert voxflow.Volume(array, model_to_world=m).spacing == (100.0, 100.0, 100.0)
    # Given and agreeing: accepted.
    assert voxflow.Volume(array, spacing=(100, 100, 100), model_to_world=m).spacing == (100.0, 100.0, 100.0)
    with pytest.raises(ValueError, match=r"spacing \(1, 2, 3\) disagrees with model_to_world, whose axes make the "
                                         r"voxels \(100, 100, 100\) mm apart"):
        voxflow.Volume(array, spacing=(1, 2, 3), model_to_world=m)
    with pytest.raises(ValueError, match="not affine|degenerate"):
        voxflow.Volume(array, spacing=(1, 2, 3), model_to_world=np.zeros((4, 4)))
    zero_axes = np.zeros((4, 4))
    zero_axes[3, 3] = 1
    with pytest.raises(ValueError, match=r"degenerate \(determinant 0\)"):
        voxflow.Volume(array, model_to_world=zero_axes)
    with pytest.raises(TypeError, match=r"spacing must be 3 numbers \(mm per voxel along x, y, z\), got None"):
        voxflow.Volume(array, spacing=None)
    with pytest.raises(TypeError, match=r"spacing must be 3 numbers .*got 'abc' \(str\)"):
        voxflow.Volume(array, spacing="abc")
    with pytest.raises(ValueError, match=r"spacing must be 3 numbers .*got 2"):
        voxflow.Volume(array, spacing=(1, 2))
    with pytest.raises(ValueError, match=r"spacing must be positive and finite"):
        voxflow.Volume(array, spacing=(1, 0, 1))
    with pytest.raises(ValueError, match="model_to_world or origin/direction, not both"):
        voxflow.Volume(array, model_to_world=m, origin=(0, 0, 0))
    with pytest.raises(ValueError, match="not a unit vector"):
        voxflow.Volume(array, direction=np.eye(3) * 2)
    with pytest.raises(TypeError, match=r"spacing must be 3 numbers .*got None"):
        voxflow.Network().add("VolumeInput").set_volume(array, spacing=None)


def test_like_places_new_data_exactly_as_the_reference():
    ref = voxflow.Volume(np.arange(24, dtype=np.int16).reshape(4, 3, 2), spacing=(0.5, 2, 3), origin=(5, 6, 7),
                         direction=np.diag([-1.0, 1, -1]))
    mask = voxflow.Volume.like(ref, (ref.array > 10).astype(np.uint8), labels=[{"value": 1, "name": "bright"}])
    assert mask.shape == ref.shape and mask.dtype == "uint8"
    assert np.array_equal(mask.model_to_world, ref.model_to_world) and mask.spacing == ref.spacing
    assert mask.origin == ref.origin and mask.orientation == ref.orientation == "RPI"
    assert mask.is_label_map and mask.labels[0]["name"] == "bright" and mask.labels[0]["value"] == 1
    assert len(mask.labels[0]["color"]) == 4
    with pytest.raises(ValueError, match=r"Volume.like: the array's grid \(4, 3, 3\) is not the reference's"):
        voxflow.Volume.like(ref, np.zeros((4, 3, 3), np.uint8))
    with pytest.raises(ValueError, match="a label map holds integers, not float32"):
        voxflow.Volume.like(ref, ref.array.astype(np.float32), labels={1: "x"})


def test_channels_are_an_axis_of_the_array():
    rgb = np.arange(4 * 3 * 2 * 3, dtype=np.uint8).reshape(4, 3, 2, 3)
    vol = voxflow.Volume(rgb)
    assert vol.channels == 3 and vol.shape == (4, 3, 2)
    assert vol.array.shape == (4, 3, 2, 3) and np.array_equal(vol.array, rgb)
    assert "x 3 channels" in repr(vol)


def test_label_maps_of_several_layers_and_beyond_16_bits():
    # Two layers (a channel each) of overlapping segments, both value 1, and
    # uint32 values beyond 16 bits: every voxel and label as given.
    layers = np.zeros((4, 3, 2, 2), np.uint32)
    layers[:, :, 0, 0] = 1            # the organ, layer 0
    layers[1:3, 1, :, 1] = 1          # the tumour over it, layer 1
    layers[3, 2, 1, 1] = 70000        # a label beyond 16 bits
    vol = voxflow.Volume(layers, labels=[{"value": 1, "name": "organ", "layer": 0},
                                         {"value": 1, "name": "tumour", "layer": 1},
                                         {"value": 70000, "name": "wide", "layer": 1}])
    assert vol.dtype == "uint32" and vol.channels == 2 and vol.is_label_map
    assert np.array_equal(vol.array, layers)
    assert [(l["layer"], l["value"], l["name"]) for l in vol.labels] == [(0, 1, "organ"), (1, 1, "tumour"),
                                                                         (1, 70000, "wide")]
    with pytest.raises(ValueError, match=r"label 1 \('x'\) is in layer 2, but the label map has 2 layers"):
        voxflow.Volume(layers, labels=[{"value": 1, "name": "x", "layer": 2}])
