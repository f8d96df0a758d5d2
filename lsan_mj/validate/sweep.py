"""The sweep runner every sweep command shares: many points, batched, pooled, resumable.

A sweep is a list of *points* (JSON-able dicts of parameters) and a *task function*
``fn(points, nthread) -> records`` that runs a group of points together, typically as
one `mujoco.batch.Batch` on ``nthread`` threads, and returns one record (a JSON-able
dict) per point, in order. `run_sweep`:

* groups the points (``group``: points of one group share a model, e.g. one object
  shape) into tasks of at most ``batch`` points;
* runs the tasks on a pool: `joblib` processes (``n_jobs``, default; no server) or, with
  ``scheduler="tcp://HOST:PORT"``, the workers of a running Dask cluster
  (`distributed.Client`);
* appends every point's record to ``OUT/results.jsonl`` as its task finishes, one JSON
  line each, flushed and fsynced, so an interruption (Ctrl-C, SIGKILL, a lost worker)
  loses at most the tasks in flight;
* with ``resume=True`` reads the records already there (a line cut short by a kill is
  dropped), checks that they belong to the same sweep (``OUT/sweep.json`` holds its
  settings) and runs only the points without one;
* keeps a point whose simulation diverged as a record with ``status = "diverged"`` and
  the reason (the task function says so); a task that raises records its points with
  ``status = "error"``, and only those are redone on resume;
* shows a progress bar with an ETA (tqdm, on stderr).

Every record carries ``key`` (the point's canonical JSON), the point's fields and
``status`` ("ok", "diverged" or "error").
"""

from __future__ import annotations

import json
import os
from collections.abc import Callable, Iterator, Sequence
from pathlib import Path
from typing import Any

from lsan_mj.errors import UserError
from lsan_mj.io import atomic_open

__all__ = ["RESULTS", "MANIFEST", "MAX_POINTS", "check_size", "point_key", "read_results",
           "run_sweep", "SweepInterrupted"]

RESULTS = "results.jsonl"
MANIFEST = "sweep.json"
_MANIFEST_VERSION = 1

MAX_POINTS = 1_000_000
"""Points in one sweep: a results.jsonl line is about 0.5 kB, so 0.5 GB of results, and a
break-away point costs about 10 ms of a core (README "Benchmarks"): three core-hours."""
CONNECT_TIMEOUT = "10s"
"""How long `run_sweep` waits for a Dask scheduler (distributed's time string)."""

TaskFn = Callable[[list[dict], int], list[dict]]


class SweepInterrupted(KeyboardInterrupt):
    """Ctrl-C during a sweep; the finished points are on disk (``done`` of ``total``)."""

    def __init__(self, done: int, total: int, out: Path):
        super().__init__(f"interrupted: {done} of {total} points done in {out / RESULTS}; "
                         "run the same command with --resume to finish")
        self.done, self.total, self.out = done, total, out


def check_size(n: int, what: str) -> None:
    """`UserError` when a sweep of ``n`` points (``what``: how it is made) is too big."""
    if n > MAX_POINTS:
        raise UserError(f"the sweep has {n} points ({what}); at most {MAX_POINTS} in one "
                        "sweep: split it into several --out folders")


def point_key(point: dict) -> str:
    """The canonical JSON of a point: its identity in ``results.jsonl``."""
    return json.dumps(point, sort_keys=True, separators=(",", ":"))


def read_results(out: str | Path) -> list[dict]:
    """The complete records in ``OUT/results.jsonl`` (a last line cut short is skipped)."""
    path = Path(out) / RESULTS
    if not path.exists():
        return []
    records = []
    for line in path.read_text().splitlines():
        try:
            records.append(json.loads(line))
        except json.JSONDecodeError:
            continue  # a line cut short by a kill
    return records


def _repair(path: Path) -> None:
    """Cut a results file back to its last complete line (after a kill mid-write)."""
    data = path.read_bytes()
    end = data.rfind(b"\n") + 1
    if end != len(data):
        with open(path, "r+b") as f:
            f.truncate(end)


def _tasks(points: Sequence[dict], group: Callable[[dict], Any], batch: int
           ) -> list[list[dict]]:
    groups: dict[str, list[dict]] = {}
    for p in points:
        groups.setdefault(json.dumps(group(p), sort_keys=True), []).append(p)
    return [g[i : i + batch] for g in groups.values() for i in range(0, len(g), batch)]


def _guarded(fn: TaskFn, points: list[dict], nthread: int) -> list[dict]:
    """Run a task; a task that raises gives ``status = "error"`` records, not a crash."""
    try:
        records = fn(points, nthread)
        if len(records) != len(points):
            raise RuntimeError(f"task returned {len(records)} records for {len(points)} points")
    except Exception as e:  # noqa: BLE001 - recorded, redone on resume
        message = f"{type(e).__name__}: {e}".replace("\n", " ")
        records = [{"status": "error", "error": message} for _ in points]
    out = []
    for p, r in zip(points, records, strict=True):
        rec = {"key": point_key(p), **p, **r}
        rec.setdefault("status", "ok")
        out.append(rec)
    return out


def _joblib(fn: TaskFn, tasks: list[list[dict]], nthread: int, n_jobs: int
            ) -> Iterator[list[dict]]:
    if n_jobs == 1 or len(tasks) <= 1:
        for t in tasks:  # in-process: no pool start-up for a small sweep
            yield _guarded(fn, t, nthread)
        return
    import joblib

    yield from joblib.Parallel(n_jobs=n_jobs, return_as="generator_unordered")(
        joblib.delayed(_guarded)(fn, t, nthread) for t in tasks)


def _dask(fn: TaskFn, tasks: list[list[dict]], nthread: int, scheduler: str
          ) -> Iterator[list[dict]]:
    try:
        from distributed import Client, as_completed
    except ImportError:
        raise UserError("--scheduler needs dask's distributed package: "
                        "pip install 'lsan-mj[cluster]'") from None
    try:
        client = Client(scheduler, timeout=CONNECT_TIMEOUT)
    except (OSError, TimeoutError) as e:
        raise UserError(f"--scheduler {scheduler}: cannot reach the Dask scheduler "
                        f"({type(e).__name__}: {e})") from None
    try:
        futures = [client.submit(_guarded, fn, t, nthread, pure=False) for t in tasks]
        for f in as_completed(futures):
            yield f.result()
    finally:
        client.close()


def run_sweep(fn: TaskFn, points: Sequence[dict], out: str | Path, *, settings: dict,
              group: Callable[[dict], Any] = lambda p: None, batch: int = 32,
              nthread: int = 1, n_jobs: int = 1, scheduler: str | None = None,
              resume: bool = False, progress: bool = True, desc: str = "sweep"
              ) -> list[dict]:
    """Run every point of a sweep (see the module docstring); return all its records.

    Args:
      fn: the task function, a module-level function (it is pickled to the workers).
      points: the grid, JSON-able dicts; duplicates are run once.
      out: the output folder (created).
      settings: everything the sweep's records depend on besides the point (scenario
        text, durations, contact mode...): saved in ``sweep.json``; `resume` refuses a
        folder whose settings differ.
      group, batch: points with equal ``group(point)`` run together, ``batch`` at most.
      nthread: `mujoco.batch` threads inside one task.
      n_jobs: joblib workers across tasks (-1: every core).
      scheduler: ``tcp://HOST:PORT`` of a Dask scheduler instead of joblib.
      resume: continue the sweep already in ``out``.
      progress: show a progress bar with an ETA.
    Raises:
      UserError: an empty grid, a folder holding another sweep, or results there
        without ``resume``.
      SweepInterrupted: on Ctrl-C, after the finished points are written.
    """
    out = Path(out)
    check_size(len(points), "as given")
    unique = {point_key(p): p for p in points}
    if not unique:
        raise UserError("the sweep's grid is empty: give at least one value on every axis")
    out.mkdir(parents=True, exist_ok=True)
    path, manifest = out / RESULTS, out / MANIFEST
    expected = {"version": _MANIFEST_VERSION, "settings": settings}
    existing = read_results(out) if path.exists() else []
    if existing or manifest.exists():
        if not resume:
            raise UserError(f"--out {out}: holds a sweep already ({len(existing)} points); "
                            "pass --resume to continue it or choose an empty folder")
        try:
            saved = json.loads(manifest.read_text())
        except (OSError, json.JSONDecodeError):
            saved = None
        if saved != json.loads(json.dumps(expected)):
            raise UserError(f"--out {out}: holds a different sweep (its {MANIFEST} settings "
                            "differ from this command's); choose another folder")
        if path.exists():
            _repair(path)
    else:
        with atomic_open(manifest, "w") as f:
            json.dump(expected, f, indent=1)
    done = {r["key"]: r for r in existing if r.get("status") != "error" and r["key"] in unique}
    todo = [p for k, p in unique.items() if k not in done]
    tasks = _tasks(todo, group, batch)
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=len(unique), initial=len(done), unit="pt", desc=desc,
                   dynamic_ncols=True, smoothing=0.1)
    results = (_dask(fn, tasks, nthread, scheduler) if scheduler
               else _joblib(fn, tasks, nthread, n_jobs))
    try:
        with open(path, "a") as f:
            for records in results:
                for rec in records:
                    f.write(json.dumps(rec) + "\n")
                    done[rec["key"]] = rec
                f.flush()
                os.fsync(f.fileno())
                if bar is not None:
                    bar.update(len(records))
    except KeyboardInterrupt:
        raise SweepInterrupted(sum(r.get("status") != "error" for r in done.values()),
                               len(unique), out) from None
    finally:
        if bar is not None:
            bar.close()
        close = getattr(results, "close", None)
        if close is not None:
            close()
    return [done[k] for k in unique]
