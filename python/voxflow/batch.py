"""voxflow.batch: render a manifest of jobs with `voxflow batch` (see
docs/scale.md) and get its summary back as a dict.

    summary = voxflow.batch("cohort.json", out="renders", jobs=2)
    failed = [j for j in summary["jobs"] if j["status"] == "failed"]

The jobs run in the `voxflow` program, not in this interpreter: each job
then has its own GL context and a crash in one workspace cannot take the
Python session with it. The program is $VOXFLOW_EXECUTABLE, else the one
next to this package (a build tree or an installation), else `voxflow` on
PATH."""
import json
import os
import pathlib
import shutil
import subprocess
import tempfile

from ._voxflow import VoxflowError


class BatchError(VoxflowError):
    """The manifest or the options were refused (`voxflow batch` exit 2)."""


def _executable():
    named = os.environ.get("VOXFLOW_EXECUTABLE")
    if named:
        return named
    here = pathlib.Path(__file__).resolve().parent
    # build/python/voxflow -> build/bin; <prefix>/lib/pythonX.Y/site-packages/voxflow -> <prefix>/bin
    for candidate in (here.parents[1] / "bin" / "voxflow", here.parents[3] / "bin" / "voxflow"):
        if candidate.is_file() and os.access(candidate, os.X_OK):
            return str(candidate)
    found = shutil.which("voxflow")
    if not found:
        raise VoxflowError("voxflow.batch needs the voxflow program: set VOXFLOW_EXECUTABLE or put it on PATH")
    return found


def _manifest_from_jobs(jobs):
    """A manifest dict (or a list of job dicts) as a file; relative workspace
    paths are taken from the current folder, as Python code expects."""
    manifest = {"format": "voxflow-batch", "version": 1, "jobs": jobs} if isinstance(jobs, list) else dict(jobs)
    fixed = []
    for job in manifest.get("jobs", []):
        job = dict(job)
        if isinstance(job.get("workspace"), (str, os.PathLike)):
            job["workspace"] = str(pathlib.Path(job["workspace"]).resolve())
        fixed.append(job)
    manifest["jobs"] = fixed
    handle = tempfile.NamedTemporaryFile("w", suffix=".json", prefix="voxflow-batch-", delete=False)
    with handle:
        json.dump(manifest, handle)
    return handle.name


def batch(manifest, out, jobs=1, index=None, plugins=(), check=False):
    """Renders every job of `manifest` into out/<job>/<canvas>.png.

    manifest: a manifest file (JSON or .csv), a manifest dict, or a list of
    job dicts ({"name", "workspace", "set", "size"}). jobs: how many at once.
    index: an int or "I:STRIDE" to render only part (as --index). Returns
    out/summary.json as a dict. Raises BatchError for a refused manifest, and
    VoxflowError when a job failed only if check is true (the summary says
    which and why either way)."""
    temporary = None
    if isinstance(manifest, (dict, list)):
        temporary = manifest = _manifest_from_jobs(manifest)
    args = [_executable(), "batch", str(manifest), "--out", str(out), "--jobs", str(int(jobs))]
    if index is not None:
        args += ["--index", str(index)]
    for plugin in plugins:
        args += ["--plugin", str(plugin)]
    try:
        result = subprocess.run(args, capture_output=True, text=True)
    finally:
        if temporary:
            os.unlink(temporary)
    if result.returncode == 2:
        raise BatchError(result.stderr.strip())
    summary_file = pathlib.Path(out) / "summary.json"
    if not summary_file.is_file():
        raise VoxflowError(f"voxflow batch exited {result.returncode} without a summary:\n{result.stderr.strip()}")
    summary = json.loads(summary_file.read_text())
    if check and result.returncode != 0:
        failed = [j["name"] + ": " + j.get("message", "") for j in summary["jobs"] if j["status"] == "failed"]
        raise VoxflowError("voxflow batch: jobs failed:\n" + "\n".join(failed))
    return summary
