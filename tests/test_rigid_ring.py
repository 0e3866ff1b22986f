"""[F] The rigid-ring tyre: .tir reading, the compiled rig against the .tir and against physics,
the car with the ring, and bad property files."""
from __future__ import annotations

import json
from importlib import resources
from pathlib import Path

import mujoco
import numpy as np
import pytest
from scipy.integrate import trapezoid

from images import assert_drawn_png
from ridesim.ride import run as ride, tyre_rig
from ridesim.model import statics
from ridesim.tyres import ring_mjcf as ring, tir
from ridesim.vehicle import reader as vehicle

DATA = Path(str(resources.files("ridesim").joinpath("data")))
PUBLISHED = DATA / "mf_swift_205_60R15.tir"


def _with_tyre_file(builtin, path: Path, axle: str = "front") -> vehicle.Vehicle:
    """The built-in car with one axle's tyre read from another .tir file (absolute path)."""
    text = builtin.source.replace(f'property_file = "paper_sedan_{axle}.tir"', f'property_file = "{path}"')
    return vehicle.parse(text, "<test>", DATA)


# --- the .tir reader -------------------------------------------------------------------
def test_published_file_values_and_derived_elements():
    f = tir.read(PUBLISHED)
    u = f.used()
    assert u["STRUCTURAL"]["FREQ_LONG"] == 76.63 and u["INERTIA"]["BELT_MASS"] == 7.698
    assert "[INERTIA] IYY" in f.unused and "[LONGITUDINAL_COEFFICIENTS] PCX1" in f.unused
    from ridesim.tyres.ring_parameters import RingTyre

    r = RingTyre(u)
    # tyre_data.md arithmetic: c_b ~ 1.78e6 N/m, c_theta ~ 8.85e4 N m/rad, c_vr ~ 2.4e5 N/m
    assert r.c_belt == pytest.approx(7.698 * (2 * np.pi * 76.63) ** 2) and 1.77e6 < r.c_belt < 1.79e6
    assert r.c_windup == pytest.approx(8.85e4, rel=0.01)
    assert 1 / (1 / r.c_residual(3500.0) + 1 / r.c_belt) == pytest.approx(209651.0, rel=1e-12)
    assert r.slip_stiffness(4000.0) == pytest.approx(4000 * 21.69)  # dfz = 0
    assert r.slip_stiffness(3500.0) == pytest.approx(7.4e4, rel=0.02)  # tyre_data.md's figure
    # Kx = Fz (PKX1 + PKX2 dfz) exp(PKX3 dfz), dfz = (Fz - FNOMIN) / FNOMIN, from the file's own numbers
    lx, fz0 = u["LONGITUDINAL_COEFFICIENTS"], u["VERTICAL"]["FNOMIN"]
    for fz in (2000.0, 3500.0, 6000.0):
        dfz = (fz - fz0) / fz0
        kx = fz * (lx["PKX1"] + lx["PKX2"] * dfz) * np.exp(lx["PKX3"] * dfz)
        assert r.slip_stiffness(fz) == pytest.approx(kx, rel=1e-12), fz


def test_rim_fixed_belt_modes_match_the_tir(builtin):
    """The compiled rig's belt modes, rim fixed and off the road: FREQ_LONG and FREQ_WINDUP within 1 %."""
    for v, axle in ((_with_tyre_file(builtin, PUBLISHED), "front"), (builtin, "front"), (builtin, "rear")):
        rig = tyre_rig.build(v, axle)
        modes = {m["name"]: m for m in tyre_rig.modes_table(rig)}
        assert modes["longitudinal"]["model_hz"] == pytest.approx(rig.ring.freq_long, rel=0.01)
        assert modes["windup"]["model_hz"] == pytest.approx(rig.ring.freq_windup, rel=0.01)
        assert modes["longitudinal"]["damping_ratio"] == pytest.approx(
            rig.ring.tir["STRUCTURAL"]["DAMP_LONG"], rel=0.02)
        # in contact: the vertical belt mode gains the residual stiffness, sqrt((c_b + c_vr) / m_b)
        wn = np.sqrt((rig.ring.c_belt + rig.ring.c_residual(rig.fz_static)) / rig.ring.belt_mass) / (2 * np.pi)
        assert modes["vertical (in contact)"]["model_hz"] == pytest.approx(wn, rel=0.01)


def test_static_vertical_stiffness_of_the_rig(builtin):
    for v in (builtin, _with_tyre_file(builtin, PUBLISHED)):
        rig = tyre_rig.build(v, "front")
        assert tyre_rig.vertical_stiffness(rig) == pytest.approx(rig.ring.c_z, rel=0.01)


def test_slow_roll_over_a_smooth_bump_gives_the_geometric_force(builtin):
    """5 km/h over a 20 mm x 1 m haversine: F_x = -F_z tan(beta) within 5 % of its peak; the
    bump takes back what it gives (the impulse is near zero)."""
    r = tyre_rig.run(builtin, "front", "haversine:height_mm=20,length_mm=1000", 5.0)
    geometric = -r.fz * r.slope
    peak = np.abs(geometric).max()
    assert peak > 100.0  # a real test: some 0.4 kN at 4 kN load and ~5 deg
    assert np.abs(r.fx - geometric).max() < 0.05 * peak
    assert abs(trapezoid(r.fx, r.t)) < 0.02 * trapezoid(np.abs(r.fx), r.t)


def _event(r):
    """(F_z change, F_x change, effective height, slope, t) while the tyre is on the obstacle
    (event_summary's window: from the first non-zero effective height to 10 ms after the last)."""
    on = np.flatnonzero(np.abs(r.height) > 1e-6)
    base = slice(on[0] - 40, on[0] - 5)
    ev = slice(on[0], on[-1] + 1 + int(0.01 / (r.t[1] - r.t[0])))
    return (r.fz[ev] - r.fz[base].mean(), r.fx[ev] - r.fx[base].mean(), r.height[ev], r.slope[ev], r.t[ev])


def test_cleat_on_the_rig_rings_at_the_tyre_modes(builtin):
    """10 x 10 mm cleat at 40 km/h: F_z rings at the in-contact vertical belt mode; dF_x is of the
    order of dF_z (drum measurements in the literature); the wheel spins back to v / r_e.

    The load change peaks at c_z times the cam's peak effective height: quasi-statically (2 km/h)
    within 5 % (measured 3.4 % below; the axle pressed down by that height gives c_z times it to
    1e-6, test_static_vertical_stiffness_of_the_rig, so the gap is in how the rolling ring takes
    the effective height up, not in its stiffness), at 40 km/h within 10 % (measured 5 % above:
    the belt's dynamics). F_x is positive forward (docs/conventions.md): the effective plane rising ahead
    of the tyre (slope > 0) retards it first, the falling side then pushes it."""
    rig = tyre_rig.build(builtin, "front")
    modes = {m["name"]: m for m in tyre_rig.modes_table(rig)}
    r = tyre_rig.run(builtin, "front", "bar", 40.0)
    s = tyre_rig.event_summary(r)
    assert s["fz_ringing_hz"] == pytest.approx(modes["vertical (in contact)"]["model_hz"], rel=0.03)
    assert 700.0 < s["dfz_max_n"] < 1600.0  # tyre_data.md: ~1-1.3 kN quasi-static
    assert 0.3 < s["fx_fz_ratio"] < 1.5
    assert s["dfx_min_n"] < -200.0 and s["dfx_max_n"] > 200.0  # retarding, then pushing
    assert r.omega[-1] * rig.rolling_radius == pytest.approx(40 / 3.6, rel=0.005)
    slow = tyre_rig.run(builtin, "front", "bar", 2.0)
    for run, tol in ((slow, 0.05), (r, 0.10)):
        dfz, dfx, height, slope, t = _event(run)
        assert height.max() == pytest.approx(5.0e-3, rel=0.2)  # tyre_data.md: 5-7 mm from a 10 mm cleat
        assert dfz.max() == pytest.approx(rig.ring.c_z * height.max(), rel=tol), (dfz.max(), height.max())
        assert t[np.argmin(dfx)] < t[np.argmax(dfx)]  # the retarding force first, then the pushing one
        first = np.flatnonzero(np.abs(dfx) > 0.2 * np.abs(dfx).max())[0]
        assert dfx[first] < 0 and slope[first] > 0, (dfx[first], slope[first])  # rising: rearward, F_x < 0
        rising, falling = slope > 0.5 * slope.max(), slope < 0.5 * slope.min()
        assert dfx[rising].mean() < 0 < dfx[falling].mean()


# --- the car ---------------------------------------------------------------------------
def test_car_stands_as_before_with_the_ring(builtin):
    """Static: zero stroke, every wheel load unchanged from the envelope car within 0.5 %."""
    ring_eq = ride.equilibrium(builtin.with_tyre_model("rigid_ring"))
    env_eq = ride.equilibrium(builtin)  # the built-in car's default tyre
    for c in ("fl", "fr", "rl", "rr"):
        assert abs(ring_eq.strokes_mm[c]) < statics.STROKE_TOL_MM
        assert ring_eq.tyre_loads_n[c] == pytest.approx(env_eq.tyre_loads_n[c], rel=0.005)


def test_flat_road_wheels_roll_free(builtin):
    """No obstacle: F_x -> 0 and every wheel spins at v / r_e after the settle phase, even when
    the wheels start 3 % too fast (the slip force, not the initial condition, brings them there).
    Judged from 0.5 s: the rear links' bushings give the rear wheel ~17 mm/kN of fore-aft
    compliance, on which the spin-up transient decays over ~0.5 s (rear F_x 16 N at 0.25 s,
    3.7 N at 0.5 s, 0.15 N at 1 s; 0.09 N at 0.25 s with rigid joints)."""
    import mujoco

    spec = ride.RunSpec(road="bar:position_m=500", duration_s=1.0, speed_kph=60.0, tyre="rigid_ring")
    prep = ride.prepare(builtin, spec)
    m, d = prep.model, mujoco.MjData(prep.model)
    full = mujoco.mjtState.mjSTATE_FULLPHYSICS
    mujoco.mj_setState(m, d, prep.initial_state, full)
    for j in range(m.njnt):
        if m.joint(j).name.split("_")[0] in ("wheel", "belt", "patch"):
            d.qvel[m.jnt_dofadr[j]] *= 1.03
    mujoco.mj_getState(m, d, prep.initial_state, full)
    r = ride.postprocess(prep, ride.execute(prep), builtin)
    assert np.abs(r.omega["fl"][0] * ride.rolling_radius_m(spec.vehicle(builtin), "front") / spec.speed_mps
                  - 1.03) < 0.005  # the run did start off
    after = r.t > 0.5
    for c, axle in (("fl", "front"), ("fr", "front"), ("rl", "rear"), ("rr", "rear")):
        re = ride.rolling_radius_m(spec.vehicle(builtin), axle)
        assert np.abs(r.fx_n[c][after]).max() < 5.0
        assert np.abs(r.omega[c][after] * re / spec.speed_mps - 1).max() < 0.002


def test_cleat_run_has_longitudinal_force_and_x_ride(rigid_builtin, tmp_path, cli):
    """On the car with rigid joints (with bushings the envelope car has its own fore-aft ride
    from the wheels' recession compliance)."""
    car = tmp_path / "rigid.toml"
    for path, text in vehicle.export_files(rigid_builtin, car):
        path.write_text(text)
    out = tmp_path / "run.npz"
    r = cli("simulate", "--vehicle", car, "--duration", "1.2", "--tyre", "rigid_ring", "-o", out, "--json")
    assert r.returncode == 0, r.stderr
    js = json.loads(r.stdout)
    assert js["tyre"] == {"front": "rigid_ring", "rear": "rigid_ring"}
    assert set(js["rmsi_mean_x"]) == set(js["rmsi_mean"])
    run = np.load(out)
    for c in ("fl", "fr", "rl", "rr"):
        assert run[f"fx_{c}"].shape == run["t"].shape and run[f"omega_{c}"].shape == run["t"].shape
    hit = (run["t"] > 0.44) & (run["t"] < 0.5)  # the front wheels on the cleat
    assert run["fx_fl"][hit].min() < -150.0 < 150.0 < run["fx_fl"][hit].max()
    for c in ("fl", "fr"):  # F_x positive forward (docs/conventions.md): the cleat retards the wheel first, then pushes it
        fx, t = run[f"fx_{c}"][hit], run["t"][hit]
        first = np.flatnonzero(np.abs(fx) > 150.0)[0]
        assert fx[first] < 0 and t[np.argmin(fx)] < t[np.argmax(fx)], c
    env = cli("simulate", "--vehicle", car, "--duration", "1.2", "--tyre", "envelope", "-o", tmp_path / "e.npz",
              "--json")
    js_env = json.loads(env.stdout)
    assert np.all(np.load(tmp_path / "e.npz")["fx_fl"] == 0.0)
    # the longitudinal cleat force adds fore-aft ride at every position (measured 1.29x the envelope car's
    # at the floor, 2.5-2.7x at the seats: the powertrain's pitch and fore-aft modes on its mounts, 7.6
    # and 9.2 Hz, give the envelope car fore-aft ride of its own, floor 0.060 m/s^2, 0.038 without them)
    for p in js["rmsi_mean_x"]:
        assert js["rmsi_mean_x"][p] > 1.2 * js_env["rmsi_mean_x"][p]


# --- vehicle-file keys -------------------------------------------------------------------
def test_vehicle_values_override_the_tir(builtin):
    text = builtin.source.replace('property_file = "paper_sedan_front.tir"',
                                  'property_file = "paper_sedan_front.tir"\nstiffness_n_per_mm = 250.0\n'
                                  '[axles.front.tyre.tir.STRUCTURAL]\nFREQ_LONG = 70.0')
    v = vehicle.parse(text, "<t>", DATA)
    t = v.axle("front").tyre
    assert t.stiffness_n_per_mm == 250.0 and t.tir["VERTICAL"]["VERTICAL_STIFFNESS"] == 250000.0
    assert t.ring().freq_long == 70.0 and v.axle("rear").tyre.ring().freq_long == 76.63
    again = vehicle.parse(v.to_toml(), "<round trip>")  # self-contained: no file to find
    assert again == v


def test_export_writes_the_property_files_beside(cli, tmp_path):
    r = cli("vehicle", "export", tmp_path / "car.toml")
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "paper_sedan_front.tir").read_text() == (DATA / "paper_sedan_front.tir").read_text()
    r = cli("tyre", "--vehicle", tmp_path / "car.toml", "--json")
    assert r.returncode == 0 and json.loads(r.stdout)["property_file"] == str(tmp_path / "paper_sedan_front.tir")


def test_tyre_command_json_and_outputs(cli, tmp_path):
    r = cli("tyre", "--axle", "rear", "--road", "bar", "--speed", "60", "-o", tmp_path / "rig.npz",
            "--plot", tmp_path / "rig.png", "--json")
    assert r.returncode == 0, r.stderr
    js = json.loads(r.stdout)
    names = {m["name"] for m in js["modes"]} if "modes" in js else set()
    assert not names  # --road without --modes: the run only
    data = np.load(tmp_path / "rig.npz")
    assert set(("t", "fx", "fz", "omega")) <= set(data.files)
    assert_drawn_png(tmp_path / "rig.png")
    m = json.loads(cli("tyre", "--modes", "--json").stdout)["modes"]
    assert {"longitudinal", "windup", "vertical"} <= {x["name"] for x in m}
    assert all(x["tir_hz"] is None or abs(x["model_hz"] / x["tir_hz"] - 1) < 0.01 for x in m)
    structural = tir.read(DATA / "paper_sedan_front.tir").used()["STRUCTURAL"]  # the front axle's, by default
    rated = {x["name"]: x for x in m if x["tir_hz"] is not None}
    # the belt's vertical mode off the road is compared with FREQ_LONG too (c_bz = c_bx, tyre_data.md)
    assert {k: x["tir_hz"] for k, x in rated.items()} == {"longitudinal": structural["FREQ_LONG"],
                                                         "windup": structural["FREQ_WINDUP"],
                                                         "vertical": structural["FREQ_LONG"]}
    for x in rated.values():
        assert x["model_hz"] == pytest.approx(x["tir_hz"], rel=0.01), x
    # off the road the belt's vertical mode is its longitudinal one (c_bz = c_bx, tyre_data.md)
    by_name = {x["name"]: x for x in m}
    assert by_name["vertical"]["model_hz"] == pytest.approx(structural["FREQ_LONG"], rel=0.01)


@pytest.mark.parametrize("args, expect", [
    (("--timestep", "0"), "--timestep: found 0.0, expected a number in 1e-05..0.005 s"),
    (("--timestep", "1e-5", "--duration", "100"), "10000000 steps; expected at most 600000"),
    (("--timestep", "nan"), "--timestep: found nan, expected a number in 1e-05..0.005 s"),
    (("--timestep", "abc"), "--timestep: invalid float value: 'abc'"),
    (("--duration", "-1"), "--duration: found -1.0, expected a number in 0.1..120 s"),
    (("--speed", "300"), "--speed: found 300.0, expected a number in 1..250 km/h"),
])
def test_tyre_rig_refuses_a_bad_step_in_one_line(cli, tmp_path, args, expect):
    """A zero step divided by zero and ten million steps would fill the memory: one line, exit 2, nothing written."""
    r = cli("tyre", "--road", "bar", *args, "-o", tmp_path / "rig.npz")
    assert r.returncode == 2 and expect in r.stderr and len(r.stderr.strip().splitlines()) == 1, r.stderr
    assert not (tmp_path / "rig.npz").exists()


def test_tyre_rig_step_without_a_road_is_refused(cli, tmp_path):
    r = cli("tyre", "--timestep", "0.001", "-o", tmp_path / "rig.npz")
    assert r.returncode == 2 and "--timestep applies to a rig run: give --road SPEC too" in r.stderr, r.stderr
    assert len(r.stderr.strip().splitlines()) == 1 and not (tmp_path / "rig.npz").exists()

# --- bad property files ----------------------------------------------------------------------
GOOD = PUBLISHED.read_text()
BAD_TIR = {
    "missing": None,
    "empty": "",
    "truncated": GOOD[: GOOD.index("PKX1 = 21.69") + 7],
    "key twice": GOOD.replace("FREQ_LONG = 76.63", "FREQ_LONG = 76.63\nFREQ_LONG = 70.0"),
    "not a number": GOOD.replace("BELT_MASS = 7.698", "BELT_MASS = heavy"),
    "negative mass": GOOD.replace("BELT_MASS = 7.698", "BELT_MASS = -7.698"),
    "negative stiffness": GOOD.replace("VERTICAL_STIFFNESS = 209651.0", "VERTICAL_STIFFNESS = -209651.0"),
    "unknown unit": GOOD.replace("LENGTH = 'meter'", "LENGTH = 'furlong'"),
    "garbage line": GOOD.replace("[INERTIA]", "[INERTIA]\nthis is not a key"),
    "units after a number": GOOD.replace("VERTICAL_STIFFNESS = 209651.0", "VERTICAL_STIFFNESS = 209651.0 N/m"),
}
EXPECT = {"missing": "axles.front.tyre.property_file: no file 'bad.tir'", "empty": "no [SECTION]", "truncated": "PKX1: found '', expected one number (the file ends after '=': is it truncated?)",
          "key twice": "[STRUCTURAL] FREQ_LONG: given twice", "not a number": "[INERTIA] BELT_MASS",
          "negative mass": "[INERTIA] BELT_MASS: found -7.698", "negative stiffness": "VERTICAL_STIFFNESS",
          "unknown unit": "[UNITS] LENGTH: found \"'furlong'\"", "garbage line": "expected [SECTION] or KEY = value",
          "units after a number": "[VERTICAL] VERTICAL_STIFFNESS: found '209651.0 N/m', expected one number"}
# only a file that ends mid-line is called truncated
assert "truncated" not in "".join(v for k, v in EXPECT.items() if k != "truncated")


@pytest.mark.parametrize("case", sorted(BAD_TIR))
def test_bad_property_file_is_one_line_naming_it(case, builtin, cli, tmp_path):
    tirpath = tmp_path / "bad.tir"
    if BAD_TIR[case] is not None:
        tirpath.write_text(BAD_TIR[case])
    car = tmp_path / "car.toml"
    car.write_text(builtin.source.replace('property_file = "paper_sedan_front.tir"', 'property_file = "bad.tir"')
                   .replace('property_file = "paper_sedan_rear.tir"', f'property_file = "{DATA / "paper_sedan_rear.tir"}"'))
    out = tmp_path / "rig.npz"
    for args in (("tyre", "--vehicle", car, "--road", "bar", "-o", out), ("vehicle", "check", car)):
        r = cli(*args)
        assert r.returncode == 2, (case, r.stderr)
        lines = r.stderr.strip().splitlines()
        assert len(lines) == 1 and "Traceback" not in r.stderr
        assert (str(tirpath) if case != "missing" else str(car)) in lines[0] and EXPECT[case] in lines[0], lines[0]
        assert not out.exists()


def test_normal_force_acts_along_the_effective_plane(builtin):
    """The anchor frame's z axis is the effective plane's normal; the normal actuator's length is
    the ring centre's distance from the anchor along it, and its force acts along it at the
    ring's centre (checked against MuJoCo's site Jacobian); ctrl adds the height."""
    rig = tyre_rig.build(builtin, "front", 40.0 / 3.6)
    m = rig.model
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    x0 = d.mocap_pos[0].copy()
    for s in (0.0, 0.1, -0.05):
        pos, quat = ring.anchor_path(x0, np.array([0.0, 0.004]), np.array([s, s]))
        assert np.allclose(pos[1], x0 - [0.004, 0.0, 0.0]) and pos[1, 2] == 0.0
        d.mocap_pos[0], d.mocap_quat[0] = pos[1], quat[1]
        mujoco.mj_forward(m, d)
        n = np.array([s, 0.0, 1.0]) / np.sqrt(1 + s * s)
        assert np.allclose(d.sensor("road_normal_rig").data, n, atol=1e-12)
        a = m.actuator("tyre_rig").id
        centre = d.site("contact_rig").xpos
        assert abs(d.actuator_length[a] - n @ (centre - pos[1])) < 1e-12
        jac = np.zeros((3, m.nv))
        mujoco.mj_jacSite(m, d, jac, None, m.site("contact_rig").id)
        moment = np.zeros(m.nv)  # the actuator's generalised force per newton
        adr, nnz = d.moment_rowadr[a], d.moment_rownnz[a]
        moment[d.moment_colind[adr:adr + nnz]] = d.actuator_moment[adr:adr + nnz]
        assert np.allclose(moment, jac.T @ n, atol=1e-12)
    h, r0 = np.array([0.0, 0.01, 0.0]), 0.3
    s = np.array([0.0, 0.1, -0.05])
    nz = 1 / np.sqrt(1 + s**2)
    assert np.allclose(ring.normal_height(h, s, r0), h * nz - r0 * (1 - nz))


def test_normal_damper_sees_the_effective_penetration_rate(builtin):
    """The normal force is c_vr delta + k_z d(delta)/dt with delta the ring's penetration of the
    effective plane (normal_height + r0 - the ring centre's distance from the anchor along the
    normal), its rate by finite differences over the bar at 40 km/h. MuJoCo's damper alone sees
    the ring centre's velocity along the normal, i.e. a plane fixed in space (road rate V s):
    over the bar the tandem cams' slope is not the effective height's gradient, and without the
    control's rate term that error is ~220 N (rms 24 N over this run; with it 4 N, the finite
    differences' own error at the 0.8 ms step)."""
    from ridesim.ride import road_input

    prep = ride.prepare(builtin, ride.RunSpec(duration_s=0.7))
    m = prep.model
    d = mujoco.MjData(m)
    mujoco.mj_setState(m, d, prep.initial_state, mujoco.mjtState.mjSTATE_FULLPHYSICS)
    a, centre, anchor = m.actuator("tyre_fr").id, m.site("contact_fr").id, m.site("road_anchor_fr").id
    length, force = np.empty(prep.nstep), np.empty(prep.nstep)
    for i in range(prep.nstep):
        ride.apply_control(prep, d, i)
        mujoco.mj_forward(m, d)
        n = d.site_xmat[anchor].reshape(3, 3)[:, 2]
        length[i], force[i] = n @ (d.site_xpos[centre] - d.site_xpos[anchor]), d.actuator_force[a]
        mujoco.mj_step(m, d)
    t = np.arange(prep.nstep) * m.opt.timestep
    ri = road_input.road_input(builtin, "bar", prep.spec.speed_mps, t)
    c_vr, k_z, r0 = m.actuator_gainprm[a, 0], -m.actuator_biasprm[a, 2], ring.free_radius(m, "fr")
    delta = ring.normal_height(ri.height["fr"], ri.slope["fr"], r0) + r0 - length
    err = force - np.maximum(c_vr * delta + k_z * np.gradient(delta, t), 0.0)
    assert np.ptp(force) > 1000.0 and np.abs(ri.slope["fr"]).max() > 0.05  # the bar was crossed
    assert np.sqrt(np.mean(err**2)) < 8.0 and np.abs(err).max() < 120.0, (np.sqrt(np.mean(err**2)), np.abs(err).max())
    # on a plane (height rising as V s t) the rate term vanishes: MuJoCo's velocity is then exact
    s, v = np.full(5, 0.1), 10.0
    h = v * s * np.arange(5) * 1e-3
    assert np.allclose(ring.normal_control(h, v * s, s, v, r0, 1e-3), ring.normal_height(h, s, r0), atol=1e-15)


def test_ride_matrix_in_both_directions(cli):
    """--direction both: 10 FR rows (5 positions in z, then in x), the x rows non-zero."""
    r = cli("design-matrix", "--kind", "ride", "--axle", "front", "--dps", "21", "--duration", "0.8",
            "--direction", "both", "--executor", "serial", "--json", timeout=300)
    assert r.returncode == 0, r.stderr
    js = json.loads(r.stdout)
    assert len(js["frs"]) == 10 and js["frs"][5].endswith(" x") and js["frs"][0].endswith(" z")
    m = np.array(js["matrix"])
    assert m.shape == (10, 1) and np.all(np.isfinite(m)) and np.abs(m[5:]).max() > 0


def test_sweep_over_a_tir_key_with_x_outputs(cli, tmp_path):
    """A .tir key is a study parameter like any vehicle key; rmsi_mean_x.* is an output."""
    r = cli("sweep", "--param", "axles.front.tyre.tir.STRUCTURAL.FREQ_LONG=60,90", "--output", "rmsi_mean_x.floor",
            "--duration", "0.8", "--tyre", "rigid_ring", "--executor", "serial", "-o", tmp_path / "s.csv", "--json",
            timeout=300)
    assert r.returncode == 0, r.stderr
    import csv

    rows = list(csv.DictReader((tmp_path / "s.csv").open()))
    assert [row["status"] for row in rows] == ["ok", "ok"]
    x = [float(row["rmsi_mean_x.floor"]) for row in rows]
    assert x[0] > 0 and abs(x[1] / x[0] - 1) > 1e-4  # the belt's stiffness reaches the fore-aft ride


def test_keys_ridesim_does_not_read_are_never_fatal():
    """An unquoted word or a '$' inside quotes in a key ridesim ignores: the file still reads."""
    text = GOOD.replace("FILE_FORMAT = 'ASCII'", "FILE_FORMAT = ASCII").replace("TYRESIDE", "TYRESIDE = 'LE$FT'\nX_")
    f = tir.parse(text, "<t>")
    assert f.values["MDI_HEADER"]["FILE_FORMAT"] == "ASCII" and f.values["MODEL"]["TYRESIDE"] == "LE$FT"
    assert f.used() == tir.parse(GOOD, "<t>").used()


@pytest.mark.parametrize("overrides, expect", [
    ("[axles.front.tyre.tir.VERTICAL]\nDREFF = 10.0\nFREFF = 10.0", "[VERTICAL] BREFF, DREFF, FREFF give a rolling"),
    ("[axles.front.tyre.tir.VERTICAL]\nFNOMIN = 1000.0\n[axles.front.tyre.tir.LONGITUDINAL_COEFFICIENTS]\n"
     "PKX2 = -100.0", "give a slip stiffness of -3.25e+05 N"),
    ("[axles.front.tyre.tir.VERTICAL]\nFNOMIN = 100.0\n[axles.front.tyre.tir.LONGITUDINAL_COEFFICIENTS]\n"
     "PKX3 = 100.0", "give a slip stiffness of inf N"),
])
def test_tir_values_that_give_no_tyre_at_the_static_load_are_refused(overrides, expect, builtin, cli, tmp_path):
    """Each key is in range, but at the corner's 4 kN the tyre would roll backwards or have a
    negative or overflowing slip stiffness: one line naming the tyre and the keys."""
    car = tmp_path / "car.toml"
    car.write_text(builtin.source.replace('property_file = "paper_sedan_front.tir"',
                                          'property_file = "paper_sedan_front.tir"\n' + overrides, 1))
    r = cli("vehicle", "check", car)
    assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1, r.stderr
    assert "axles.front.tyre" in r.stderr and expect in r.stderr, r.stderr


def test_the_ring_patch_is_not_a_bushing_mode(rigid_builtin):
    """The bushing fit condenses out the ring's contact patch (a ~1.9 kHz spin on the contact
    spring, overdamped by the implicit slip damper), which would otherwise scale every rigid-ring
    car's bushings: the strut-top mount of the force-element example has the same fastest bushing
    mode on the ring car as on the envelope car (its own)."""
    from dataclasses import replace

    from ridesim.model import builder, bushing_step

    example = vehicle.load(Path(__file__).resolve().parents[1] / "docs/examples/sedan_force_elements.toml")
    mount = {"strut_top": example.axle("front").bushings["strut_top"]}
    hz = {}
    for model in ("rigid_ring", "envelope"):
        car = rigid_builtin.with_tyre_model(model)
        car = car.with_axle(replace(car.axle("front"), bushings=mount))
        compiled = builder.build(car, statics.first_estimate(car))[0].compile()
        omega, shape, share = bushing_step._Modes(compiled, None).fastest()
        hz[model] = omega / (2 * np.pi)
        names = [compiled.joint(compiled.dof_jntid[i]).name for i in np.argsort(-np.abs(shape))[:3]]
        assert share > bushing_step.ENERGY_SHARE and any(n.startswith("strut_top_") for n in names), names
    assert abs(hz["rigid_ring"] / hz["envelope"] - 1) < 0.01, hz


def test_a_stiff_bushing_runs_at_the_rings_step_with_its_mode_scaled(builtin, own_caches):
    """The example's lower-arm bushing (236 Hz, constrained) was refused at the ring car's own
    0.8 ms step: now the run fits it (armature on its DOFs) so that its mode sits at the step's
    accurate frequency, the same whether the equilibrium is solved for this run or known from
    a run at another step; a run at 0.5 ms needs less armature."""
    from dataclasses import replace

    from ridesim.model import bushing_step

    example = vehicle.load(Path(__file__).resolve().parents[1] / "docs/examples/sedan_force_elements.toml")
    car = builtin.with_axle(replace(builtin.axle("front"), bushings=example.axle("front").bushings))

    def cone_armature(step):
        m = ride.prepare(car, ride.RunSpec(timestep_s=step, duration_s=0.3)).model
        omega = bushing_step._Modes(m, None).fastest()[0]
        assert omega * m.opt.timestep < bushing_step.ACCURATE_OMEGA_DT * 1.01, (omega, m.opt.timestep)
        return sum(float(m.dof_armature[m.jnt_dofadr[m.joint(f"lower_arm_bush_cone_{c}").id]]) for c in ("fl", "fr"))

    own_caches()
    fine = cone_armature(0.0005)
    known = cone_armature(None)  # the equilibrium known from the 0.5 ms run
    own_caches()
    solved = cone_armature(None)  # solved for this run
    assert known > fine >= 0.0
    assert known == pytest.approx(solved, rel=1e-9)