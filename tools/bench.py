"""ridesim benchmarks, every figure measured side by side in one run; writes bench.json.

1. Kinematic sweep (41 points, -80..+80 mm) per axle: ridesim's batched Newton-Raphson
   against the scipy least_squares baseline (tools/bench_kinematics.py).
2. SDF design matrix per axle, both methods (central differences "fd" and the exact
   implicit-function "ift"), with their agreement.
3. The default bar run (10 x 10 mm cleat, 40 km/h, 3 s) through ridesim's rollout path
   against a bare mj_step loop of the same model (tools/bench_ride.py).
4. The ride design matrix of both axles (central differences +-1 mm over the paper's DPs:
   front 21, rear 27, plus the unperturbed car = 97 runs of the bar test, each warm-started
   from the unperturbed car's equilibrium) on every executor: serial, threads, processes
   and a Dask LocalCluster (its start included; "dask-warm": on a cluster already up, as with
   --scheduler), all with the same worker count. Parallel efficiency = serial
   wall / (workers x parallel wall). Every executor's results must be bitwise identical
   to serial's. Caches are emptied before each executor (each pays the reference
   equilibrium once per process, as a fresh sweep would). Also: the cost of one run by
   stage, and the start-up of a process worker and of the Dask cluster.
5. The same matrices on the linear model (design-matrix --method linear) beside the
   nonlinear ones on processes, both on the envelope tyre: median wall times, their ratio
   (target: the linear one <= 3 s on 2 cores), one perturbed linear car's CPU by stage, each
   element's difference relative to its row's largest |element| and the A/B/C marks.
6. The FE car against the lumped car: the built-in car with the beam-frame FE body of the
   tests (ridesim.examples.fe_frame, 10 modes to 80 Hz, 25 nodes) against the built-in car itself,
   both on the rigid ring at its 0.8 ms step: a 20 s bar run as a user starts it
   (`python -m ridesim simulate --vehicle F --duration 20 --json`, a fresh process each:
   import, build, statics, run and metrics), alternated, median wall; their ratio (target
   <= FE_TARGET_RATIO, issue 20) and, in this process, each car's prepare time and
   microseconds per step.

The machine's load average is recorded beside each measurement (other work on a 2-core
machine shows up in the wall times). Run: python tools/bench.py [--out bench.json]
[--workers 2] [--rounds 10] [--ride-duration 3.0] [--executors serial,threads,processes,dask].
Exit status 1 if the ride matrix target (<= 30 s wall with the best executor and >= 90 %
parallel efficiency) or the FE cost target (section 6) is missed.
"""
from __future__ import annotations

import argparse
import contextlib
import io
import json
import os
import platform
import statistics
import sys
import tempfile
import threading
import time
from pathlib import Path

import bench_kinematics  # beside this script: python puts its folder on sys.path
import bench_ride
import numpy as np

from ridesim import __version__
from ridesim.design import matrix as design_matrix
from ridesim.ride import run as ride, road_input
from ridesim.studies import ride_matrix, sweep
from ridesim.vehicle import reader as vehicle

TARGET_WALL_S = 30.0
TARGET_EFFICIENCY = 0.90
LINEAR_TARGET_WALL_S = 3.0  # issue 14: the linear ride matrix of both axles on 2 cores
FE_TARGET_RATIO = 2.0  # issue 20: the FE car's 20 s run (start-up included) against the lumped car's
FE_RUN_S = 20.0


def _load() -> float:
    return float(os.getloadavg()[0])


def _cpu_machine() -> float:
    """Busy CPU seconds of the whole machine so far (/proc/stat, all cores)."""
    try:
        with open("/proc/stat") as fh:
            v = [int(x) for x in fh.readline().split()[1:9]]
    except OSError:
        return float("nan")
    return (sum(v) - v[3] - v[4]) / os.sysconf("SC_CLK_TCK")


def _cpu_ours() -> float:
    """CPU seconds of this process and its finished children (pool and cluster workers)."""
    import resource

    a, b = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return a.ru_utime + a.ru_stime + b.ru_utime + b.ru_stime


def wait_quiet(max_wait_s: float, threshold: float = 0.1, sample_s: float = 2.0) -> float:
    """Wait (up to max_wait_s) until the rest of the machine uses < threshold of its cores.

    Returns the busy fraction of the last sample (this process is idle meanwhile)."""
    t_end = time.monotonic() + max_wait_s
    while True:
        m0 = _cpu_machine()
        time.sleep(sample_s)
        busy = (_cpu_machine() - m0) / (sample_s * (os.cpu_count() or 1))
        if busy < threshold or time.monotonic() > t_end:
            return float(busy)


def _machine() -> dict:
    import mujoco
    import scipy

    return {"python": sys.version.split()[0], "numpy": np.__version__, "scipy": scipy.__version__,
            "mujoco": mujoco.__version__, "ridesim": __version__, "platform": platform.platform(),
            "processor": platform.processor() or platform.machine(), "cpus": os.cpu_count()}


def source_hash() -> str:
    """Hash of ridesim's source: workers started later import what is on disk then, so an edit
    during the benchmark would make their numbers differ from the first executor's."""
    import hashlib

    import ridesim

    h = hashlib.sha256()
    for p in sorted(Path(ridesim.__file__).parent.rglob("*.py")):
        h.update(p.read_bytes())
    return h.hexdigest()[:16]


def clear_caches() -> None:
    """Forget every per-process cache, so each measurement starts as a fresh sweep does."""
    from ridesim.model import meshes

    ride._EQUILIBRIA.clear()
    ride._BUSHING_FITS.clear()
    sweep._PARSED.clear()
    road_input._PROFILES.clear()
    meshes.tyre.cache_clear()
    meshes._shell.cache_clear()


# --- 1. kinematics ------------------------------------------------------------------------------
def bench_kinematic_sweep(v, rounds: int, inner: int) -> dict:
    out = {}
    for pos in ("front", "rear"):
        r = bench_kinematics.bench_axle(v.axle(pos).corner(), rounds, inner)
        out[pos] = {"ridesim_curves_ms": r["ridesim_curves"]["median_ms"],
                    "ridesim_solve_ms": r["ridesim_solve"]["median_ms"],
                    "baseline_lsq_jac_ms": r["baseline_lsq_jac"]["median_ms"],
                    "baseline_lsq_fd_ms": r["baseline_lsq_fd"]["median_ms"],
                    "speedup_vs_lsq_jac": r["ratio_curves_vs_lsq_jac"],
                    "speedup_vs_lsq_fd": r["ratio_curves_vs_lsq_fd"],
                    "max_sdf_difference": max(r["max_sdf_difference_to_baseline"].values())}
    return out


# --- 2. SDF design matrix -------------------------------------------------------------------------
def bench_sdf_matrix(v, repeats: int) -> dict:
    out = {}
    for pos in ("front", "rear"):
        ax = v.axle(pos)
        times = {"fd": [], "ift": []}
        mats = {}
        for _ in range(repeats):
            for method in ("ift", "fd"):  # alternating
                t0 = time.perf_counter()
                mats[method] = design_matrix.sdf_design_matrix(ax, method)
                times[method].append(time.perf_counter() - t0)
        rel = design_matrix.relative_difference(mats["fd"].matrix, mats["ift"].matrix)
        out[pos] = {"shape": list(mats["ift"].shape), "fd_ms": 1e3 * statistics.median(times["fd"]),
                    "ift_ms": 1e3 * statistics.median(times["ift"]),
                    "speedup_ift_vs_fd": statistics.median(times["fd"]) / statistics.median(times["ift"]),
                    "fd_step_mm": design_matrix.DEFAULT_STEP_MM, "max_rel_difference_fd_vs_ift": float(np.nanmax(rel))}
    return out


# --- 3. bar run vs bare mj_step ---------------------------------------------------------------------
def bench_bar_run(repeats: int) -> dict:
    """tools/bench_ride.py's measurement (its own output captured; its JSON read back)."""
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "bench_ride.json"
        argv = sys.argv
        sys.argv = ["bench_ride.py", "--repeats", str(repeats), "--json-out", str(path)]
        try:
            with contextlib.redirect_stdout(io.StringIO()):
                bench_ride.main()
        finally:
            sys.argv = argv
        return json.loads(path.read_text())


# --- 4. ride design matrix on every executor --------------------------------------------------------
def ride_tasks(v, duration_s: float):
    spec = ride.RunSpec(duration_s=duration_s)
    plans = {a: ride_matrix.ride_design_tasks(v, a, 1.0, spec) for a in ("front", "rear")}
    tasks, seen = [], set()
    for p in plans.values():
        for t in p.tasks:
            if t.key not in seen:
                seen.add(t.key)
                tasks.append(t)
    return plans, tasks


def run_breakdown(v, duration_s: float) -> dict:
    """Where one perturbed run's time goes (the steps of ride.prepare / simulate, in order)."""
    from ridesim import bodies
    from ridesim.model import builder, statics

    clear_caches()
    spec = ride.RunSpec(duration_s=duration_s)
    ax = v.axle("front")
    dp = design_matrix.axle_dps(ax)[2]
    moved = v.with_axle(ax.with_hardpoints(design_matrix.moved_hardpoints(ax, (dp,), (1.0,))))
    text, ref_text = moved.to_toml(), v.to_toml()
    out = {}
    t0 = time.perf_counter()
    vp = vehicle.parse(text)
    ref = vehicle.parse(ref_text)
    out["parse_vehicle_and_reference_s"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    warm = ride.equilibrium(ref)
    out["reference_equilibrium_cold_s (once per process)"] = time.perf_counter() - t0
    spec = spec.resolved(vp)  # the model's own step, as ride.prepare takes it
    nstep = int(round(spec.duration_s / spec.timestep_s))
    t_ctrl = np.arange(nstep) * spec.timestep_s
    road_input._PROFILES.clear()
    t0 = time.perf_counter()
    ri = road_input.road_input(vp, spec.road, spec.speed_mps, t_ctrl)
    out["road_input_first_s"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    road_input.road_input(vp, spec.road, spec.speed_mps, t_ctrl)
    out["road_input_cached_s"] = time.perf_counter() - t0
    t0 = time.perf_counter()  # the run model, as ride.prepare builds it once (statics.solved_model)
    b_spec, _ = builder.build(vp, warm.preloads, road=ri.road, speed_mps=spec.speed_mps, textures=False)
    out["run_model_build_s"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    bodies.BODIES["lumps"].coupling(vp, builder)  # the built-in car's lumped body
    out["of_which_modal_coupling_per_build_s"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    model = b_spec.compile()
    out["run_model_compile_s"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    statics.solve(vp, model, warm.preloads, warm)
    out["equilibrium_warm_newton_s"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    ride.prepare(vp, spec, ref)  # the steps above in one call (the reference's equilibrium known)
    out["prepare_total_s"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    prep = ride.prepare(vp, spec, ref)
    out["prepare_total_with_equilibrium_cached_s"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    sd = ride.execute(prep)
    out["rollout_s"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    res = ride.postprocess(prep, sd, vp)
    out["postprocess_s"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    sweep.outputs_of(res)
    out["outputs_s"] = time.perf_counter() - t0
    clear_caches()
    t0 = time.perf_counter()
    sweep.run_task(sweep.Task(ref_text, spec.as_dict()))  # warms the reference, as a worker's first task
    out["first_task_in_process_s"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    sweep.run_task(sweep.Task(text, spec.as_dict(), ref_text))
    out["perturbed_task_s"] = time.perf_counter() - t0
    out["nstep"] = nstep
    return out


def startup_costs(workers: int) -> dict:
    """A forked process worker's first result, and a Dask LocalCluster's start and first result."""
    import concurrent.futures as cf

    out = {}
    t0 = time.perf_counter()
    with cf.ProcessPoolExecutor(workers, mp_context=sweep._mp_context()) as pool:
        list(pool.map(int, range(workers)))
    out["process_pool_start_and_first_result_s"] = time.perf_counter() - t0
    out["process_start_method"] = sweep._mp_context().get_start_method()
    try:
        from dask.distributed import Client, LocalCluster
    except ImportError:
        return out
    t0 = time.perf_counter()
    with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None) as cluster, Client(cluster) as client:
        out["dask_local_cluster_start_s"] = time.perf_counter() - t0
        t1 = time.perf_counter()
        client.gather(client.map(lambda i: __import__("ridesim.ride.run").__name__, range(workers), pure=False))
        out["dask_workers_import_ridesim_s"] = time.perf_counter() - t1
    return out


@contextlib.contextmanager
def _warm_cluster(workers: int):
    """A LocalCluster already up, its workers having imported ridesim (an existing cluster, as
    with --scheduler); yields its address. Its start is not in the measurement."""
    from dask.distributed import Client, LocalCluster

    with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None) as cluster, Client(cluster) as client:
        client.run(lambda: __import__("ridesim.studies.sweep") and __import__("ridesim.ride.run") and None)
        yield cluster.scheduler_address


def bench_ride_matrix(v, executors, workers: int, duration_s: float, log, wait_s: float = 0.0) -> dict:
    plans, tasks = ride_tasks(v, duration_s)
    out = {"runs": len(tasks), "workers": workers, "run": ride.RunSpec(duration_s=duration_s).as_dict(),
           "dps": {a: len(p.tasks) // 2 for a, p in plans.items()}, "executors": {}}
    reference = None
    src0 = source_hash()
    out["source_hash"] = src0
    for ex in executors:
        clear_caches()
        busy0 = wait_quiet(wait_s) if wait_s > 0 else float("nan")
        load0 = _load()
        log(f"ride matrix, {len(tasks)} runs on {ex} ({workers} workers) ...")
        stats: dict = {}
        with _warm_cluster(workers) if ex == "dask-warm" else contextlib.nullcontext() as address:
            t0 = time.perf_counter()
            cpu0 = time.process_time()
            m0, o0 = _cpu_machine(), _cpu_ours()
            results = sweep.run_tasks(tasks, "dask" if ex == "dask-warm" else ex, 1 if ex == "serial" else workers,
                                      None, address, progress=True, label=f"  {ex}", stats=stats)
            wall = time.perf_counter() - t0
            cpu_here = time.process_time() - cpu0
            m1 = _cpu_machine()
        other = (m1 - m0) - (_cpu_ours() - o0)  # busy CPU of everything else on the machine meanwhile
        failed = sum(r["status"] != "ok" for r in results)
        outs = [(r["key"], r["outputs"]) for r in results]
        if reference is None:
            reference = outs
        rec = {"wall_s": wall, "failed": failed, "cpu_s_this_process": cpu_here, "threads_here": threading.active_count(),
               "sum_run_wall_s": float(sum(r["wall_s"] for r in results)),
               "identical_to_first": outs == reference, "load_before": load0, "load_after": _load(),
               "others_busy_before": busy0, "others_cpu_s_during": other,
               "others_cores_during": other / wall, "source_changed": source_hash() != src0}
        out["executors"][ex] = rec
        if ex == executors[0]:
            mats = {a: p.assemble(results) for a, p in plans.items()}
            out["matrix_shapes"] = {a: list(m.shape) for a, m in mats.items()}
            out["fr_values"] = {a: m.fr_values.tolist() for a, m in mats.items()}
    if "serial" in out["executors"]:
        s = out["executors"]["serial"]["wall_s"]
        for ex, rec in out["executors"].items():
            n = 1 if ex == "serial" else workers
            rec["speedup_vs_serial"] = s / rec["wall_s"]
            rec["parallel_efficiency"] = s / (n * rec["wall_s"])
        par = {ex: r for ex, r in out["executors"].items() if ex not in ("serial", "dask-warm")}
        if par:
            best = min(par, key=lambda e: par[e]["wall_s"])
            out["best_executor"] = best
            out["target"] = {"wall_s": TARGET_WALL_S, "efficiency": TARGET_EFFICIENCY,
                             "met": bool(par[best]["wall_s"] <= TARGET_WALL_S
                                         and par[best]["parallel_efficiency"] >= TARGET_EFFICIENCY),
                             "wall_met": bool(par[best]["wall_s"] <= TARGET_WALL_S),
                             "efficiency_met": bool(par[best]["parallel_efficiency"] >= TARGET_EFFICIENCY)}
    return out


def linear_breakdown(v, spec: dict) -> dict:
    """5. Where one perturbed car of the linear ride matrix spends its CPU (the steps of
    linear.run_task in order, its reference's equilibrium already known), median of 10 cars."""
    from ridesim import blas
    from ridesim.linear import model as linear
    from ridesim.model import builder, statics

    clear_caches()
    run = ride.RunSpec(**spec)
    run = run.resolved(run.vehicle(v))
    tasks = ride_matrix.ride_design_tasks(v, "rear", 1.0, run).tasks[1:11]
    stages: dict[str, list[float]] = {}

    def lap(name, t0):
        stages.setdefault(name, []).append(time.perf_counter() - t0)
        return time.perf_counter()

    with blas.single_thread():
        ride.equilibrium(run.vehicle(v))
        for task in tasks:
            t0 = time.perf_counter()
            vp, ref = sweep._vehicles(task)
            vp, ref = run.vehicle(vp), run.vehicle(ref)
            t0 = lap("parse_s", t0)
            ri = road_input.road_input(vp, run.road, run.speed_mps, np.arange(int(round(run.duration_s / run.timestep_s)))
                                       * run.timestep_s)
            t0 = lap("road_input_s", t0)
            warm = ride.equilibrium(ref)
            b_spec, _ = builder.build(vp, warm.preloads, road=ri.road, speed_mps=run.speed_mps, textures=False)
            t0 = lap("build_s", t0)
            model = b_spec.compile()
            t0 = lap("compile_s", t0)
            statics.solve(vp, model, warm.preloads, warm)
            t0 = lap("equilibrium_newton_s", t0)
            prep = ride.prepare(vp, run, ref)  # the same three steps again (to time the rest), then the start
            t0 = time.perf_counter()
            lm = linear.linearise(prep)
            t0 = lap("linearise_s", t0)
            linear.matrix_outputs(lm)
            lap("lsim_and_rmsi_s", t0)
    return {k: float(np.median(x)) for k, x in stages.items()}


def bench_linear_matrix(v, workers: int, duration_s: float, log, wait_s: float = 0.0, repeats: int = 3) -> dict:
    """5. The ride design matrix of both axles, linear (linear.ride_matrices: the same perturbed cars
    linearised and lsim'd) beside the nonlinear one on processes, in one run, the envelope tyre on
    both (the linear ride matrix refuses the rigid ring: docs/linear.md): median wall times of ``repeats`` each, their
    ratio, the largest difference of each matrix's elements relative to its row's largest
    |element| and the A/B/C marks against the SDF matrix."""
    from ridesim.design import sdf_study as design
    from ridesim.linear import model as linear
    from ridesim.studies import design_ride

    spec = ride.RunSpec(duration_s=duration_s, tyre="envelope").as_dict()
    out = {"workers": workers, "run": spec, "repeats": repeats, "walls": {}, "all_walls": {}, "load": {},
           "linear_car_breakdown": linear_breakdown(v, spec)}
    mats = {}
    for name in ("nonlinear", "linear", "linear-serial"):
        out["all_walls"][name], out["load"][name] = [], []
        for _ in range(repeats):
            clear_caches()
            if wait_s > 0:
                wait_quiet(wait_s)
            out["load"][name].append(_load())
            log(f"ride matrix of both axles, {name} ...")
            t0 = time.perf_counter()
            if name == "nonlinear":
                mats[name] = design_ride.ride_matrices(v, spec=spec, executor="processes", workers=workers,
                                                       progress=False)
            else:
                mats[name] = linear.ride_matrices(v, spec=spec, workers=1 if name == "linear-serial" else workers,
                                                  progress=False)
            out["all_walls"][name].append(time.perf_counter() - t0)
        out["walls"][name] = float(np.median(out["all_walls"][name]))
    out["ratio_nonlinear_over_linear"] = out["walls"]["nonlinear"] / out["walls"]["linear"]
    out["target_wall_s"] = LINEAR_TARGET_WALL_S
    out["target_met"] = bool(out["walls"]["linear"] <= LINEAR_TARGET_WALL_S)
    out["axles"] = {}
    for a in ("front", "rear"):
        nl, lin = mats["nonlinear"][a], mats["linear"][a]
        rel = np.abs(lin.matrix - nl.matrix) / np.abs(nl.matrix).max(axis=1, keepdims=True)
        sdf = design.sdf_design_matrix(v.axle(a), "ift", design.DEFAULT_STEP_MM, design.axle_dps(v.axle(a), None))
        m_nl, m_lin = design_ride.combined_marks(sdf, nl).overall, design_ride.combined_marks(sdf, lin).overall
        worst = np.unravel_index(np.argmax(rel), rel.shape)
        out["axles"][a] = {"max_rel_to_row_max": float(rel.max()), "per_row": rel.max(axis=1).tolist(),
                           "worst": [nl.frs[worst[0]], nl.dps[worst[1]]], "marks_equal": m_nl == m_lin,
                           "marks_nonlinear": list(m_nl), "marks_linear": list(m_lin),
                           "identical_linear_serial_vs_processes": bool(
                               np.array_equal(lin.matrix, mats["linear-serial"][a].matrix)),
                           "equilibrium_offset_nonlinear": nl.meta.get("equilibrium_offset"),
                           "matrix_linear": lin.matrix.tolist(), "matrix_nonlinear": nl.matrix.tolist()}
    return out


# --- 6. the FE car against the lumped car --------------------------------------------------------
def fe_vehicle_file(folder: Path) -> Path:
    """The built-in car with the tests' beam-frame FE body (NPZ, modes to 80 Hz), on its own tyres."""
    from ridesim.examples import fe_frame

    frame = fe_frame.Frame()
    frame.write_npz(folder / "body.npz", 22)
    path = folder / "fe_car.toml"
    path.write_text(fe_frame.fe_vehicle_text(frame, "body.npz", max_hz=80.0))
    return path


def bench_fe_cost(repeats: int, log, wait_s: float = 0.0) -> dict:
    import subprocess

    with tempfile.TemporaryDirectory() as tmp:
        fe_path = fe_vehicle_file(Path(tmp))
        cars = {"lumped": [], "fe": ["--vehicle", str(fe_path)]}
        walls: dict[str, list[float]] = {k: [] for k in cars}
        loads = []
        for i in range(repeats):
            for name, extra in cars.items():
                if wait_s:
                    wait_quiet(wait_s)
                log(f"FE cost: {name} 20 s run {i + 1}/{repeats} ...")
                loads.append(_load())
                t0 = time.perf_counter()
                r = subprocess.run([sys.executable, "-m", "ridesim", "simulate", *extra, "--duration", f"{FE_RUN_S:g}",
                                    "--json"], capture_output=True, text=True, timeout=1800)
                walls[name].append(time.perf_counter() - t0)
                if r.returncode != 0:
                    raise RuntimeError(f"{name} run failed: {r.stderr.strip()}")
        stages = {}
        for name, path in (("lumped", None), ("fe", fe_path)):
            v = vehicle.load(path) if path else vehicle.load()
            clear_caches()
            t0 = time.perf_counter()
            prep = ride.prepare(v, ride.RunSpec(duration_s=2.0))
            t_prep = time.perf_counter() - t0
            steps = []
            for _ in range(3):
                c0 = time.process_time()
                ride.execute(prep)
                steps.append((time.process_time() - c0) / prep.nstep * 1e6)
            stages[name] = {"prepare_s": t_prep, "us_per_step": min(steps), "nv": int(prep.model.nv),
                            "neq": int(prep.model.neq), "timestep_s": float(prep.model.opt.timestep)}
    med = {k: statistics.median(w) for k, w in walls.items()}
    ratio = med["fe"] / med["lumped"]
    return {"run_s": FE_RUN_S, "walls_s": walls, "median_wall_s": med, "ratio_fe_over_lumped": ratio,
            "target_ratio": FE_TARGET_RATIO, "target_met": ratio <= FE_TARGET_RATIO, "stages": stages,
            "step_ratio": stages["fe"]["us_per_step"] / stages["lumped"]["us_per_step"],
            "load_during": [min(loads), max(loads)]}


# --- table -----------------------------------------------------------------------------------------
def table(res: dict) -> str:
    L = []
    k = res.get("kinematic_sweep")
    if k:
        L.append("1. Kinematic sweep, 41 points -80..+80 mm (median ms)")
        L.append(f"   {'axle':6} {'ridesim':>9} {'lsq(jac)':>10} {'lsq(fd)':>10} {'x vs jac':>9} {'x vs fd':>8}")
        for a, r in k.items():
            L.append(f"   {a:6} {r['ridesim_curves_ms']:9.3f} {r['baseline_lsq_jac_ms']:10.2f} "
                     f"{r['baseline_lsq_fd_ms']:10.2f} {r['speedup_vs_lsq_jac']:8.1f}x {r['speedup_vs_lsq_fd']:7.1f}x")
    s = res.get("sdf_design_matrix")
    if s:
        L.append("2. SDF design matrix (median ms)")
        L.append(f"   {'axle':6} {'shape':>7} {'fd':>9} {'ift':>9} {'ift x':>7} {'max rel fd-ift':>15}")
        for a, r in s.items():
            L.append(f"   {a:6} {'x'.join(map(str, r['shape'])):>7} {r['fd_ms']:9.2f} {r['ift_ms']:9.2f} "
                     f"{r['speedup_ift_vs_fd']:6.1f}x {r['max_rel_difference_fd_vs_ift']:15.1e}")
    b = res.get("bar_run")
    for name, m in (b or {}).get("models", {}).items():  # bench_ride's cases, side by side
        L.append(f"3. Bar run, {name}: {m['nstep']} steps of {m['timestep_s'] * 1e3:g} ms "
                 f"(nv {m['nv']}, {m['integrator']}): prepare {m['prepare_s']:.3f} s")
        L.append(f"   ridesim rollout {m['rollout_median_s']:.3f} s (RTF {m['rtf_rollout']:.1f}), + post-processing "
                 f"{m['postprocess_median_s']:.3f} s; bare mj_step {m['bare_mj_step_median_s']:.3f} s "
                 f"(RTF {m['rtf_bare']:.1f}); rollout vs bare {100 * m['overhead_vs_bare']:+.1f} %")
    r = res.get("ride_matrix")
    if r:
        L.append(f"4. Ride design matrix, both axles: {r['runs']} runs of {r['run']['duration_s']:g} s "
                 f"({r['dps']['front']} + {r['dps']['rear']} DPs x +-1 mm + the unperturbed car), "
                 f"{r['workers']} workers")
        L.append(f"   {'executor':10} {'wall s':>8} {'speedup':>8} {'efficiency':>10} {'identical':>9} "
                 f"{'other work':>11}")
        for ex, e in r["executors"].items():
            eff = e.get("parallel_efficiency")
            L.append(f"   {ex:10} {e['wall_s']:8.1f} {e.get('speedup_vs_serial', float('nan')):7.2f}x "
                     f"{'' if eff is None else f'{100 * eff:9.1f}%'} {str(e['identical_to_first']):>9} "
                     f"{e['others_cores_during']:5.2f} cores"
                     + ("  (ridesim's source changed during the run: not comparable)" if e["source_changed"] else ""))
        L.append("   (other work: CPU that other processes on the machine used meanwhile, in cores)")
        if "target" in r:
            t = r["target"]
            L.append(f"   target <= {t['wall_s']:g} s and >= {100 * t['efficiency']:g} % with the best executor "
                     f"({r['best_executor']}): {'met' if t['met'] else 'MISSED'} (wall {'ok' if t['wall_met'] else 'over'}, "
                     f"efficiency {'ok' if t['efficiency_met'] else 'under'})")
    lm = res.get("linear_matrix")
    if lm:
        w = lm["walls"]
        L.append(f"5. Ride design matrix of both axles, linear vs nonlinear ({lm['workers']} workers, envelope tyre, "
                 f"median of {lm.get('repeats', 1)}): nonlinear (processes) {w['nonlinear']:.2f} s, linear "
                 f"{w['linear']:.2f} s (serial {w['linear-serial']:.2f} s): {lm['ratio_nonlinear_over_linear']:.1f}x; "
                 f"target linear <= {lm['target_wall_s']:g} s: {'met' if lm['target_met'] else 'MISSED'}")
        if "linear_car_breakdown" in lm:
            L.append("   one perturbed car, linear (ms): " + ", ".join(
                f"{k.removesuffix('_s')} {1e3 * x:.1f}" for k, x in lm["linear_car_breakdown"].items()))
        for a, r in lm["axles"].items():
            L.append(f"   {a:6} largest |linear - nonlinear| / row max {100 * r['max_rel_to_row_max']:.1f} % "
                     f"({r['worst'][0]}, {r['worst'][1]}); A/B/C marks {'equal' if r['marks_equal'] else 'DIFFER'}")
    fe = res.get("fe_cost")
    if fe:
        m, st = fe["median_wall_s"], fe["stages"]
        L.append(f"6. FE car vs lumped car, {fe['run_s']:g} s bar run on the rigid ring, start-up included (median of "
                 f"{len(fe['walls_s']['fe'])}): lumped {m['lumped']:.2f} s, FE {m['fe']:.2f} s: "
                 f"{fe['ratio_fe_over_lumped']:.2f}x; target <= {fe['target_ratio']:g}x: "
                 f"{'met' if fe['target_met'] else 'MISSED'} (load {fe['load_during'][0]:.1f}-{fe['load_during'][1]:.1f})")
        L.append("   " + "; ".join(f"{k}: prepare {x['prepare_s']:.2f} s, {x['us_per_step']:.0f} us/step (nv {x['nv']}, "
                                   f"{x['neq']} equalities)" for k, x in st.items())
                 + f"; per step {fe['step_ratio']:.2f}x")
    br = res.get("run_breakdown")
    if br:
        L.append("   one perturbed run by stage (s): " + ", ".join(
            f"{k.replace(' (once per process)', '*').removesuffix('_s')} {v:.3f}" for k, v in br.items()
            if isinstance(v, float)))
    su = res.get("startup")
    if su:
        L.append("   start-up (s): " + ", ".join(f"{k} {v:.2f}" if isinstance(v, float) else f"{k} {v}"
                                            for k, v in su.items()))
    return "\n".join(L)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", "--json-out", dest="out", default="bench.json", metavar="FILE")
    ap.add_argument("--workers", type=int, default=os.cpu_count() or 2)
    ap.add_argument("--rounds", type=int, default=10, help="kinematic benchmark rounds (default 10)")
    ap.add_argument("--repeats", type=int, default=5, help="repeats of the SDF matrix and bar run timings")
    ap.add_argument("--ride-duration", type=float, default=3.0, metavar="S",
                    help="duration of each ride matrix run (default 3: the paper's bar test)")
    ap.add_argument("--executors", default="serial,threads,processes,dask,dask-warm",
                    help="dask-warm: the Dask run on a cluster already up (as with --scheduler), start not timed")
    ap.add_argument("--wait-quiet", type=float, default=120.0, metavar="S",
                    help="before each ride matrix measurement wait up to S s for the rest of the machine to be "
                    "idle (< 10 %% of its cores); 0: do not wait")
    ap.add_argument("--skip", default="", help="comma list of sections to skip: kinematics,sdf,bar,ride,linear,fe")
    ap.add_argument("--fe-repeats", type=int, default=3, metavar="N", help="20 s runs of each car in section 6")
    ap.add_argument("--linear-repeats", type=int, default=3, metavar="N",
                    help="repeats of each section 5 measurement (medians are reported)")
    args = ap.parse_args(argv)
    executors = [e for e in args.executors.split(",") if e]
    skip = set(filter(None, args.skip.split(",")))

    def log(msg):
        print(msg, file=sys.stderr, flush=True)

    v = vehicle.load()
    res: dict = {"benchmark": "ridesim bench", "machine": _machine(), "load_start": _load()}
    if "kinematics" not in skip:
        log("kinematic sweep ...")
        res["kinematic_sweep"] = bench_kinematic_sweep(v, args.rounds, 10)
    if "sdf" not in skip:
        log("SDF design matrices ...")
        res["sdf_design_matrix"] = bench_sdf_matrix(v, args.repeats)
    if "bar" not in skip:
        log("bar run vs bare mj_step ...")
        res["bar_run"] = bench_bar_run(args.repeats)
    ok = True
    if "ride" not in skip:
        log("one run by stage, start-up costs ...")
        res["run_breakdown"] = run_breakdown(v, args.ride_duration)
        res["ride_matrix"] = bench_ride_matrix(v, executors, args.workers, args.ride_duration, log, args.wait_quiet)
        res["startup"] = startup_costs(args.workers)
        ok = res["ride_matrix"].get("target", {}).get("met", True)
        ok &= all(e["identical_to_first"] and e["failed"] == 0 for e in res["ride_matrix"]["executors"].values())
    if "linear" not in skip:
        res["linear_matrix"] = bench_linear_matrix(v, args.workers, args.ride_duration, log, args.wait_quiet,
                                                   args.linear_repeats)
    if "fe" not in skip:
        res["fe_cost"] = bench_fe_cost(args.fe_repeats, log, args.wait_quiet)
        ok &= res["fe_cost"]["target_met"]
    res["load_end"] = _load()
    print(table(res))
    path = Path(args.out)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp")
    tmp.write_text(json.dumps(res, indent=2) + "\n")
    os.replace(tmp, path)
    log(f"wrote {path}")
    return 0 if ok else 1


if __name__ == "__main__":
    raise SystemExit(main())
