"""examples/python/, each run as a user runs it, at a small size, and its output checked."""

import csv
import os
import subprocess
import sys

import numpy as np

import phong
from conftest import SOURCE_DIR

EXAMPLES = os.path.join(SOURCE_DIR, "examples", "python")


def run_example(name, *args, cwd):
    done = subprocess.run([sys.executable, os.path.join(EXAMPLES, name), *args], capture_output=True, text=True,
                          cwd=cwd, timeout=120)
    assert done.returncode == 0, done.stderr
    return done


def test_turntable_gives_numpy_frames(tmp_path):
    run_example("turntable.py", "--frames", "4", "--size", "48x32", "--backend", "soft", "--out", "t.npy",
                cwd=tmp_path)
    frames = np.load(tmp_path / "t.npy")
    assert frames.shape == (4, 32, 48, 4) and frames.dtype == np.uint8
    first = phong.Renderer("soft").render(phong.load("builtin:teapot", aspect=48 / 32), 48, 32)
    assert np.array_equal(frames[0], first)  # frame 0 is the unmoved camera
    assert all(not np.array_equal(frames[0], f) for f in frames[1:])


def test_dataset_writes_a_png_per_view(tmp_path):
    done = run_example("dataset.py", "--views", "12", "--size", "40x30", "--backend", "soft", "--out", "d",
                       cwd=tmp_path)
    assert "12/12" in done.stderr.splitlines()[-1]  # the progress bar's last state
    with open(tmp_path / "d" / "cameras.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 12 and len(set(r["eye_x"] for r in rows)) == 12
    scene = phong.load("builtin:teapot", aspect=40 / 30)
    renderer = phong.Renderer("soft")
    for row in (rows[0], rows[-1]):
        scene.camera.eye = tuple(float(row[f"eye_{c}"]) for c in "xyz")
        written = phong.read_image(str(tmp_path / "d" / row["file"]))
        assert np.array_equal(written, renderer.render(scene, 40, 30))


def test_aov_figure_draws_each_term(tmp_path):
    run_example("aov_figure.py", "--size", "80x60", "--backend", "soft", "--out", "f.png", cwd=tmp_path)
    figure = phong.read_image(str(tmp_path / "f.png"))
    assert figure.shape[1] == 1500 and 250 < figure.shape[0] < 350  # 5 panels of 3 inches at 100 dpi
    columns = np.array_split(figure[..., :3].astype(int), 5, axis=1)
    assert all(len(np.unique(c.reshape(-1, 3), axis=0)) > 20 for c in columns)  # an image in every panel
