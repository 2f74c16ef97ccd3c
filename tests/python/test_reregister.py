"""A notebook re-runs the cell that defines a Python processor: the new
class replaces the old one with a warning, and the processors made from the
old one in open networks are re-created from the new one (same id,
connections and property values), so the network runs the new code."""
import warnings

import numpy as np
import pytest

import voxflow


def define(scale):
    @voxflow.register
    class Rescale(voxflow.Processor):
        """Multiplies a volume by a factor."""
        type = "ReRegisteredRescale"
        inports = [voxflow.Inport("volume", "Volume")]
        outports = [voxflow.Outport("volume", "Volume")]
        properties = [voxflow.FloatProperty("gain", "Gain", 1.0, 0.0, 10.0)]

        def process(self):
            v = self.input("volume")
            return voxflow.Volume.like(v, (v.array * self.gain * scale).astype(np.float32))

    return Rescale


def test_registering_again_replaces_the_class_and_recreates_instances():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", voxflow.VoxflowWarning)
        define(1.0)  # the first registration (or a re-run of this test file) is quiet enough
    net = voxflow.Network()
    net.add("VolumeInput", "vin").set_volume(np.ones((2, 2, 2), np.float32))
    net.add("ReRegisteredRescale", "scale").gain = 3.0
    net.connect("vin.volume", "scale.volume")
    assert float(net["scale"].output("volume").array.max()) == 3.0
    with pytest.warns(voxflow.VoxflowWarning, match=r"processor type 'ReRegisteredRescale' registered again: the new "
                                                    r"class replaces the old one; re-created: .*scale"):
        define(10.0)
    # Same id, connection and property value; the new code runs.
    assert net["scale"].gain == 3.0
    assert net.connections == [("vin.volume", "scale.volume")]
    assert float(net["scale"].output("volume").array.max()) == 30.0
    assert net["scale"].instance.__class__.__module__ == __name__
    # New processors are of the new class too.
    net.add("ReRegisteredRescale", "scale2")
    net.connect("vin.volume", "scale2.volume")
    assert float(net["scale2"].output("volume").array.max()) == 10.0


def test_a_property_the_new_class_lacks_is_reported():
    @voxflow.register
    class Probe(voxflow.Processor):
        type = "ReRegisteredProbe"
        outports = [voxflow.Outport("volume", "Volume")]
        properties = [voxflow.IntProperty("level", "Level", 1, 0, 9)]

        def process(self):
            return np.full((2, 2, 2), self.level, np.uint8)

    net = voxflow.Network()
    net.add("ReRegisteredProbe", "probe").level = 5
    with pytest.warns(voxflow.VoxflowWarning, match=r"probe.level: the new class has no such property"):
        @voxflow.register
        class Probe(voxflow.Processor):  # noqa: F811  (the notebook's second run)
            type = "ReRegisteredProbe"
            outports = [voxflow.Outport("volume", "Volume")]
            properties = [voxflow.IntProperty("amount", "Amount", 2, 0, 9)]

            def process(self):
                return np.full((2, 2, 2), self.amount, np.uint8)
    assert int(net["probe"].output("volume").array.max()) == 2


def test_a_standard_type_name_is_still_refused():
    with pytest.raises(voxflow.NetworkError, match="a processor type 'RayCaster' is already registered by module"):
        @voxflow.register
        class RayCaster(voxflow.Processor):
            outports = [voxflow.Outport("image", "Image")]

            def process(self):
                return None
