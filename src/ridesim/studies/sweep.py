"""Runs at scale: one task interface, four executors, a resumable result store.

A task is a vehicle (TOML text), a run spec and an optional reference vehicle (whose
equilibrium warm-starts the task's, see ride.equilibrium). Each task has a key: the
SHA-256 of (vehicle, run spec, reference, ridesim version). Executors:
- ``serial``: one after the other in this process;
- ``threads``: a thread pool in this process; each thread prepares its runs (model
  compile and the equilibrium's mj_step loop release the GIL) and the runs of a batch,
  equal in size, are stepped together by one ``mujoco.rollout`` call on ``workers``
  threads (the runs are independent, so results are identical);
- ``processes``: a local process pool (default workers = CPU cores; forked where that
  is safe, so workers start without re-importing);
- ``dask``: a Dask distributed cluster (an existing scheduler, or a local cluster that
  listens on loopback only).
Every executor does the same steps (``run_task``), so a study gives bitwise-identical
results on each. Results are checked (key, fields, finite numbers) before they are
stored; a failed run is stored with its error and the others carry on.

A task may also ask for kinematic outputs (``kinematics``: axles whose Eq. 5 indices
``index.<axle>.<fr>`` are computed) and may have no ride run (``run`` None).
"""
from __future__ import annotations

import concurrent.futures as cf
import hashlib
import json
import math
import multiprocessing as mp
import os
import stat
import threading
import time
import traceback
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ridesim import __version__, blas, inputs, interrupts
from ridesim.errors import UserError
from ridesim.files import WriteError, write_text
from ridesim import roads
from ridesim.vehicle.reader import to_mm

EXECUTORS = ("serial", "threads", "processes", "dask")
MAX_ENTRY_BYTES = 1 << 20  # a store entry larger than this is not ours: run it again
STALE_TEMP_S = 600.0  # a store's half-written temp file older than this is debris of a killed sweep


@dataclass(frozen=True)
class Task:
    """One run to do. ``inputs`` are the study's parameter values, echoed in results.

    ``run``: a RunSpec as a dict, or None for no ride run. ``kinematics``: axles whose
    performance indices (Eq. 5) become outputs ``index.<axle>.<fr>``.
    """

    vehicle_toml: str
    run: dict | None
    reference_toml: str | None = None
    inputs: dict = field(default_factory=dict)
    kinematics: tuple[str, ...] = ()

    @property
    def key(self) -> str:
        what = {"vehicle": self.vehicle_toml, "run": self.run, "reference": self.reference_toml,
                "version": __version__}
        if self.kinematics:  # only then, so ride-only keys stay as they were
            what["kinematics"] = list(self.kinematics)
        road_file = roads.source_file(self.run["road"]) if self.run and "road" in self.run else None
        if road_file is not None:  # a csv/crg road: its contents, so an edited file is run again
            what["road_file_sha256"] = _file_digest(road_file)
        blob = json.dumps(what, sort_keys=True)
        return hashlib.sha256(blob.encode()).hexdigest()[:32]


_DIGESTS: dict[tuple, str] = {}


def _file_digest(path: str) -> str:
    """sha256 of a regular file's bytes, streamed ("unreadable" or "not a regular file"
    otherwise, never blocking on a FIFO: the run's road loader then reports why).

    Kept per (path, size, mtime): a task's key is asked for several times per run, and a
    measured road (CRG) can be hundreds of MB."""
    try:
        p = Path(path).resolve()
        st = p.stat()
        if not stat.S_ISREG(st.st_mode):
            return "not a regular file"
        stamp = (str(p), st.st_size, st.st_mtime_ns)
        if stamp not in _DIGESTS:
            with open(p, "rb") as fh:
                _DIGESTS[stamp] = hashlib.file_digest(fh, "sha256").hexdigest()
        return _DIGESTS[stamp]
    except OSError:
        return "unreadable"


def outputs_of(result) -> dict[str, float]:
    """Scalar outputs of a ride run (a ridesim.Run): its metrics, as ``simulate --json`` gives them
    (RMSI mean z and x, ISO 2631-1 Wk a_w, VDV, MTVV; with seats, SEAT and the seat surface's),
    named ``<metric>.<position>``, and the closure error."""
    m = result.metrics()
    out = {f"{k}.{p}": float(v) for k in ("rmsi_mean", "rmsi_mean_x") for p, v in m[k].items()}
    for group in (m["iso2631_wk"], m.get("seat", {})):
        out.update({f"{k}.{p}": float(v) for p, values in group.items() for k, v in values.items()})
    out["max_link_violation_mm"] = float(to_mm(result.max_link_violation_m))
    return out


def kinematic_outputs(vehicle, axles) -> dict[str, float]:
    """Eq. 5 performance indices of the given axles: {'index.front.toe': ..., ...}."""
    from ridesim.design.performance import performance_index

    out = {}
    for a in axles:
        for fr, val in performance_index(vehicle.axle(a)).items():
            out[f"index.{a}.{fr}"] = float(val)
    return out


def _failed(task: Task, err: BaseException, t0: float) -> dict:
    user = isinstance(err, UserError)
    msg = " ".join(str(err).split()) if user else f"{type(err).__name__}: {err}"
    return {"key": task.key, "status": "failed", "error": msg, "outputs": {}, "inputs": task.inputs,
            "wall_s": time.perf_counter() - t0, **({} if user else {"traceback": traceback.format_exc()})}


def _lost(task: Task, err: BaseException) -> dict:
    """A run whose worker failed (died, lost): a failed row that a rerun tries again."""
    return {"key": task.key, "status": "failed", "error": f"worker failed: {type(err).__name__}: {err}",
            "outputs": {}, "inputs": task.inputs, "wall_s": 0.0,
            "traceback": "".join(traceback.format_exception(type(err), err, err.__traceback__))}


def retry_on_rerun(res: dict) -> bool:
    """A stored failure that was not the design's (an unexpected error, a lost worker) is run again."""
    return res.get("status") == "failed" and "traceback" in res


def _ok(task: Task, outputs: dict, t0: float) -> dict:
    return {"key": task.key, "status": "ok", "error": "", "outputs": outputs, "inputs": task.inputs,
            "wall_s": time.perf_counter() - t0}


_PARSED: dict[str, object] = {}  # reference vehicles parsed in this process (by text hash)
_PARSED_LOCK = threading.Lock()


def _vehicles(task: Task):
    """(vehicle, reference or None) of a task; a reference is parsed once per process."""
    from ridesim.vehicle import reader as vehicle

    v = vehicle.parse(task.vehicle_toml, "<sweep vehicle>")
    if not task.reference_toml:
        return v, None
    h = hashlib.sha256(task.reference_toml.encode()).hexdigest()
    with _PARSED_LOCK:
        ref = _PARSED.get(h)
    if ref is None:
        ref = vehicle.parse(task.reference_toml, "<sweep reference>")
        with _PARSED_LOCK:
            if len(_PARSED) > 64:
                _PARSED.clear()
            _PARSED[h] = ref
    return v, ref


def run_task(task: Task) -> dict:
    """Do one task; never raises for a bad design (the error is returned in the row)."""
    from ridesim.ride import run as ride

    t0 = time.perf_counter()
    try:
        v, ref = _vehicles(task)
        outputs = kinematic_outputs(v, task.kinematics)
        if task.run is not None:
            outputs.update(outputs_of(ride.simulate(v, ride.RunSpec(**task.run), reference=ref)))
        return _ok(task, outputs, t0)
    except Exception as err:  # a failed run is a row, not the end of the sweep
        return _failed(task, err, t0)


def check_result(task: Task, res) -> dict:
    """Accept a result from a worker only if it is the task's and well formed."""
    return check_entry(res, task.key)


def check_entry(res, key: str) -> dict:
    """``res`` if it is a well-formed result of the run ``key`` (RuntimeError otherwise)."""
    if not isinstance(res, dict) or res.get("key") != key:
        raise RuntimeError(f"worker returned a result for another run (expected key {key})")
    if res.get("status") not in ("ok", "failed"):
        raise RuntimeError(f"run {key}: malformed result status {res.get('status')!r}")
    wall = res.get("wall_s", 0.0)
    if (not isinstance(res.get("error", ""), str) or not isinstance(res.get("outputs", {}), dict)
            or isinstance(wall, bool) or not isinstance(wall, (int, float)) or not math.isfinite(wall)):
        raise RuntimeError(f"run {key}: malformed result (error, outputs or wall_s)")
    if res["status"] == "ok":
        outs = res.get("outputs")
        if not isinstance(outs, dict) or not outs:
            raise RuntimeError(f"run {key}: no outputs")
        for k, v in outs.items():
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
                raise RuntimeError(f"run {key}: output {k} is not a finite number ({v!r})")
    return res


class Store:
    """Finished runs as one JSON file per key (atomic), so a killed sweep resumes cleanly.

    A file is only ever complete (written to a temp file, then renamed), so a sweep killed
    at any moment leaves finished runs and, at worst, a hidden temp file, removed the next
    time the store is opened once it is old.
    """

    def __init__(self, folder: str | Path, scratch: bool = False):
        """``scratch``: a store removed when the command ends (nothing to resume from)."""
        self.folder, self.scratch = Path(folder), scratch
        if self.folder.exists() and not self.folder.is_dir():
            raise UserError(f"store: {self.folder} exists and is not a folder")
        self.folder.mkdir(parents=True, exist_ok=True)
        now = time.time()
        for p in self.folder.glob(".*.json"):  # temp files of files.atomic_path
            try:
                if now - p.stat().st_mtime > STALE_TEMP_S:
                    p.unlink()
            except OSError:
                pass

    def _path(self, key: str) -> Path:
        return self.folder / f"{key}.json"

    def get(self, key: str) -> dict | None:
        p = self._path(key)
        if not p.exists():
            return None
        try:
            res = json.loads(inputs.read_text(p, "store entry", MAX_ENTRY_BYTES))
            inputs.check_structure(res, str(p))
            return check_entry(res, key)
        except (UserError, RuntimeError, ValueError, RecursionError):
            return None  # unreadable, tampered or someone else's: run it again

    def put(self, res: dict) -> None:
        """Store one finished run. Not fsync'd: an entry torn by a crash does not parse and is run
        again (:meth:`get`); a full disk is a WriteError naming the entry, and nothing of it is left."""
        try:
            write_text(self._path(res["key"]), json.dumps(res, sort_keys=True), durable=False)
        except WriteError as e:
            if self.scratch:
                raise
            raise WriteError(e.path, e, "the runs finished before it are in the store: run the same command "
                             "again to resume") from None

    def keys(self) -> list[str]:
        return sorted(p.stem for p in self.folder.glob("*.json") if not p.name.startswith("."))

    def __len__(self) -> int:
        return len(self.keys())


class Progress:
    """Runs done (and failed) of a sweep as a tqdm bar on stderr; see :mod:`ridesim.progress`."""

    def __init__(self, total: int, label: str, enabled: bool = True):
        from ridesim.progress import bar

        self.total, self.done, self.failed = total, 0, 0
        self._bar = bar(total, label, "run", enabled)

    def update(self, ok: bool) -> None:
        self.done += 1
        if not ok:
            self.failed += 1
            self._bar.set_postfix(failed=self.failed, refresh=False)
        self._bar.update(1)

    def close(self) -> None:
        self._bar.close()


class SweepInterrupted(KeyboardInterrupt):
    """Ctrl-C during a sweep: finished runs are in the store; run again to resume."""

    def __init__(self, done: int, total: int, store: Store | None):
        self.done, self.total, self.store = done, total, store
        where = f" in the store {store.folder}" if store is not None else " (no store: they are lost)"
        super().__init__(f"interrupted after {done} of {total} runs; the finished ones are{where}")


# --- executors ---------------------------------------------------------------------------
def _serial(tasks, workers, on_result, **_):
    for t in tasks:
        on_result(t, run_task(t))


def _mp_context():
    """fork (workers inherit the imported modules) unless threads run here; else forkserver."""
    methods = mp.get_all_start_methods()
    if "fork" in methods and threading.active_count() == 1:
        return mp.get_context("fork")
    return mp.get_context("forkserver" if "forkserver" in methods else "spawn")


def _processes(tasks, workers, on_result, **_):
    pool = cf.ProcessPoolExecutor(max_workers=min(workers, len(tasks)), mp_context=_mp_context(),
                                  initializer=blas.one_thread)
    try:
        futures = {pool.submit(run_task, t): t for t in tasks}
        for fut in cf.as_completed(futures):
            try:
                res = fut.result()
            except Exception as err:  # the worker died (a crash takes the pool: the rest fail, retried on a rerun)
                res = _lost(futures[fut], err)
            on_result(futures[fut], res)
    except BaseException:
        procs = list((getattr(pool, "_processes", None) or {}).values())
        pool.shutdown(wait=False, cancel_futures=True)
        for p in procs:  # do not wait for the runs in flight
            if p.is_alive():
                p.terminate()
        raise
    pool.shutdown(wait=True)


def _model_signature(model, nstep: int) -> tuple:
    """Runs that mujoco.rollout can step together: equal step count and model sizes."""
    import mujoco

    return (nstep, mujoco.mj_stateSize(model, mujoco.mjtState.mjSTATE_FULLPHYSICS), model.nu, model.nsensordata,
            model.nq, model.nv, model.na, model.nbody, model.neq, model.ngeom, model.nmocap)


def _threads(tasks, workers, on_result, **_):
    """Prepare on a thread pool; step each batch of equal models in one rollout call.

    Pipelined: while one batch is stepped (``mujoco.rollout`` on ``workers`` threads, GIL
    released), the pool prepares the next (model compile and the equilibrium's mj_step
    loop release the GIL too) and post-processes the previous one. Batches of
    ``2 * workers`` runs bound the memory (a batch's sensor and state histories).
    """
    import mujoco
    from mujoco import rollout

    from ridesim.ride import run as ride

    def prepare(t):
        t0 = time.perf_counter()
        try:
            v, ref = _vehicles(t)
            outputs = kinematic_outputs(v, t.kinematics)
            prep = ride.prepare(v, ride.RunSpec(**t.run), reference=ref) if t.run is not None else None
            return t, v, prep, outputs, t0, None
        except Exception as err:
            return t, None, None, None, t0, _failed(t, err, t0)

    def post(item):
        (t, v, prep, outputs, t0, _), sd = item
        try:
            if prep is not None:
                outputs = {**outputs, **outputs_of(ride.postprocess(prep, sd, v))}
            return t, _ok(t, outputs, t0)
        except Exception as err:
            return t, _failed(t, err, t0)

    def step(runs):
        """Roll out the prepared runs, grouped by model size; [(prepared, sensordata)]."""
        groups: dict[tuple, list] = {}
        for item in runs:
            groups.setdefault(_model_signature(item[2].model, item[2].nstep), []).append(item)
        out = []
        for sig, items in groups.items():
            models = [it[2].model for it in items]
            datas = [mujoco.MjData(models[0]) for _ in range(min(workers, len(items)))]
            states = np.stack([it[2].initial_state for it in items])
            controls = np.concatenate([it[2].control for it in items])
            state, sd = rollout.rollout(models, datas, states, controls, control_spec=items[0][2].control_spec,
                                        nstep=sig[0])
            # as ride.execute: rows after a MuJoCo reset (divergence) become NaN, so they fail
            out.extend((it, ride.mark_stopped(it[2], st, s)) for it, st, s in zip(items, state, sd))
        return out

    def finish(stepped, extra):
        for t, res in pool.map(post, extra + stepped):
            on_result(t, res)

    batch = max(1, 2 * workers)
    with cf.ThreadPoolExecutor(max_workers=workers) as pool, cf.ThreadPoolExecutor(max_workers=1) as stepper:
        pending = None  # (future of the batch being stepped, its kinematics-only items)
        for i in range(0, len(tasks), batch):
            ready, runs = [], []
            for item in pool.map(prepare, tasks[i:i + batch]):
                if item[5] is not None:
                    on_result(item[0], item[5])
                elif item[2] is None:  # kinematics only: nothing to step
                    ready.append((item, None))
                else:
                    runs.append(item)
            if pending is not None:
                finish(pending[0].result(), pending[1])
            pending = (stepper.submit(step, runs), ready)
        if pending is not None:
            finish(pending[0].result(), pending[1])


def _dask(tasks, workers, on_result, scheduler=None, **_):
    try:
        from dask.distributed import Client, LocalCluster, as_completed
    except ImportError:
        raise UserError("the dask executor needs dask[distributed]: pip install 'ridesim[dask]'") from None
    cluster = None
    if scheduler:
        try:
            client = Client(scheduler, timeout="20s")
        except (OSError, TimeoutError) as e:
            raise UserError(f"--scheduler {scheduler}: cannot connect to the Dask scheduler ({e})") from None
    else:
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, host="127.0.0.1",
                               dashboard_address=None)
        client = Client(cluster)
    try:
        futures = client.map(run_task, tasks, pure=False)
        index = {f.key: t for f, t in zip(futures, tasks)}
        for fut in as_completed(futures):
            try:
                res = fut.result()
            except Exception as err:  # e.g. KilledWorker: the worker died running it
                res = _lost(index[fut.key], err)
            on_result(index[fut.key], res)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


_RUNNERS = {"serial": _serial, "threads": _threads, "processes": _processes, "dask": _dask}


def run_tasks(tasks: list[Task], executor: str = "processes", workers: int | None = None,
              store: Store | None = None, scheduler: str | None = None, progress: bool = True,
              label: str = "runs", stats: dict | None = None) -> list[dict]:
    """Results in task order; finished runs in ``store`` are skipped, new ones stored.

    A stored failure of the design (a value the vehicle file rejects, a linkage that cannot
    assemble, a run that diverges) is final; an unexpected error or a lost worker is run again.

    ``stats`` (a dict), if given, receives ``reused`` (runs found in the store), ``ran``
    and ``failed`` (of those run now). Ctrl-C raises :class:`SweepInterrupted` (a
    KeyboardInterrupt) after the finished runs are stored.
    """
    if executor not in _RUNNERS:
        raise UserError(f"executor: found {executor!r}, expected one of {', '.join(EXECUTORS)}")
    workers = workers or os.cpu_count() or 1
    if workers < 1:
        raise UserError(f"workers: found {workers}, expected >= 1")
    results: dict[str, dict] = {}
    todo, queued = [], set()
    for t in tasks:
        if t.key in results or t.key in queued:
            continue
        old = store.get(t.key) if store else None
        if old is not None and not retry_on_rerun(old):
            results[t.key] = old
        else:
            todo.append(t)
            queued.add(t.key)
    reused = len(results)
    bar = Progress(len(todo), label, progress)
    if stats is not None:
        stats.update(reused=reused, ran=0, failed=0)

    def on_result(task: Task, res) -> None:
        try:
            res = check_result(task, res)
        except RuntimeError as err:  # never store what a worker sent for the wrong run or malformed
            res = _lost(task, err)
        if store is not None:
            store.put(res)
        results[task.key] = res
        bar.update(res["status"] == "ok")
        if stats is not None:
            stats["ran"] += 1
            stats["failed"] += res["status"] != "ok"
        interrupts.check()  # a Ctrl-C that a dependency swallowed (e.g. in an import) still stops the sweep

    try:
        if todo:
            with blas.single_thread():  # every executor computes on one BLAS thread, as dask's workers do
                _RUNNERS[executor](todo, workers, on_result, scheduler=scheduler)
            interrupts.check()
    except KeyboardInterrupt:
        raise SweepInterrupted(len(results), len(queued) + reused, store) from None
    finally:  # before any error line (a full store, ...), not after it
        bar.close()
    return [results[t.key] for t in tasks]
