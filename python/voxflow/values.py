"""The nicer Python forms of property values that are more than numbers:
cameras and transfer functions. Both convert to and from the property's JSON
form (to_json / from_json), which is what the property itself checks.

A value read from a property is bound to it: changing a field in place
(``rc.camera.eye = (0, 0, 500)``, ``rc.transfer_function.keys = [...]``)
sets the property, checked as an assignment of the whole value would be
(a refused value raises PropertyError and leaves both unchanged). Fields
are immutable tuples, so ``rc.camera.eye[0] = 1`` raises instead of doing
nothing. ``copy()`` gives an unbound copy to edit freely."""


def _vector(value, n, what):
    items = tuple(float(v) for v in value)
    if len(items) != n:
        raise ValueError(f"{what} must be {n} numbers, got {len(items)}: {value!r}")
    return items


class _Bound:
    """Writes itself back to the property it was read from on every change."""

    _fields = ()

    def _bind(self, setter, path):
        object.__setattr__(self, "_setter", setter)
        object.__setattr__(self, "_path", path)

    def _normalise(self, name, value):
        raise NotImplementedError

    def __setattr__(self, name, value):
        if name not in self._fields:
            raise AttributeError(f"{type(self).__name__} has no field '{name}' (fields: {', '.join(self._fields)})")
        value = self._normalise(name, value)
        setter = self.__dict__.get("_setter")
        old = self.__dict__.get(name)
        object.__setattr__(self, name, value)
        if setter is not None:
            try:
                setter(self)
            except Exception:
                object.__setattr__(self, name, old)
                raise

    def copy(self):
        """The same value, not bound to any property."""
        return type(self).from_json(self.to_json())


class Camera(_Bound):
    """A look-at camera: eye, center, up (world units, mm), fov (degrees)."""

    _fields = ("eye", "center", "up", "fov", "near", "far")

    def __init__(self, eye=(0.0, 0.0, 400.0), center=(0.0, 0.0, 0.0), up=(0.0, 1.0, 0.0), fov=30.0,
                 near=1.0, far=5000.0):
        for name, value in zip(self._fields, (eye, center, up, fov, near, far)):
            object.__setattr__(self, name, self._normalise(name, value))

    def _normalise(self, name, value):
        return _vector(value, 3, f"Camera.{name}") if name in ("eye", "center", "up") else float(value)

    @classmethod
    def from_json(cls, j):
        return cls(j["eye"], j["center"], j["up"], j["fov"], j.get("near", 1.0), j.get("far", 5000.0))

    def to_json(self):
        return {"eye": list(self.eye), "center": list(self.center), "up": list(self.up), "fov": self.fov,
                "near": self.near, "far": self.far}

    def __eq__(self, other):
        return isinstance(other, Camera) and self.to_json() == other.to_json()

    def __repr__(self):
        return f"Camera(eye={self.eye}, center={self.center}, up={self.up}, fov={self.fov})"


class TransferFunction(_Bound):
    """Keys (position in [0, 1] of the data range, RGBA colour), sorted by
    position. TransferFunction([(0.0, (1, 1, 1, 0)), (1.0, (1, 1, 1, 1))])."""

    _fields = ("keys",)

    def __init__(self, keys=()):
        object.__setattr__(self, "keys", self._normalise("keys", keys))

    def _normalise(self, name, keys):
        return tuple(sorted(((float(p), tuple(float(c) for c in color)) for p, color in keys), key=lambda k: k[0]))

    @classmethod
    def from_json(cls, j):
        return cls((k["pos"], k["color"]) for k in j)

    def to_json(self):
        return [{"pos": p, "color": list(c)} for p, c in self.keys]

    def __len__(self):
        return len(self.keys)

    def __iter__(self):
        return iter(self.keys)

    def __eq__(self, other):
        return isinstance(other, TransferFunction) and self.keys == other.keys

    def __repr__(self):
        return f"TransferFunction({list(self.keys)})"
