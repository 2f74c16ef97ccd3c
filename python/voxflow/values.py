"""The nicer Python forms of property values that are more than numbers:
cameras and transfer functions. Both convert to and from the property's JSON
form (to_json / from_json), which is what the property itself checks."""


class Camera:
    """A look-at camera: eye, center, up (world units, mm), fov (degrees)."""

    def __init__(self, eye=(0.0, 0.0, 400.0), center=(0.0, 0.0, 0.0), up=(0.0, 1.0, 0.0), fov=30.0,
                 near=1.0, far=5000.0):
        self.eye = tuple(float(v) for v in eye)
        self.center = tuple(float(v) for v in center)
        self.up = tuple(float(v) for v in up)
        self.fov = float(fov)
        self.near = float(near)
        self.far = float(far)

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


class TransferFunction:
    """Keys (position in [0, 1] of the data range, RGBA colour), sorted by
    position. TransferFunction([(0.0, (1, 1, 1, 0)), (1.0, (1, 1, 1, 1))])."""

    def __init__(self, keys=()):
        self.keys = sorted(((float(p), tuple(float(c) for c in color)) for p, color in keys), key=lambda k: k[0])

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
        return f"TransferFunction({self.keys})"
