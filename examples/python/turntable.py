#!/usr/bin/env python3
"""A turntable: the camera circles a mesh, and the frames come back as one numpy array
(frames, height, width, 4), uint8 RGBA — ready for a video writer, a GIF or a model.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/turntable.py \
        --mesh builtin:teapot --frames 36 --size 256x256 --out turntable.npy
"""

import argparse
import math

import numpy as np

import phong


def turntable(scene, frames, width, height, renderer):
    """`frames` views around scene.camera.at at the camera's height and distance."""
    camera = scene.camera
    at = np.array(camera.at)
    offset = np.array(camera.eye) - at
    radius = math.hypot(offset[0], offset[2])
    start = math.atan2(offset[2], offset[0])
    out = np.empty((frames, height, width, 4), np.uint8)
    for i in range(frames):
        angle = start + 2 * math.pi * i / frames
        camera.eye = (at[0] + radius * math.cos(angle), at[1] + offset[1], at[2] + radius * math.sin(angle))
        scene.camera = camera
        out[i] = renderer.render(scene, width, height)
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--mesh", default="builtin:teapot", help="builtin:NAME, .obj, .gltf/.glb or scene .json")
    parser.add_argument("--frames", type=int, default=36)
    parser.add_argument("--size", default="256x256", help="WxH")
    parser.add_argument("--backend", default="auto", help="auto|gl|soft")
    parser.add_argument("--out", default="turntable.npy", help="where to save the frames (.npy)")
    args = parser.parse_args()
    width, height = (int(v) for v in args.size.split("x"))
    scene = phong.load(args.mesh, aspect=width / height)
    frames = turntable(scene, args.frames, width, height, phong.Renderer(args.backend))
    np.save(args.out, frames)
    print(f"{args.out}: {frames.shape[0]} frames of {width}x{height}")


if __name__ == "__main__":
    main()
