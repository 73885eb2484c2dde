#!/usr/bin/env python3
"""A dataset loop: many views of a mesh, each written as a PNG with its camera in a CSV, with a
progress bar. One Renderer draws every view (its caches and threads are kept).

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/dataset.py \
        --mesh builtin:teapot --views 500 --size 128x128 --out dataset/
"""

import argparse
import csv
import math
import os
import sys
import time

import numpy as np

import phong


def progress(done, total, started, out=sys.stderr):
    """One line, redrawn in place: [#####.....] 50/100  12.3 views/s"""
    width = 30
    filled = width * done // total
    rate = done / max(time.monotonic() - started, 1e-9)
    out.write(f"\r[{'#' * filled}{'.' * (width - filled)}] {done}/{total}  {rate:.1f} views/s")
    if done == total:
        out.write("\n")
    out.flush()


def random_eye(rng, at, radius):
    """A point on the sphere of `radius` around `at`, above the horizon."""
    azimuth = rng.uniform(0, 2 * math.pi)
    elevation = rng.uniform(0.1, 1.2)
    return (at[0] + radius * math.cos(elevation) * math.cos(azimuth), at[1] + radius * math.sin(elevation),
            at[2] + radius * math.cos(elevation) * math.sin(azimuth))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--mesh", default="builtin:teapot")
    parser.add_argument("--views", type=int, default=100)
    parser.add_argument("--size", default="128x128", help="WxH")
    parser.add_argument("--backend", default="auto", help="auto|gl|soft")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", default="dataset")
    args = parser.parse_args()
    width, height = (int(v) for v in args.size.split("x"))
    scene = phong.load(args.mesh, aspect=width / height)
    at = scene.camera.at
    radius = float(np.linalg.norm(np.subtract(scene.camera.eye, at)))
    rng = np.random.default_rng(args.seed)
    renderer = phong.Renderer(args.backend)
    os.makedirs(args.out, exist_ok=True)
    started = time.monotonic()
    with open(os.path.join(args.out, "cameras.csv"), "w", newline="") as f:
        rows = csv.writer(f)
        rows.writerow(["file", "eye_x", "eye_y", "eye_z", "at_x", "at_y", "at_z"])
        for i in range(args.views):
            scene.camera.eye = random_eye(rng, at, radius)
            name = f"view_{i:05d}.png"
            phong.write_png(renderer.render(scene, width, height), os.path.join(args.out, name))
            rows.writerow([name, *scene.camera.eye, *at])
            progress(i + 1, args.views, started)


if __name__ == "__main__":
    main()
