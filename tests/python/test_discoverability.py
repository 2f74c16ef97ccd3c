"""What a newcomer meets: help() of a handle describes that processor,
reprs say what things are, sequences behave as Python sequences, wrong
arguments say what was expected, and misspelt names get a "did you mean"."""
import collections.abc
import pydoc

import numpy as np
import pytest

import voxflow


@pytest.fixture
def rc():
    net = voxflow.Network()
    return net.add("RayCaster", "rc")


def test_help_of_a_handle_lists_its_ports_and_properties(rc):
    text = pydoc.render_doc(rc, renderer=pydoc.plaintext)
    assert "RayCaster" in text and "'rc'" in text
    desc = {p["id"]: p for p in rc.describe()["properties"]}
    for port in rc.inports + rc.outports:
        assert f"    {port} (" in text
    for pid, p in desc.items():
        assert f"    {pid} ({p['type']}) = " in text, pid
        if "description" in p:
            assert p["description"] in text
        if "options" in p:
            assert "one of: " + " ".join(f"'{o['id']}'" for o in p["options"][:1]) in text
        if p.get("unit"):
            assert f"{p['display_name']}, in {p['unit']}" in text, pid
    ranged = next(p for p in desc.values() if "min" in p and p["type"] == "float")
    assert f"range {ranged['min']!r} .. {ranged['max']!r}" in text
    # The class keeps its own documentation.
    assert "A processor of a network, by id" in voxflow.ProcessorHandle.__doc__


def test_help_of_a_python_processor_has_its_docstring_and_declarations():
    @voxflow.register
    class HelpfulThing(voxflow.Processor):
        """Adds a constant to every voxel."""
        inports = [voxflow.Inport("volume", "Volume", "The data to shift")]
        outports = [voxflow.Outport("volume", "Volume")]
        properties = [voxflow.FloatProperty("offset", "Offset", 0.5, -10.0, 10.0, description="Added to each value",
                                            unit="HU")]

        def process(self):
            return self.input("volume")

    h = voxflow.Network().add("HelpfulThing", "thing")
    doc = h.__doc__
    assert "Adds a constant to every voxel." in doc
    assert "volume (Volume): The data to shift" in doc
    assert "offset (float) = 0.5" in doc and "Offset, in HU; range -10.0 .. 10.0" in doc and "Added to each value" in doc
    assert h.describe()["properties"][0]["unit"] == "HU"


def test_reprs_say_what_things_are(rc):
    assert repr(rc) == "<voxflow processor 'rc' (RayCaster), not ready: " + rc.status.split(": ", 1)[1] + ">"
    vol = voxflow.Volume(np.zeros((4, 3, 2), np.uint8), spacing=(1, 2, 3))
    assert repr(vol).startswith("<voxflow.Volume 2x3x4 uint8, spacing (1, 2, 3) mm, origin (-0.5, -2, -4.5) mm, LPS")
    assert repr(rc.__class__) == "<class 'voxflow._voxflow.ProcessorHandle'>"
    net = voxflow.Network()
    net.add("VolumeSource", "source")
    net.add("Canvas", "canvas")
    assert repr(net) == "<voxflow.Network of 2 processors: source, canvas>"
    seq = voxflow.VolumeSequence([np.zeros((2, 2, 2), np.uint8)] * 3, times=[0, 0.5, 1])
    assert repr(seq) == "<voxflow.VolumeSequence 3 steps of 2x2x2 uint8, times 0 .. 1>"


def test_volume_sequences_behave_as_python_sequences():
    steps = [np.full((2, 2, 2), v, np.uint8) for v in range(5)]
    seq = voxflow.VolumeSequence(steps)
    assert isinstance(seq, collections.abc.Sequence)
    assert len(seq) == 5
    assert int(seq[-1].array.max()) == 4 and int(seq[-5].array.max()) == 0
    part = seq[1:4]
    assert isinstance(part, voxflow.VolumeSequence) and part.times == [1.0, 2.0, 3.0]
    assert [int(v.array.max()) for v in seq[::2]] == [0, 2, 4]
    assert [int(v.array.max()) for v in seq] == [0, 1, 2, 3, 4]
    assert [int(v.array.max()) for v in reversed(seq)] == [4, 3, 2, 1, 0]
    assert np.shares_memory(seq[1:][0].array, seq[1].array)  # slices share the steps
    with pytest.raises(IndexError, match=r"step 5 of a VolumeSequence of 5 steps \(valid: 0..4, or -5..-1"):
        seq[5]
    with pytest.raises(IndexError, match="step -6"):
        seq[-6]
    with pytest.raises(TypeError, match="VolumeSequence indices must be integers or slices, not str"):
        seq["a"]


def test_wrong_arguments_say_what_was_expected():
    net = voxflow.Network()
    net.add("Canvas", "canvas")
    with pytest.raises(TypeError, match=r"size must be \(width, height\): two whole numbers of pixels in 1..32768, "
                                        r"got \(100.5, 100\) \(width 100.5 is not a whole number\)"):
        net.render("canvas", size=(100.5, 100))
    with pytest.raises(ValueError, match=r"size must be \(width, height\).*got \(0, 100\)"):
        net.render("canvas", size=(0, 100))
    for call in (lambda: net.add(123), lambda: net.connect("a.b"), lambda: voxflow.load(3.5)):
        with pytest.raises(TypeError) as info:
            call()
        message = str(info.value)
        assert "incompatible function arguments" not in message and "takes (" in message and "got " in message
    with pytest.raises(TypeError, match=r"Network.add\(\) takes \(type: str, id: str = ''\); got 123 \(int\)"):
        net.add(123)
    with pytest.raises(TypeError, match=r"there is no argument 'spcing' \(did you mean 'spacing'\?\)"):
        voxflow.Volume(np.zeros((2, 2, 2), np.uint8), spcing=(1, 1, 1))


def test_did_you_mean_for_types_properties_ports_and_ids(rc):
    net = voxflow.Network()
    with pytest.raises(voxflow.NetworkError, match=r"unknown processor type 'Raycaster' \(did you mean 'RayCaster'\?\)"):
        net.add("Raycaster")
    rc = net.add("RayCaster", "rc")
    with pytest.raises(AttributeError, match=r"has no property 'transfer_fuction' \(did you mean 'transfer_function'\?\)"):
        rc.transfer_fuction
    with pytest.raises(KeyError, match=r"no property 'mdoe' \(did you mean 'mode'\?\)"):
        rc["mdoe"]
    net.add("VolumeSource", "source")
    with pytest.raises(voxflow.NetworkError, match=r"VolumeSource 'source' has no outport 'volum' \(did you mean 'volume'\?\)"):
        net.connect("source.volum", "rc.volume")
    with pytest.raises(voxflow.NetworkError, match=r"no processor 'sorce' for outport 'sorce.volume' \(did you mean 'source'\?\)"):
        net.connect("sorce.volume", "rc.volume")
    with pytest.raises(voxflow.NetworkError, match=r"RayCaster 'rc' has no inport 'vol' "):
        net.connect("source.volume", "rc.vol")
    with pytest.raises(KeyError, match=r"no processor 'rcc' \(did you mean 'rc'\?\)"):
        net["rcc"]


def test_version_is_the_projects():
    assert isinstance(voxflow.__version__, str) and voxflow.__version__.count(".") == 2
    assert all(part.isdigit() for part in voxflow.__version__.split("."))
