"""Animations from Python: ws.animation (tracks and keys), ws.animate()
yielding each frame as a numpy array, equal to `voxflow animate`'s PNGs."""
import json

import numpy as np
import pytest

import voxflow
from conftest import read_png_rgba8, run_voxflow


def animated(source_dir):
    return source_dir / "tests/cli/workspaces/animated-mip.json"


def test_animation_is_the_section_as_a_dict(source_dir):
    ws = voxflow.load(animated(source_dir))
    anim = ws.animation
    assert anim["fps"] == 8 and anim["duration"] == 1
    assert [t["target"] for t in anim["tracks"]] == ["raycaster.camera", "background.color"]
    assert anim["tracks"][0]["keys"][0]["interpolation"] == "catmull-rom"
    assert ws.frame_count == 8
    # Saved with the workspace.
    assert json.loads(ws.to_json())["animation"] == anim


def test_setting_tracks_checks_them_against_the_network(source_dir):
    ws = voxflow.load(source_dir / "workspaces/mip.json")
    assert ws.animation is None and ws.frame_count == 0
    ws.animation = {"duration": 1, "fps": 4, "tracks": [
        {"target": "background.color", "keys": [{"time": 0, "value": [0, 0, 0, 1]}, {"time": 1, "value": [1, 1, 1, 1]}]}]}
    assert ws.frame_count == 4
    with pytest.raises(voxflow.WorkspaceError, match="no processor 'nosuch'"):
        ws.animation = {"tracks": [{"target": "nosuch.color", "keys": []}]}
    with pytest.raises(voxflow.WorkspaceError, match="can only step"):
        ws.animation = {"tracks": [{"target": "raycaster.mode", "keys": [{"time": 0, "value": "dvr"}]}]}
    assert ws.frame_count == 4  # a refused animation changes nothing
    ws.animation = None
    assert "animation" not in json.loads(ws.to_json())


def test_animate_yields_the_frames_voxflow_animate_writes(source_dir, tmp_path):
    ws = voxflow.load(animated(source_dir))
    frames = list(ws.animate(out=tmp_path / "py", frames=range(0, 8, 3)))
    assert len(frames) == 3 and frames[0].shape == (48, 64, 4) and frames[0].dtype == np.uint8
    assert not np.array_equal(frames[0], frames[1])  # the camera moved
    run_voxflow("animate", animated(source_dir), "--out", tmp_path / "cli")
    for frame, array in zip(range(0, 8, 3), frames):
        png = read_png_rgba8(tmp_path / "cli" / ("canvas-%05d.png" % frame))
        assert np.array_equal(png, array), frame
        assert np.array_equal(read_png_rgba8(tmp_path / "py" / ("canvas-%05d.png" % frame)), array)


def test_animate_without_an_animation_says_so(source_dir):
    ws = voxflow.load(source_dir / "workspaces/mip.json")
    with pytest.raises(voxflow.RenderError, match="no animation"):
        next(ws.animate())
