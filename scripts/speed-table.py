#!/usr/bin/python3
"""Prints the README's speed table (markdown) from `phong bench --suite --json`.

    build/release/phong bench --suite --threads 2 --json > suite.json
    scripts/speed-table.py suite.json          # or: ... --json | scripts/speed-table.py
    scripts/speed-table.py --stages suite.json # soft's time per pass instead

Input that is not such JSON (no file, not JSON, rows without scene and backend): one line on
standard error, exit status 1.

Columns: median ms per back end, each back end's frame rate as a multiple of the baseline's
(the minimal GLES program of bench/baseline: > 1 is faster), and soft's ns and cycles per
shaded fragment per thread (cycles at the nominal clock below: the machine has no cycle
counters to read)."""

import json
import math
import sys

CLOCK_GHZ = 2.1  # AMD EPYC, nominal


def cell_ms(row):
    return f"{row['median_ms']:.1f}" if row and "median_ms" in row else "—"


def cell_ratio(row):
    if not row or row.get("baseline_ratio") is None:
        return "—"
    return f"{row['baseline_ratio']:.2f}×"


def stages_table(rows):
    """Soft's median ms per pass (RenderStats::stages) and each pass's share of their sum."""
    passes = ("vertex", "geometry", "shadows", "tiles")
    print("| scene | soft ms | " + " | ".join(f"{p} ms" for p in passes) + " | tiles share |")
    print("|---|---:|" + "---:|" * len(passes) + "---:|")
    for row in rows:
        if row["backend"] != "soft" or "stages_ms" not in row:
            continue
        st = row["stages_ms"]
        total = sum(st[p] for p in passes)
        share = f"{100 * st['tiles'] / total:.0f} %" if total > 0 else "—"
        print(f"| {row['scene']} | {row['median_ms']:.2f} | " + " | ".join(f"{st[p]:.2f}" for p in passes)
              + f" | {share} |")


def main():
    args = sys.argv[1:]
    stages = "--stages" in args
    args = [a for a in args if a != "--stages"]
    source = args[0] if args else "standard input"
    try:
        rows = json.load(open(args[0]) if args else sys.stdin)
    except (OSError, ValueError) as e:
        sys.exit(f"speed-table.py: cannot read {source}: {e}")
    if not isinstance(rows, list) or not all(isinstance(r, dict) and "scene" in r and "backend" in r for r in rows):
        sys.exit(f"speed-table.py: {source} is not `phong bench --suite --json` output (rows with scene and backend)")
    if stages:
        return stages_table(rows)
    scenes = {}
    for row in rows:
        scenes.setdefault(row["scene"], {})[row["backend"]] = row
    print("| scene | triangles | fragments | baseline ms | gl ms | soft ms | gl × baseline | "
          "soft × baseline | soft × gl | soft ns (cycles) / fragment / thread |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    logs = {"gl": [], "soft": []}
    soft_vs_gl = []
    for name, by in scenes.items():
        any_row = next(r for r in by.values() if "median_ms" in r)
        base, gl, soft = by.get("baseline"), by.get("gl"), by.get("soft")
        vs_gl = "—"
        if gl and soft and "median_ms" in gl and "median_ms" in soft:
            vs_gl = f"{gl['median_ms'] / soft['median_ms']:.2f}×"
            soft_vs_gl.append(gl["median_ms"] / soft["median_ms"])
        ns = "—"
        if soft and "median_ms" in soft:
            n = soft["ns_per_fragment_per_thread"]
            ns = f"{n:.1f} ({n * CLOCK_GHZ:.0f})"
        for key, row in (("gl", gl), ("soft", soft)):
            if row and row.get("baseline_ratio") is not None:
                logs[key].append(math.log(row["baseline_ratio"]))
        print(f"| {name} | {any_row['triangles']:,} | {any_row['fragments_shaded']:,} | {cell_ms(base)} | "
              f"{cell_ms(gl)} | {cell_ms(soft)} | {cell_ratio(gl)} | {cell_ratio(soft)} | {vs_gl} | {ns} |")
    notes = []
    for key in ("gl", "soft"):
        if logs[key]:
            notes.append(f"{key} × baseline, geometric mean over {len(logs[key])} scenes: "
                         f"{math.exp(sum(logs[key]) / len(logs[key])):.2f}×")
    if soft_vs_gl:
        g = math.exp(sum(map(math.log, soft_vs_gl)) / len(soft_vs_gl))
        notes.append(f"soft × gl over all {len(soft_vs_gl)} scenes: {g:.2f}×")
    first = next(r for r in rows if "median_ms" in r)
    print()
    print(f"{first['width']}×{first['height']}, {first['threads']} threads, median of {first['frames']} frames; "
          + "; ".join(notes) + ".")


if __name__ == "__main__":
    main()
