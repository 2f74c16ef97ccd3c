"""Voxflow from Python: volumes read in one line, workspaces and networks,
numpy in and out, processors written in Python. See docs/python.md.

    import voxflow
    vol = voxflow.read_volume("head.nii.gz")   # .array, .spacing, .origin, .direction, .orientation
    ws = voxflow.load("workspaces/mip.json")
    ws["raycaster"].mode = "dvr"
    img = ws.render("canvas", size=(800, 600))
    img.color.shape  # (600, 800, 4) uint8
"""
import collections.abc as _abc

from ._voxflow import (
    Image,
    Network,
    NetworkError,
    ProcessorHandle,
    PropertyError,
    ReadError,
    RenderError,
    Volume,
    VolumeSequence,
    VoxflowError,
    VoxflowWarning,
    WorkspaceError,
    __version__,
    load,
    load_plugin,
    loads,
    processors,
    read_series,
    read_volume,
)
from . import _arguments
from .processor import (
    BoolProperty,
    CameraProperty,
    ColorProperty,
    FloatProperty,
    Inport,
    IntProperty,
    IVec2Property,
    IVec3Property,
    OptionProperty,
    Outport,
    Processor,
    StringProperty,
    TransferFunctionProperty,
    Vec2Property,
    Vec3Property,
    Vec4Property,
    register,
)
from .values import Camera, TransferFunction
from .batch import BatchError, batch

__all__ = [name for name in dir() if not name.startswith("_")] + ["__version__"]


def _animate(self, out=None, canvas=None, frames=None, size=None):
    """Yields the animation's frames as numpy arrays (H x W x 4 uint8, straight
    alpha: the bytes of `voxflow animate`'s PNGs), one per frame of `frames`
    (a range; default every frame). canvas: the canvas's id (default the only
    one). out: a folder to write <canvas>-00000.png per frame too. size:
    (width, height). Lazy: each frame renders when it is asked for."""
    import os

    if self.animation is None:
        raise RenderError("the network has no animation (set ws.animation first)")
    if canvas is None:
        canvases = [i for i in self.processors if self[i].type == "Canvas"]
        if len(canvases) != 1:
            raise RenderError("name the canvas to animate (the network's canvases: %s)" % (", ".join(canvases) or "none"))
        canvas = canvases[0]
    if frames is None:
        frames = range(self.frame_count)
    if out is not None:
        os.makedirs(out, exist_ok=True)
    for frame in frames:
        image = self.render_frame(frame, canvas, size=size)
        if out is not None:
            image.save(os.path.join(out, "%s-%05d.png" % (canvas, frame)))
        yield image.color


Network.animate = _animate


# A VolumeSequence is a read-only sequence of Volumes (len, indices, slices,
# iteration): isinstance(seq, collections.abc.Sequence) says so, and
# index/count/reversed/`in` come from the ABC.
_abc.Sequence.register(VolumeSequence)
for _name in ("index", "count", "__reversed__", "__contains__"):
    setattr(VolumeSequence, _name, getattr(_abc.Sequence, _name))


class _HandleDoc:
    """ProcessorHandle.__doc__: on a handle, that processor's own help (ports,
    properties with descriptions, units and ranges), so help(rc), IPython's
    rc? and inspect.getdoc(rc) describe the RayCaster and not handles in
    general; on the class, the class's documentation."""

    def __init__(self, class_doc):
        self.class_doc = class_doc

    def __get__(self, handle, cls=None):
        if handle is None:
            return self.class_doc
        try:
            return handle._help()
        except VoxflowError as e:  # a handle to a removed processor
            return f"{self.class_doc}\n\n({e})"


ProcessorHandle.__doc__ = _HandleDoc(ProcessorHandle.__doc__)

# pybind11's "incompatible function arguments" walls become one line saying
# what was expected (voxflow/_arguments.py).
_arguments.install(globals(), ["load", "loads", "load_plugin", "read_volume", "read_series"],
                   [Network, ProcessorHandle, Image, Volume, VolumeSequence])
