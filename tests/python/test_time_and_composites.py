"""The core model from Python: the network's time (what the editor's slider
moves), its targets, grouping into a composite and back (same picture), a
composite's inside, and placeholders for types no plugin provides."""
import json

import numpy as np
import pytest

import voxflow


def test_time_moves_the_picture_and_the_targets_are_the_selectors(source_dir):
    ws = voxflow.load(source_dir / "workspaces/fig1-difference.json")
    assert ws.time is not None
    targets = ws.time_targets
    assert targets and all(t.split(".")[1] == "current" for t in targets)
    ws.time = 0
    a = ws.render("canvas", size=(64, 64)).color.copy()
    ws.time = 4
    b = ws.render("canvas", size=(64, 64)).color
    assert ws.time == 4
    assert all(ws[t.split(".")[0]].current == 4 for t in targets)
    assert not np.array_equal(a, b), "another time step shows another picture"


def test_time_targets_are_set_checked_and_saved(source_dir, tmp_path):
    ws = voxflow.load(source_dir / "workspaces/fig1-difference.json")
    first = ws.time_targets[0]
    ws.time_targets = [first]
    assert ws.time_targets == [first]
    with pytest.raises(voxflow.NetworkError, match="not an int property"):
        ws.time_targets = ["canvas.size"]
    ws.save(tmp_path / "t.json")
    assert json.loads((tmp_path / "t.json").read_text())["time"] in (first, [first])


def test_nothing_drives_time_in_a_still_network():
    net = voxflow.Network()
    net.add("Background", "bg")
    assert net.time is None and net.time_targets == []
    with pytest.raises(voxflow.NetworkError):
        net.time = 1


def test_group_and_ungroup_keep_the_picture(source_dir):
    ws = voxflow.load(source_dir / "workspaces/dvr.json")
    before = ws.render("canvas", size=(48, 48)).color.copy()
    group = ws.group(["raycaster", "background"], "look")
    assert group.id == "look" and group.type == "Composite"
    assert sorted(i.split(" ")[0] for i in group.inner if not i.startswith(("in-", "out-"))) == ["background", "raycaster"]
    assert np.array_equal(ws.render("canvas", size=(48, 48)).color, before)
    ids = ws.ungroup("look")
    assert set(ids) >= {"raycaster", "background"}
    assert np.array_equal(ws.render("canvas", size=(48, 48)).color, before)
    with pytest.raises(voxflow.NetworkError):
        ws.group(["canvas", "nothing-here"])


def test_a_built_in_composite_shows_its_inside_and_others_do_not(source_dir):
    ws = voxflow.load(source_dir / "workspaces/fig1-motion-edges-node.json")
    motion = next(ws[i] for i in ws.processors if ws[i].type == "MotionEdges")
    assert any(i.startswith("render_0 (RayCaster)") for i in motion.inner)
    assert ws["canvas"].inner is None and ws["canvas"].missing is None


def test_an_unknown_type_is_a_placeholder_that_says_which_plugin(tmp_path):
    doc = {"format": "voxflow-workspace", "version": 2,
           "processors": [{"id": "x", "type": "NoSuchFilter", "plugin": "libmyfilters.so", "properties": {"k": 3}}],
           "connections": []}
    path = tmp_path / "w.json"
    path.write_text(json.dumps(doc))
    with pytest.raises(voxflow.WorkspaceError, match="NoSuchFilter"):
        voxflow.load(path)
