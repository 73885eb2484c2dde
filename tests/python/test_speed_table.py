"""scripts/speed-table.py: the README's speed table and the per-pass table from a suite's
JSON (rows written here, so the numbers are known), and a one-line error, exit 1, for input
that is not `phong bench --suite --json` output."""

import json
import os
import subprocess
import sys

SCRIPT = os.path.join(os.environ["PHONG_SOURCE_DIR"], "scripts", "speed-table.py")


def row(backend, ms, **extra):
    r = {"scene": "plane", "backend": backend, "median_ms": ms, "triangles": 2, "fragments_shaded": 1000,
         "width": 64, "height": 48, "threads": 2, "frames": 5, "ns_per_fragment_per_thread": 2.0 * ms,
         "baseline_ratio": 8.0 / ms}
    r.update(extra)
    return r


ROWS = [row("baseline", 8.0), row("gl", 10.0),
        row("soft", 2.0, stages_ms={"vertex": 0.1, "geometry": 0.3, "shadows": 0.0, "tiles": 1.6})]


def run(args, stdin):
    return subprocess.run([sys.executable, SCRIPT, *args], input=stdin, capture_output=True, text=True, timeout=60)


def test_speed_table_ratios_and_geometric_means():
    r = run([], json.dumps(ROWS))
    assert r.returncode == 0, r.stderr
    line = next(l for l in r.stdout.splitlines() if l.startswith("| plane |"))
    cells = [c.strip() for c in line.strip("|").split("|")]
    assert cells[3:6] == ["8.0", "10.0", "2.0"]    # baseline, gl, soft ms
    assert cells[6:9] == ["0.80×", "4.00×", "5.00×"]  # gl × baseline, soft × baseline, soft × gl
    assert "soft × baseline, geometric mean over 1 scenes: 4.00×" in r.stdout


def test_stages_table_per_pass_and_tiles_share():
    r = run(["--stages"], json.dumps(ROWS))
    assert r.returncode == 0, r.stderr
    rows = [l for l in r.stdout.splitlines() if l.startswith("| plane |")]
    assert rows == ["| plane | 2.00 | 0.10 | 0.30 | 0.00 | 1.60 | 80 % |"]


def test_bad_input_is_one_line_and_exit_1(tmp_path):
    for args, stdin in (([str(tmp_path / "missing.json")], ""), ([], "not json"), ([], '{"scene": 1}'),
                        ([], json.dumps([{"backend": "soft", "median_ms": 1.0}]))):
        r = run(args, stdin)
        assert r.returncode == 1, (args, stdin, r.stdout)
        assert r.stderr.startswith("speed-table.py: "), r.stderr
        assert len(r.stderr.strip().splitlines()) == 1, r.stderr
