"""Issue 11: every example of hostile input it lists, as a regression test.

Each case: exit 2, one line on stderr naming the file/option and what was expected, no
traceback, no file left behind (and nothing written outside what the user named). Most run
the CLI in this process (tests/hostile.py: the same code path as ``python -m ridesim``);
what needs a process of its own (a FIFO, Ctrl-C, MUJOCO_LOG.TXT) runs one.
"""
from __future__ import annotations

import json
import os
import re
import signal
import subprocess
import sys
import time
import tracemalloc

import numpy as np
import pytest

from cli_runner import run_subprocess
from hostile import assert_refused, files_in, run_main
from ridesim.ride import run as ride
from ridesim.vehicle import reader as vehicle
from ridesim.errors import UserError


@pytest.fixture(scope="module")
def car_text(tmp_path_factory) -> str:
    """The built-in car's vehicle file, tyre model pinned (its default may change)."""
    return vehicle.export_text(vehicle.load())


def _edit(text: str, old: str, new: str, after: str = "") -> str:
    start = text.index(after) if after else 0
    i = text.index(old, start)
    return text[:i] + new + text[i + len(old):]


def _write(folder, name: str, text: str):
    p = folder / name
    p.write_text(text)
    return p


# --- a vehicle name is used as a file path ------------------------------------------------
@pytest.mark.parametrize("name, stem", [("../escaped", "escaped"), ("/tmp/abs/olute", "tmp_abs_olute"),
                                        ("my car (v2)", "my_car_v2")])
def test_vehicle_name_cannot_escape_the_output_folder(car_text, tmp_path, name, stem):
    v = _write(tmp_path, "v.toml", _edit(car_text, 'name = "paper-sedan"', f"name = {json.dumps(name)}"))
    (tmp_path / "out").mkdir()
    r = run_main("generate", "--vehicle", v, "-o", tmp_path / "out" / "gen", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert files_in(tmp_path) == ["out", "out/gen", "out/gen/assets", *[f"out/gen/assets/{a}" for a in sorted(
        os.listdir(tmp_path / "out" / "gen" / "assets"))], f"out/gen/{stem}.xml", "v.toml"]
    assert not os.path.exists("/tmp/abs")


def test_nul_in_the_name_is_refused_by_check(car_text, tmp_path):
    v = _write(tmp_path, "v.toml", _edit(car_text, 'name = "paper-sedan"', 'name = "a\\u0000b"'))
    for cmd in (("vehicle", "check", v), ("generate", "--vehicle", v, "-o", tmp_path / "gen")):
        assert_refused(run_main(*cmd, cwd=tmp_path), "v.toml: name:", "control characters")
    assert files_in(tmp_path) == ["v.toml"]


# --- files that vehicle check accepted and that crashed later -----------------------------------
FRONT_TIR = 'property_file = "paper_sedan_front.tir"'  # the tyre table's values override the file's
LATER_CRASHES = {
    "body inertia breaks the triangle inequality": (
        "inertia_kgm2 = [450.0, 2000.0, 2150.0]", "inertia_kgm2 = [450.0, 2000.0, 9000.0]",
        "body.inertia_kgm2", "triangle inequality"),
    "wheel inertia breaks the triangle inequality": (
        "wheel_inertia_kgm2 = [0.55, 0.85, 0.55]", "wheel_inertia_kgm2 = [0.05, 0.85, 0.05]",
        "axles.front.masses.wheel_inertia_kgm2", "triangle inequality"),
    "tyre radius so small the rim has no size": (
        FRONT_TIR, FRONT_TIR + "\nfree_radius_mm = 100.0", "axles.front.tyre.free_radius_mm", "design radius"),
    "0.001 mm tyre width": (FRONT_TIR, FRONT_TIR + "\nwidth_mm = 0.001", "axles.front.tyre.width_mm", ">= 50"),
    "tyre wider than its radius": (FRONT_TIR, FRONT_TIR + "\nwidth_mm = 400.0", "axles.front.tyre.width_mm",
                                   "a rim fits"),
    "1e-300 kg mass": ("carrier_kg = 16.0", "carrier_kg = 1e-300", "axles.front.masses.carrier_kg", ">= 0.1"),
    "1e-300 N/mm spring": ("rate_n_per_mm = 28.0", "rate_n_per_mm = 1e-300", "axles.front.spring.rate_n_per_mm",
                           ">= 1"),
    "1e-300 N/mm tyre": (FRONT_TIR, FRONT_TIR + "\nstiffness_n_per_mm = 1e-300",
                         "axles.front.tyre.stiffness_n_per_mm", ">= 10"),
    "zero target curve": ("toe_deg = [-0.15, -0.03, 0.0, -0.09, -0.35]", "toe_deg = [0.0, 0.0, 0.0, 0.0, 0.0]",
                          "axles.front.targets.toe_deg", "not identically zero"),
    "springs too soft to carry the car": ("rate_n_per_mm = 28.0", "rate_n_per_mm = 1.0",
                                          "axles.front.spring.rate_n_per_mm",
                                          "more than its installed length of 465 mm; expected"),
}


@pytest.mark.parametrize("kind", list(LATER_CRASHES))
def test_check_refuses_what_crashed_later(car_text, tmp_path, kind):
    old, new, key, expect = LATER_CRASHES[kind]
    v = _write(tmp_path, "v.toml", _edit(car_text, old, new))
    assert_refused(run_main("vehicle", "check", v, cwd=tmp_path), "v.toml: ", key, expect)


def test_preloads_that_do_not_converge_name_file_and_key(car_text, monkeypatch):
    """Was: 'spring preloads did not converge' naming no file and no key."""
    from ridesim.model import statics

    monkeypatch.setattr(statics, "MAX_ITERATIONS", 1)
    monkeypatch.setattr(statics, "STROKE_TOL_MM", 1e-12)
    with pytest.raises(statics.StaticsError, match=r"^car\.toml: axles\.front\.spring, axles\.rear\.spring: "
                       "spring preloads did not converge"):
        statics.flat_road(vehicle.parse(car_text, "car.toml"))


# --- numbers and structures that broke the reader ---------------------------------------------
@pytest.mark.parametrize("old, new, expect", [
    ("mass_kg = 1280.0", "mass_kg = " + "9" * 300, "an integer of 300 digits"),
    ('dp_set = "paper"', "dp_set = " + "[" * 1000 + "]" * 1000, "nested too deeply"),
    ("mass_kg = 1280.0", "mass_kg = [" + ", ".join(["1"] * 100_000) + "]", "(100000 items)"),
    ("mass_kg = 1280.0", "mass_kg = [" + ", ".join(["1"] * 100_001) + "]", "100001 entries"),
], ids=["huge integer", "deep list", "long list echoed", "list too long"])
def test_reader_structure_limits(car_text, tmp_path, old, new, expect):
    v = _write(tmp_path, "v.toml", _edit(car_text, old, new))
    r = run_main("vehicle", "check", v, cwd=tmp_path)
    assert_refused(r, "v.toml", expect)
    assert len(r.stderr) < 300  # not a 500 KB line


# --- sizes that exhausted memory: refused before allocation ---------------------------------------
MAX_REFUSAL_BYTES = 100e6  # memory a refusal may take (parsing the car and the options)


@pytest.mark.parametrize("args, expect", [
    (("simulate", "--road", "iso8608:length_m=1e9"), "grid points; expected at most"),
    (("simulate", "--road", "iso8608:dx_m=1e-9"), "grid points; expected at most"),
    (("sweep", "--param", "run.speed_kph=30:40:1000000000000000000"), "expected at most 100000 points"),
    (("design-matrix", "--kind", "ride", "--dps", "1-1000000000"), "is not a range of 1..100 DPs"),
    (("simulate", "--duration", "120", "--timestep", "0.00001"), "12000000 steps; expected at most 600000"),
    (("kinematics", "--travel", "-80:80:100000000000"), "2 <= N <= 10000"),
], ids=["iso length", "iso dx", "sweep axis", "dps", "run steps", "travel"])
def test_sizes_refused_before_allocation(tmp_path, args, expect):
    tracemalloc.start()  # numpy's arrays are traced too
    try:
        r = run_main(*args, cwd=tmp_path)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert_refused(r, expect)
    assert peak < MAX_REFUSAL_BYTES, peak  # each size asked for is gigabytes or more
    assert files_in(tmp_path) == []


def test_csv_road_with_a_huge_field(tmp_path):
    (tmp_path / "road.csv").write_text("x_m,h_m\n0," + "1" * (128 * 1024 + 10) + "\n")
    assert_refused(run_main("simulate", "--road", "csv:path=road.csv", cwd=tmp_path), "road.csv:2")


# --- reading what is not a file ----------------------------------------------------------------
def test_fifo_and_dev_zero_are_refused_at_once(tmp_path):
    os.mkfifo(tmp_path / "fifo")
    for path, kind in ((tmp_path / "fifo", "FIFO"), ("/dev/zero", "device")):
        for args in (("hardpoints", "--vehicle", path), ("sweep", path), ("simulate", "--road", f"csv:path={path}")):
            r = run_main(*args, cwd=tmp_path)  # a blocking open would hang the test here
            assert_refused(r, str(path), kind)
    assert_refused(run_subprocess("vehicle", "check", tmp_path / "fifo", timeout=60), "FIFO")


# --- outputs all or nothing ----------------------------------------------------------------
@pytest.mark.parametrize("args, expect", [
    (("simulate", "-o", "a.npz", "--csv", "/proc/x.csv"), "--csv /proc/x.csv: cannot write here"),
    (("simulate", "-o", "a.npz", "--plot", "/proc/x.png"), "--plot /proc/x.png: cannot write here"),
    (("kinematics", "-o", "k.csv", "--plot", "/proc/x.png"), "--plot /proc/x.png"),
    (("sweep", "--param", "run.speed_kph=30,40", "--plot", "/proc/x.png"), "--plot /proc/x.png"),
    (("simulate", "--duration", "0.2500001", "-o", "sim.npz"), "expected a metrics window of at least 0.04 s"),
    (("report", "-o", "rep", "--sdf-tol", "-1"), "--sdf-tol: found '-1'"),
    (("report", "-o", "rep", "--workers", "0"), "--workers: found '0'"),
    (("simulate", "-o", "x.npz", "--csv", "x.npz"), "--csv x.npz: the same file as -o x.npz"),
    (("simulate", "-o", "sub", "--csv", "sub/x.csv"), "expected a file name ending in .npz"),
    (("design-matrix", "-o", "m.csv", "--sensitivities", "./m.csv"), "the same file as -o m.csv"),
    (("simulate", "-o", "dir.npz"), "is a folder"),
], ids=["csv", "plot", "kinematics", "sweep", "window", "report tol", "report workers", "twice",
        "suffix", "twice normalised", "folder"])
def test_outputs_all_or_nothing(tmp_path, args, expect, monkeypatch):
    (tmp_path / "dir.npz").mkdir()

    def no_run(*a, **k):  # refused before the work, not after it (main makes this an internal error, exit 70)
        raise AssertionError("a ride run was prepared before the outputs were checked")

    monkeypatch.setattr(ride, "prepare", no_run)
    assert_refused(run_main(*args, cwd=tmp_path), expect)
    assert files_in(tmp_path) == ["dir.npz"]


def test_read_only_output_is_not_replaced(tmp_path):
    ro = tmp_path / "ro.csv"
    ro.write_text("mine")
    ro.chmod(0o444)
    assert_refused(run_main("kinematics", "-o", ro, cwd=tmp_path), "is read-only")
    assert ro.read_text() == "mine" and files_in(tmp_path) == ["ro.csv"]


def test_a_late_failure_removes_every_staged_output(tmp_path, monkeypatch):
    """The run itself fails after the outputs were staged: none of them is left."""
    from ridesim.reports import ride_figures as ride_report

    def broken(*a, **k):
        raise ride.RunError("a late failure")

    monkeypatch.setattr(ride_report, "write_csv", broken)
    r = run_main("simulate", "--duration", "0.3", "-o", "a.npz", "--csv", "a.csv", "--plot", "p/a.png", cwd=tmp_path)
    assert r.returncode == 2 and r.stderr.splitlines()[-1] == "ridesim: error: a late failure"
    assert files_in(tmp_path) == []


# --- MuJoCo's own output --------------------------------------------------------------------
def test_mujoco_warnings_are_one_line_and_no_log_file(tmp_path, rigid_builtin):
    """A run that blows up: one error line naming the likely key, no flood, no MUJOCO_LOG.TXT (the
    car without its bushings: with them a 5 ms step is shrunk to one that runs)."""
    car = tmp_path.parent / f"{tmp_path.name}_rigid.toml"
    car.write_text(rigid_builtin.to_toml())
    r = run_subprocess("simulate", "--vehicle", str(car), "--timestep", "0.005", "-o", "x.npz", cwd=tmp_path)
    assert r.returncode == 2 and "Traceback" not in r.stderr
    errors = [ln for ln in r.stderr.splitlines() if ln.startswith("ridesim: error: ")]
    assert len(errors) == 1 and len(r.stderr.splitlines()) <= 2, r.stderr  # the 'simulating ...' line, the error
    assert re.search(r"diverged at t = .*MuJoCo: NaN, Inf or huge \w+ at DOF \d+, joint '\w+'; check "
                     r"(body|axles)\.", errors[0]), errors[0]
    assert files_in(tmp_path) == []  # neither x.npz nor MUJOCO_LOG.TXT


# --- study files ---------------------------------------------------------------------------
STUDY = '''
design = "grid"
outputs = ["rmsi_mean.vip"]
[run]
duration_s = 0.3
[[parameter]]
name = "run.speed_kph"
values = [30.0, 40.0]
'''


@pytest.mark.parametrize("old, new, expect", [
    ('design = "grid"', "design = 3", "design: found 3, expected one of grid"),
    ('design = "grid"', 'design = "list"\npoints = 5', "points: found 5, expected a list of rows"),
    ('design = "grid"', 'design = "lhs"\nsamples = 4\nseed = -1', "seed: found -1, expected an integer in 0..2^53"),
    ("duration_s = 0.3", 'duration_s = "long"', "duration_s: found 'long', expected a number"),
    ("values = [30.0, 40.0]", 'values = [30.0, "fast"]', "parameter[0].values: found 'fast'"),
    ('outputs = ["rmsi_mean.vip"]', "outputs = []", "outputs: found [], expected at least one output"),
    ("values = [30.0, 40.0]", "low = 30.0\nhigh = 40.0\nn = 100000000000000000", "an integer of magnitude"),
], ids=["design", "points", "seed", "string run", "string value", "no outputs", "huge n"])
def test_study_file_mistakes(tmp_path, old, new, expect):
    s = _write(tmp_path, "s.toml", _edit(STUDY, old, new))
    assert_refused(run_main("sweep", s, cwd=tmp_path), "s.toml", expect)
    assert files_in(tmp_path) == ["s.toml"]


def test_tampered_store_entry_is_run_again(tmp_path):
    s = _write(tmp_path, "s.toml", STUDY)
    r = run_main("sweep", s, "--executor", "serial", "--json", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    first = json.loads(r.stdout)
    entries = sorted((tmp_path / "s_results.store").glob("*.json"))
    assert len(entries) == 2
    doc = json.loads(entries[0].read_text())
    doc["outputs"] = {"rmsi_mean.vip": "not a number"}  # was a pyarrow traceback
    entries[0].write_text(json.dumps(doc))
    entries[1].write_text(json.dumps({"key": entries[1].stem, "status": "ok", "outputs": [1, 2]}))
    r = run_main("sweep", s, "--executor", "serial", "--json", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    again = json.loads(r.stdout)
    assert (again["reused"], again["ran"]) == (0, 2)
    assert [row["rmsi_mean.vip"] for row in again["rows"]] == [row["rmsi_mean.vip"] for row in first["rows"]]


# --- Ctrl-C ------------------------------------------------------------------------------
def _popen(args, cwd):
    env = dict(os.environ, MPLBACKEND="Agg")
    return subprocess.Popen([sys.executable, "-m", "ridesim", *map(str, args)], cwd=cwd, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True)


def _interrupt(proc, timeout=30, sig=signal.SIGINT):
    os.killpg(proc.pid, sig)
    try:
        return proc.communicate(timeout=timeout)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)


@pytest.mark.parametrize("sig, code", [(signal.SIGINT, 130), (signal.SIGTERM, 143)], ids=["ctrl-c", "kill"])
def test_ctrl_c_stops_simulate_mid_rollout(tmp_path, sig, code):
    """The signal lands in the rollout (500000 steps) and ends it at the next chunk: 130 or 143,
    one line, nothing written. (How fast is the benchmark's business, not a wall-clock assert.)"""
    proc = _popen(["simulate", "--duration", "100", "--timestep", "0.0002", "-o", "long.npz", "--csv", "a.csv"],
                  tmp_path)
    line = proc.stderr.readline()  # 'simulating ...': the model is being built; the rollout follows
    assert line.startswith("simulating"), line
    time.sleep(1.5)
    assert proc.poll() is None  # 500000 steps (~20 s): still rolling out
    _, err = _interrupt(proc, sig=sig)
    assert proc.returncode == code and err.splitlines()[-1].startswith("ridesim: interrupted"), err
    assert "Traceback" not in err and len(err.splitlines()) == 1
    assert files_in(tmp_path) == []


def test_ctrl_c_early_in_a_sweep_is_not_swallowed(tmp_path):
    """Ctrl-C as the sweep starts (the first run's imports and model build) ends it with 130.

    Sent once the command has said what it runs: earlier, in Python's own start-up (``import
    ridesim`` imports numpy before ``ridesim.cli.main`` installs its handler), Python prints a
    traceback and dies of SIGINT; a fixed half-second sleep hit that on a loaded machine."""
    proc = _popen(["sweep", "--param", "run.speed_kph=20:60:24", "--duration", "0.5", "--executor", "serial",
                   "--store", "st"], tmp_path)
    first = proc.stderr.readline()
    assert first.startswith("study 'sweep': "), first
    _, err = _interrupt(proc, timeout=60)
    assert proc.returncode == 130, err
    assert "Traceback" not in err
    for p in (tmp_path / "st").glob("*.json") if (tmp_path / "st").exists() else ():
        json.loads(p.read_text())  # the store holds only whole entries
    assert not (tmp_path / "sweep_results.csv").exists()


# --- chunked rollout: bitwise the same as one rollout call -------------------------------------
def test_chunked_rollout_is_bitwise_one_rollout(builtin):
    import mujoco
    from mujoco import rollout

    prep = ride.prepare(builtin, ride.RunSpec(duration_s=1.0))
    state, sd = rollout.rollout(prep.model, mujoco.MjData(prep.model), prep.initial_state[None], prep.control,
                                control_spec=prep.control_spec, nstep=prep.nstep)
    whole = ride.mark_stopped(prep, state[0], sd[0])
    for chunk in (ride.CHUNK_STEPS, 333, 7):
        assert np.array_equal(ride.execute(prep, chunk=chunk), whole)
    assert prep.nstep > ride.CHUNK_STEPS  # the default chunking does split this run


# --- bounds: every number of a vehicle file has one, enforced and documented -------------------
def _leaves(d, prefix=""):
    """(key path, container, key) of every number and list of numbers in a vehicle document."""
    items = d.items() if isinstance(d, dict) else enumerate(d)
    for k, v in items:
        path = (f"{prefix}.{k}" if prefix else k) if isinstance(d, dict) else f"{prefix}[{k}]"
        if isinstance(v, dict) or (isinstance(v, list) and v and all(isinstance(x, dict) for x in v)):
            yield from _leaves(v, path)
        elif isinstance(v, (int, float)) and not isinstance(v, bool):
            yield path, d, k
        elif isinstance(v, list) and v and all(isinstance(x, (int, float)) for x in v):
            yield path, d, k


def test_every_number_has_a_bound_that_is_enforced(builtin):
    """Every number of the built-in car's file, pushed past its bound (its field's, where it
    has one, else the reader's own, never beyond 1e9), is refused naming its key path."""
    import tomli_w

    from ridesim.vehicle import reference

    doc = builtin.to_dict()
    leaves = list(_leaves(doc))
    assert len(leaves) > 60
    tabled = 0
    for path, node, key in leaves:
        b = reference.bound(path)
        bad = [1e12, -1e12]
        if b is not None:
            tabled += 1
            value = np.ravel(node[key])
            assert b.lo <= value.min() and value.max() <= b.hi, path  # the built-in car is inside
            bad += [b.hi + abs(b.hi) + 1.0, b.lo - abs(b.lo) - 1.0]
        good = node[key]
        for x in bad:  # the one number changed in place (not a copy of the whole document each time), then put back
            node[key] = [x] + good[1:] if isinstance(good, list) else x
            where = path.split(".tir.")[0] + ".tir: " if ".tir." in path else f"{path}: found"  # .tir keys: [SECTION] KEY
            try:
                with pytest.raises(UserError, match=re.escape(f"bad.toml: {where}")):
                    vehicle.parse(tomli_w.dumps(doc), "bad.toml")
            finally:
                node[key] = good
    assert tabled > 50


def test_docs_state_the_bounds():
    from pathlib import Path

    from ridesim.vehicle import bounds, reference

    readme = (Path(__file__).parents[1] / "docs" / "bad-input.md").read_text()
    assert reference.bounds_markdown() in readme
    lo, hi = bounds.RUN["timestep_s"]
    assert f"timestep {lo:g}..{hi:g} s" in readme and f"at most {bounds.MAX_RUN_STEPS} steps" in readme
