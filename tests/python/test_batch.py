"""phong.batch: the same checks and the same bytes as `phong batch` (one C++ implementation),
over a list of dicts or a jobs file."""

import json
import os

import pytest

import phong
import phong.batch
from conftest import run_phong


def teapot_jobs(n, size="32x32"):
    return [{"mesh": "builtin:teapot", "size": size, "backend": "soft",
             "camera": {"eye": [i % 40 - 20, 25, 30]}, "output": "out/%03d.png" % i} for i in range(n)]


def write_jobs(path, jobs):
    with open(path, "w") as f:
        f.write("".join((job if isinstance(job, str) else json.dumps(job)) + "\n" for job in jobs))


def read_bytes(path):
    with open(path, "rb") as f:
        return f.read()


def test_a_list_of_dicts_renders_the_bytes_phong_batch_writes(tmp_path):
    jobs = teapot_jobs(24)
    summary = phong.batch.run(jobs, workers=2, folder=tmp_path / "py")
    assert (summary["total"], summary["rendered"], summary["skipped"], summary["exit_code"]) == (24, 24, 0, 0)
    assert summary["failed"] == [] and summary["not_run"] == []
    os.makedirs(tmp_path / "cli")
    write_jobs(tmp_path / "cli" / "jobs.jsonl", jobs)
    run_phong("batch", "--workers", "2", str(tmp_path / "cli" / "jobs.jsonl"))
    for i in range(24):
        name = "out/%03d.png" % i
        assert read_bytes(tmp_path / "py" / name) == read_bytes(tmp_path / "cli" / name), name
    again = phong.batch.run(jobs, workers=2, resume=True, folder=tmp_path / "py")
    assert (again["rendered"], again["skipped"]) == (0, 24)


def test_bad_jobs_raise_input_error_naming_each_and_render_nothing(tmp_path):
    jobs = teapot_jobs(2) + [{"mesh": "builtin:teapot", "camera": {"eye": [1, 2]}, "output": "a.png"},
                             {"mesh": "builtin:teapot", "shininess": 3, "output": "b.png"}]
    with pytest.raises(phong.InputError) as raised:
        phong.batch.run(jobs, folder=tmp_path)
    assert raised.value.errors == ["<jobs>:3: /camera/eye: expected [X, Y, Z]",
                                   "<jobs>:4: /shininess: unknown key (accepted: mesh, scene, objects, size, "
                                   "background, camera, lights, material, shading, specular, cull, twoSided, "
                                   "backend, output, aov)"]
    assert not os.path.exists(tmp_path / "out")


def test_a_missing_mesh_fails_its_job_only_and_is_listed_for_a_rerun(tmp_path):
    bad = json.dumps({"mesh": "nope.obj", "size": "16x16", "output": "bad.png"})
    write_jobs(tmp_path / "jobs.jsonl", teapot_jobs(3) + [bad] + teapot_jobs(6)[3:])
    summary = phong.batch.run(str(tmp_path / "jobs.jsonl"), workers=2)
    assert (summary["rendered"], summary["exit_code"]) == (6, 3)
    [failure] = summary["failed"]
    assert failure["line"] == 4 and failure["code"] == 3
    assert failure["message"].startswith("%s:4: %s: cannot open" % (tmp_path / "jobs.jsonl", tmp_path / "nope.obj"))
    assert summary["failed_jobs"] == str(tmp_path / "jobs.failed.jsonl")
    assert (tmp_path / "jobs.failed.jsonl").read_text() == bad + "\n"
    assert not os.path.exists(tmp_path / "bad.png")


def test_a_bounded_cache_renders_the_same_bytes_and_a_bad_bound_is_refused(tmp_path):
    # cube, sphere and teapot in turn through a cache of 1 MiB: whatever the bound drops is read
    # again by the next job that needs it, and the images do not change.
    meshes = ["builtin:cube", "builtin:sphere", "builtin:teapot"]
    jobs = [{"mesh": meshes[i % 3], "size": "16x16", "backend": "soft", "output": "%d.png" % i} for i in range(9)]
    small = phong.batch.run(jobs, workers=2, folder=tmp_path / "small", cache_mb=1)
    big = phong.batch.run(jobs, workers=2, folder=tmp_path / "big", cache_mb=1024)
    assert small["exit_code"] == 0 and big["exit_code"] == 0 and small["sync_error"] == ""
    for i in range(9):
        assert read_bytes(tmp_path / "small" / ("%d.png" % i)) == read_bytes(tmp_path / "big" / ("%d.png" % i))
    for bad in (0, -1, "1", True):
        with pytest.raises(ValueError, match="cache_mb"):
            phong.batch.run(jobs, folder=tmp_path / "bad", cache_mb=bad)
