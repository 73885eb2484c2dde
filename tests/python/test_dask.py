"""phong.dask on a LocalCluster of 2 worker processes on 127.0.0.1: the bytes `phong batch` and
`phong render` write, a worker killed mid-run, bad lines and a missing mesh. The cluster is
started once for the file and torn down at its end; every run has a deadline."""

import concurrent.futures
import json
import os
import signal

import pytest

import phong
import phong.dask
from conftest import run_phong
from test_batch import read_bytes, write_jobs

distributed = pytest.importorskip("distributed")

RUN_TIMEOUT = 120  # seconds for one whole render(): a hung cluster fails the test, never the suite


def eye(i):
    return [i % 50 - 25, 10 + i % 7 * 3, 30]


def jobs_of(n):
    return [{"mesh": "builtin:teapot", "size": "32x32", "backend": "soft", "camera": {"eye": eye(i)},
             "output": "out/%03d.png" % i} for i in range(n)]


@pytest.fixture(scope="module")
def client():
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                                       dashboard_address=None, silence_logs=50)
    with distributed.Client(cluster, timeout=60) as c:
        yield c
    cluster.close(timeout=30)


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """200 jobs rendered by `phong batch`, and by one `phong render` per job."""
    folder = tmp_path_factory.mktemp("reference")
    write_jobs(folder / "jobs.jsonl", jobs_of(200))
    run_phong("batch", "--workers", "2", str(folder / "jobs.jsonl"))
    os.makedirs(folder / "render")

    def render(i):
        run_phong("render", "builtin:teapot", "--size", "32x32", "--backend", "soft", "--eye",
                  ",".join(map(str, eye(i))), "-o", str(folder / "render" / ("%03d.png" % i)))

    with concurrent.futures.ThreadPoolExecutor(2) as pool:
        list(pool.map(render, range(200)))
    return folder


def expect_identical(folder, reference, n=200):
    for i in range(n):
        name = "%03d.png" % i
        got = read_bytes(folder / "out" / name)
        assert got == read_bytes(reference / "out" / name), name
        assert got == read_bytes(reference / "render" / name), name
    assert sorted(os.listdir(folder / "out")) == ["%03d.png" % i for i in range(n)]  # no temporaries


def test_200_jobs_are_byte_identical_to_phong_batch_and_phong_render(client, reference, tmp_path):
    write_jobs(tmp_path / "jobs.jsonl", jobs_of(200))
    summary = phong.dask.render(str(tmp_path / "jobs.jsonl"), client, chunk=16, timeout=RUN_TIMEOUT)
    assert (summary["rendered"], summary["failed"], summary["exit_code"]) == (200, [], 0)
    expect_identical(tmp_path, reference)


def test_gathered_outputs_are_written_by_the_client_byte_identical(client, reference, tmp_path):
    summary = phong.dask.render(jobs_of(200), client, chunk=32, gather=True, folder=tmp_path, timeout=RUN_TIMEOUT)
    assert (summary["rendered"], summary["exit_code"]) == (200, 0)
    expect_identical(tmp_path, reference)


def test_a_worker_killed_mid_run_has_its_chunk_rerun_elsewhere(client, reference, tmp_path):
    pids = list(client.run(os.getpid).values())
    assert len(pids) == 2
    killed = []

    def kill_one_worker(done, total, rendered, seconds):
        if not killed and done >= 8:  # the first chunk is back; the workers hold the others
            os.kill(pids[0], signal.SIGKILL)
            killed.append(pids[0])

    summary = phong.dask.render(jobs_of(200), client, chunk=8, folder=tmp_path, progress=kill_one_worker,
                                timeout=RUN_TIMEOUT)
    assert killed
    assert (summary["rendered"], summary["failed"], summary["exit_code"]) == (200, [], 0)
    expect_identical(tmp_path, reference)
    client.wait_for_workers(2, timeout=60)  # the nanny restarted it: the cluster is whole again


def test_bad_lines_are_reported_before_anything_is_sent(client, tmp_path):
    write_jobs(tmp_path / "jobs.jsonl", [json.dumps(j) for j in jobs_of(3)] + ['{"mesh": "builtin:cube", "output"'])
    with pytest.raises(phong.InputError) as raised:
        phong.dask.render(str(tmp_path / "jobs.jsonl"), client, timeout=RUN_TIMEOUT)
    assert raised.value.errors == ["%s:4: invalid JSON: syntax error while parsing object separator - unexpected "
                                   "end of input; expected ':'" % (tmp_path / "jobs.jsonl")]
    assert not os.path.exists(tmp_path / "out")


def test_a_missing_mesh_fails_its_job_only(client, tmp_path):
    bad = json.dumps({"mesh": "nope.obj", "output": "bad.png"})
    write_jobs(tmp_path / "jobs.jsonl", jobs_of(5) + [bad])
    summary = phong.dask.render(str(tmp_path / "jobs.jsonl"), client, timeout=RUN_TIMEOUT)
    assert (summary["rendered"], summary["exit_code"]) == (5, 3)
    assert [f["line"] for f in summary["failed"]] == [6]
    assert "nope.obj: cannot open" in summary["failed"][0]["message"]
    assert (tmp_path / "jobs.failed.jsonl").read_text() == bad + "\n"


def test_the_command_line_runs_on_a_scheduler(client, tmp_path):
    import subprocess
    import sys

    write_jobs(tmp_path / "jobs.jsonl", jobs_of(10))
    done = subprocess.run([sys.executable, "-m", "phong.dask", str(tmp_path / "jobs.jsonl"), "--scheduler",
                           client.scheduler.address, "--gather"], capture_output=True, text=True, timeout=RUN_TIMEOUT)
    assert done.returncode == 0, done.stderr
    assert "10 jobs: 10 rendered, 0 skipped, 0 failed" in done.stdout
    assert len(os.listdir(tmp_path / "out")) == 10
