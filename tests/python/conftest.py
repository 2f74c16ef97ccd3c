"""Shared set-up of the Python tests: where the repository and the voxflow
binaries are (ctest passes them; defaults fit a build in build/), and a
small PNG reader so the tests can compare against `voxflow render` files
without any imaging package."""
import os
import pathlib
import struct
import subprocess
import sys
import zlib

import numpy as np
import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("VOXFLOW_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
BIN_DIR = pathlib.Path(os.environ.get("VOXFLOW_BIN_DIR", SOURCE_DIR / "build" / "bin"))


@pytest.fixture
def source_dir():
    return SOURCE_DIR


def run_voxflow(*args, check=True):
    """Runs the CLI; returns the CompletedProcess (text output)."""
    result = subprocess.run([str(BIN_DIR / "voxflow"), *map(str, args)], capture_output=True, text=True)
    if check and result.returncode != 0:
        raise AssertionError(f"voxflow {' '.join(map(str, args))} exited {result.returncode}:\n{result.stderr}")
    return result


def read_png_rgba8(path):
    """Decodes an 8-bit RGBA, non-interlaced PNG (what writePng writes) into
    an H x W x 4 uint8 array."""
    data = pathlib.Path(path).read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", f"{path} is not a PNG"
    pos, idat, header = 8, b"", None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    width, height, depth, color_type, _, _, interlace = header
    assert (depth, color_type, interlace) == (8, 6, 0), f"{path}: not 8-bit RGBA non-interlaced"
    raw = np.frombuffer(zlib.decompress(idat), dtype=np.uint8).reshape(height, 1 + width * 4)
    out = np.zeros((height, width * 4), dtype=np.int32)
    bpp = 4
    for y in range(height):
        f, line = raw[y, 0], raw[y, 1:].astype(np.int32)
        prev = out[y - 1] if y else np.zeros(width * 4, dtype=np.int32)
        if f == 0:
            row = line
        elif f == 2:
            row = (line + prev) & 255
        else:  # Sub, Average, Paeth depend on the pixel to the left
            row = np.zeros_like(line)
            for x in range(width * 4):
                a = row[x - bpp] if x >= bpp else 0
                b = prev[x]
                c = prev[x - bpp] if x >= bpp else 0
                if f == 1:
                    pred = a
                elif f == 3:
                    pred = (a + b) // 2
                else:
                    p = a + b - c
                    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                    pred = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                row[x] = (line[x] + pred) & 255
        out[y] = row
    return out.reshape(height, width, 4).astype(np.uint8)
