#!/usr/bin/python3
"""Batch throughput: images per second for N teapot jobs at 256x256 with varying cameras, run
side by side in one go (never timed in tests):

  render/job     one `phong render` process per job (a sample of the jobs: --sample), the best
                 of: one after another with all cores each, or one per core with --threads 1
  batch 1        `phong batch --workers 1`
  batch N        `phong batch` on all cores
  dask 2         phong.dask on a LocalCluster of 2 single-threaded worker processes (the
                 cluster's start is not timed; outputs on the shared path)

    PYTHONPATH=build/release/python /usr/bin/python3 bench/batch_throughput.py \
        --phong build/release/phong [--jobs 2000] [--sample 200] [--repeat 3]

Each figure is the median of --repeat runs; ratios are against render/job.
"""

import argparse
import concurrent.futures
import json
import os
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


def per_job(phong, folder, sample, parallel):
    fresh(folder)

    def one(i):
        args = [phong, "render", "builtin:teapot", "--size", "256x256", "--eye", ",".join(map(str, eye(i))),
                "-o", os.path.join(folder, "out", "%05d.png" % i)]
        if parallel > 1:
            args += ["--threads", "1"]
        subprocess.run(args, check=True)

    start = time.perf_counter()
    with concurrent.futures.ThreadPoolExecutor(parallel) as pool:
        list(pool.map(one, range(sample)))
    return sample / (time.perf_counter() - start)


def batch(phong, folder, jobs, n, workers):
    fresh(folder)
    start = time.perf_counter()
    subprocess.run([phong, "batch", "--workers", str(workers), jobs], check=True, stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)
    return n / (time.perf_counter() - start)


def dask(client, folder, jobs, n, chunk):
    import phong.dask

    fresh(folder)
    start = time.perf_counter()
    summary = phong.dask.render(jobs, client, chunk=chunk)
    assert summary["exit_code"] == 0, summary["failed"][:3]
    return n / (time.perf_counter() - start)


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
    runs = {"render/job": [], "batch 1": [], "batch %d" % cores: [], "dask 2": []}
    for _ in range(args.repeat):  # interleaved, so that a slow moment of the machine hits every one
        runs["render/job"].append(max(per_job(args.phong, folder, args.sample, 1),
                                      per_job(args.phong, folder, args.sample, cores)))
        runs["batch 1"].append(batch(args.phong, folder, jobs, args.jobs, 1))
        runs["batch %d" % cores].append(batch(args.phong, folder, jobs, args.jobs, 0))
        runs["dask 2"].append(dask(client, folder, jobs, args.jobs, args.chunk))
    client.close()
    cluster.close()
    shutil.rmtree(folder)
    base = statistics.median(runs["render/job"])
    print("%d teapot jobs at 256x256 (render/job: %d of them), %d cores, median of %d" % (
        args.jobs, args.sample, cores, args.repeat))
    for name, rates in runs.items():
        rate = statistics.median(rates)
        print("%-12s %8.1f images/s  %6.1fx render/job" % (name, rate, rate / base))
    batch_all = statistics.median(runs["batch %d" % cores])
    print("dask 2 / batch %d: %.2f" % (cores, statistics.median(runs["dask 2"]) / batch_all))


if __name__ == "__main__":
    sys.exit(main())
