"""output() brings what it returns up to date: a lone VolumeSource (no
canvas downstream) gives its volume, and a processor that cannot produce
data says why instead of returning None."""
import numpy as np
import pytest

import voxflow


def test_a_lone_volume_source_gives_its_volume():
    net = voxflow.Network()
    src = net.add("VolumeSource", "source")
    src.phantom_size = 16
    with pytest.warns(voxflow.VoxflowWarning, match=r"no sink .*output\(port\) runs what that port needs"):
        assert net.evaluate() == []  # no sink: evaluation runs nothing...
    vol = src.output("volume")   # ...but output() pulls what it needs
    assert isinstance(vol, voxflow.Volume) and vol.shape == (16, 16, 16)
    assert src.run_count == 1
    assert len(src.output("sequence")) >= 1
    src.output("volume")
    assert src.run_count == 1  # nothing changed: not run again
    src.phantom_size = 20
    assert src.output("volume").shape == (20, 20, 20) and src.run_count == 2


def test_output_runs_only_the_upstream_of_a_processor_no_sink_needs():
    net = voxflow.Network()
    net.add("VolumeInput", "vin").set_volume(np.ones((4, 4, 4), np.uint8))
    net.add("VolumeSource", "other")
    vol = net["vin"].output("volume")
    assert vol.shape == (4, 4, 4)
    assert net["other"].run_count == 0


def test_output_of_a_processor_that_cannot_run_says_why(tmp_path):
    net = voxflow.Network()
    src = net.add("VolumeSource", "source")
    src.source = "file"
    src.file = str(tmp_path / "missing.nii")
    with pytest.raises(voxflow.VoxflowError, match=r"source.volume has no data: VolumeSource 'source': error: .*missing.nii"):
        src.output("volume")
    net.add("VolumeInput", "vin")
    with pytest.raises(voxflow.VoxflowError, match=r"vin.volume has no data: .*set_volume"):
        net["vin"].output("volume")


def test_output_names_the_outports_and_the_nearest_one():
    net = voxflow.Network()
    src = net.add("VolumeSource", "source")
    with pytest.raises(KeyError, match=r"no outport 'volumes' \(did you mean 'volume'\?\) \(its outports: sequence, volume\)"):
        src.output("volumes")


def test_output_of_a_processor_under_a_canvas_renders_at_the_canvas_size():
    net = voxflow.Network()
    net.add("VolumeSource", "source").phantom_size = 16
    net.add("RayCaster", "rc")
    net.add("Canvas", "canvas").size = (24, 16)
    net.connect("source.volume", "rc.volume")
    net.connect("rc.image", "canvas.image")
    image = net["rc"].output("image")
    assert (image.width, image.height) == (24, 16)
