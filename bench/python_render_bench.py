"""Render into numpy vs the CLI's PNG path (issue 15): the best time of
ws.render() + .color (8-bit straight alpha, what the PNG holds) against the
same workspace rendered in C++ by bench_render_path (evaluate + rgba8, i.e.
`voxflow render` minus the PNG encoding), in the same run, alternating.
Not a test; run it by hand on an idle machine:

    PYTHONPATH=build/python python3 bench/python_render_bench.py [--rounds N] [--size S]
"""
import argparse
import json
import os
import pathlib
import subprocess
import time

import voxflow

ROOT = pathlib.Path(__file__).resolve().parents[1]


def python_best(ws_path, size, rounds):
    ws = voxflow.load(ws_path)
    ws["canvas"].size = (size, size)
    cam = ws["raycaster"].camera
    best_color, best_float = float("inf"), float("inf")
    for r in range(rounds):
        for flt in (False, True):
            cam.eye = ((1.0 if (2 * r + flt) % 2 else -1.0), cam.eye[1], cam.eye[2])  # re-run the ray caster
            ws["raycaster"].camera = cam
            t0 = time.perf_counter()
            img = ws.render("canvas", float_color=flt)
            _ = img.color
            ms = (time.perf_counter() - t0) * 1000
            if flt:
                best_float = min(best_float, ms)
            else:
                best_color = min(best_color, ms)
    return best_color, best_float


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=20)
    parser.add_argument("--size", type=int, default=512)
    parser.add_argument("--workspace", default=str(ROOT / "workspaces/mip.json"))
    parser.add_argument("--bin", default=str(ROOT / "build/bin"))
    args = parser.parse_args()
    cpp = json.loads(subprocess.run([os.path.join(args.bin, "bench_render_path"), args.workspace, "--rounds",
                                     str(args.rounds), "--size", str(args.size)],
                                    check=True, capture_output=True, text=True).stdout)
    color, flt = python_best(args.workspace, args.size, args.rounds)
    load = os.getloadavg()[0]
    print(json.dumps({
        "size": args.size, "rounds": args.rounds, "load_average_1min": round(load, 2),
        "cpp_evaluate_rgba8_ms": cpp["evaluate_rgba8_ms"], "cpp_evaluate_png_ms": cpp["evaluate_png_ms"],
        "python_render_color_ms": round(color, 3), "python_render_float_view_ms": round(flt, 3),
        "python_overhead_percent": round(100 * (color / cpp["evaluate_rgba8_ms"] - 1), 2),
    }, indent=2))


if __name__ == "__main__":
    main()
