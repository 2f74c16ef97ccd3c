"""A Python edge filter: a processor written in Python (Sobel on the alpha
channel with numpy) in a network, next to the built-in EdgeDetect.

Run it as a script, or give it to the CLI or the editor, which then know
the PyEdges type:  voxflow render WS.json --python examples/python/edge_filter.py

    PYTHONPATH=build/python python3 examples/python/edge_filter.py --out /tmp
"""
import argparse
import pathlib

import numpy as np

import voxflow

ROOT = pathlib.Path(__file__).resolve().parents[2]


@voxflow.register
class PyEdges(voxflow.Processor):
    """Edges of an image's silhouette (Sobel on alpha), drawn in a colour."""
    display_name = "Edges (Python)"
    inports = [voxflow.Inport("image", "Image", "A rendered image")]
    outports = [voxflow.Outport("image", "Image", "Its edges over transparent black")]
    properties = [
        voxflow.FloatProperty("threshold", "Threshold", 0.1, 0.0, 4.0),
        voxflow.ColorProperty("color", "Edge colour", (1.0, 0.8, 0.0, 1.0)),
    ]

    def process(self):
        img = self.input("image")
        a = np.pad(img.color_float[..., 3], 1, mode="edge")
        # Sobel, normalised like EdgeDetect's (a unit step gives 0.5).
        gx = (a[:-2, 2:] + 2 * a[1:-1, 2:] + a[2:, 2:] - a[:-2, :-2] - 2 * a[1:-1, :-2] - a[2:, :-2]) / 8
        gy = (a[2:, :-2] + 2 * a[2:, 1:-1] + a[2:, 2:] - a[:-2, :-2] - 2 * a[:-2, 1:-1] - a[:-2, 2:]) / 8
        edge = (np.hypot(gx, gy) >= self.threshold).astype(np.float32)
        r, g, b, alpha = self.color
        out = np.stack([edge * r * alpha, edge * g * alpha, edge * b * alpha, edge * alpha], axis=-1)
        return voxflow.Image(out, np.where(edge > 0, img.depth, 1.0))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=".", help="folder for edges.png")
    args = parser.parse_args()

    net = voxflow.Network()
    net.add("VolumeSource", "source").phantom_size = 96
    net["source"].phantom = "vessels"
    net.add("RayCaster", "raycaster").mode = "mip"
    net.add("PyEdges", "pyedges")
    net.add("EdgeDetect", "edges")  # the built-in filter, for comparison
    net["edges"].thin = False
    net.add("Canvas", "canvas").size = (256, 256)
    net.add("Canvas", "builtin").size = (256, 256)
    net.connect("source.volume", "raycaster.volume")
    net.connect("raycaster.image", "pyedges.image")
    net.connect("raycaster.image", "edges.image")
    net.connect("pyedges.image", "canvas.image")
    net.connect("edges.image", "builtin.image")
    mine, builtin = net.render("canvas"), net.render("builtin")
    out = pathlib.Path(args.out)
    mine.save(out / "edges.png")
    net.save(out / "edges.json")  # PyEdges is saved by its type name
    ours, theirs = mine.color[..., 3] > 0, builtin.color[..., 3] > 0
    agree = np.count_nonzero(ours & theirs) / max(1, np.count_nonzero(ours | theirs))
    assert ours.any(), "no edges found"
    assert agree > 0.9, f"the Python and built-in Sobel edges differ ({agree:.1%} agree)"
    print(f"{out / 'edges.png'}: {np.count_nonzero(ours)} edge pixels, {agree:.1%} the same as EdgeDetect's")


if __name__ == "__main__":
    main()
