"""Processors written in Python.

    @voxflow.register
    class Invert(voxflow.Processor):
        '''Inverts the colour of an image.'''
        inports = [voxflow.Inport("image", "Image")]
        outports = [voxflow.Outport("image", "Image")]
        properties = [voxflow.FloatProperty("amount", "Amount", 1.0, 0.0, 1.0)]

        def process(self):
            rgba = self.input("image").color_float          # H x W x 4, premultiplied
            out = rgba.copy()
            out[..., :3] = rgba[..., 3:] - rgba[..., :3] * self.amount
            return voxflow.Image(out)                       # or {"image": ...}

The class declares; the network owns real ports and properties made from
the declaration (so run counts, invalidation, links, saving and the editor
work as for C++ processors). process() reads inputs with self.input(name)
and property values as attributes, and returns the outputs (one value for a
single outport, else a dict), or sets them with self.set_output(name, value).
Whatever it raises becomes the processor's error status.
"""
from . import _voxflow


class Inport:
    """An input port: data type "Image", "Volume" or "VolumeSequence"."""

    def __init__(self, name, type, description="", optional=False, multi=False):
        self.name, self.type, self.description, self.optional, self.multi = name, type, description, optional, multi

    def spec(self):
        return {"name": self.name, "type": self.type, "description": self.description, "optional": self.optional,
                "multi": self.multi}


class Outport:
    """An output port: data type "Image", "Volume" or "VolumeSequence"."""

    def __init__(self, name, type, description=""):
        self.name, self.type, self.description = name, type, description

    def spec(self):
        return {"name": self.name, "type": self.type, "description": self.description}


class _Property:
    """id, name (default: the id), default, description, unit ("mm", "px",
    "s": shown by help() and `voxflow processors`)."""
    kind = None

    def __init__(self, id, name=None, default=None, description="", unit=""):
        self.id, self.name, self.default, self.description, self.unit = id, name or id, default, description, unit

    def spec(self):
        s = {"kind": self.kind, "id": self.id, "name": self.name, "description": self.description, "unit": self.unit}
        if self.default is not None:
            s["default"] = self.default
        return s


class _Ranged(_Property):
    def __init__(self, id, name, default, min, max, description="", unit=""):
        super().__init__(id, name, default, description, unit)
        self.min, self.max = min, max

    def spec(self):
        s = super().spec()
        s["min"], s["max"] = self.min, self.max
        return s


class BoolProperty(_Property):
    kind = "bool"


class StringProperty(_Property):
    kind = "string"


class ColorProperty(_Property):
    """RGBA in [0, 1] (or "#rrggbb")."""
    kind = "color"


class CameraProperty(_Property):
    kind = "camera"


class TransferFunctionProperty(_Property):
    """Default: a voxflow.TransferFunction, a list of {"pos", "color"} keys or a preset name."""
    kind = "transfer_function"


class OptionProperty(_Property):
    """options: ids, or (id, label) pairs; default: one of the ids (else the first)."""
    kind = "option"

    def __init__(self, id, name, options, default=None, description="", unit=""):
        super().__init__(id, name, default, description, unit)
        self.options = [list(o) if isinstance(o, (tuple, list)) else o for o in options]

    def spec(self):
        s = super().spec()
        s["options"] = self.options
        return s


class IntProperty(_Ranged):
    kind = "int"


class FloatProperty(_Ranged):
    kind = "float"


class IVec2Property(_Ranged):
    kind = "ivec2"


class IVec3Property(_Ranged):
    kind = "ivec3"


class Vec2Property(_Ranged):
    kind = "vec2"


class Vec3Property(_Ranged):
    kind = "vec3"


class Vec4Property(_Ranged):
    kind = "vec4"


class Processor:
    """Base class of processors written in Python (see the module's doc)."""

    type = None          # the type name in workspaces; default: the class name
    display_name = None
    category = "Python"
    description = None   # default: the first paragraph of the docstring
    sink = False         # evaluation is rooted at sinks (canvases, writers)
    time_limit = 60.0    # seconds one process() may take (None: no limit); past it, a TimeoutError
    inports = []
    outports = []
    properties = []

    def input(self, port):
        """The data on an inport: voxflow.Image / Volume / VolumeSequence, None
        when unconnected (optional inports), a list for a multi inport."""
        return self._native.input(port)

    def set_output(self, port, value):
        """Puts data on an outport: a voxflow data object or a numpy array."""
        self._native.set_output(port, value)

    @property
    def id(self):
        return self._native.id

    def process(self):
        raise NotImplementedError(f"{type(self).__name__} does not implement process()")

    def __getattr__(self, name):
        # Only reached for names that are not normal attributes: properties.
        native = self.__dict__.get("_native")
        if native is not None and native.has_property(name):
            value = native.get(name)
            if hasattr(value, "_bind"):  # a camera or transfer function: changing it in place sets the property
                value._bind(lambda v: native.set(name, v), f"{native.id}.{name}")
            return value
        raise AttributeError(f"{type(self).__name__} has no attribute or property '{name}'")

    def __setattr__(self, name, value):
        native = self.__dict__.get("_native")
        if native is not None and native.has_property(name):
            native.set(name, value)
        else:
            object.__setattr__(self, name, value)


def register(cls):
    """Registers a voxflow.Processor subclass as a processor type (usable as a
    class decorator). Registering a type again (a notebook re-running the
    cell) replaces the old class, re-creates its processors in open networks
    and warns (voxflow.VoxflowWarning); a name a C++ module or plugin took
    raises NetworkError."""
    if not (isinstance(cls, type) and issubclass(cls, Processor)):
        raise TypeError(f"voxflow.register expects a voxflow.Processor subclass, got {cls!r}")
    _voxflow._register_class(cls)
    return cls
