"""Linear ride analysis (linear.py, linear_response.py): each result against an independent truth.

The tyre is pinned to the tandem-cam envelope model (RunSpec(tyre="envelope")), which the
hand estimates and the analytic road filter below assume.
"""
from __future__ import annotations

import json
from dataclasses import replace

import numpy as np
import pytest

import iso_runs
from images import assert_drawn_png

from ridesim.linear import model as linear, response as linear_response
from ridesim.model import modal
from ridesim.ride import run as ride
from ridesim import roads
from ridesim.studies import design_ride
from ridesim.model import statics

TYRE = "envelope"


@pytest.fixture(scope="module")
def lm40(rigid_builtin):
    """(Rigid joints: the hand half-car and the free-free body modes it is held to have none.)"""
    return linear.prepare(rigid_builtin, ride.RunSpec(duration_s=0.5, settle_s=0.0, tyre=TYRE))


@pytest.fixture(scope="module")
def modes40(lm40):
    return linear.modes(lm40)


def _half_car(v) -> dict[str, float]:
    """Pitch-plane 4-DOF (body heave, pitch, front and rear wheels) with springs, dampers and
    tyres from the vehicle file; wheel rate = rate x MR^2 (MR from the kinematics); the lower arm
    counted half unsprung (an arm pivoted on the body). Damped |s| / 2 pi of each mode (Hz)."""
    b = v.body
    ms, iy, xcg = b.mass_kg, b.inertia_kgm2[1], b.cg_mm[0] / 1e3
    m = np.diag([ms, iy, 0.0, 0.0])
    k, c = np.zeros((4, 4)), np.zeros((4, 4))
    for i, name in enumerate(("front", "rear")):
        ax = v.axle(name)
        mr = statics.design_motion_ratio(ax)
        x = ax.hardpoints["wheel_centre"][0] / 1e3 - xcg
        arm = ax.masses.arms.get("lower_arm")
        m[2 + i, 2 + i] = 2 * (statics.unsprung_kg(v, name) - 0.5 * (arm.kg if arm else 0.0))
        g = np.array([1.0, x, 0.0, 0.0])
        g[2 + i] = -1.0  # suspension deflection: body point over the axle minus wheel
        k += 2e3 * ax.spring.rate_n_per_mm * mr**2 * np.outer(g, g)
        c += 2 * ax.spring.damping_ns_per_m * mr**2 * np.outer(g, g)
        k[2 + i, 2 + i] += 2e3 * ax.tyre.stiffness_n_per_mm
        c[2 + i, 2 + i] += 2 * ax.tyre.damping_ns_per_m
    a = np.block([[np.zeros((4, 4)), np.eye(4)], [-np.linalg.solve(m, k), -np.linalg.solve(m, c)]])
    lam, vec = np.linalg.eig(a)
    names = ("heave", "pitch", "wheel hop front (in phase)", "wheel hop rear (in phase)")
    out = {}
    for s, v_ in zip(lam, vec.T):
        if s.imag > 0:
            out[names[int(np.argmax(np.abs(v_[:4]) * np.sqrt(np.diag(m))))]] = abs(s) / (2 * np.pi)
    return out


def test_body_and_wheel_hop_modes_match_a_hand_half_car(rigid_builtin, modes40):
    hand = _half_car(rigid_builtin)
    assert set(hand) == {"heave", "pitch", "wheel hop front (in phase)", "wheel hop rear (in phase)"}
    found = {m.name: m for m in modes40}
    for name, hz in hand.items():
        assert name in found, f"no {name} mode in {[m.name for m in modes40]}"
        assert abs(found[name].hz / hz - 1) < 0.05, (name, found[name].hz, hz)
    assert "roll" in found and found["heave"].hz < found["roll"].hz < 3.0
    assert {"wheel hop front (anti-phase)", "wheel hop rear (anti-phase)"} <= set(found)


def test_body_flexible_modes_sit_just_below_the_free_free_ones(rigid_builtin):
    """The attached suspension lowers each body mode a little: the mounts carry suspension
    mass that moves with them (strut rods, arms, carriers through the links) while the
    springs to wheels that stay nearly still add little stiffness. The seated occupants
    (ridesim.seats, ~4 Hz) are driven far above their resonance, a small negative apparent mass
    that lifts a mode by up to a few tenths of a percent (mode 4: +0.26 %). On the car without its
    powertrain (the engine a 140 kg lump of the body, in the free-free body too; with it: the next test)."""
    bare = replace(rigid_builtin, powertrain=None)
    free = [m.model_hz for m in modal.modes(bare)]
    lm = linear.prepare(bare, ride.RunSpec(duration_s=0.5, settle_s=0.0, tyre=TYRE))
    car = [m for m in linear.modes(lm) if m.name.startswith("body flexible mode")]
    assert len(car) == len(free) == 7
    for n, (m, f) in enumerate(zip(car, free), 1):
        assert m.name == f"body flexible mode {n}"
        assert -0.06 < m.hz / f - 1 < 0.005, (n, m.hz, f)
        assert m.energy["body_flex"] > 0.9


def test_the_powertrain_on_its_mounts_lifts_the_body_modes_and_shares_the_first_torsion(modes40):
    """The 180 kg powertrain on its mounts (its six modes 6.3-15.9 Hz with the body held) is driven
    above them by the body modes: a negative apparent mass that lifts each (free-free, the structure
    without it: 22.1, 24.04, 27.88, 35.42, 42.3, 47.9, 56.72 Hz), most those near its roll, and its
    roll (15.9 Hz) and the body's first torsion (22.1 Hz) share a mode at 18.2 Hz, the torsion's
    other part at 24.6 Hz, beside the first bending (24.04 Hz), whose shapes it mixes (measured)."""
    car = [m for m in modes40 if m.name.startswith("body flexible mode")]
    assert [m.name for m in car] == [f"body flexible mode {n}" for n in range(1, 8)]
    assert [m.hz for m in car] == pytest.approx([24.04, 24.61, 30.26, 36.45, 43.01, 47.98, 55.65], rel=0.005)
    assert all(m.energy["body_flex"] > 0.75 for m in car)  # the powertrain's share rides along (0.78 at 30.3 Hz)
    roll = next(m for m in modes40 if m.name == "powertrain roll")
    assert roll.hz == pytest.approx(18.22, rel=0.005)
    assert 0.4 < roll.energy["body_flex"] < 0.5  # the torsion's share (measured 0.46; the powertrain's 0.50)


def test_road_gains_are_the_tandem_cam_filter_with_damper_term_and_wheelbase_delay(builtin):
    """For a smooth small road the two cams follow it: w_eff(x) = (h(x + l_s/2) + h(x - l_s/2)) / 2,
    a gain cos(pi n l_s); the tyre's control adds (c/k) d/dt; the rear lags by wheelbase / v."""
    lm = linear.prepare(builtin, ride.RunSpec(speed_kph=60.0, duration_s=0.5, settle_s=0.0, tyre=TYRE))
    v = lm.prep.spec.speed_mps
    f = np.array([0.7, 3.0, 11.0, 30.0])
    gains = linear_response.road_gains(lm, builtin, f)
    model = lm.model
    for k, name in enumerate(lm.input_names):
        corner = name.removeprefix("tyre_")
        axle = builtin.axle("front" if corner[0] == "f" else "rear")
        l_s = 0.32 * axle.tyre.free_radius_mm / 1e3
        i = model.actuator(name).id
        c_over_k = model.actuator_biasprm[i, 2] / -model.actuator_gainprm[i, 0]
        tau = linear_response.corner_offset_m(builtin, corner) / v
        w = 2 * np.pi * f
        expect = np.cos(np.pi * f / v * l_s) * (1 + 1j * w * c_over_k) * np.exp(-1j * w * tau)
        track = "left" if corner[1] == "l" else "right"
        other = "right" if track == "left" else "left"
        assert np.max(np.abs(gains[track][:, k] - expect)) < 0.01, (name, gains[track][:, k], expect)
        assert np.max(np.abs(gains[other][:, k])) < 1e-9


@pytest.mark.parametrize("f_hz", [1.4, 9.0])
def test_transmissibility_is_the_steady_state_of_a_linear_run_on_a_sine_road(builtin, f_hz):
    """Frequency domain (solve of z I - A) against the time domain (lsim of a harmonic road)."""
    v = 60.0 / 3.6
    road = linear.Harmonic(1e-3, v / f_hz)
    spec = ride.RunSpec(road=road, speed_kph=60.0, duration_s=6.0, settle_s=0.0, tyre=TYRE)
    prep = ride.prepare(builtin, spec)
    lm = linear.linearise(prep)
    res = ride.postprocess(prep, linear.response(lm, lm.road_deviation()), builtin)
    tr = linear_response.transmissibility(lm, builtin, np.array([f_hz]))
    late = res.t > 3.0
    t = res.t[late]
    basis = np.column_stack([np.cos(2 * np.pi * f_hz * t), np.sin(2 * np.pi * f_hz * t), np.ones_like(t)])
    for p in ("driver", "vip"):
        for axis, i in (("z", 2), ("x", 0)):
            coef = np.linalg.lstsq(basis, res.acc[p][late, i], rcond=None)[0]
            amp = np.hypot(coef[0], coef[1]) / 1e-3
            assert amp == pytest.approx(tr.acceleration(f"{p}_{axis}")[0], rel=0.01), (p, axis)


def test_cleat_rmsi_of_the_linear_run_is_within_2pct_of_the_nonlinear_run(builtin):
    prep = ride.prepare(builtin, ride.RunSpec(tyre=TYRE))  # the paper's test on the envelope tyre
    nonlinear = ride.postprocess(prep, ride.execute(prep), builtin)
    lin, validity = linear.simulate(builtin, prep.spec)
    for axis in (2, 0):
        a, b = lin.rmsi_means(axis), nonlinear.rmsi_means(axis)
        for p in ride.POSITIONS:
            assert abs(a[p] / b[p] - 1) < 0.02, (axis, p, a[p], b[p])
    assert validity.holds and 0.05 < validity.largest < 0.9
    static = {c: float(np.median(nonlinear.tyre_load_n[c][: int(0.4 / prep.spec.timestep_s)])) for c in
              linear.CORNER_NAMES}
    for c in linear.CORNER_NAMES:
        nl_drop = (static[c] - nonlinear.tyre_load_n[c].min()) / static[c]
        assert validity.drop[c] == pytest.approx(nl_drop, abs=0.02)


def test_iso8608_a_w_in_the_frequency_domain_matches_the_time_domain_run(builtin):
    """Class B at 60 km/h: the road model's harmonics over 300 m against the PSD integral."""
    _, _, fd, td = iso_runs.class_b_runs(builtin, TYRE)
    iso_runs.assert_a_w_agree(fd, td)
    assert fd.validity.holds


DPS = {"front": [9, 12], "rear": [12, 18]}  # each row's largest element and the worst one (bench.py)


def _matrices(v, road):
    dps = {a: design_ride.select_dps(v.axle(a), n) for a, n in DPS.items()}
    spec = {"road": road, "tyre": TYRE}
    lin = linear.ride_matrices(v, spec=spec, dps=dps, workers=1, progress=False)
    nonlin = design_ride.ride_matrices(v, spec=spec, dps=dps, executor="serial", progress=False)
    return lin, nonlin


def _rel_err(lin, nonlin):
    return np.abs(lin.matrix - nonlin.matrix) / np.abs(nonlin.matrix).max(axis=1, keepdims=True)


def test_linear_ride_matrix_matches_the_nonlinear_one_and_converges_at_small_amplitude(rigid_builtin):
    """A reduced DP set (the full matrices of both axles run side by side in tools/bench.py): at the
    paper's cleat the front within 3.3 % of each row's largest element. The rear, whose five-link
    geometry is the more nonlinear over the cleat's strokes, differs by more (~7 %), and that is
    the nonlinearity of the 10 mm cleat, not noise: the cars stand at their exact static states
    (no settling residue), and the gap shrinks with the cleat's height, to within 3 % once the
    cleat is a quarter as high (the linear model is the small-amplitude limit). On the car with
    rigid joints: with the built-in car's bushings the front is within 10.3 % (8.9 % without its
    powertrain), 1.3 % at 2.5 mm (measured)."""
    builtin = rigid_builtin
    lin, nonlin = _matrices(builtin, "bar")
    for a in DPS:
        assert lin[a].dps == nonlin[a].dps and lin[a].method == "linear"
    at_10 = {a: _rel_err(lin[a], nonlin[a]).max() for a in DPS}
    lin, nonlin = _matrices(builtin, "bar:height_mm=2.5,length_mm=10")
    at_2_5 = {a: _rel_err(lin[a], nonlin[a]).max() for a in DPS}
    for a in DPS:
        assert at_2_5[a] < 0.03
        assert at_10[a] > 4 * at_2_5[a], (a, at_10[a], at_2_5[a])  # it scales with the amplitude: no floor of noise
    assert at_10["front"] < 0.033  # the powertrain over the front axle: 3.10 % (2.12 % without it), 0.41 % at 2.5 mm
    assert at_10["rear"] < 0.10


# --- the command line --------------------------------------------------------------------------
def test_linear_cli_json_modes_csv_and_iso_response(cli, tmp_path, builtin):
    r = cli("linear", "--speed", "60", "--road", "iso8608:class=B", "--tyre", TYRE, "--json", "--csv", tmp_path / "tr.csv",
            "--psd-csv", tmp_path / "psd.csv", "--plot", tmp_path / "lin.png")
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    names = [m["name"] for m in out["modes"]]
    assert {"heave", "pitch", "roll", "body flexible mode 1"} <= set(names)
    assert all(set(m) >= {"hz", "damping_ratio", "name"} for m in out["modes"])
    assert set(out["a_w"]) == set(ride.POSITIONS) and all(0.05 < x < 5 for x in out["a_w"].values())
    # what the library gives for that car and road (its frequency-domain a_w matches a time-domain run:
    # test_iso8608_a_w_in_the_frequency_domain_matches_the_time_domain_run, class B at 60 km/h too)
    lm = linear.prepare(builtin, ride.RunSpec(speed_kph=60.0, duration_s=0.5, settle_s=0.0, tyre=TYRE))
    rr = linear_response.iso8608_response(lm, builtin, roads.road_from_spec("iso8608:class=B"))
    assert out["a_w"] == pytest.approx(rr.a_w, rel=1e-9) and out["a_w_x"] == pytest.approx(rr.a_w_x, rel=1e-9)
    assert out["validity"]["holds"] is True
    head = (tmp_path / "tr.csv").read_text().splitlines()[0].split(",")
    assert head[0] == "f_hz" and "acc_driver_z_m_s2_per_m" in head and "acc_vip_x_m_s2_per_m" in head
    assert (tmp_path / "psd.csv").exists()
    assert_drawn_png(tmp_path / "lin.png")


def test_simulate_method_linear_keeps_the_json_and_reports_validity(cli, tmp_path):
    args = ("simulate", "--duration", "1.2", "--tyre", TYRE, "--json", "-o")
    lin = cli(*args, tmp_path / "lin.npz", "--method", "linear")
    nonlin = cli(*args, tmp_path / "nl.npz")
    assert lin.returncode == 0 and nonlin.returncode == 0, lin.stderr + nonlin.stderr
    a, b = json.loads(lin.stdout), json.loads(nonlin.stdout)
    assert set(b) <= set(a) and a["method"] == "linear" and a["validity"]["holds"] is True
    for p in ride.POSITIONS:
        assert a["rmsi_mean"][p] == pytest.approx(b["rmsi_mean"][p], rel=0.02)
    saved = np.load(tmp_path / "lin.npz")
    assert saved["acc_driver"].shape[1] == 3


def test_a_road_that_lifts_a_tyre_is_flagged_not_refused(cli, tmp_path):
    r = cli("simulate", "--method", "linear", "--road", "bar:height_mm=80,length_mm=300", "--duration", "1.5",
            "--tyre", TYRE, "--json", "-o", tmp_path / "lift.npz")
    assert r.returncode == 0, r.stderr
    val = json.loads(r.stdout)["validity"]
    assert val["holds"] is False and val["max_tyre_load_drop"] >= 1.0 and "does not hold" in val["warning"]
    assert "warning" in r.stderr and "does not hold" in r.stderr
    r = cli("linear", "--road", "iso8608:class=F", "--speed", "120", "--json")
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["validity"]["holds"] is False and "does not hold" in r.stderr


@pytest.mark.parametrize("args, expect", [
    (("linear", "--speed", "0"), "speed_kph: found 0.0"),
    (("linear", "--road", "iso9999:class=C"), "road kind"),
    (("linear", "--road", "bar"), "needs an iso8608 road"),
    (("linear", "--psd-csv", "x.csv"), "--psd-csv needs --road"),
    (("simulate", "--method", "linear", "--speed", "0"), "--speed: found '0', expected a number in 1..250 km/h"),
    (("design-matrix", "--kind", "ride", "--method", "ift"), "does not apply to --kind ride"),
    (("design-matrix", "--kind", "sdf", "--method", "linear"), "does not apply to --kind sdf"),
    (("design-matrix", "--kind", "ride", "--method", "linear", "--store", "s"), "does not apply to --method linear"),
])
def test_bad_input_is_one_clear_line(cli, tmp_path, args, expect):
    r = cli(*args, cwd=tmp_path)
    assert r.returncode == 2 and r.stdout == ""
    lines = r.stderr.strip().splitlines()
    assert lines[-1].startswith("ridesim: error:") and expect in lines[-1], r.stderr
    assert "Traceback" not in r.stderr
    assert not any(tmp_path.iterdir())


def test_a_vehicle_that_cannot_settle_is_one_clear_line(cli, tmp_path, exported_text):
    path = tmp_path / "weak.toml"
    path.write_text(exported_text.replace("rate_n_per_mm = 28.0\n", "rate_n_per_mm = 28.0\npreload_n = 10.0\n", 1))
    for args in (("linear",), ("simulate", "--method", "linear"), ("design-matrix", "--kind", "ride", "--method",
                                                                    "linear", "--dps", "9")):
        r = cli(*args, "--vehicle", path, cwd=tmp_path)
        assert r.returncode == 2, r.stderr
        assert r.stderr.strip().splitlines()[-1].startswith("ridesim: error:")
        assert "axles.front.spring.preload_n" in r.stderr and "Traceback" not in r.stderr


def test_design_matrix_ride_linear_json(cli):
    r = cli("design-matrix", "--kind", "ride", "--method", "linear", "--axle", "front", "--dps", "9,21", "--json",
            "--executor", "serial", "--tyre", TYRE)
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out["dps"] == ["DP9 lower_ball_joint.z", "DP21 strut_top.z"] and len(out["matrix"]) == 5
    assert out["method"] == "linear" and out["validity"]["holds"] is True
    assert all(abs(row[0]) > abs(row[1]) for row in out["matrix"])  # DP9 strong, strut top Z weak (README)
