#!/usr/bin/env python3
"""The Python module's in-memory bake against `meso bake --bits 32` on the benchmark pair
(bench_bake make-pair: a 1M-triangle high mesh over its low plane), 2048², normal and height
maps: prints, per map, whether the floats are identical and the largest difference, and both
runs' wall times (the Python one includes no file I/O for the maps).

    PYTHONPATH=build/python /usr/bin/python3 bench/python_bake_check.py [BUILD_DIR]
"""
import pathlib
import subprocess
import sys
import tempfile
import time

import numpy as np

import meso

build = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "build")
pair = build / "bench_bake"
if not (pair / "high.obj").exists():
    subprocess.run([str(build / "bin" / "bench_bake"), "make-pair", str(pair)], check=True)
options = {"high": str(pair / "high.obj"), "low": str(pair / "low.obj"), "size": 2048,
           "samples": 1, "extrude": 0.02, "map": ["normal", "height"]}
with tempfile.TemporaryDirectory() as out:
    start = time.perf_counter()
    subprocess.run([str(build / "bin" / "meso"), "bake", "-q", "--high", options["high"],
                    "--low", options["low"], "--size", "2048", "--samples", "1",
                    "--extrude", "0.02", "--map", "normal", "--map", "height", "--bits", "32",
                    "-o", f"{out}/b.exr"], check=True)
    command_seconds = time.perf_counter() - start
    start = time.perf_counter()
    maps = meso.bake(options)
    python_seconds = time.perf_counter() - start
    for name in ("normal", "height"):
        written = meso.read_image(f"{out}/b_{name}.exr")
        same = maps[name].shape == written.shape and np.array_equal(maps[name], written)
        diff = float(np.abs(maps[name] - written).max()) if maps[name].shape == written.shape \
            else float("inf")
        print(f"{name:8s} {maps[name].shape} identical={same} max_difference={diff:.3g}")
print(f"meso bake --bits 32: {command_seconds:.2f} s wall; meso.bake: {python_seconds:.2f} s wall")
