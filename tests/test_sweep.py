"""Sweeps at scale ([E]): executors give identical results, the store survives kill -9 and
Ctrl-C, an impossible point is a failed row, designs give the expected points, and user
mistakes are one-line errors (exit 2).

Runs are short (0.6 s of simulated time, few points) so the file stays fast; the physics of
a run is tested elsewhere, here only that every path through the executors gives the same
numbers and keeps the store consistent.
"""
from __future__ import annotations

import csv
import hashlib
import json
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest

from ridesim.ride import run as ride
from ridesim import roads
from ridesim.studies import ride_matrix, parameter_study as study, sweep
from ridesim.design.matrix import axle_dps
from ridesim.errors import UserError

SHORT = {"duration_s": 0.6}
OUTS = ["rmsi_mean.*", "a_w.vip", "max_link_violation_mm", "index.front.toe"]


def _small_study(vehicle, n_rate: int = 2) -> study.Study:
    """2 x 2 grid: a DP move (reference-warm-started equilibrium) and a spring rate."""
    return study.build(vehicle, ["dp.front.lower_ball_joint.z=-1,1", f"axles.rear.spring.rate_n_per_mm=20:26:{n_rate}"],
                       OUTS, "grid", run=SHORT, param_flags=True)


def _outputs(results):
    return [(r["key"], r["status"], r["outputs"]) for r in results]


def _sweep_env():
    return dict(os.environ, MPLBACKEND="Agg", PYTHONUNBUFFERED="1")


# ---------------------------------------------------------------------------------------
# a worker that dies
# ---------------------------------------------------------------------------------------
_REAL_RUN_TASK = sweep.run_task


def _dying_run_task(task):
    """A worker that dies (as a segfault would) on the point with DP1 = 1 mm."""
    if task.inputs.get("dp.rear.DP1") == 1.0:
        os._exit(3)
    return _REAL_RUN_TASK(task)


def test_a_dead_worker_gives_failed_rows_that_a_rerun_retries(tmp_path, builtin, monkeypatch):
    """On any start method: a forked worker inherits the patched run_task, a forkserver or
    spawned one unpickles it by name from this module (tests/ is on its sys.path)."""
    tasks = study.build(builtin, ["dp.rear.DP1=0,1,2,3"], ["index.rear.toe"], "grid", param_flags=True).tasks()
    store = sweep.Store(tmp_path / "s")
    monkeypatch.setattr(sweep, "run_task", _dying_run_task)
    res = sweep.run_tasks(tasks, "processes", 2, store, progress=False)
    lost = [r for r in res if r["status"] == "failed"]
    assert lost and all(r["error"].startswith("worker failed: ") and sweep.retry_on_rerun(r) for r in lost)
    assert res[1] in lost
    monkeypatch.setattr(sweep, "run_task", _REAL_RUN_TASK)
    stats = {}
    res = sweep.run_tasks(tasks, "processes", 2, store, progress=False, stats=stats)
    assert all(r["status"] == "ok" for r in res)
    assert stats["ran"] == len(lost) and stats["reused"] == 4 - len(lost)
    # a design failure is final: not run again
    bad = study.build(builtin, ["axles.rear.spring.rate_n_per_mm=-1"], ["index.rear.toe"], "grid",
                      param_flags=True).tasks()
    sweep.run_tasks(bad, "serial", store=store, progress=False)
    stats = {}
    (r,) = sweep.run_tasks(bad, "serial", store=store, progress=False, stats=stats)
    assert r["status"] == "failed" and not sweep.retry_on_rerun(r) and stats == {"reused": 1, "ran": 0, "failed": 0}


# ---------------------------------------------------------------------------------------
# executors: identical results, Dask on a real local cluster (loopback, 2 workers)
# ---------------------------------------------------------------------------------------
def test_executors_identical_including_dask_local_cluster(builtin):
    """Over 10 s alone, and it cannot be cheaper: two real Dask clusters (a scheduler and two worker
    processes each, every worker importing MuJoCo and ridesim) are what it tests; the runs are
    already the shortest a ride run can be (0.6 s)."""
    from dask import distributed  # a test dependency: a broken install fails here, it does not skip
    tasks = _small_study(builtin).tasks()
    assert len(tasks) == 4 and len({t.key for t in tasks}) == 4
    serial = sweep.run_tasks(tasks, "serial", progress=False)
    assert all(r["status"] == "ok" for r in serial), serial
    for r in serial:
        assert set(r["outputs"]) >= {"rmsi_mean.vip", "a_w.vip", "index.front.toe"}
        assert all(np.isfinite(v) for v in r["outputs"].values())
    assert _outputs(sweep.run_tasks(tasks, "threads", 2, progress=False)) == _outputs(serial)
    assert _outputs(sweep.run_tasks(tasks, "processes", 2, progress=False)) == _outputs(serial)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                                  dashboard_address=None) as cluster:
        assert cluster.scheduler_address.startswith("tcp://127.0.0.1:")
        with distributed.Client(cluster) as client:
            client.wait_for_workers(2, timeout=60)
            workers = client.run(lambda: 0)  # address -> result, from every worker
            assert len(workers) == 2
            for w in workers:
                assert w.startswith("tcp://127.0.0.1:")
        dask = sweep.run_tasks(tasks, "dask", scheduler=cluster.scheduler_address, progress=False)
    assert _outputs(dask) == _outputs(serial)  # bitwise: == on the floats
    # the executor's own local cluster (--dask-local 2)
    assert _outputs(sweep.run_tasks(tasks[:2], "dask", 2, progress=False)) == _outputs(serial[:2])


def test_worker_results_are_checked():
    t = sweep.Task("x", None)
    good = {"key": t.key, "status": "ok", "outputs": {"a": 1.0}}
    assert sweep.check_result(t, good) is good
    for bad in ({**good, "key": "other"}, {**good, "status": "done"}, {**good, "outputs": {}},
                {**good, "outputs": {"a": float("nan")}}, {**good, "outputs": {"a": "1"}}, None):
        with pytest.raises(RuntimeError):
            sweep.check_result(t, bad)


# ---------------------------------------------------------------------------------------
# the store: rerun skips, kill -9 and Ctrl-C leave it consistent
# ---------------------------------------------------------------------------------------
POINTS = 6  # of the interrupted sweeps: few, so that their reruns are short


def _sweep_args(tmp_path, *extra):
    return ["sweep", "--param", f"axles.front.spring.rate_n_per_mm=20:30:{POINTS}", "--output", "rmsi_mean.vip",
            "--duration", "0.6", "--store", str(tmp_path / "store"), "-o", str(tmp_path / "res.csv"), *extra]


def _sweep_cmd(tmp_path, *extra):
    """The sweep as a real process (to be killed); its reruns go through the cli fixture."""
    return [sys.executable, "-m", "ridesim", *_sweep_args(tmp_path, *extra)]


def _stored(store: Path) -> list[Path]:
    return sorted(p for p in store.glob("*.json") if not p.name.startswith("."))


def _wait_for_runs(store: Path, n: int, proc, timeout: float = 120.0) -> None:
    t0 = time.monotonic()
    while len(_stored(store)) < n:
        assert proc.poll() is None, "the sweep ended before it could be killed"
        assert time.monotonic() - t0 < timeout, "no runs stored in time"
        time.sleep(0.02)


def _check_complete(tmp_path, tasks_expected: int):
    files = _stored(tmp_path / "store")
    docs = [json.loads(p.read_text()) for p in files]  # every file parses: none is corrupt
    assert len(files) == tasks_expected
    assert [d["key"] for d in docs] == [p.stem for p in files]
    assert all(d["status"] == "ok" for d in docs)
    with open(tmp_path / "res.csv") as fh:
        rows = list(csv.DictReader(fh))
    assert len(rows) == tasks_expected and len({r["key"] for r in rows}) == tasks_expected
    assert {r["key"] for r in rows} == {p.stem for p in files}
    assert all(r["status"] == "ok" for r in rows)
    return {d["key"]: d for d in docs}


def test_kill9_mid_sweep_then_resume_runs_each_once(tmp_path, cli):
    """Killed once 2 of the POINTS are stored (2 workers, polled every 20 ms): the rerun runs the rest."""
    proc = subprocess.Popen(_sweep_cmd(tmp_path, "--executor", "processes", "--workers", "2"), env=_sweep_env(),
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    try:
        _wait_for_runs(tmp_path / "store", 2, proc)
    finally:
        os.killpg(proc.pid, signal.SIGKILL)  # the sweep and its workers, at once
        proc.wait(timeout=30)
    before = {p.stem: p.read_text() for p in _stored(tmp_path / "store")}
    assert 2 <= len(before) < POINTS
    for text in before.values():
        json.loads(text)
    r = cli(*_sweep_args(tmp_path, "--json"), timeout=300)
    assert r.returncode == 0, r.stderr
    obj = json.loads(r.stdout)
    assert obj["points"] == POINTS and obj["runs"] == POINTS
    assert obj["reused"] == len(before) and obj["ran"] == POINTS - len(before)  # nothing lost, nothing run twice
    docs = _check_complete(tmp_path, POINTS)
    for k, text in before.items():
        assert (tmp_path / "store" / f"{k}.json").read_text() == text  # finished runs were not redone
    # a third run does nothing at all
    r = cli(*_sweep_args(tmp_path, "--json"))
    obj = json.loads(r.stdout)
    assert (obj["reused"], obj["ran"]) == (POINTS, 0)
    assert {row["key"]: row["rmsi_mean.vip"] for row in obj["rows"]} == {
        k: d["outputs"]["rmsi_mean.vip"] for k, d in docs.items()}


def test_ctrl_c_leaves_store_consistent_and_says_how_to_resume(tmp_path, cli):
    """The interrupt, sent once the first of the POINTS is stored (polled every 20 ms), lands long
    before the last (serial: a ride run a point); the rerun runs the rest."""
    proc = subprocess.Popen(_sweep_cmd(tmp_path, "--executor", "serial"), env=_sweep_env(),
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True)
    try:
        _wait_for_runs(tmp_path / "store", 1, proc)
        os.killpg(proc.pid, signal.SIGINT)
        _, err = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
    assert proc.returncode == 130, err
    assert "run the same command again to resume" in err
    assert str(tmp_path / "store") in err
    n = len(_stored(tmp_path / "store"))
    assert 1 <= n < POINTS
    r = cli(*_sweep_args(tmp_path, "--json"), timeout=300)
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["reused"] == n
    _check_complete(tmp_path, POINTS)


def test_store_ignores_debris_and_foreign_files(tmp_path):
    st = sweep.Store(tmp_path / "s")
    t = sweep.Task("v", None)
    (st.folder / f"{t.key}.json").write_text('{"key": "')  # torn file (not from atomic writes, but still)
    assert st.get(t.key) is None
    (st.folder / f"{t.key}.json").write_text(json.dumps({"key": "someone-else"}))
    assert st.get(t.key) is None
    old = st.folder / f".{t.key}.json.abc.json"
    old.write_text("{")
    os.utime(old, (time.time() - 3600, time.time() - 3600))
    fresh = st.folder / f".{t.key}.json.def.json"
    fresh.write_text("{")
    sweep.Store(tmp_path / "s")
    assert not old.exists() and fresh.exists()  # only stale temp files are removed
    assert st.keys() == [t.key]


# ---------------------------------------------------------------------------------------
# an impossible point fails alone
# ---------------------------------------------------------------------------------------
def test_impossible_linkage_is_a_failed_row_and_the_rest_finish(cli, tmp_path, builtin):
    r = cli("sweep", "--param", "dp.front.tie_rod_inner.y=0,500,-2", "--output", "rmsi_mean.vip,index.front.toe",
            "--duration", "0.6", "--executor", "processes", "--workers", "2", "-o", tmp_path / "r.csv", "--json",
            "--plot", tmp_path / "p.png", "--tornado", tmp_path / "t.png", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    obj = json.loads(r.stdout)
    rows = {row["dp.front.tie_rod_inner.y"]: row for row in obj["rows"]}
    assert obj["failed"] == 1
    bad = rows[500.0]
    assert bad["status"] == "failed" and bad["rmsi_mean.vip"] is None
    assert "assembl" in bad["error"] and "\n" not in bad["error"]
    front = builtin.axle("front")
    for y in (0.0, -2.0):
        assert rows[y]["status"] == "ok" and rows[y]["error"] == ""
        assert rows[y]["rmsi_mean.vip"] > 0
        # the same car, moved by hand, run directly (warm-started from the built-in car as a moved row is)
        x0, y0, z0 = front.hardpoints["tie_rod_inner"]
        moved = builtin.with_axle(front.with_hardpoints({"tie_rod_inner": (x0, y0 + y, z0)}))
        direct = ride.simulate(moved, ride.RunSpec(duration_s=0.6), reference=builtin if y else None)
        assert rows[y]["rmsi_mean.vip"] == pytest.approx(direct.rmsi_means()["vip"], rel=1e-9), y
    with open(tmp_path / "r.csv") as fh:
        csv_rows = list(csv.DictReader(fh))
    assert [c["status"] for c in csv_rows] == ["ok", "failed", "ok"]
    assert "assembl" in csv_rows[1]["error"] and csv_rows[1]["rmsi_mean.vip"] == ""
    assert float(csv_rows[0]["wall_s"]) > 0
    for png in ("p.png", "t.png"):
        assert (tmp_path / png).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert obj["figures"] == {"plot": str(tmp_path / "p.png"), "tornado": str(tmp_path / "t.png")}


def test_invalid_values_are_failed_rows(builtin):
    st = study.build(builtin, ["axles.rear.spring.rate_n_per_mm=-5,20", "run.speed_kph=40,0"], ["index.rear.toe"],
                     "list", param_flags=True)
    res = sweep.run_tasks(st.tasks(), "serial", progress=False)
    assert res[0]["status"] == "failed" and "rate_n_per_mm" in res[0]["error"]
    assert res[1]["status"] == "ok"  # kinematics only: speed 0 is never used
    st = study.build(builtin, ["run.speed_kph=40,0"], ["rmsi_mean.vip"], "grid", run=SHORT, param_flags=True)
    res = sweep.run_tasks(st.tasks()[1:], "serial", progress=False)
    assert res[0]["status"] == "failed" and "speed_kph" in res[0]["error"]


# ---------------------------------------------------------------------------------------
# designs and tasks
# ---------------------------------------------------------------------------------------
def test_grid_list_lhs_sobol_points(builtin):
    from scipy.stats import qmc

    flags = ["axles.rear.spring.rate_n_per_mm=18:30:3", "run.speed_kph=30,50"]
    st = study.build(builtin, flags, ["rmsi_mean.vip"], "grid", param_flags=True)
    assert st.points.tolist() == [[18, 30], [18, 50], [24, 30], [24, 50], [30, 30], [30, 50]]
    st = study.build(builtin, ["axles.rear.spring.rate_n_per_mm=18,20,22", "run.speed_kph=30,40,50"],
                     ["rmsi_mean.vip"], "list", param_flags=True)
    assert st.points.tolist() == [[18, 30], [20, 40], [22, 50]]
    with pytest.raises(UserError, match="same number of values"):
        study.build(builtin, ["run.speed_kph=30,40", "road.height_mm=5"], ["rmsi_mean.vip"], "list", param_flags=True)

    ranges = ["axles.rear.spring.rate_n_per_mm=18:30", "dp.front.lower_ball_joint.z=-5:5", "road.height_mm=5:15"]
    lo, hi = np.array([18.0, -5.0, 5.0]), np.array([30.0, 5.0, 15.0])
    lhs = study.build(builtin, ranges, ["rmsi_mean.vip"], "lhs", samples=10, seed=7, param_flags=True).points
    assert lhs.shape == (10, 3)
    for j in range(3):  # a Latin hypercube: exactly one point in each of the n strata of every parameter
        strata = np.floor((lhs[:, j] - lo[j]) / (hi[j] - lo[j]) * 10).astype(int)
        assert sorted(strata) == list(range(10))
    np.testing.assert_array_equal(lhs, lo + qmc.LatinHypercube(d=3, rng=7).random(10) * (hi - lo))
    again = study.build(builtin, ranges, ["rmsi_mean.vip"], "lhs", samples=10, seed=7, param_flags=True).points
    np.testing.assert_array_equal(lhs, again)  # seeded
    other = study.build(builtin, ranges, ["rmsi_mean.vip"], "lhs", samples=10, seed=8, param_flags=True).points
    assert not np.array_equal(lhs, other)

    sob = study.build(builtin, ranges, ["rmsi_mean.vip"], "sobol", samples=16, seed=3, param_flags=True).points
    np.testing.assert_array_equal(sob, lo + qmc.Sobol(d=3, scramble=True, rng=3).random(16) * (hi - lo))
    assert np.all((sob >= lo) & (sob <= hi))
    for j in range(3):  # (0, m, s)-net: 16 points, one in each of 16 equal intervals of every coordinate
        strata = np.floor((sob[:, j] - lo[j]) / (hi[j] - lo[j]) * 16).astype(int)
        assert sorted(strata) == list(range(16))
    with pytest.raises(UserError, match="low and high"):
        study.build(builtin, ["run.speed_kph=30,40"], ["rmsi_mean.vip"], "lhs", samples=4, param_flags=True)


def test_points_become_tasks_with_the_right_vehicle_run_and_reference(builtin):
    from ridesim.vehicle import reader as vehicle

    st = study.build(builtin, ["dp.front.lower_ball_joint.z=0,2", "run.speed_kph=40,60", "road.height_mm=10,12.5"],
                     ["rmsi_mean.vip"], "grid", run={"road": "bar:height_mm=10,length_mm=10", "duration_s": 1.0},
                     param_flags=True)
    tasks = st.tasks()
    base = builtin.to_toml()
    for t in tasks:
        moved = t.inputs["dp.front.lower_ball_joint.z"] != 0
        v = vehicle.parse(t.vehicle_toml)
        z = v.axle("front").hardpoints["lower_ball_joint"][2]
        assert z == builtin.axle("front").hardpoints["lower_ball_joint"][2] + t.inputs["dp.front.lower_ball_joint.z"]
        assert (t.reference_toml == base) if moved else (t.reference_toml is None and t.vehicle_toml == base)
        assert t.run["speed_kph"] == t.inputs["run.speed_kph"] and t.run["duration_s"] == 1.0
        assert t.run["road"] == {"kind": "bar", "height_mm": t.inputs["road.height_mm"], "length_mm": "10"}
    # vehicle key paths and DPs by number
    st = study.build(builtin, ["body.flex.damping_ratio=0.05", "axles.front.tyre.stiffness_n_per_mm=180",
                               "body.cg_mm.x=2850", "dp.rear.DP3=1.5"], ["index.rear.camber"], "grid", param_flags=True)
    (t,) = st.tasks()
    assert t.run is None and t.kinematics == ("rear",)  # kinematic outputs only: no ride run
    v = vehicle.parse(t.vehicle_toml)
    assert v.body.flex.damping_ratio == 0.05 and v.axle("front").tyre.stiffness_n_per_mm == 180
    assert v.body.cg_mm[0] == 2850
    dp3 = axle_dps(builtin.axle("rear"))[2]
    assert v.axle("rear").hardpoints[dp3.hardpoint][dp3.coord] == builtin.axle("rear").hardpoints[dp3.hardpoint][2] + 1.5
    res = sweep.run_task(t)
    assert res["status"] == "ok" and set(res["outputs"]) == {"index.rear.toe", "index.rear.camber",
                                                            "index.rear.wheelbase_change"}


def test_study_file(tmp_path, builtin):
    (tmp_path / "s.toml").write_text("""
name = "front dps"
design = "grid"
outputs = ["index.front.*"]

[run]
road = "haversine:height_mm=20,length_mm=300"

[[parameter]]
name = "dp.front.strut_top.y"
low = -3.0
high = 3.0
n = 3

[[parameter]]
name = "road.length_mm"
values = [200.0, 400.0]
""")
    st = study.load(tmp_path / "s.toml")
    assert st.name == "front dps" and st.design == "grid" and st.points.shape == (6, 2)
    assert st.outputs == tuple(f"index.front.{fr}" for fr in builtin.axle("front").frs)
    out = study.run(st, "serial", progress=False)
    assert out.failed == 0 and len(out.rows) == 6
    sens = study.sensitivities(out)  # a balanced grid: main effects
    assert sens["index.front.toe"]["road.length_mm"] == pytest.approx(0.0, abs=1e-9)  # no road in kinematics
    assert abs(sens["index.front.toe"]["dp.front.strut_top.y"]) > 0
    # a balanced 3 x 2 grid: the least-squares effect over the range is the high level's mean less the low one's
    toe = {y: np.mean([r["index.front.toe"] for r in out.rows if r["dp.front.strut_top.y"] == y]) for y in (-3.0, 3.0)}
    assert sens["index.front.toe"]["dp.front.strut_top.y"] == pytest.approx(toe[3.0] - toe[-3.0], rel=1e-9)
    assert abs(toe[3.0] - toe[-3.0]) > 1e-6 * abs(toe[3.0])  # the strut top moves the toe index
    (tmp_path / "bad.toml").write_text('design = "grid"\noutptus = ["rmsi_mean.vip"]\n')
    with pytest.raises(UserError, match="did you mean 'outputs'"):
        study.load(tmp_path / "bad.toml")


# ---------------------------------------------------------------------------------------
# user mistakes: one line, exit 2
# ---------------------------------------------------------------------------------------
@pytest.mark.parametrize("args, expect", [
    (["--param", "axles.rear.spring.rate_n_per_m=18:30:3"], "did you mean 'axles.rear.spring.rate_n_per_mm'"),
    (["--param", "axles.rear.spring.rate_n_per_mm=18:30:3", "--output", "rmsi_mean.vipp"],
     "did you mean 'rmsi_mean.vip'"),
    (["--param", "dp.front.lower_ball_joynt.z=-1,1"], "did you mean 'dp.front.lower_ball_joint.z'"),
    (["--param", "road.heigth_mm=5,10"], "did you mean 'road.height_mm'"),
    (["--param", "run.sped_kph=30,40"], "did you mean 'run.speed_kph'"),
    (["--param", "axles.rear.spring.rate_n_per_mm=30:18:3"], "LOW < HIGH"),
    (["--param", "axles.rear.spring.rate_n_per_mm"], "expected NAME=LOW:HIGH:N"),
    (["--param", "run.speed_kph=30:40", "--design", "lhs"], "samples"),
    (["--param", "run.speed_kph=30,40", "--executor", "threads", "--scheduler", "tcp://127.0.0.1:1"], "Dask"),
    (["missing_study.toml"], "cannot read the study file"),
], ids=["param", "output", "dp", "road", "run", "range", "syntax", "samples", "executor", "file"])
def test_user_errors_are_one_line_exit_2(cli, tmp_path, args, expect):
    r = cli("sweep", *args, cwd=tmp_path)
    assert r.returncode == 2, r.stderr
    lines = [ln for ln in r.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1 and lines[0].startswith("ridesim: error: "), r.stderr
    assert expect in lines[0]
    assert r.stdout == ""
    assert not any(tmp_path.iterdir())  # nothing written


# ---------------------------------------------------------------------------------------
# the ride design matrix's task list and assembly
# ---------------------------------------------------------------------------------------
def test_ride_design_tasks_and_assembly(builtin):
    plan = ride_matrix.ride_design_tasks(builtin, "front", 1.0, SHORT)
    dps = axle_dps(builtin.axle("front"))
    assert len(plan.tasks) == 1 + 2 * len(dps) == 43
    centre = plan.tasks[0]
    assert centre.reference_toml is None and centre.vehicle_toml == builtin.to_toml()
    assert all(t.reference_toml == builtin.to_toml() for t in plan.tasks[1:])
    assert plan.tasks[1].inputs == {"axle": "front", "dp": dps[0].label, "delta_mm": 1.0}
    rng = np.random.default_rng(0)
    fake = []
    for t in plan.tasks:  # synthetic results: RMSI linear in the DP moves
        slope = rng.normal(size=5)
        fake.append({"key": t.key, "status": "ok", "error": "", "wall_s": 0.1,
                     "outputs": {f"rmsi_mean.{p}": 1.0 + t.inputs["delta_mm"] * slope[i]
                                 for i, p in enumerate(("driver", "floor", "steering", "vip", "passenger"))}})
    dm = plan.assemble(fake)
    assert dm.kind == "ride" and dm.axle == "front" and dm.shape == (5, 21) and dm.units == "m/s^2/mm"
    assert dm.frs[0] == "FR1 driver" and dm.dps == tuple(d.label for d in dps)
    for j in range(21):
        plus, minus = fake[1 + 2 * j]["outputs"], fake[2 + 2 * j]["outputs"]
        assert dm.matrix[3, j] == pytest.approx((plus["rmsi_mean.vip"] - minus["rmsi_mean.vip"]) / 2.0)
    np.testing.assert_array_equal(dm.fr_values, np.ones(5))
    fake[5] = {**fake[5], "status": "failed", "error": "boom", "outputs": {}}
    with pytest.raises(UserError, match="boom"):
        plan.assemble(fake)


def test_results_files_csv_and_parquet(tmp_path, builtin):
    st = study.build(builtin, ["dp.rear.DP1=0,1"], ["index.rear.*"], "grid", param_flags=True)
    out = study.run(st, "serial", progress=False)
    pq_path = study.write_results(tmp_path / "r.csv", out)
    with open(tmp_path / "r.csv") as fh:
        rows = list(csv.DictReader(fh))
    assert list(rows[0]) == study.columns(st)
    assert [float(r["dp.rear.DP1"]) for r in rows] == [0.0, 1.0]
    assert float(rows[1]["index.rear.toe"]) == out.rows[1]["index.rear.toe"]
    import pyarrow.parquet as pa  # a test dependency (the .parquet beside the CSV needs it)
    table = pa.read_table(pq_path)
    assert table.column_names == study.columns(st) and table.num_rows == 2


def test_road_file_is_read_once_and_its_keys_are_parameters(tmp_path, builtin):
    (tmp_path / "bump.toml").write_text('[road]\nkind = "haversine"\nheight_mm = 20\nlength_mm = 300\n')
    (tmp_path / "s.toml").write_text('outputs = ["rmsi_mean.vip"]\n[run]\nroad = "bump.toml"\n'
                                     '[[parameter]]\nname = "road.height_mm"\nvalues = [10.0, 30.0]\n')
    tasks = study.load(tmp_path / "s.toml").tasks()  # the road file is found beside the study
    assert [t.run["road"] for t in tasks] == [{"kind": "haversine", "height_mm": h, "length_mm": 300}
                                              for h in (10.0, 30.0)]


def test_an_edited_road_file_gets_a_new_store_key(tmp_path, builtin):
    """A csv/crg road's key carries the file's contents: edit the file and the run is not reused."""
    path = tmp_path / "road.csv"
    path.write_text("x_m,h_left_m,h_right_m\n0,0,0\n100,0,0\n")
    base = builtin.to_toml()
    for road in (f"csv:path={path}", {"kind": "csv", "path": str(path)}):
        before = sweep.Task(base, {"road": road}).key
        assert sweep.Task(base, {"road": road}).key == before
        path.write_text("x_m,h_left_m,h_right_m\n0,0,0\n50,0.01,0.01\n100,0,0\n")
        assert sweep.Task(base, {"road": road}).key != before
        path.write_text("x_m,h_left_m,h_right_m\n0,0,0\n100,0,0\n")
        assert sweep.Task(base, {"road": road}).key == before
    assert roads.source_file("bar:height_mm=10") is None and roads.source_file({"kind": "bar"}) is None


def test_a_road_file_is_hashed_once_per_version(tmp_path, builtin, monkeypatch):
    """A task's key is asked for several times per run: the file (a CRG can be hundreds of MB)
    is read once while its size and mtime stay, and again once it changes."""
    path = tmp_path / "road.csv"
    path.write_text("x_m,h_left_m,h_right_m\n0,0,0\n100,0,0\n")
    reads = []
    real = hashlib.file_digest
    monkeypatch.setattr(hashlib, "file_digest", lambda fh, name: reads.append(fh.name) or real(fh, name))
    task = sweep.Task(builtin.to_toml(), {"road": f"csv:path={path}"})
    first = {task.key for _ in range(5)}
    assert len(first) == 1 and len(reads) == 1
    path.write_text("x_m,h_left_m,h_right_m\n0,0,0\n50,0.01,0.01\n100,0,0\n")
    assert task.key not in first and len(reads) == 2


def test_a_road_path_that_is_a_fifo_does_not_block_the_store_key(tmp_path, builtin):
    """Hashing a FIFO would wait for a writer forever: the key names it instead, and the run's
    road loader refuses it in one line."""
    fifo = tmp_path / "road.csv"
    os.mkfifo(fifo)
    keys = []
    worker = threading.Thread(target=lambda: keys.append(sweep.Task(builtin.to_toml(),
                                                                    {"road": f"csv:path={fifo}"}).key), daemon=True)
    worker.start()
    worker.join(10.0)
    assert not worker.is_alive() and len(keys) == 1 and len(keys[0]) == 32
    assert sweep._file_digest(str(fifo)) == "not a regular file"

@pytest.mark.parametrize("executor", ["serial", "threads"])
def test_a_diverging_run_is_a_failed_row_on_every_executor(rigid_builtin, executor):
    """MuJoCo resets a diverged state and rollout repeats it: that must not pass as a result
    (the car without its bushings: with them a 5 ms step is shrunk to one that runs)."""
    builtin = rigid_builtin
    base = builtin.to_toml()
    tasks = [sweep.Task(base, {"duration_s": 0.3, "settle_s": 0.1}),
             sweep.Task(base, {"duration_s": 0.3, "settle_s": 0.1, "timestep_s": 0.005})]
    ok, bad = sweep.run_tasks(tasks, executor, workers=2, progress=False)
    assert ok["status"] == "ok" and ok["outputs"]["rmsi_mean.driver"] >= 0.0
    direct = ride.simulate(builtin, ride.RunSpec(duration_s=0.3, settle_s=0.1)).rmsi_means()
    assert ok["outputs"]["rmsi_mean.driver"] == pytest.approx(direct["driver"], rel=1e-12)
    assert bad["status"] == "failed" and "diverged at t =" in bad["error"], bad["error"]
