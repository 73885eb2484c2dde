#!/usr/bin/python3
"""Batch throughput: images per second for N teapot jobs at 256x256 with varying cameras, run
side by side in one go (never timed in tests):

  render/job gl    one `phong render` process per job (a sample of the jobs: --sample), as it
                   defaults (`--backend auto`: an EGL probe, gl on a GPU, else soft), the best
                   of: one after another with all cores each, or one per core with --threads 1
                   (as `xargs -P CORES` would run them)
  render/job soft  the same with `--backend soft`: the best a process per job can do here, and
                   the reference of every ratio
  batch 1        `phong batch --workers 1`
  batch N        `phong batch` on all cores
  dask 2         phong.dask on a LocalCluster of 2 single-threaded worker processes (the
                 cluster's start is not timed; outputs on the shared path)

    PYTHONPATH=build/release/python /usr/bin/python3 bench/batch_throughput.py \
        --phong build/release/phong [--jobs 2000] [--sample 200] [--repeat 3]

Each figure is the median of --repeat runs; ratios are against the best process per job.
Also printed: the CPU time per image (user + sys of the child processes, which a loaded machine
does not inflate the way it does wall-clock time) and the load average before and after.
"""

import argparse
import concurrent.futures
import json
import os
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time


def eye(i):
    return [round(40 * ((i * 37) % 100 / 50 - 1), 3), 10 + i % 30, 30 + i % 11]


def write_jobs(folder, n):
    path = os.path.join(folder, "jobs.jsonl")
    with open(path, "w") as f:
        for i in range(n):
            f.write(json.dumps({"mesh": "builtin:teapot", "size": "256x256", "camera": {"eye": eye(i)},
                                "output": "out/%05d.png" % i}) + "\n")
    return path


def fresh(folder):
    shutil.rmtree(os.path.join(folder, "out"), ignore_errors=True)
    os.makedirs(os.path.join(folder, "out"))


def children_cpu():
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def timed(n, work):
    """(images/s, CPU ms per image of the child processes) of work() making n images."""
    cpu, start = children_cpu(), time.perf_counter()
    work()
    return n / (time.perf_counter() - start), (children_cpu() - cpu) * 1000 / n


def per_job(phong, folder, sample, parallel, backend):
    fresh(folder)

    def one(i):
        args = [phong, "render", "builtin:teapot", "--size", "256x256", "--eye", ",".join(map(str, eye(i))),
                "-o", os.path.join(folder, "out", "%05d.png" % i)]
        if backend:
            args += ["--backend", backend]
        if parallel > 1:
            args += ["--threads", "1"]
        subprocess.run(args, check=True)

    def work():
        with concurrent.futures.ThreadPoolExecutor(parallel) as pool:
            list(pool.map(one, range(sample)))

    return timed(sample, work)


def best_per_job(phong, folder, sample, cores, backend):
    """The faster of one after another and one per core."""
    return max(per_job(phong, folder, sample, 1, backend), per_job(phong, folder, sample, cores, backend))


def batch(phong, folder, jobs, n, workers):
    fresh(folder)
    return timed(n, lambda: subprocess.run([phong, "batch", "--workers", str(workers), jobs], check=True,
                                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))


def dask(client, folder, jobs, n, chunk):
    import phong.dask

    fresh(folder)
    start = time.perf_counter()
    summary = phong.dask.render(jobs, client, chunk=chunk)
    assert summary["exit_code"] == 0, summary["failed"][:3]
    return n / (time.perf_counter() - start), None  # its workers are not waited-for children: no CPU figure


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--phong", default="build/release/phong")
    parser.add_argument("--jobs", type=int, default=2000)
    parser.add_argument("--sample", type=int, default=200, help="jobs timed for render/job")
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--chunk", type=int, default=64)
    args = parser.parse_args()
    cores = os.cpu_count()
    folder = tempfile.mkdtemp(prefix="phong-batch-bench-")
    jobs = write_jobs(folder, args.jobs)
    from distributed import Client, LocalCluster

    cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                           dashboard_address=None, silence_logs=50)
    client = Client(cluster)
    batch_all = "batch %d" % cores
    runs = {"render/job gl": [], "render/job soft": [], "batch 1": [], batch_all: [], "dask 2": []}
    load_before = os.getloadavg()
    for _ in range(args.repeat):  # interleaved, so that a slow moment of the machine hits every one
        runs["render/job gl"].append(best_per_job(args.phong, folder, args.sample, cores, None))
        runs["render/job soft"].append(best_per_job(args.phong, folder, args.sample, cores, "soft"))
        runs["batch 1"].append(batch(args.phong, folder, jobs, args.jobs, 1))
        runs[batch_all].append(batch(args.phong, folder, jobs, args.jobs, 0))
        runs["dask 2"].append(dask(client, folder, jobs, args.jobs, args.chunk))
    load_after = os.getloadavg()
    client.close()
    cluster.close()
    shutil.rmtree(folder)
    rate = {name: statistics.median(r for r, _ in rates) for name, rates in runs.items()}
    base_name = max(("render/job gl", "render/job soft"), key=rate.get)
    print("%d teapot jobs at 256x256 (render/job: %d of them), %d cores, median of %d; load average %s before, "
          "%s after" % (args.jobs, args.sample, cores, args.repeat, "/".join("%.1f" % x for x in load_before),
                        "/".join("%.1f" % x for x in load_after)))
    for name, rates in runs.items():
        cpus = [c for _, c in rates if c is not None]
        cpu = "%7.1f ms CPU/image" % statistics.median(cpus) if cpus else ""
        print("%-16s %8.1f images/s  %6.1fx %s  %s" % (name, rate[name], rate[name] / rate[base_name], base_name, cpu))
    print("dask 2 / %s: %.2f" % (batch_all, rate["dask 2"] / rate[batch_all]))


if __name__ == "__main__":
    sys.exit(main())
