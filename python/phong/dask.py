"""phong.dask: render jobs on a Dask distributed cluster (Debian's python3-distributed).

    from distributed import Client
    import phong.dask
    summary = phong.dask.render("jobs.jsonl", Client("tcp://scheduler:8786"), chunk=64)

    python3 -m phong.dask JOBS.jsonl --scheduler ADDRESS      # an existing cluster
    python3 -m phong.dask JOBS.jsonl --local 2 [--gather]      # a LocalCluster of 2 processes

The client checks every job first (phong.batch.read: the C++ library's checks, nothing
rendered when any is bad), sorts them by the asset they load and sends them in chunks of
`chunk` jobs: one Dask task per chunk, so that each worker loads a mesh once (its process keeps
an asset cache for its whole life) and the scheduler sees hundreds of tasks, not millions.
Per job only its JSON line travels. A worker renders a chunk job after job, single-threaded,
and writes each output atomically on a path every worker can write — or, with gather=True,
sends the PNG bytes back and the client writes them (atomically too). A worker that dies
mid-chunk has its chunk run again elsewhere by Dask's own rescheduling (the `allowed-failures`
setting); outputs are whole files either way and each job is counted once.
"""

import argparse
import os
import sys
import time

from . import _batch
from .batch import ProgressBar, _cache_bytes, read
from .errors import Error

__all__ = ["render", "main"]


def _render_chunk(jobs, gather, allow_any_path, cache_bytes=0):
    """Runs on a Dask worker: each job through this process's asset cache. Returns per job
    (line, message or None, exit code, [(path, png bytes)] when gathering). The outputs it wrote
    are flushed to the disk before it returns (one syncfs per chunk, not an fsync per file)."""
    if cache_bytes:
        _batch.set_cache_budget(cache_bytes)
    results = []
    for job in jobs:
        try:
            results.append((job[1], None, 0, _batch.render_job(job, gather, allow_any_path)))
        except Error as e:
            results.append((job[1], str(e), e.code, []))
    if not gather:
        _batch.sync_outputs(jobs)
    return results


def _chunks(jobs, chunk):
    """Jobs sorted by the asset they load (then by line), `chunk` at a time."""
    ordered = sorted(jobs, key=lambda job: (job[5], job[1]))
    return [ordered[i:i + chunk] for i in range(0, len(ordered), chunk)]


def _completed(futures, timeout):
    """Yields futures as they finish (distributed.as_completed, with an overall deadline)."""
    from distributed import wait

    deadline = None if timeout is None else time.monotonic() + timeout
    pending = set(futures)
    while pending:
        left = None if deadline is None else max(deadline - time.monotonic(), 0.0)
        done, pending = wait(pending, timeout=left, return_when="FIRST_COMPLETED")
        yield from done


def render(jobs, client, chunk=64, gather=False, resume=False, progress=False, folder=None,
           allow_any_path=False, timeout=None, cache_mb=None):
    """Renders `jobs` (a jobs file, or a list of dicts: see phong.batch.read) on `client`'s
    cluster; returns the summary phong.batch.run returns. resume: skip each job whose output
    exists whole. progress: True for a bar on stderr, or a callable(done, total, rendered, seconds).
    timeout: seconds for the whole run (distributed's TimeoutError past it). cache_mb: the bound
    of each worker's asset cache in MiB (default 1024)."""
    start = time.monotonic()
    checked = read(jobs, folder, allow_any_path)
    todo = [job for job in checked if not (resume and _batch.output_complete(job[4]))]
    cache_bytes = 0 if cache_mb is None else _cache_bytes(cache_mb)
    by_line = {job[1]: job for job in checked}
    report = ProgressBar() if progress is True else (progress or None)
    summary = {"total": len(checked), "rendered": 0, "skipped": len(checked) - len(todo), "failed": [],
               "not_run": [], "interrupted": False}
    parts = _chunks(todo, max(int(chunk), 1))
    futures = {client.submit(_render_chunk, part, gather, allow_any_path, cache_bytes, pure=False): part
               for part in parts}
    done = summary["skipped"]
    for future in _completed(futures, timeout):
        try:
            results = future.result()
        except Exception as e:  # the chunk could not be run at all (its workers kept dying)
            results = [(job[1], "%s: %s" % (job[0] + ":" + str(job[1]), e), 4, []) for job in futures[future]]
        for line, message, code, files in results:
            if message is None:
                for path, data in files:
                    _batch.write_file(path, data)
                summary["rendered"] += 1
            else:
                summary["failed"].append({"line": line, "output": by_line[line][4], "message": message,
                                          "code": code})
        done += len(results)
        if report:
            report(done, len(checked), summary["rendered"], time.monotonic() - start)
    # A worker killed mid-write leaves its temporary beside the output; every chunk is over now,
    # so whatever temporaries remain beside these outputs are such leftovers (on any machine).
    _batch.remove_stale_temporaries(checked, True)
    if gather and summary["rendered"]:
        _batch.sync_outputs(todo)  # what the client wrote
    summary["failed"].sort(key=lambda f: f["line"])
    summary["seconds"] = time.monotonic() - start
    summary["exit_code"] = max([f["code"] for f in summary["failed"]], default=0)
    if isinstance(jobs, (str, os.PathLike)):
        _write_failed(checked, summary, _batch.failed_jobs_path(os.fspath(jobs)))
    return summary


def _write_failed(checked, summary, path):
    """JOBS.failed.jsonl: the failed jobs' lines, a jobs file for a rerun (removed when none)."""
    lines = {f["line"] for f in summary["failed"]}
    if not lines:
        if os.path.exists(path):
            os.remove(path)
        return
    text = "".join(job[2] + "\n" for job in checked if job[1] in lines)
    _batch.write_file(path, text.encode())
    summary["failed_jobs"] = path


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python3 -m phong.dask", description=__doc__.split("\n")[0])
    parser.add_argument("jobs", help="jobs file: one JSON object per line (docs/batch.md)")
    where = parser.add_mutually_exclusive_group(required=True)
    where.add_argument("--scheduler", metavar="ADDRESS", help="the Dask scheduler to use (tcp://HOST:PORT)")
    where.add_argument("--local", metavar="N", type=int, help="start a LocalCluster of N single-threaded processes")
    parser.add_argument("--gather", action="store_true", help="send the PNGs back; the client writes them")
    parser.add_argument("--chunk", type=int, default=64, help="jobs per Dask task (default 64)")
    parser.add_argument("--resume", action="store_true", help="skip each job whose output exists whole")
    args = parser.parse_args(argv)
    from distributed import Client, LocalCluster

    try:
        if args.local is not None:
            if args.local < 1:
                parser.error("--local: expected a number of workers ≥ 1")
            cluster = LocalCluster(n_workers=args.local, threads_per_worker=1, processes=True, host="127.0.0.1",
                                   dashboard_address=None)
            client = Client(cluster)
        else:
            cluster, client = None, Client(args.scheduler)
        with client:
            s = render(args.jobs, client, args.chunk, args.gather, args.resume, progress=True)
        if cluster is not None:
            cluster.close()
    except Error as e:
        print("phong: " + str(e).replace("\n", "\nphong: "), file=sys.stderr)
        return e.code
    for f in s["failed"]:
        print("phong: " + f["message"], file=sys.stderr)
    print("phong: dask: %d jobs: %d rendered, %d skipped, %d failed; %.2f s, %.1f images/s" % (
        s["total"], s["rendered"], s["skipped"], len(s["failed"]), s["seconds"],
        s["rendered"] / s["seconds"] if s["seconds"] > 0 else 0.0))
    if "failed_jobs" in s:
        print("phong: dask: the jobs to rerun are in " + s["failed_jobs"])
    return s["exit_code"]


if __name__ == "__main__":
    sys.exit(main())
