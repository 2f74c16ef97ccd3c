"""Voxflow from Python: workspaces and networks, numpy in and out, processors
written in Python. See docs/python.md.

    import voxflow
    ws = voxflow.load("workspaces/mip.json")
    ws["raycaster"].mode = "dvr"
    img = ws.render("canvas", size=(800, 600))
    img.color.shape  # (600, 800, 4) uint8
"""
from ._voxflow import (
    Image,
    Network,
    NetworkError,
    ProcessorHandle,
    PropertyError,
    RenderError,
    Volume,
    VolumeSequence,
    VoxflowError,
    WorkspaceError,
    load,
    load_plugin,
    loads,
    processors,
)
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

__all__ = [name for name in dir() if not name.startswith("_")]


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
