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
