"""Runs at scale: one task interface, four executors, a resumable result store.

A task is a vehicle (TOML text), a run spec and an optional reference vehicle (whose
equilibrium warm-starts the task's, see ride.equilibrium). Each task has a key: the
SHA-256 of (vehicle, run spec, reference, ridesim version). Executors:
- ``serial``: one after the other in this process;
- ``threads``: models prepared here, stepped together by ``mujoco.rollout`` threads
  (tasks of equal step count; the runs are independent, so results are identical);
- ``processes``: a local process pool (default workers = CPU cores);
- ``dask``: a Dask distributed cluster (an existing scheduler, or a local cluster that
  listens on loopback only).
Every executor calls the same ``run_task``, so a study gives bitwise-identical results
on each. Results are checked (key, fields, finite numbers) before they are stored; a
failed run is stored with its error and the others carry on.
"""
from __future__ import annotations

import concurrent.futures as cf
import hashlib
import json
import math
import os
import sys
import time
import traceback
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ridesim import __version__
from ridesim.errors import UserError
from ridesim.files import write_text

EXECUTORS = ("serial", "threads", "processes", "dask")


@dataclass(frozen=True)
class Task:
    """One run to do. ``inputs`` are the study's parameter values, echoed in results."""

    vehicle_toml: str
    run: dict
    reference_toml: str | None = None
    inputs: dict = field(default_factory=dict)

    @property
    def key(self) -> str:
        blob = json.dumps({"vehicle": self.vehicle_toml, "run": self.run, "reference": self.reference_toml,
                           "version": __version__}, sort_keys=True)
        return hashlib.sha256(blob.encode()).hexdigest()[:32]


def outputs_of(result) -> dict[str, float]:
    """Scalar outputs of a ride run: RMSI mean, ISO 2631-1 Wk metrics per position, closure."""
    out = {f"rmsi_mean.{p}": v for p, v in result.rmsi_means().items()}
    for p, m in result.comfort().items():
        for k in ("a_w", "vdv", "mtvv"):
            out[f"{k}.{p}"] = float(m[k])
    out["max_link_violation_mm"] = result.max_link_violation_m * 1e3
    return out


def _failed(task: Task, err: BaseException, t0: float) -> dict:
    user = isinstance(err, UserError)
    msg = " ".join(str(err).split()) if user else f"{type(err).__name__}: {err}"
    return {"key": task.key, "status": "failed", "error": msg, "outputs": {}, "inputs": task.inputs,
            "wall_s": time.perf_counter() - t0, **({} if user else {"traceback": traceback.format_exc()})}


def run_task(task: Task) -> dict:
    """Do one task; never raises for a bad design (the error is returned in the row)."""
    from ridesim import ride, vehicle

    t0 = time.perf_counter()
    try:
        v = vehicle.parse(task.vehicle_toml, "<sweep vehicle>")
        ref = vehicle.parse(task.reference_toml, "<sweep reference>") if task.reference_toml else None
        result = ride.simulate(v, ride.RunSpec(**task.run), reference=ref)
        return {"key": task.key, "status": "ok", "error": "", "outputs": outputs_of(result),
                "inputs": task.inputs, "wall_s": time.perf_counter() - t0}
    except Exception as err:  # a failed run is a row, not the end of the sweep
        return _failed(task, err, t0)


def check_result(task: Task, res) -> dict:
    """Accept a result from a worker only if it is the task's and well formed."""
    if not isinstance(res, dict) or res.get("key") != task.key:
        raise RuntimeError(f"worker returned a result for another run (expected key {task.key})")
    if res.get("status") not in ("ok", "failed"):
        raise RuntimeError(f"run {task.key}: malformed result status {res.get('status')!r}")
    if res["status"] == "ok":
        outs = res.get("outputs")
        if not isinstance(outs, dict) or not outs:
            raise RuntimeError(f"run {task.key}: no outputs")
        for k, v in outs.items():
            if not isinstance(v, (int, float)) or not math.isfinite(v):
                raise RuntimeError(f"run {task.key}: output {k} is not a finite number ({v!r})")
    return res


class Store:
    """Finished runs as one JSON file per key (atomic), so a killed sweep resumes cleanly."""

    def __init__(self, folder: str | Path):
        self.folder = Path(folder)
        self.folder.mkdir(parents=True, exist_ok=True)

    def _path(self, key: str) -> Path:
        return self.folder / f"{key}.json"

    def get(self, key: str) -> dict | None:
        p = self._path(key)
        if not p.exists():
            return None
        try:
            return json.loads(p.read_text())
        except (OSError, json.JSONDecodeError):
            return None  # unreadable: run it again

    def put(self, res: dict) -> None:
        write_text(self._path(res["key"]), json.dumps(res, sort_keys=True))


class Progress:
    """A one-line progress bar with ETA on stderr."""

    def __init__(self, total: int, label: str, enabled: bool = True):
        self.total, self.label, self.done, self.failed = total, label, 0, 0
        self.t0 = time.perf_counter()
        self.enabled = enabled and total > 0

    def update(self, ok: bool) -> None:
        self.done += 1
        self.failed += 0 if ok else 1
        if not self.enabled:
            return
        el = time.perf_counter() - self.t0
        eta = el / self.done * (self.total - self.done)
        bar = "#" * int(30 * self.done / self.total)
        sys.stderr.write(f"\r{self.label} [{bar:30}] {self.done}/{self.total} failed {self.failed} "
                         f"elapsed {el:5.1f}s ETA {eta:5.1f}s")
        if self.done == self.total:
            sys.stderr.write("\n")
        sys.stderr.flush()


def _serial(tasks, workers, on_result, **_):
    for t in tasks:
        on_result(t, run_task(t))


def _processes(tasks, workers, on_result, **_):
    with cf.ProcessPoolExecutor(max_workers=workers) as pool:
        futures = {pool.submit(run_task, t): t for t in tasks}
        for fut in cf.as_completed(futures):
            on_result(futures[fut], fut.result())


def _threads(tasks, workers, on_result, **_):
    """Prepare in this process, step all models of equal step count in rollout threads."""
    import mujoco
    from mujoco import rollout

    from ridesim import ride, vehicle

    prepared = []
    for t in tasks:
        t0 = time.perf_counter()
        try:
            v = vehicle.parse(t.vehicle_toml, "<sweep vehicle>")
            ref = vehicle.parse(t.reference_toml, "<sweep reference>") if t.reference_toml else None
            prepared.append((t, v, ride.prepare(v, ride.RunSpec(**t.run), reference=ref), t0))
        except Exception as err:
            on_result(t, _failed(t, err, t0))
    groups: dict[int, list] = {}
    for item in prepared:
        groups.setdefault(item[2].nstep, []).append(item)
    for nstep, items in groups.items():
        models = [p.model for _, _, p, _ in items]
        datas = [mujoco.MjData(models[0]) for _ in range(min(workers, len(items)))]
        states = np.stack([p.initial_state for _, _, p, _ in items])
        controls = np.concatenate([p.control for _, _, p, _ in items])
        _, sd = rollout.rollout(models, datas, states, controls, nstep=nstep)
        for (t, v, p, t0), s in zip(items, sd):
            try:
                res = ride.postprocess(p, s, v)
                on_result(t, {"key": t.key, "status": "ok", "error": "", "outputs": outputs_of(res),
                              "inputs": t.inputs, "wall_s": time.perf_counter() - t0})
            except Exception as err:
                on_result(t, _failed(t, err, t0))


def _dask(tasks, workers, on_result, scheduler=None, **_):
    try:
        from dask.distributed import Client, LocalCluster, as_completed
    except ImportError:
        raise UserError("the dask executor needs dask[distributed]: pip install 'ridesim[dask]'") from None
    cluster = None
    if scheduler:
        client = Client(scheduler)
    else:
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, host="127.0.0.1",
                               dashboard_address=None)
        client = Client(cluster)
    try:
        futures = client.map(run_task, tasks, pure=False)
        index = {f.key: t for f, t in zip(futures, tasks)}
        for fut in as_completed(futures):
            on_result(index[fut.key], fut.result())
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


_RUNNERS = {"serial": _serial, "threads": _threads, "processes": _processes, "dask": _dask}


def run_tasks(tasks: list[Task], executor: str = "processes", workers: int | None = None,
              store: Store | None = None, scheduler: str | None = None, progress: bool = True,
              label: str = "runs") -> list[dict]:
    """Results in task order; finished runs in ``store`` are skipped, new ones stored."""
    if executor not in _RUNNERS:
        raise UserError(f"executor: found {executor!r}, expected one of {', '.join(EXECUTORS)}")
    workers = workers or os.cpu_count() or 1
    results: dict[str, dict] = {}
    todo = []
    for t in tasks:
        old = store.get(t.key) if store else None
        if old is not None and old.get("key") == t.key:
            results[t.key] = old
        elif t.key not in {x.key for x in todo}:
            todo.append(t)
    bar = Progress(len(todo), label, progress)

    def on_result(task: Task, res) -> None:
        res = check_result(task, res)
        if store is not None:
            store.put(res)
        results[task.key] = res
        bar.update(res["status"] == "ok")

    if todo:
        _RUNNERS[executor](todo, workers, on_result, scheduler=scheduler)
    return [results[t.key] for t in tasks]
