"""A numpy volume through the paper's cross-hair (fig. 2, relative depth):
two balls at different depths made with numpy replace the workspace's
phantom; the cross-hair colours the depth along its row and column.

    PYTHONPATH=build/python python3 examples/python/numpy_crosshair.py --out /tmp
"""
import argparse
import pathlib

import numpy as np

import voxflow

ROOT = pathlib.Path(__file__).resolve().parents[2]


def two_balls(n=96):
    """A near ball (+z, left) and a far ball (-z, right) in an n^3 grid, both
    low in y (below the legend in the image)."""
    z, y, x = np.mgrid[0:n, 0:n, 0:n].astype(np.float32) / (n - 1)
    near = np.exp(-(((x - 0.3) ** 2 + (y - 0.3) ** 2 + (z - 0.75) ** 2) / 0.01))
    far = np.exp(-(((x - 0.7) ** 2 + (y - 0.3) ** 2 + (z - 0.25) ** 2) / 0.01))
    return (np.maximum(near, far) * 1000).astype(np.uint16)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=".", help="folder for crosshair.png")
    args = parser.parse_args()

    ws = voxflow.load(ROOT / "workspaces/fig2-crosshair-relative.json")
    # Swap the phantom source for a VolumeInput holding the numpy volume.
    ws.remove("source")
    ws.add("VolumeInput", "source").set_volume(two_balls(), spacing=(1.5, 1.5, 1.5))
    ws.connect("source.volume", "raycaster.volume")
    row = 174  # through both balls (the near one is larger and a little lower)
    ws["crosshair"].position = (0.5, row / 256)
    img = ws.render("canvas", size=(384, 256))
    out = pathlib.Path(args.out) / "crosshair.png"
    img.save(out)
    # Both balls are on the cross-hair row, the near one in the left half of
    # the image: where each half is brightest (a ray through a ball's centre)
    # the ray caster's depth must be smaller on the left.
    rendered = ws["raycaster"].output("image")
    bright = rendered.color[row, :, :3].astype(int).sum(axis=1)
    half = bright.size // 2
    left = rendered.depth[row, np.argmax(bright[:half])]
    right = rendered.depth[row, half + np.argmax(bright[half:])]
    assert bright[:half].max() > 0 and bright[half:].max() > 0, "the rays missed the balls"
    assert left < right, f"the near ball should be nearer (depth {left:.3f} vs {right:.3f})"
    print(f"{out}: depth of the near ball {left:.3f}, of the far ball {right:.3f}")


if __name__ == "__main__":
    main()
