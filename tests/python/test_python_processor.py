"""Processors written in Python: they run in networks, re-run only when
their inputs or properties change, turn their failures into a status, are
saved by type name, and load in the CLI with --python."""
import json
import pathlib

import numpy as np
import pytest

import cli_processors  # noqa: F401  (registers TestPattern and TestGain)
import voxflow
from conftest import read_png_rgba8, run_voxflow

HERE = pathlib.Path(__file__).resolve().parent


def chain():
    net = voxflow.Network()
    net.add("TestPattern", "pattern")
    net.add("TestGain", "gain")
    net.add("Canvas", "canvas")
    net.connect("pattern.image", "gain.image")
    net.connect("gain.image", "canvas.image")
    return net


def test_a_python_processor_computes_on_numpy_arrays():
    net = chain()
    img = net.render("canvas")
    assert img.shape == (6, 8)
    red = img.color_float[..., 0]
    assert np.allclose(red[0], np.linspace(0.0, 0.5, 8))  # gain 0.5 of the ramp
    assert np.allclose(img.color_float[:, 0, 1], np.linspace(0.0, 0.5, 6))
    assert np.allclose(img.depth[0], np.linspace(0.0, 0.9, 8))  # depth passed through
    assert isinstance(net["gain"].instance, cli_processors.TestGain)


def test_runs_only_when_inputs_or_properties_change():
    net = chain()
    net.render("canvas")
    net.render("canvas")
    assert (net["pattern"].run_count, net["gain"].run_count) == (1, 1)
    net["gain"].gain = 0.25  # its own property: it re-runs, its source does not
    img = net.render("canvas")
    assert (net["pattern"].run_count, net["gain"].run_count) == (1, 2)
    assert np.isclose(img.color_float[0, -1, 0], 0.25)
    net["gain"].gain = 0.25  # the same value: nothing changes
    net.render("canvas")
    assert net["gain"].run_count == 2
    net["pattern"].width = 4  # an input changes: both re-run
    assert net.render("canvas").shape == (6, 4)
    assert (net["pattern"].run_count, net["gain"].run_count) == (2, 3)


@pytest.mark.parametrize("fail, message", [
    ("raise", "ValueError: boom (" + str(HERE / "cli_processors.py") + " line 38, in process)"),
    ("shape", "H x W x 4 (RGBA), H x W x 3 (RGB) or H x W (grey), got shape (3, 5, 7)"),
    ("nothing", "process() put no data on outport 'image'"),
    ("type", "a str cannot go on outport 'image' (Image)"),
])
def test_failures_become_the_processor_status(fail, message):
    net = chain()
    net["gain"].fail = fail
    with pytest.raises(voxflow.RenderError) as e:
        net.render("canvas")
    assert message in net["gain"].error
    assert net["gain"].status.startswith("error: ")
    assert "gain (TestGain): error: " in str(e.value) and message in str(e.value)
    net["gain"].fail = "no"  # and it recovers, nothing crashed
    assert net.render("canvas").shape == (6, 8)
    assert net["gain"].error is None


def test_bad_declarations_are_refused_and_duplicates_replace_with_a_warning():
    # Registering a type again (a notebook re-running its cell) replaces it
    # (tests/python/test_reregister.py); a C++ type's name stays refused.
    with pytest.warns(voxflow.VoxflowWarning, match="processor type 'TestGain' registered again"):
        voxflow.register(cli_processors.TestGain)

    class Canvas(voxflow.Processor):
        def process(self):
            pass

    with pytest.raises(voxflow.NetworkError, match="'Canvas' is already registered"):
        voxflow.register(Canvas)

    class BadPort(voxflow.Processor):
        inports = [voxflow.Inport("x", "Mesh")]

        def process(self):
            pass

    with pytest.raises(ValueError, match="'Mesh' is not a data type"):
        voxflow.register(BadPort)

    class BadDefault(voxflow.Processor):
        properties = [voxflow.IntProperty("n", "N", 20, 0, 10)]

        def process(self):
            pass

    with pytest.raises(ValueError, match="outside the range"):
        voxflow.register(BadDefault)
    with pytest.raises(TypeError):
        voxflow.register(int)


def test_property_declarations_drive_values_and_refusals():
    net = chain()
    with pytest.raises(voxflow.PropertyError, match="gain.gain: 2 is outside the range 0 to 1"):
        net["gain"].gain = 2.0
    assert net["gain"].gain == 0.5
    desc = {p["id"]: p for p in net["gain"].describe()["properties"]}
    assert desc["gain"]["min"] == 0.0 and desc["gain"]["max"] == 1.0
    types = {t["type"]: t for t in voxflow.processors()}
    assert types["TestGain"]["category"] == "Python"
    assert types["TestGain"]["description"].startswith("Scales the colour")


def test_saved_by_type_name_and_rendered_by_the_cli(tmp_path):
    net = chain()
    net["gain"].gain = 0.75
    ws = tmp_path / "py.json"
    net.save(ws)
    saved = json.loads(ws.read_text())
    assert [p["type"] for p in saved["processors"]] == ["TestPattern", "TestGain", "Canvas"]
    assert voxflow.load(ws)["gain"].gain == 0.75  # loads here, where the types are registered
    # The workspace names the file each Python processor comes from
    # (relative to the workspace's folder), and the CLI, which knows the
    # types only with --python, says which --python it needs.
    by_type = {p["type"]: p for p in saved["processors"]}
    recorded = (tmp_path / by_type["TestGain"]["python"]).resolve()
    assert recorded == (HERE / "cli_processors.py").resolve()
    assert "python" not in by_type["Canvas"]
    bad = run_voxflow("validate", ws, check=False)
    assert bad.returncode == 1 and "TestGain" in bad.stdout + bad.stderr
    assert "run with --python " + str(HERE.resolve() / "cli_processors.py") in bad.stdout + bad.stderr
    run_voxflow("validate", ws, "--python", HERE / "cli_processors.py")
    listed = json.loads(run_voxflow("processors", "--python", HERE / "cli_processors.py").stdout)
    assert any(t["type"] == "TestGain" and t["origin"] == "python:cli_processors.py" for t in listed)
    run_voxflow("render", ws, "--python", HERE / "cli_processors.py", "--out", tmp_path)
    assert np.array_equal(read_png_rgba8(tmp_path / "canvas.png"), net.render("canvas").color)


def test_cli_reports_a_broken_python_file(tmp_path):
    broken = tmp_path / "broken.py"
    broken.write_text("import voxflow\nraise RuntimeError('no luck')\n")
    result = run_voxflow("processors", "--python", broken, check=False)
    assert result.returncode == 1
    assert f"{broken}: RuntimeError: no luck ({broken} line 2, in <module>)" in result.stderr


@voxflow.register
class TestForever(voxflow.Processor):
    """Never returns unless told to stop after `loops` rounds (0: never)."""
    inports = [voxflow.Inport("image", "Image")]
    outports = [voxflow.Outport("image", "Image")]
    properties = [voxflow.IntProperty("loops", "Loops", 0, 0, 1000)]
    time_limit = 0.5

    def process(self):
        n = 0
        while self.loops == 0 or n < self.loops:
            n += 1
        return self.input("image")


def test_a_python_processor_past_its_time_limit_is_stopped_with_a_reason():
    net = voxflow.Network()
    net.add("TestPattern", "pattern")
    net.add("TestForever", "forever")
    net.add("Canvas", "canvas")
    net.connect("pattern.image", "forever.image")
    net.connect("forever.image", "canvas.image")
    with pytest.raises(voxflow.RenderError):
        net.render("canvas")
    assert "ran longer than its time limit of 0.5 s" in net["forever"].error
    assert "TestForever.time_limit" in net["forever"].error
    # It recovers, and no stray TimeoutError reaches later Python code.
    net["forever"].loops = 10
    assert net.render("canvas").shape == (6, 8)
    sum(range(100000))


def test_time_limits_are_checked_when_the_class_is_registered():
    for bad, message in [(-1, "between 0 and 1e9"), ("soon", "must be seconds")]:
        cls = type("BadLimit", (voxflow.Processor,), {"time_limit": bad, "process": lambda self: None})
        with pytest.raises((ValueError, TypeError), match=message):
            voxflow.register(cls)
