"""voxflow.batch: a list of jobs in, the summary out, the pictures on disk;
a refused manifest raises BatchError."""
import pytest

import voxflow
from conftest import BIN_DIR, read_png_rgba8


@pytest.fixture(autouse=True)
def the_built_program(monkeypatch):
    monkeypatch.setenv("VOXFLOW_EXECUTABLE", str(BIN_DIR / "voxflow"))


def test_batch_renders_jobs_and_returns_the_summary(source_dir, tmp_path):
    ws = source_dir / "workspaces/mip.json"
    jobs = [{"name": "mip", "workspace": str(ws), "size": [32, 24]},
            {"name": "dvr", "workspace": str(ws), "set": {"raycaster.mode": "dvr"}, "size": [32, 24]},
            {"name": "broken", "workspace": str(ws), "set": {"nosuch.mode": "mip"}}]
    summary = voxflow.batch(jobs, out=tmp_path, jobs=2)
    by_name = {j["name"]: j for j in summary["jobs"]}
    assert summary["counts"]["done"] == 2 and summary["counts"]["failed"] == 1
    assert "no processor 'nosuch'" in by_name["broken"]["message"]
    color = read_png_rgba8(tmp_path / "dvr" / "canvas.png")
    assert color.shape == (24, 32, 4)
    with pytest.raises(voxflow.VoxflowError, match="broken"):
        voxflow.batch(jobs, out=tmp_path, check=True)
    again = voxflow.batch(jobs, out=tmp_path, index="0:2")
    assert {j["name"]: j["status"] for j in again["jobs"]} == {"mip": "skipped", "dvr": "done", "broken": "failed"}


def test_a_refused_manifest_raises(tmp_path):
    with pytest.raises(voxflow.BatchError, match=r"jobs\[0\].workspace"):
        voxflow.batch([{"name": "a"}], out=tmp_path)
