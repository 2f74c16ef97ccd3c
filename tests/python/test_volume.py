"""numpy volumes into networks: every voxel type, spacing and transform,
time series with a shared data range, and geometry through a ray caster."""
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import voxflow

DTYPES = [np.uint8, np.int16, np.uint16, np.float32]


def pipeline(data, size=(64, 64), **kw):
    """VolumeInput -> RayCaster (MIP, linear ramp) -> Canvas."""
    net = voxflow.Network()
    net.add("VolumeInput", "vin").set_volume(data, **kw)
    rc = net.add("RayCaster", "rc")
    rc.mode = "mip"
    rc.camera = voxflow.Camera(eye=(0, 0, 400), center=(0, 0, 0), up=(0, 1, 0), fov=30)
    rc.transfer_function = [(0.0, (1, 1, 1, 0)), (1.0, (1, 1, 1, 1))]
    net.add("Canvas", "canvas").size = size
    net.connect("vin.volume", "rc.volume")
    net.connect("rc.image", "canvas.image")
    return net


@pytest.mark.parametrize("dtype", DTYPES)
def test_volume_round_trips_through_a_network(dtype):
    rng = np.random.default_rng(7)
    info = np.iinfo(dtype) if np.issubdtype(dtype, np.integer) else None
    lo, hi = (info.min, info.max) if info else (-1000.0, 1000.0)
    array = rng.uniform(lo, hi, size=(5, 6, 7)).astype(dtype)
    # Axes of shape * spacing (7 x 0.5, 6 x 0.25, 5 x 2 mm): a matrix that agrees with the spacing.
    m2w = np.array([[3.5, 0, 0, -3], [0, 1.5, 0, 4], [0, 0, 10.0, 5], [0, 0, 0, 1]])
    vol = voxflow.Volume(array, spacing=(0.5, 0.25, 2.0), model_to_world=m2w)
    assert vol.shape == (5, 6, 7) and vol.dtype == np.dtype(dtype).name
    assert not np.shares_memory(vol.array, array)  # copied once, into the volume
    net = pipeline(vol, size=(16, 16))
    net.render("canvas")
    out = net["vin"].output("volume")
    assert np.shares_memory(out.array, vol.array)  # the network shares it: no second copy
    assert np.array_equal(out.array, array) and out.array.dtype == dtype
    assert out.spacing == (0.5, 0.25, 2.0)
    assert np.allclose(out.model_to_world, m2w)
    assert out.value_range == (float(array.min()), float(array.max()))
    assert out.data_range == out.value_range


def test_default_transform_centres_the_volume_with_its_physical_size():
    vol = voxflow.Volume(np.zeros((4, 3, 2), np.uint8), spacing=(1.0, 2.0, 3.0))
    m = vol.model_to_world
    extent = np.array([2 * 1.0, 3 * 2.0, 4 * 3.0])  # x, y, z
    assert np.allclose(np.diag(m)[:3], extent) and np.allclose(m[:3, 3], -extent / 2)


def test_strided_and_byte_swapped_arrays_copy_correctly():
    base = np.arange(4 * 6 * 8, dtype=np.int16).reshape(4, 6, 8)
    view = base[:, ::2, ::-1]  # not contiguous
    assert np.array_equal(voxflow.Volume(view).array, view)
    swapped = base.astype(">i2")
    assert np.array_equal(voxflow.Volume(swapped).array, base)


def test_unsupported_arrays_are_refused_clearly():
    with pytest.raises(TypeError, match="float64 is not a voxel type: use uint8, int16, uint16, float32 or uint32"):
        voxflow.Volume(np.zeros((2, 2, 2)))
    with pytest.raises(ValueError, match=r"3-D array \(z, y, x\), got shape \(2, 2\)"):
        voxflow.Volume(np.zeros((2, 2), np.uint8))
    with pytest.raises(TypeError, match="must be a numpy array"):
        voxflow.Volume([[[1]]])
    with pytest.raises(TypeError, match="needs a VolumeInput"):
        voxflow.Network().add("Canvas").set_volume(np.zeros((2, 2, 2), np.uint8))


def test_hostile_shapes_placements_and_ranges_are_refused():
    # A broadcast view of 2^31 voxels along x costs no memory; its extent
    # used to be cast to int (negative) and the copy wrote past the buffer.
    wide = np.broadcast_to(np.zeros((1, 1, 1), np.uint8), (1, 1, 2**31))
    with pytest.raises(ValueError, match=r"at most 2\^31 - 1 voxels, got shape \(1, 1, 2147483648\)"):
        voxflow.Volume(wide)
    with pytest.raises(ValueError, match="runs backwards"):
        voxflow.Volume(np.zeros((2, 2, 2), np.uint8), data_range=(5, 1))
    with pytest.raises(ValueError, match="not finite"):
        voxflow.Volume(np.zeros((2, 2, 2), np.uint8), data_range=(0, float("nan")))
    m = np.eye(4)
    m[0, 3] = np.nan
    with pytest.raises(ValueError, match="holds a value that is not finite"):
        voxflow.Volume(np.zeros((2, 2, 2), np.uint8), model_to_world=m)


def test_two_threads_rendering_on_first_use_do_not_deadlock(tmp_path):
    """In a fresh interpreter (numpy's C API is set up on first use): two
    threads render at once, each with its own size on one network."""
    script = tmp_path / "race.py"
    script.write_text(textwrap.dedent("""
        import threading, numpy as np, voxflow
        net = voxflow.Network()
        net.add("VolumeInput", "vin").set_volume(np.ones((4, 4, 4), np.uint8))
        net.add("RayCaster", "rc")
        net.add("Canvas", "canvas")
        net.connect("vin.volume", "rc.volume")
        net.connect("rc.image", "canvas.image")
        sizes, wrong = [(8, 6), (6, 8)], []
        def run(size):
            for _ in range(5):
                image = net.render("canvas", size=size)
                if (image.width, image.height) != size:
                    wrong.append(((image.width, image.height), size))
        threads = [threading.Thread(target=run, args=(s,)) for s in sizes]
        [t.start() for t in threads]
        [t.join() for t in threads]
        assert not wrong, wrong
        print("done")
    """))
    result = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, timeout=120)
    assert result.returncode == 0 and "done" in result.stdout, result.stderr


def test_time_series_share_one_data_range():
    steps = [np.full((4, 4, 4), v, np.float32) for v in (1.0, 5.0, 3.0)]
    steps[0][0, 0, 0] = -2.0
    seq = voxflow.VolumeSequence(steps, times=[0.0, 0.5, 1.0], spacing=(2, 2, 2))
    assert len(seq) == 3 and seq.times == [0.0, 0.5, 1.0]
    for i in range(3):
        assert seq[i].data_range == (-2.0, 5.0)  # the union, as for a 4-D file
    assert seq[1].value_range == (5.0, 5.0)
    net = pipeline(steps, size=(8, 8))
    net["vin"].timestep = 1
    net.render("canvas")
    assert net["vin"].output("volume").value_range == (5.0, 5.0)
    assert len(net["vin"].output("sequence")) == 3
    net["vin"].timestep = 99  # clamped to the last step, as VolumeSource does
    net.render("canvas")
    assert net["vin"].output("volume").value_range == (3.0, 3.0)


def test_geometry_of_a_numpy_volume_in_the_image():
    # A bright slab in the low-x half and the low-y rows of a dark cube. The
    # default camera looks along -z with y up, so low x is left in the image
    # and low y is at the bottom (row 0 is the top).
    array = np.zeros((32, 32, 32), np.float32)
    array[:, :, :10] = 1.0   # x < 10
    array[:, :8, 20:] = 1.0  # y < 8, x >= 20
    net = pipeline(array, size=(64, 64), spacing=(4, 4, 4))
    img = net.render("canvas")
    alpha = img.color[..., 3].astype(int)
    # The volume spans 128 mm of the ~214 mm the camera sees at 400 mm.
    px = lambda mm: int(round(32 + mm / 214.4 * 64))  # world x/y (mm) -> column / (flipped) row
    assert alpha[32, px(-50)] == 255            # x = -50 mm: inside the x < 10 slab
    assert alpha[32, px(0)] == 0                # centre: dark
    assert alpha[px(50), px(40)] == 255         # y = -50 mm (bottom), x = 40 mm: the low-y block
    assert alpha[64 - px(50), px(40)] == 0      # y = +50 mm (top): dark
    # Moving the volume 40 mm right moves the slab with it.
    m = voxflow.Volume(array, spacing=(4, 4, 4)).model_to_world
    m[0, 3] += 40.0
    img2 = pipeline(array, size=(64, 64), spacing=(4, 4, 4), model_to_world=m).render("canvas")
    assert img2.color[32, px(-50), 3] == 0 and img2.color[32, px(-10), 3] == 255
