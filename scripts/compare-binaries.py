#!/usr/bin/env python3
"""Soft's frame time of two or more phong binaries, side by side on this machine.

    scripts/compare-binaries.py [--rounds N] [--threads T] [--frames F] SCENES BIN BIN...

SCENES is `phong bench --suite`'s list (e.g. teapot,sphere-1m). Each round runs every binary
once (`bench --suite SCENES --backends soft`, under `chrt -f 1` where allowed), in turn, the
order reversed every other round, so that a drift in the machine's load falls on all of them.
Per scene it prints, for each binary, the least and the median of its per-round medians and
their ratios to the first binary's (< 1: faster). On a shared machine the least is the steadier
figure: other work only ever adds time.
"""
import argparse
import json
import shutil
import statistics
import subprocess
import sys


def run(binary, scenes, threads, frames):
    command = [binary, "bench", "--suite", scenes, "--backends", "soft", "--threads", str(threads),
               "--frames", str(frames), "--json"]
    if shutil.which("chrt") and subprocess.run(["chrt", "-f", "1", "true"], capture_output=True).returncode == 0:
        command = ["chrt", "-f", "1"] + command
    out = subprocess.run(command, capture_output=True, text=True)
    if out.returncode != 0:
        last = (out.stderr.strip().splitlines() or [f"exit status {out.returncode}"])[-1]
        sys.exit(f"compare-binaries: {binary} failed: {last}")
    return {row["scene"]: row["median_ms"] for row in json.loads(out.stdout) if row["backend"] == "soft"}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=6)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--frames", type=int, default=9)
    parser.add_argument("scenes")
    parser.add_argument("binaries", nargs="+")
    args = parser.parse_args()
    if len(args.binaries) < 2:
        sys.exit("compare-binaries: give two binaries or more")
    times = {b: {} for b in args.binaries}
    for r in range(args.rounds):
        order = args.binaries if r % 2 == 0 else list(reversed(args.binaries))
        for b in order:
            for scene, ms in run(b, args.scenes, args.threads, args.frames).items():
                times[b].setdefault(scene, []).append(ms)
    first = args.binaries[0]
    for scene in times[first]:
        least0, median0 = min(times[first][scene]), statistics.median(times[first][scene])
        cells = []
        for b in args.binaries:
            least, median = min(times[b][scene]), statistics.median(times[b][scene])
            cells.append(f"{b}: least {least:.3f} ({least / least0:.3f}) median {median:.3f} ({median / median0:.3f})")
        print(f"{scene:16} " + "  ".join(cells))


if __name__ == "__main__":
    main()
