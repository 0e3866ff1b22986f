"""[C] Ride runs, checked against independent truths.

- quarter car (one corner of the generated car under its share of the body, on a vertical
  slide) against the linear two-degree-of-freedom model derived here from the [A]
  kinematics and the vehicle file: natural frequencies and the response to a haversine bump
  (scipy.signal.lsim);
- determinism (two `ridesim simulate` processes, bitwise), divergence stops with RunError
  naming the time and cause, and the CLI then writes nothing;
- RMSI means recomputed from the saved run with an Eq. 10 implementation written here;
- the `simulate --json` contract, zero acceleration at rest (gravity removed);
- plausibility over the bar cleat: magnitudes, positive tyre loads, impact timing.
"""
from __future__ import annotations

import copy
import dataclasses
import json
import re
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import mujoco
import numpy as np
import pytest
import scipy.signal

from ridesim.ride import run as ride
from ridesim import roads
from ridesim.model import builder, quarter_car, statics

G = 9.81
POSITIONS = ("driver", "floor", "steering", "vip", "passenger")
CORNERS = ("fl", "fr", "rl", "rr")


# --- 8. quarter car against the linear 2-DOF model --------------------------------------
@dataclasses.dataclass
class TwoDof:
    """M q'' + C q' + K q = B (k_t z_r + c_t z_r') in q = (body heave z, stroke s), m."""

    M: np.ndarray
    K: np.ndarray
    C: np.ndarray
    B: np.ndarray
    q_eq: np.ndarray
    k_t: float
    c_t: float
    wheel_rate: float  # K_ss less the tyre's part, N/m
    spring_mr2: float  # spring rate x motion ratio^2, N/m (classical wheel rate, for reference)


def two_dof_model(veh, info: quarter_car.QuarterCarInfo, rod: dict | None) -> TwoDof:
    """The corner's linear 2-DOF model, derived without MuJoCo.

    Kinematics: the [A] Newton-Raphson solver gives the carrier pose at each stroke s, hence
    the positions of the part CoMs, the spring length and the tyre contact point (a carrier
    point, radius below the wheel centre). Masses: the vehicle file (carrier, wheel, lower
    arm, inertias); the quarter car's body share; the builder's split of the front carrier
    into strut rod and carrier (``rod``: mass, CoM offset and inertia of the rod body).
    M from the kinetic energy with every part moving with the body plus its velocity per
    unit stroke (the free wheel spin removed); K = Hessian of the potential energy
    (gravity, preloaded spring, tyre spring with its free-radius offset) at the equilibrium
    found here (so the spring's geometric stiffness from the motion-ratio gradient is in);
    C from the strut damper (times motion ratio^2) and the tyre damper.
    """
    axle = veh.axle(info.axle)
    lk = axle.corner().linkage
    hp = {k: np.asarray(x, float) for k, x in axle.hardpoints.items()}
    masses = axle.masses
    mcpherson = axle.template.name == "mcpherson"
    contact_local = np.array([0.0, 0.0, -axle.design_radius_mm])  # zero static toe and camber
    if mcpherson:
        a, b = hp["lower_arm_front"], hp["lower_arm_rear"]
        hinge = (b - a) / np.linalg.norm(b - a)
        foot = a + hinge * np.dot(hp["lower_ball_joint"] - a, hinge)
        spring_body, spring_carrier = hp["strut_top"], hp["strut_lower"]
    else:
        spring_body, spring_carrier = hp["spring_upper"], hp["spring_lower"]

    def geometry(s_m: float):
        poses = lk.solve(np.array([s_m * 1e3]))
        point = lambda x: poses.point(x - lk.p0)[0]  # carrier point at this stroke, mm
        out = {"wc": poses.p[0], "contact": poses.p[0] + poses.R[0] @ contact_local,
               "spring_len": np.linalg.norm(spring_body - point(spring_carrier))}
        if mcpherson:
            out["arm_com"] = 0.5 * (foot + point(hp["lower_ball_joint"]))
            out["rod_com"] = hp["strut_top"] + poses.R[0] @ rod["ipos_mm"]
        return {k: np.asarray(val) * 1e-3 for k, val in out.items()}, poses

    parts = [("wc", masses.carrier_kg * ((1 - builder.STRUT_ROD_FRACTION) if mcpherson else 1.0)),
             ("wc", masses.wheel_kg)]
    if mcpherson:
        parts += [("arm_com", masses.arms["lower_arm"].kg), ("rod_com", rod["mass"])]
    m_total = info.sprung_kg + sum(m for _, m in parts)
    k_s, c_s = axle.spring.rate_n_per_mm * 1e3, axle.spring.damping_ns_per_m
    k_t, c_t = axle.tyre.stiffness_n_per_mm * 1e3, axle.tyre.damping_ns_per_m
    delta = (axle.tyre.free_radius_mm - axle.design_radius_mm) * 1e-3  # tyre free at this much overlap
    length0 = geometry(0.0)[0]["spring_len"]

    def potential(q):
        z, s = q
        p, _ = geometry(s)
        e = G * info.sprung_kg * z + sum(G * m * (z + p[key][2]) for key, m in parts)
        e += 0.5 * k_s * (length0 - p["spring_len"] + info.preload_n / k_s) ** 2
        overlap = -(info.chassis_z_m + z + p["contact"][2]) + delta  # road at 0
        return e + 0.5 * k_t * max(overlap, 0.0) ** 2

    def grad_hess(q, h=2e-4):
        g = np.zeros(2)
        hess = np.zeros((2, 2))
        e = np.eye(2) * h
        for i in range(2):
            g[i] = (potential(q + e[i]) - potential(q - e[i])) / (2 * h)
            for j in range(2):
                hess[i, j] = (potential(q + e[i] + e[j]) - potential(q + e[i] - e[j])
                              - potential(q - e[i] + e[j]) + potential(q - e[i] - e[j])) / (4 * h * h)
        return g, hess

    q = np.array([delta - m_total * G / k_t, 0.0])
    for _ in range(20):  # Newton on dV/dq = 0
        g, hess = grad_hess(q)
        step = np.linalg.solve(hess, g)
        q = q - step
        if np.abs(step).max() < 1e-10:
            break
    _, K = grad_hess(q)
    # velocities per unit stroke at the equilibrium
    hs = 1e-4
    (pp, _), (pm, _) = geometry(q[1] + hs), geometry(q[1] - hs)
    vel = {k: (pp[k] - pm[k]) / (2 * hs) for k in pp}
    p_eq, poses = geometry(q[1])
    omega = lk.tangent(poses)[0, 3:] * 1e3  # carrier angular velocity per m of stroke
    rot = poses.R[0]
    m_zs = sum(m * vel[key][2] for key, m in parts)
    m_ss = sum(m * vel[key] @ vel[key] for key, m in parts)
    m_ss += omega @ rot @ np.diag(masses.carrier_inertia_kgm2) @ rot.T @ omega
    i_w = rot @ np.diag(masses.wheel_inertia_kgm2) @ rot.T
    spin = rot @ axle.corner().spin_axis0
    m_ss += omega @ i_w @ omega - (spin @ i_w @ omega) ** 2 / (spin @ i_w @ spin)  # the wheel spins freely
    if mcpherson:
        m_ss += omega @ rot @ np.diag(rod["inertia"]) @ rot.T @ omega  # rod turns with the carrier
        r = 2 * (p_eq["arm_com"] - foot * 1e-3)  # ball joint from the hinge axis; hinge rate from its velocity
        theta_rate = np.cross(hinge, r) @ (2 * vel["arm_com"]) / (r @ r)
        m_ss += theta_rate**2 * hinge @ np.diag(masses.arms["lower_arm"].inertia_kgm2) @ hinge
    M = np.array([[m_total, m_zs], [m_zs, m_ss]])
    vc, mr = vel["contact"][2], -vel["spring_len"]
    C = c_s * mr**2 * np.array([[0.0, 0.0], [0.0, 1.0]]) + c_t * np.array([[1.0, vc], [vc, vc * vc]])
    return TwoDof(M, K, C, np.array([1.0, vc]), q, k_t, c_t, K[1, 1] - k_t * vc * vc, k_s * mr**2)


def _state_matrices(lin: TwoDof):
    minv = np.linalg.inv(lin.M)
    a = np.block([[np.zeros((2, 2)), np.eye(2)], [-minv @ lin.K, -minv @ lin.C]])
    b = np.concatenate([np.zeros(2), minv @ lin.B])[:, None]
    return a, b


def _natural_hz(eigenvalues: np.ndarray) -> np.ndarray:
    """|lambda| / 2 pi of the oscillatory pairs below 50 Hz, ascending."""
    lam = eigenvalues[(eigenvalues.imag > 1.0) & (np.abs(eigenvalues) < 2 * np.pi * 50)]
    return np.sort(np.abs(lam)) / (2 * np.pi)


@pytest.fixture(scope="module", params=["fr", "rr"])
def quarter(request, rigid_builtin):
    return settled_quarter_car(rigid_builtin, request.param)  # the 2-DOF truth has rigid joints


def settled_quarter_car(builtin, c: str) -> dict:
    """Quarter car of a McPherson (fr) or five-link (rr) corner, settled on a flat road."""
    spec, info = quarter_car.build_quarter_car(builtin, c)
    model = spec.compile()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    statics.settle(model, data, 3.0)
    rod = None
    if info.axle == "front":
        i = model.body(f"strut_rod_{c}").id
        rod = {"mass": model.body_mass[i], "ipos_mm": model.body_ipos[i] * 1e3, "inertia": model.body_inertia[i]}
        assert abs(rod["mass"] + model.body_mass[model.body(f"carrier_{c}").id]
                   - builtin.axle("front").masses.carrier_kg) < 1e-9
    return {"corner": c, "model": model, "data": data, "info": info, "lin": two_dof_model(builtin, info, rod)}


def _mujoco_natural_hz(model, data, timestep: float) -> np.ndarray:
    m = copy.copy(model)
    m.opt.timestep = timestep
    n = 2 * m.nv + m.na
    a = np.zeros((n, n))
    mujoco.mjd_transitionFD(m, data, 1e-7, True, a, None, None, None)
    return _natural_hz(np.log(np.linalg.eigvals(a).astype(complex)) / timestep)


def test_quarter_car_static_state_matches_the_2dof_equilibrium(quarter, rigid_builtin):
    builtin = rigid_builtin
    data, info, lin = quarter["data"], quarter["info"], quarter["lin"]
    c = quarter["corner"]
    heave = data.sensor("heave").data[0]
    stroke = data.sensor(f"wheel_pos_{c}").data[2] - builtin.axle(info.axle).hardpoints["wheel_centre"][2] * 1e-3
    assert abs(heave - lin.q_eq[0]) < 1e-4 and abs(stroke - lin.q_eq[1]) < 1e-4, (heave, stroke, lin.q_eq)
    assert abs(data.sensor(f"tyre_load_{c}").data[0] / (lin.M[0, 0] * G) - 1.0) < 1e-3  # it carries all


def test_quarter_car_natural_frequencies(quarter):
    """mjd_transitionFD eigenvalues of the quarter car against the 2-DOF eigenvalues: within
    2 % at the run timestep (0.5 ms; the semi-implicit Euler step shifts the heavily damped
    wheel hop by ~1 %) and within 0.2 % at 25 us (the model itself is the 2-DOF model)."""
    a, _ = _state_matrices(quarter["lin"])
    want = _natural_hz(np.linalg.eigvals(a))
    assert len(want) == 2 and 0.8 < want[0] < 2.5 and 8.0 < want[1] < 20.0, want  # body, wheel hop
    model, data = quarter["model"], quarter["data"]
    at_run_step = _mujoco_natural_hz(model, data, model.opt.timestep)
    fine = _mujoco_natural_hz(model, data, 2.5e-5)
    assert len(at_run_step) == 2 and len(fine) == 2, (at_run_step, fine)
    np.testing.assert_allclose(at_run_step, want, rtol=0.02)
    np.testing.assert_allclose(fine, want, rtol=0.002)


def test_quarter_car_haversine_bump_response(quarter):
    """A 5 mm x 1 m haversine at 40 km/h (point follower): heave and stroke histories from
    MuJoCo (the run's 0.5 ms step) against lsim of the 2-DOF model, within 5 % RMS."""
    (heave, stroke), y = bump_response(quarter)

    def rel_rms(got, want):
        return float(np.sqrt(np.mean((got - want) ** 2) / np.mean(want**2)))

    assert np.abs(y[:, 0]).max() > 1e-3 and np.abs(y[:, 1]).max() > 1e-3  # a real response, > 1 mm
    assert rel_rms(heave, y[:, 0]) < 0.05, rel_rms(heave, y[:, 0])
    assert rel_rms(stroke, y[:, 1]) < 0.05, rel_rms(stroke, y[:, 1])


def bump_response(quarter):
    """(MuJoCo heave and stroke from the settled state, lsim states (z, s, z', s')) over 1.5 s."""
    model, data, lin, c = quarter["model"], copy.copy(quarter["data"]), quarter["lin"], quarter["corner"]
    dt = model.opt.timestep
    n = int(round(1.5 / dt))
    t = np.arange(n) * dt
    rise, length, start, speed = 0.005, 1.0, 0.5, 40.0 / 3.6
    x = speed * t - start
    inside = (x > 0) & (x < length)
    z_r = np.where(inside, rise * np.sin(np.pi * x / length) ** 2, 0.0)
    z_r_rate = np.where(inside, rise * np.pi / length * np.sin(2 * np.pi * x / length) * speed, 0.0)
    act = model.actuator(f"tyre_{c}").id
    wc0 = data.sensor(f"wheel_pos_{c}").data[2]
    z0 = data.sensor("heave").data[0]
    heave, stroke = np.empty(n), np.empty(n)
    for i in range(n):
        data.ctrl[act] = z_r[i] + lin.c_t / lin.k_t * z_r_rate[i]
        mujoco.mj_step(model, data)
        heave[i] = data.sensor("heave").data[0] - z0
        stroke[i] = data.sensor(f"wheel_pos_{c}").data[2] - wc0
    a, b = _state_matrices(lin)
    u = lin.k_t * z_r + lin.c_t * z_r_rate  # held over each step, as MuJoCo holds ctrl
    _, y, _ = scipy.signal.lsim((a, b, np.eye(4), np.zeros((4, 1))), u, t, interp=False)
    y = np.vstack([y[1:], y[-1:]])  # MuJoCo's sample i is the state after step i (t + dt)
    return (heave, stroke), y


def test_quarter_car_wheel_rate_is_spring_rate_times_motion_ratio_squared(quarter, builtin):
    """The 2-DOF model's wheel rate (from its potential) against the textbook k mr^2 plus the
    preloaded spring's geometric stiffness F0 dmr/ds, both from the [A] motion-ratio curve
    (front: +2.6 N/mm, 10 % of k mr^2, left out it would move the body mode by 5 %)."""
    lin, info = quarter["lin"], quarter["info"]
    axle = builtin.axle(info.axle)
    s_mm = lin.q_eq[1] * 1e3 + np.array([-2.0, 0.0, 2.0])
    mr = axle.corner().curves(s_mm)["motion_ratio"]
    k = axle.spring.rate_n_per_mm * 1e3
    force = info.preload_n + k * mr[1] * lin.q_eq[1]  # spring force at the equilibrium
    textbook = k * mr[1] ** 2 + force * (mr[2] - mr[0]) / 4e-3
    assert abs(lin.spring_mr2 / (k * mr[1] ** 2) - 1.0) < 1e-3
    assert abs(lin.wheel_rate / textbook - 1.0) < 0.02, (lin.wheel_rate, textbook, k * mr[1] ** 2)


# --- the saved runs from the CLI --------------------------------------------------------
FLAT_ROAD = "step:height_mm=1,position_m=500"  # the step is 500 m away: a flat road for 3 s


@pytest.fixture(scope="module")
def cli_runs(cli, tmp_path_factory, rigid_builtin):
    """`ridesim simulate --json` twice with the defaults, once on a flat road, once with an
    absurd timestep (on the car with rigid joints: one with bushings runs no coarser than
    bushing_step.largest_scalable_step); two at a time, each in a fresh process and folder."""
    from ridesim.vehicle import reader as vehicle

    rigid = tmp_path_factory.mktemp("rigid") / "rigid.toml"
    for path, text in vehicle.export_files(rigid_builtin, rigid):
        path.write_text(text)
    jobs = {"a": [], "b": [], "flat": ["--road", FLAT_ROAD], "diverge": ["--vehicle", rigid, "--timestep", "0.005"]}
    dirs = {k: tmp_path_factory.mktemp(f"run_{k}") for k in jobs}

    def go(k):
        return cli("simulate", "--json", "-o", dirs[k] / "run.npz", *jobs[k], cwd=dirs[k], timeout=300)

    with ThreadPoolExecutor(max_workers=2) as pool:
        results = dict(zip(jobs, pool.map(go, jobs)))
    return {k: (results[k], dirs[k]) for k in jobs}


def _payload(r) -> dict:
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    assert len(lines) == 1, r.stdout  # exactly one JSON object on stdout, nothing else
    obj = json.loads(lines[0])
    assert isinstance(obj, dict)
    return obj


# --- 9. determinism and divergence ------------------------------------------------------
def test_two_identical_runs_are_bitwise_identical(cli_runs):
    (ra, da), (rb, db) = cli_runs["a"], cli_runs["b"]
    pa, pb = _payload(ra), _payload(rb)
    assert pa["rmsi_mean"] == pb["rmsi_mean"]
    with np.load(da / "run.npz") as a, np.load(db / "run.npz") as b:
        assert sorted(a.files) == sorted(b.files) and len(a.files) > 10
        for k in a.files:
            assert a[k].dtype == b[k].dtype and np.array_equal(a[k], b[k]), k


def test_in_process_runs_repeat_bitwise(default_run, builtin):
    prep, sd, _ = default_run
    assert np.array_equal(ride.execute(prep), sd)


def _diverged_time(message: str) -> float:
    m = re.search(r"t = ([0-9.]+) s", message)
    assert m, message
    return float(m.group(1))


def test_absurd_timestep_raises_run_error(rigid_builtin, tmp_path, monkeypatch):
    """(Rigid joints: a car with bushings runs no coarser than bushing_step.largest_scalable_step.)"""
    monkeypatch.chdir(tmp_path)  # MuJoCo writes MUJOCO_LOG.TXT into the working folder
    with pytest.raises(ride.RunError) as err:
        ride.simulate(rigid_builtin, ride.RunSpec(timestep_s=0.005, duration_s=1.0))
    msg = str(err.value)
    assert 0.0 < _diverged_time(msg) < 1.0
    assert "closure" in msg or "non-finite" in msg, msg


def test_nan_in_the_state_raises_run_error_at_its_time(builtin, tmp_path, monkeypatch):
    """MuJoCo resets a NaN state and rollout then repeats the last state: without a check
    that record is finite and looks like a car at rest. It must be an error instead."""
    monkeypatch.chdir(tmp_path)
    prep = ride.prepare(builtin, ride.RunSpec(duration_s=0.5))
    state = prep.initial_state.copy()
    state[1 + prep.model.nq + 2] = np.nan  # chassis vertical velocity (state: time, qpos, qvel, ...)
    bad = dataclasses.replace(prep, initial_state=state)
    with pytest.raises(ride.RunError) as err:
        ride.postprocess(bad, ride.execute(bad), builtin)
    assert "non-finite" in str(err.value)
    assert _diverged_time(str(err.value)) <= 3 * prep.spec.timestep_s
    # and a healthy prepared run on the same model is still fine
    ride.postprocess(prep, ride.execute(prep), builtin)


def test_cli_diverged_run_writes_nothing(cli_runs):
    r, folder = cli_runs["diverge"]
    assert r.returncode == 2, (r.returncode, r.stderr[-2000:])
    assert r.stdout == ""
    errors = [l for l in r.stderr.splitlines() if l.startswith("ridesim: error: ")]
    assert len(errors) == 1 and "diverged at t = " in errors[0], r.stderr
    assert "Traceback" not in r.stderr
    # MUJOCO_LOG.TXT is MuJoCo's own warning log, not an output of ridesim
    left = sorted(p.name for p in folder.iterdir() if p.name != "MUJOCO_LOG.TXT")
    assert left == [], left


# --- 10. RMSI recomputed from the saved run ---------------------------------------------
def rmsi_mean_from_scratch(t: np.ndarray, a: np.ndarray, window, dT: float = 0.04) -> float:
    """Eq. 10: RMSI(t) = sqrt(1/dT * integral over [t - dT/2, t + dT/2] of a^2), trapezoid rule;
    near the record's ends over the part inside it (divided by that part's length); then the
    mean over the samples in the window."""
    dt = t[1] - t[0]
    half = int(round(0.5 * dT / dt))
    assert abs(half * dt - 0.5 * dT) < 1e-9 * dT
    a2 = a * a
    out = np.empty(len(t))
    for i in range(len(t)):
        lo, hi = max(i - half, 0), min(i + half, len(t) - 1)
        seg = a2[lo: hi + 1]
        out[i] = np.sqrt((np.sum(seg) - 0.5 * (seg[0] + seg[-1])) / (hi - lo))  # (trapezoid * dt) / ((hi-lo) dt)
    inside = (t >= window[0] - 1e-12) & (t <= window[1] + 1e-12)
    return float(np.mean(out[inside]))


def test_rmsi_means_recomputed_from_the_saved_run(cli_runs):
    r, folder = cli_runs["a"]
    obj = _payload(r)
    with np.load(folder / "run.npz") as run:
        t, window = run["t"], run["window"]
        for p in POSITIONS:
            mine = rmsi_mean_from_scratch(t, run[f"acc_{p}"][:, 2], window)
            assert abs(mine / obj["rmsi_mean"][p] - 1.0) < 0.005, (p, mine, obj["rmsi_mean"][p])


# --- 11. the JSON contract and the saved run; rest ---------------------------------------
def test_simulate_json_and_saved_run_contract(cli_runs, builtin):
    r, folder = cli_runs["a"]
    obj = _payload(r)
    assert {"road", "speed_kph", "rmsi_mean", "units", "time_history"} <= set(obj)
    assert obj["road"] == "bar" and obj["speed_kph"] == 40.0 and obj["units"] == "m/s^2"
    assert sorted(obj["rmsi_mean"]) == sorted(POSITIONS)
    assert all(isinstance(v, float) and np.isfinite(v) for v in obj["rmsi_mean"].values())
    path = Path(obj["time_history"])
    path = path if path.is_absolute() else folder / path
    assert path.resolve() == (folder / "run.npz").resolve() and path.exists()
    with np.load(path) as run:
        t = run["t"]
        step = builder.timestep(builtin)  # the model's own: 0.8 ms with the built-in rigid rings
        assert t.ndim == 1 and np.allclose(np.diff(t), step) and abs(t[-1] - 3.0) < 1e-9
        for p in POSITIONS:
            assert run[f"acc_{p}"].shape == (len(t), 3), p
        w = run["window"]
        assert w.shape == (2,) and 0.0 < w[0] < w[1] <= t[-1]
    assert sorted(f.name for f in folder.iterdir()) == ["run.npz"]  # no temp files left


def test_accelerations_are_zero_at_rest(cli_runs):
    """Flat road: the car rolls at constant speed from its settled state, so every position's
    acceleration is ~0: the start is a true equilibrium (no start-up transient) and the
    saved accelerations carry no gravity or chassis-frame offset."""
    r, folder = cli_runs["flat"]
    obj = _payload(r)
    assert all(v < 1e-3 for v in obj["rmsi_mean"].values()), obj["rmsi_mean"]
    with np.load(folder / "run.npz") as run:
        for p in POSITIONS:
            assert np.abs(run[f"acc_{p}"]).max() < 0.02, (p, np.abs(run[f"acc_{p}"]).max(axis=0))


# --- 12. physical plausibility over the cleat -------------------------------------------
def test_cleat_run_is_physically_plausible(default_run, builtin):
    prep, _, res = default_run
    rmsi = res.rmsi_means()
    assert all(0.02 < v < 2.0 for v in rmsi.values()), rmsi
    # against a second model of the same test: the linearised car on the envelope tyre (within 2 % of
    # its nonlinear run, test_linear.py). The ring's tyre shapes the input the body gets, the body
    # passes it on: every seat's z RMSI is the envelope car's times one factor (measured 0.786-0.820,
    # mean 0.803, on MuJoCo 4.2), below 1 (the .tir's elliptical cams envelope the bar into a lower input
    # than the circular ones, only partly given back by the ring's own dynamics; README, rigid ring against
    # envelope). The powertrain on its mounts (modes 7-16 Hz, where the two inputs differ most) passes
    # that band to the front and rear positions differently: -2.1 % floor to +2.1 % passenger about the
    # mean (+-1.2 % with the powertrain rigid in the body, 2.7 % on mounts of half the rates)
    from ridesim.linear import model as linear

    lin, _ = linear.simulate(builtin, dataclasses.replace(prep.spec, tyre="envelope", timestep_s=None))
    ratio = {p: rmsi[p] / v for p, v in lin.rmsi_means().items()}
    mean = float(np.mean(list(ratio.values())))
    assert 0.75 < mean < 0.90, ratio
    assert all(abs(r / mean - 1) < 0.03 for r in ratio.values()), ratio
    for c in CORNERS:
        assert res.tyre_load_n[c].min() > 0.0, (c, res.tyre_load_n[c].min())  # never airborne
    # impact timing: the front contact centre reaches the cleat's middle at (position + length/2)/v,
    # the rear one wheelbase later
    bar = roads.road_from_spec(prep.spec.road)
    v = prep.spec.speed_mps
    wheelbase = (builtin.axle("rear").hardpoints["tyre_contact"][0]
                 - builtin.axle("front").hardpoints["tyre_contact"][0]) * 1e-3
    t_front = (bar.position + 0.5 * bar.length) / v
    for c in ("fl", "fr"):
        assert abs(res.t[np.argmax(res.tyre_load_n[c])] - t_front) < 0.010, c
    for c in ("rl", "rr"):
        assert abs(res.t[np.argmax(res.tyre_load_n[c])] - (t_front + wheelbase / v)) < 0.010, c
    # and the cleat is what they feel: well above the static loads
    for c in CORNERS:
        assert res.tyre_load_n[c].max() > 1.2 * res.tyre_load_n[c][0], c


def test_the_speed_servo_holds_the_fastest_run_it_accepts(builtin):
    """At the 250 km/h RunSpec allows, the run starts at its set point: the servo is not clamped
    (a clamped set point brakes the car with ~20 kN per m/s short of it)."""
    top = ride.RUN_BOUNDS["speed_kph"][1]
    prep = ride.prepare(builtin, ride.RunSpec(speed_kph=top, duration_s=0.3, settle_s=0.0))
    data = mujoco.MjData(prep.model)
    mujoco.mj_setState(prep.model, data, prep.initial_state, mujoco.mjtState.mjSTATE_FULLPHYSICS)
    ride.apply_control(prep, data, 0)
    mujoco.mj_forward(prep.model, data)
    speed = prep.model.actuator("speed").id
    assert prep.model.actuator_ctrlrange[speed, 1] >= top / 3.6
    assert abs(data.actuator_force[speed]) < 50.0, data.actuator_force[speed]
    # so the linearised car at 250 km/h has the body bounce of every other speed (clamped: +11 %)
    from ridesim.linear import model as linear

    heave = {kph: next(m.hz for m in linear.modes(linear.prepare(builtin, ride.RunSpec(speed_kph=kph, tyre="envelope")))
                       if m.name == "heave") for kph in (40.0, top)}
    assert abs(heave[top] / heave[40.0] - 1.0) < 0.01, heave


def test_a_run_with_the_models_own_step_is_checked_at_every_step_a_model_can_have():
    """timestep_s None is 0.5 ms or 0.8 ms (rigid rings): a window that only the finer step
    leaves is refused when the spec is made, not by every row of a study at prepare."""
    ride.RunSpec(duration_s=0.29, timestep_s=0.0005)  # 580 steps: 0.04 s after the settle
    with pytest.raises(ride.RunError, match="at a 0.8 ms step"):
        ride.RunSpec(duration_s=0.29)  # 362 steps of 0.8 ms: 0.0396 s
    ride.RunSpec(duration_s=0.2905)
