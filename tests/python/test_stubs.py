"""The type stubs (_voxflow.pyi, generated at build time from the built
module by python/tools/make_stubs.py) describe the module as it is, and a
type checker (mypy, Debian's python3-mypy) accepts correct code against
them and catches wrong code."""
import os
import pathlib
import shutil
import subprocess
import sys
import textwrap

import pytest

import voxflow

PACKAGE = pathlib.Path(voxflow.__file__).parent
SOURCE_DIR = pathlib.Path(os.environ.get("VOXFLOW_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))


def mypy(tmp_path, code):
    pytest.importorskip("mypy", reason="python3-mypy is not installed (scripts/install-deps.sh)")
    script = tmp_path / "user_code.py"
    script.write_text(textwrap.dedent(code))
    env = dict(os.environ, MYPYPATH=str(PACKAGE.parent))
    result = subprocess.run([sys.executable, "-m", "mypy", "--no-incremental", "--cache-dir", str(tmp_path / "cache"),
                             "--follow-imports=silent", "--ignore-missing-imports", "--python-version", "3.11",
                             str(script)], capture_output=True, text=True, env=env, cwd=tmp_path)
    return result.returncode, result.stdout + result.stderr


def test_the_built_stubs_are_those_of_the_module(tmp_path):
    stubs = PACKAGE / "_voxflow.pyi"
    assert stubs.is_file() and (PACKAGE / "py.typed").is_file(), "the build generates the stubs (ninja python)"
    copy = tmp_path / "voxflow"
    shutil.copytree(PACKAGE, copy, ignore=shutil.ignore_patterns("*.pyi", "__pycache__"))
    subprocess.run([sys.executable, str(SOURCE_DIR / "python" / "tools" / "make_stubs.py"), str(copy)], check=True)
    assert (copy / "_voxflow.pyi").read_text() == stubs.read_text()
    text = stubs.read_text()
    for name in ("read_volume", "read_series", "class Volume", "class VolumeSequence", "class Network",
                 "class ProcessorHandle", "class ReadError(VoxflowError)", "__version__: str"):
        assert name in text, name
    assert "def origin(self) -> tuple" in text


def test_mypy_accepts_correct_code(tmp_path):
    rc, out = mypy(tmp_path, """
        import numpy
        import voxflow

        vol: voxflow.Volume = voxflow.read_volume("head.nii.gz", series=0, placement="file")
        origin: tuple = vol.origin
        direction: numpy.ndarray = vol.direction
        code: str = vol.orientation
        like = voxflow.Volume.like(vol, vol.array)
        seq = voxflow.read_series("series.nii")
        first: voxflow.Volume = seq[0]
        part: voxflow.VolumeSequence = seq[1:]
        for step in seq:
            step.spacing
        net = voxflow.Network()
        handle = net.add("VolumeSource", "source")
        handle.phantom_size = 32
        image = net.render("canvas", size=(64, 64))
        pixels: numpy.ndarray = image.color
        version: str = voxflow.__version__
    """)
    assert rc == 0, out


def test_mypy_catches_wrong_code(tmp_path):
    rc, out = mypy(tmp_path, """
        import voxflow

        vol = voxflow.read_volume("head.nii.gz")
        vol.spacing = (1, 2, 3)
        voxflow.Network().render(canvas=3)
        n: int = voxflow.read_series("x")[0]
    """)
    assert rc != 0
    assert 'Property "spacing" defined in "Volume" is read-only' in out, out
    assert 'Argument "canvas" to "render" of "Network" has incompatible type "int"; expected "str"' in out, out
    assert 'Incompatible types in assignment (expression has type "Volume", variable has type "int")' in out, out
