"""phong.batch: many render jobs on this machine, as `phong batch` runs them.

    import phong.batch
    summary = phong.batch.run("jobs.jsonl", workers=2, resume=True)
    summary = phong.batch.run([{"mesh": "builtin:teapot", "camera": {"eye": [0, 20, 40]},
                                "size": "256x256", "output": "out/0.png"}], workers=2)

A job is a dict (or a line of a jobs file) with a scene file's keys plus render options and
"output" (docs/batch.md). Every job is checked before the first render: bad jobs raise
phong.InputError naming each one (`jobs.jsonl:17: /camera/eye: expected [X, Y, Z]`) and nothing
is rendered. Jobs then run over `workers` single-threaded workers (threads in this process,
the GIL released), sharing one asset cache; outputs are written atomically. A failing job does
not stop the others (unless fail_fast): it is in the summary, and for a jobs file in
JOBS.failed.jsonl, a jobs file for a rerun. The checking and running are the C++ library's
(include/phong/batch.hpp), the same code as `phong batch`.
"""

import json
import os
import sys
import time

from . import _batch
from .errors import InputError

__all__ = ["read", "run", "ProgressBar"]


def read(jobs, folder=None, allow_any_path=False):
    """Checks `jobs` (a jobs file's path, or a list of dicts or JSON strings) and returns them as
    the tuples the library runs: (source, line, text, folder, output, asset_key). Paths in the
    jobs are relative to the jobs file's folder, or to `folder` (default: the working directory)
    for a list. Raises phong.InputError listing every bad job; nothing is rendered."""
    if isinstance(jobs, (str, os.PathLike)):
        checked, errors = _batch.read_jobs_file(os.fspath(jobs), allow_any_path)
    else:
        lines = [job if isinstance(job, str) else json.dumps(job) for job in jobs]
        checked, errors = _batch.read_job_lines(lines, "<jobs>", os.fspath(folder or ""), allow_any_path)
    if errors:
        error = InputError("\n".join(errors))
        error.errors = errors
        raise error
    return checked


class ProgressBar:
    """done/total, images per second and the time left on stderr: a bar redrawn in place on a
    terminal, else one line per 5 % (as `phong batch` reports it)."""

    def __init__(self, stream=None):
        self.stream = stream or sys.stderr
        self.terminal = self.stream.isatty()
        self.step = 0
        self.last = 0.0

    def __call__(self, done, total, rendered, seconds):
        if total == 0:
            return
        rate = done / seconds if seconds > 0 else 0.0
        left = (total - done) / rate if rate > 0 else 0.0
        text = "%d/%d jobs, %.1f images/s, %d:%02d left" % (
            done, total, rendered / seconds if seconds > 0 else 0.0, left // 60, left % 60)
        if not self.terminal:
            step = done * 20 // total
            if step > self.step:
                self.step = step
                print("phong: batch %3d%% %s" % (step * 5, text), file=self.stream, flush=True)
            return
        now = time.monotonic()
        if done < total and now - self.last < 0.1:
            return
        self.last = now
        filled = done * 30 // total
        self.stream.write("\r[%s%s] %s\x1b[K" % ("#" * filled, "." * (30 - filled), text))
        if done == total:
            self.stream.write("\n")
        self.stream.flush()


def _cache_bytes(cache_mb):
    """cache_mb (MiB, a number ≥ 1) in bytes; a ValueError otherwise."""
    if isinstance(cache_mb, bool) or not isinstance(cache_mb, (int, float)) or not 1 <= cache_mb <= 1 << 24:
        raise ValueError("cache_mb: expected a number of MiB from 1 to 16777216, got %r" % (cache_mb,))
    return int(cache_mb * (1 << 20))


def run(jobs, workers=0, resume=False, fail_fast=False, progress=False, folder=None, allow_any_path=False,
        cache_mb=None):
    """Runs `jobs` (see read()) over `workers` threads (0: one per core) and returns the summary:
    a dict with total, rendered, skipped, failed (a list of {line, output, message, code}),
    not_run (lines), seconds, exit_code (0 only when every job succeeded) and interrupted.
    resume: skip each job whose output exists whole. progress: True for a ProgressBar on stderr,
    or a callable(done, total, rendered, seconds). cache_mb: the bound of this process's asset
    cache in MiB (default 1024; least recently used assets dropped past it). For a jobs file,
    JOBS.failed.jsonl is written beside it (and removed once every job succeeds)."""
    checked = read(jobs, folder, allow_any_path)
    _batch.remove_stale_temporaries(checked)
    failed_path = ""
    if isinstance(jobs, (str, os.PathLike)):
        failed_path = _batch.failed_jobs_path(os.fspath(jobs))
    report = ProgressBar() if progress is True else (progress or None)
    cache_bytes = 0 if cache_mb is None else _cache_bytes(cache_mb)
    summary = _batch.run_jobs(checked, workers, resume, fail_fast, allow_any_path, failed_path, report, cache_bytes)
    if failed_path and (summary["failed"] or summary["not_run"]):
        summary["failed_jobs"] = failed_path
    return summary
