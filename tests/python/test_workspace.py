"""Workspaces and networks from Python: loading, properties, rendering,
saving, building from scratch, and errors with the network's messages."""
import json

import numpy as np
import pytest

import voxflow
from conftest import read_png_rgba8, run_voxflow


def test_render_gives_the_canvas_shape(source_dir):
    ws = voxflow.load(source_dir / "workspaces/mip.json")
    img = ws.render("canvas", size=(64, 48))
    assert img.color.shape == (48, 64, 4) and img.color.dtype == np.uint8
    assert img.depth.shape == (48, 64) and img.depth.dtype == np.float32
    # The MIP of the vessel phantom: something bright in the middle, the
    # background (gradient, no hit) at the border with depth 1.
    assert img.color[24, 32, :3].max() > 100
    assert img.depth[0, 0] == 1.0


def test_image_equals_the_cli_png_pixel_for_pixel(source_dir, tmp_path):
    ws_file = source_dir / "workspaces/mip.json"
    run_voxflow("render", ws_file, "--size", "96x72", "--out", tmp_path)
    from_cli = read_png_rgba8(tmp_path / "canvas.png")
    img = voxflow.load(ws_file).render("canvas", size=(96, 72))
    assert from_cli.shape == img.color.shape
    assert np.array_equal(from_cli, img.color)
    # The straight 8-bit colour is Image::rgba8(): where alpha is partial the
    # float colour is premultiplied, and un-premultiplying it gives the bytes.
    f = img.color_float
    opaque = f[..., 3] == 1.0
    assert np.array_equal(np.rint(np.clip(f[opaque][:, :3], 0, 1) * 255).astype(np.uint8), img.color[opaque][:, :3])


def test_float_color_flag(source_dir):
    img = voxflow.load(source_dir / "workspaces/mip.json").render("canvas", size=(32, 32), float_color=True)
    assert img.color.dtype == np.float32 and img.color.shape == (32, 32, 4)
    assert not img.color.flags.writeable  # a view of the image the canvas holds


def test_properties_read_and_write_python_values(source_dir):
    ws = voxflow.load(source_dir / "workspaces/mip.json")
    rc = ws["raycaster"]
    assert rc.mode == "mip"
    rc.mode = "dvr"
    assert rc["mode"] == "dvr"
    ws["canvas"].size = (40, 30)
    assert ws["canvas"].size == (40, 30)
    assert ws.render("canvas").color.shape == (30, 40, 4)
    ws["background"].color = np.array([0.5, 0.25, 0.0, 1.0])  # numpy works too
    assert ws["background"].color == pytest.approx((0.5, 0.25, 0.0, 1.0))


def test_camera_and_transfer_function_types(source_dir):
    ws = voxflow.load(source_dir / "workspaces/mip.json")
    cam = ws["raycaster"].camera
    assert isinstance(cam, voxflow.Camera) and cam.eye == (0.0, 0.0, 330.0) and cam.fov == 30.0
    cam.eye = (0.0, 0.0, 500.0)
    ws["raycaster"].camera = cam
    assert ws["raycaster"].camera.eye == (0.0, 0.0, 500.0)
    tf = ws["raycaster"].transfer_function
    assert isinstance(tf, voxflow.TransferFunction) and len(tf) == 3 and tf.keys[-1] == (1.0, (1.0, 1.0, 1.0, 1.0))
    ws["raycaster"].transfer_function = [(0.0, (0, 0, 0, 0)), (1.0, (1, 0, 0, 1))]  # a list of keys
    assert ws["raycaster"].transfer_function.keys[1][1] == (1.0, 0.0, 0.0, 1.0)
    ws["raycaster"].transfer_function = "ct-bone"  # presets, as in JSON
    assert len(ws["raycaster"].transfer_function) > 2


def test_refused_values_raise_with_the_property_message(source_dir):
    ws = voxflow.load(source_dir / "workspaces/mip.json")
    with pytest.raises(voxflow.PropertyError) as e:
        ws["raycaster"].mode = "foo"
    # The same message the CLI gives for --set (the property's own).
    cli = run_voxflow("render", source_dir / "workspaces/mip.json", "--set", "raycaster.mode=foo", check=False)
    assert cli.returncode == 2
    reason = str(e.value).split(": ", 1)[1]
    assert reason in cli.stderr and str(e.value).startswith("raycaster.mode: ")
    assert ws["raycaster"].mode == "mip"  # unchanged
    with pytest.raises(voxflow.PropertyError, match="outside the range"):
        ws["source"].phantom_size = 4
    with pytest.raises(ValueError):  # PropertyError is a ValueError too
        ws["canvas"].size = "big"
    with pytest.raises(AttributeError, match="has no property 'nope'"):
        ws["canvas"].nope = 1
    with pytest.raises(KeyError, match="no processor 'nope'"):
        ws["nope"]


def test_save_round_trips_and_is_atomic(source_dir, tmp_path):
    ws = voxflow.load(source_dir / "workspaces/mip.json")
    ws["raycaster"].mode = "dvr"
    out = tmp_path / "saved.json"
    ws.save(out)
    assert ws.path == str(out)
    again = voxflow.load(out)
    assert again["raycaster"].mode == "dvr" and again.connections == ws.connections
    assert list(tmp_path.iterdir()) == [out]  # no temporary file left behind
    # A save into a folder that does not exist fails and leaves nothing.
    with pytest.raises(voxflow.WorkspaceError):
        ws.save(tmp_path / "missing" / "x.json")
    # A failed save keeps the previous file intact.
    before = out.read_text()
    (tmp_path / "blocker").mkdir()
    with pytest.raises(voxflow.WorkspaceError):
        ws.save(tmp_path / "blocker")
    assert out.read_text() == before


def test_build_a_network_from_scratch():
    net = voxflow.Network()
    src = net.add("VolumeSource", "src")
    src.phantom = "vessels"
    src.phantom_size = 32
    net.add("RayCaster", "rc").mode = "mip"
    net.add("Canvas", "canvas").size = (32, 32)
    net.connect("src.volume", "rc.volume")
    net.connect("rc.image", "canvas.image")
    assert net.processors == ["src", "rc", "canvas"]
    img = net.render("canvas")
    # The vessels are hit in the middle (nearer than the background), the
    # corners show nothing.
    hit = img.color[..., 3] > 0
    assert hit[8:24, 8:24].any() and not hit[0, 0] and not hit[-1, -1]
    assert (img.depth[hit] < 1.0).all() and (img.depth[~hit] == 1.0).all()
    assert sorted(net.evaluate()) == []  # nothing changed, nothing runs
    assert net["rc"].run_count == 1
    # An empty id picks one from the type.
    assert net.add("Background").id == "background"


def test_network_errors_carry_the_network_message(source_dir, tmp_path):
    net = voxflow.Network()
    net.add("VolumeSource", "src")
    net.add("Canvas", "canvas")
    with pytest.raises(voxflow.NetworkError) as e:
        net.connect("src.volume", "canvas.image")
    # The same refusal, from the workspace loader of `voxflow validate`.
    bad = {"format": "voxflow-workspace", "version": 1,
           "processors": [{"id": "src", "type": "VolumeSource"}, {"id": "canvas", "type": "Canvas"}],
           "connections": [["src.volume", "canvas.image"]]}
    (tmp_path / "bad.json").write_text(json.dumps(bad))
    cli = run_voxflow("validate", tmp_path / "bad.json", check=False)
    assert cli.returncode == 1 and str(e.value) in cli.stdout + cli.stderr
    with pytest.raises(voxflow.NetworkError, match="unknown processor type 'Nope'"):
        net.add("Nope")
    with pytest.raises(voxflow.NetworkError):
        net.add("Canvas", "canvas")  # id taken
    with pytest.raises(voxflow.WorkspaceError, match="bad.json does not load"):
        voxflow.load(tmp_path / "bad.json")
    with pytest.raises(voxflow.RenderError, match="no canvas 'src'"):
        net.render("src")


def test_render_explains_a_canvas_without_image():
    net = voxflow.Network()
    net.add("RayCaster", "rc")
    net.add("Canvas", "canvas")
    net.connect("rc.image", "canvas.image")
    with pytest.raises(voxflow.RenderError, match="canvas 'canvas' has no image") as e:
        net.render("canvas", size=(8, 8))
    assert "rc (RayCaster): not ready" in str(e.value)


def test_processors_lists_types_with_their_documentation():
    types = {t["type"]: t for t in voxflow.processors()}
    assert {"VolumeSource", "RayCaster", "Canvas", "VolumeInput"} <= set(types)
    rc = types["RayCaster"]
    assert rc["description"] and rc["category"]
    assert any(p["id"] == "mode" and "options" in p for p in rc["properties"])
    assert [p["name"] for p in types["Canvas"]["inports"]] == ["image"]
