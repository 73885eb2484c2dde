#!/usr/bin/env python3
"""Speed from Python: the teapot at 256x256, frames through `import phong` (one reused
Renderer, a new numpy array per frame) vs the same frames as `phong render` subprocesses, and
the module's overhead per frame over the C++ render itself (`phong bench`, in-process, same
back end, size and threads). The module and `phong bench` run in alternating rounds so that the
machine's load hits both alike; each side's number is its median frame.

    PYTHONPATH=build/release/python /usr/bin/python3 bench/python_bench.py \
        --phong build/release/phong --frames 1000 --backend soft --threads 2
"""

import argparse
import json
import os
import statistics
import subprocess
import tempfile
import time

import phong

SIZE = 256


def module_frames(renderer, scene, frames):
    """Per-frame seconds of renderer.render(): the call, the frame drawn and its numpy array."""
    times = []
    for _ in range(frames):
        start = time.perf_counter()
        renderer.render(scene, SIZE, SIZE)
        times.append(time.perf_counter() - start)
    return times


def cpp_median(binary, backend, threads, frames):
    """`phong bench`'s median frame in seconds (the C++ loop, pixels in host memory)."""
    out = subprocess.run([binary, "bench", "builtin:teapot", "--size", f"{SIZE}x{SIZE}", "--frames", str(frames),
                          "--warmup", "10", "--backends", backend, "--threads", str(threads), "--json"],
                         check=True, capture_output=True, text=True).stdout
    return json.loads(out)[0]["median_ms"] / 1000


def cli_frames(binary, backend, threads, frames):
    """Per-frame seconds of whole `phong render` processes (start, load, draw, PNG)."""
    times = []
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "frame.png")
        for _ in range(frames):
            start = time.perf_counter()
            subprocess.run([binary, "render", "builtin:teapot", "--size", f"{SIZE}x{SIZE}", "--backend", backend,
                            "--threads", str(threads), "-o", out], check=True)
            times.append(time.perf_counter() - start)
    return times


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--phong", default="build/release/phong", help="the phong program")
    parser.add_argument("--frames", type=int, default=1000, help="frames per side")
    parser.add_argument("--rounds", type=int, default=10, help="alternating module / phong bench rounds")
    parser.add_argument("--backend", default="soft", choices=["soft", "gl"])
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    if args.backend == "gl":  # as phong bench does: llvmpipe's threads = --threads
        os.environ["LP_NUM_THREADS"] = str(args.threads)

    scene = phong.builtin("teapot")
    renderer = phong.Renderer(args.backend, threads=args.threads)
    module_frames(renderer, scene, 10)  # warm-up, as phong bench's --warmup 10
    per_round = max(1, args.frames // args.rounds)
    module, cpp = [], []
    for _ in range(args.rounds):
        module += module_frames(renderer, scene, per_round)
        cpp.append(cpp_median(args.phong, args.backend, args.threads, per_round))
    cli = cli_frames(args.phong, args.backend, args.threads, args.frames)

    result = {
        "backend": renderer.description, "size": f"{SIZE}x{SIZE}", "frames": len(module),
        "module_median_ms": statistics.median(module) * 1000,
        "cpp_median_ms": statistics.median(cpp) * 1000,
        "cli_median_ms": statistics.median(cli) * 1000,
    }
    result["module_overhead_percent"] = 100 * (result["module_median_ms"] / result["cpp_median_ms"] - 1)
    result["cli_over_module"] = result["cli_median_ms"] / result["module_median_ms"]
    if args.json:
        print(json.dumps(result, indent=2))
        return
    print(f"{result['backend']}, teapot {SIZE}x{SIZE}, {len(module)} frames per side (medians)")
    print(f"  phong module (reused Renderer)  {result['module_median_ms']:8.3f} ms/frame")
    print(f"  C++ render (phong bench)        {result['cpp_median_ms']:8.3f} ms/frame")
    print(f"  phong render subprocesses       {result['cli_median_ms']:8.3f} ms/frame")
    print(f"  module overhead over C++        {result['module_overhead_percent']:+7.2f} %")
    print(f"  subprocesses / module           {result['cli_over_module']:8.1f} x")


if __name__ == "__main__":
    main()
