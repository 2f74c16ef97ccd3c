"""A property sweep into a mosaic: the ray caster's camera orbits the vessel
phantom in eight steps; the frames are tiled with numpy and saved as one PNG.

    PYTHONPATH=build/python python3 examples/python/property_sweep.py --out /tmp
"""
import argparse
import math
import pathlib

import numpy as np

import voxflow

ROOT = pathlib.Path(__file__).resolve().parents[2]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=".", help="folder for sweep.png")
    parser.add_argument("--size", type=int, default=128, help="frame size in pixels")
    args = parser.parse_args()

    ws = voxflow.load(ROOT / "workspaces/mip.json")
    ws["source"].phantom_size = 96
    cam = ws["raycaster"].camera
    radius = math.dist(cam.eye, cam.center)
    frames = []
    for i in range(8):
        angle = 2 * math.pi * i / 8
        cam.eye = (radius * math.sin(angle), 0.0, radius * math.cos(angle))
        ws["raycaster"].camera = cam
        frames.append(ws.render("canvas", size=(args.size, args.size)).color)
    # Two rows of four frames: the 8-bit straight-alpha colours tile directly.
    mosaic = np.concatenate([np.concatenate(frames[:4], axis=1), np.concatenate(frames[4:], axis=1)], axis=0)
    out = pathlib.Path(args.out) / "sweep.png"
    voxflow.Image(mosaic).save(out)
    # Each view of the tree differs from the first (it really turned).
    changed = [int(np.count_nonzero(np.any(f != frames[0], axis=2))) for f in frames[1:]]
    assert min(changed) > 0, "the camera sweep produced identical frames"
    print(f"{out}: {mosaic.shape[1]}x{mosaic.shape[0]}, pixels differing from the first view: {changed}")


if __name__ == "__main__":
    main()
