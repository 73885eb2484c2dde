#!/usr/bin/env python3
"""Speed from Python: the teapot at 256x256, frames through `import phong` (one reused
Renderer, a new numpy array per frame) vs the same frames as `phong render` subprocesses, and
the module's overhead per frame over the C++ render.

The overhead is measured on the same frames: each frame's time through the module (the Python
call, argument checks, the scene copy, the GIL released and taken back, the image and its numpy
array) minus the time the back end's C++ render() took for that frame in the same process
(Renderer.last_render_ms), so that the load of a shared machine, which moves frame times by
tens of percent from one second to the next, cancels. `phong bench` (the C++ frame loop, its
own process) runs in alternating rounds with the module as a second reference.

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
    """(seconds of renderer.render(), seconds of its C++ render()) per frame."""
    times = []
    for _ in range(frames):
        start = time.perf_counter()
        renderer.render(scene, SIZE, SIZE)
        times.append((time.perf_counter() - start, renderer.last_render_ms / 1000))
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

    overhead = [total - inside for total, inside in module]
    result = {
        "backend": renderer.description, "size": f"{SIZE}x{SIZE}", "frames": len(module),
        "module_median_ms": statistics.median(t for t, _ in module) * 1000,
        "module_cpp_render_median_ms": statistics.median(c for _, c in module) * 1000,
        "module_overhead_median_ms": statistics.median(overhead) * 1000,
        "phong_bench_median_ms": statistics.median(cpp) * 1000,
        "cli_median_ms": statistics.median(cli) * 1000,
    }
    result["module_overhead_percent"] = 100 * result["module_overhead_median_ms"] / result["module_cpp_render_median_ms"]
    result["cli_over_module"] = result["cli_median_ms"] / result["module_median_ms"]
    if args.json:
        print(json.dumps(result, indent=2))
        return
    print(f"{result['backend']}, teapot {SIZE}x{SIZE}, {len(module)} frames per side (medians)")
    print(f"  phong module, renderer.render()       {result['module_median_ms']:8.3f} ms/frame")
    print(f"    of which the C++ render()           {result['module_cpp_render_median_ms']:8.3f} ms/frame")
    print(f"    the module's own work               {result['module_overhead_median_ms']:8.3f} ms/frame"
          f"  ({result['module_overhead_percent']:.2f} % of the C++ render)")
    print(f"  phong bench (C++ loop, alternating)   {result['phong_bench_median_ms']:8.3f} ms/frame")
    print(f"  phong render subprocesses             {result['cli_median_ms']:8.3f} ms/frame"
          f"  ({result['cli_over_module']:.0f}x the module)")


if __name__ == "__main__":
    main()
