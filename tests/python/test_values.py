"""Values as Python reads and writes them: floats read back as written
(the shortest decimal of the float32 the property holds), in-place changes
of a camera or transfer function set the property, and the network's time
is checked against the steps there are."""
import json

import numpy as np
import pytest

import voxflow


@pytest.fixture
def net():
    net = voxflow.Network()
    net.add("VolumeSource", "source").phantom_size = 16
    net.add("RayCaster", "rc")
    net.add("Canvas", "canvas").size = (8, 8)
    net.connect("source.volume", "rc.volume")
    net.connect("rc.image", "canvas.image")
    return net


def float_property(handle):
    return next(p for p in handle.describe()["properties"] if p["type"] == "float")


def test_floats_read_back_as_written(net):
    rc = net["rc"]
    p = float_property(rc)
    for value in (0.2, 0.1, 1.3, p["max"] * 0.7):
        value = min(max(value, p["min"]), p["max"])
        rc[p["id"]] = value
        expected = float(np.float32(value))  # what a float32 holds...
        got = rc[p["id"]]
        assert np.float32(got) == np.float32(expected)
        assert got == float(repr(np.float32(value)))  # ...read back as its shortest decimal
    rc[p["id"]] = 0.2 if p["min"] <= 0.2 <= p["max"] else p["min"]
    assert repr(rc[p["id"]]) in ("0.2", repr(float(p["min"])))
    camera = rc.camera
    rc.camera = voxflow.Camera(eye=(0.1, 0.2, 300.3), fov=33.3)
    assert rc.camera.eye == (0.1, 0.2, 300.3) and rc.camera.fov == 33.3
    colour = next((p["id"] for p in rc.describe()["properties"] if p["type"] == "color"), None)
    if colour:
        rc[colour] = (0.1, 0.2, 0.3, 0.4)
        assert rc[colour] == (0.1, 0.2, 0.3, 0.4)
        with pytest.raises(TypeError):
            rc[colour][0] = 1.0  # a colour reads as a tuple: changing it in place raises
    # describe() and processors() give defaults and ranges the same way.
    for d in rc.describe()["properties"]:
        for key in ("default", "min", "max"):
            if isinstance(d.get(key), float):
                assert d[key] == float(repr(np.float32(d[key])))
    rc.camera = camera


def test_in_place_changes_of_a_camera_set_the_property(net):
    rc = net["rc"]
    rc.camera.eye = (0.0, 0.0, 550.0)
    assert rc.camera.eye == (0.0, 0.0, 550.0)
    cam = rc.camera
    cam.fov = 20.0
    assert rc.camera.fov == 20.0
    with pytest.raises(TypeError):
        rc.camera.eye[0] = 1.0  # a tuple: raises instead of doing nothing
    with pytest.raises(voxflow.PropertyError):
        rc.camera.fov = -5.0
    assert rc.camera.fov == 20.0 and cam.fov == 20.0  # a refused change leaves both as they were
    free = rc.camera.copy()
    free.fov = 40.0
    assert rc.camera.fov == 20.0  # a copy is not bound
    with pytest.raises(AttributeError, match="no field 'eyes'"):
        rc.camera.eyes = (1, 2, 3)


def test_a_python_processors_camera_is_bound_too():
    @voxflow.register
    class Viewer(voxflow.Processor):
        outports = [voxflow.Outport("volume", "Volume")]
        properties = [voxflow.CameraProperty("view", "View")]

        def process(self):
            return np.zeros((2, 2, 2), np.uint8)

    h = voxflow.Network().add("Viewer", "viewer")
    h.instance.view.fov = 12.5  # through the processor's own object
    assert h.view.fov == 12.5


def test_in_place_changes_of_a_transfer_function_set_the_property(net):
    rc = net["rc"]
    rc.transfer_function.keys = [(0.0, (1, 0, 0, 0)), (1.0, (1, 0, 0, 1))]
    assert rc.transfer_function.keys == ((0.0, (1.0, 0.0, 0.0, 0.0)), (1.0, (1.0, 0.0, 0.0, 1.0)))
    with pytest.raises(AttributeError):
        rc.transfer_function.keys.append((0.5, (1, 1, 1, 1)))  # a tuple: no silent no-op


def test_time_is_checked_against_the_steps_there_are():
    steps = [np.full((2, 2, 2), v, np.uint8) for v in range(8)]
    net = voxflow.Network()
    net.add("VolumeInput", "vin").set_volume(steps)
    net.add("TimeStepSelector", "select")
    net.connect("vin.sequence", "select.sequence")
    assert net.time is not None
    net.time = 7
    assert net.time == 7
    with pytest.raises(voxflow.PropertyError, match=r"time 99 is not a step of the series: select\.\w+ has 8 steps \(0..7\)"):
        net.time = 99
    with pytest.raises(voxflow.PropertyError, match=r"time -1 is not a step"):
        net.time = -1
    with pytest.raises(TypeError, match=r"time \(a step index\) must be a whole number, got 2.5"):
        net.time = 2.5
    assert net.time == 7
