"""The linear model on the rigid ring (linear.py, linear_response.py): the road frames' tilt as an
input, F_x = -F_n0 beta to first order, against the analytic force, the nonlinear run and the PSD;
the bilinear validity check; design-matrix --method linear refused in one line."""
from __future__ import annotations

import copy
import json

import mujoco
import numpy as np
import pytest

import iso_runs
from ridesim.linear import model as linear
from ridesim.model import solver
from ridesim import tyres
from ridesim.ride import run as ride
from ridesim.tyres import ring_mjcf as ring


@pytest.fixture(scope="module")
def bar01(builtin):
    return ride.prepare(builtin, ride.RunSpec(road="bar:height_mm=0.1"))


def test_tilt_input_turns_the_normal_force_f_x_is_minus_f_n0_beta(bar01):
    """The D column of each tilt (central differences of one step of the compiled model), pushed through
    ring.forces (the force as MuJoCo applies it), is dF_x / dbeta = -F_n0. The normal force changes by
    the tilted plane's penetration alone, -c_vr (x_ring - x_anchor) per rad, once the control's rate
    term -(k/c) V s (the damper reads the plane as fixed in space: ring.normal_control) is added."""
    lm = linear.linearise(bar01)
    m = lm.model
    assert [c for _, c in lm.tilt_corners()] == list(linear.CORNER_NAMES)
    data = mujoco.MjData(m)
    mujoco.mj_setState(m, data, bar01.initial_state, mujoco.mjtState.mjSTATE_FULLPHYSICS)
    ride.set_inputs(m, data, bar01.control[0, 0])
    mujoco.mj_forward(m, data)
    for j, c in lm.tilt_corners():
        h = 1e-6
        _, fx1 = ring.forces(m, (lm.y0 + h * lm.D[:, j])[None], c)
        _, fx0 = ring.forces(m, lm.y0[None], c)
        assert (fx1 - fx0)[0] / h == pytest.approx(-lm.static_load_n[c], rel=1e-4)
        act = m.actuator(f"tyre_{c}").id
        c_vr, k_z = m.actuator_gainprm[act, 0], -m.actuator_biasprm[act, 2]
        row = lm.sensor_rows(f"tyre_load_{c}").start
        dfn = lm.D[row, j] - lm.D[row, lm.inputs.index(act)] * k_z / c_vr * bar01.spec.speed_mps
        dx = data.site(f"contact_{c}").xpos[0] - data.site(f"road_anchor_{c}").xpos[0]
        assert dfn == pytest.approx(-c_vr * dx, rel=1e-4)
        assert abs(dx) > 1e-3  # the ring centre sits off its anchor: the check is not 0 = 0


def test_one_step_differences_are_mjd_transition_fd_s(bar01):
    """The tilt columns' procedure (linear._step_change: one step of a copy of the operating point,
    central difference in the tangent space) applied to a control gives mjd_transitionFD's B column
    (through Newton's solve, as linearise takes it: a PGS step's last digits move a 1e-6 difference)."""
    lm = linear.linearise(bar01)
    m = copy.copy(lm.model)
    solver.use_newton(m.opt)
    data = mujoco.MjData(m)
    mujoco.mj_setState(m, data, bar01.initial_state, mujoco.mjtState.mjSTATE_FULLPHYSICS)
    ride.set_inputs(m, data, bar01.control[0, 0])
    data.ctrl[:] = lm.u0
    data.mocap_quat[:] = tyres.tilted(0.0)
    mujoco.mj_forward(m, data)
    nx = lm.A.shape[0]
    for k, act in enumerate(lm.inputs):
        cols = []
        for sign in (1.0, -1.0):
            d = mujoco.MjData(m)
            mujoco.mj_copyData(d, m, data)
            d.ctrl[act] += sign * linear.FD_EPS
            cols.append(linear._step_change(m, d)[:nx])
        col = (cols[0] - cols[1]) / (2 * linear.FD_EPS)
        np.testing.assert_allclose(col, lm.B[:, k], rtol=0, atol=1e-6 * np.abs(lm.B[:, k]).max())


def _rmsi_ratio(lin, nonlin, axis):
    a, b = lin.rmsi_means(axis), nonlin.rmsi_means(axis)
    return np.array([a[p] / b[p] - 1 for p in ride.POSITIONS])


def test_small_bar_linear_run_is_the_nonlinear_run(builtin, bar01):
    """0.1 mm bar: the small-amplitude limit, where the linear model must be the nonlinear one."""
    lin, validity = linear.simulate(builtin, bar01.spec)
    nonlin = ride.postprocess(bar01, ride.execute(bar01), builtin)
    assert np.abs(_rmsi_ratio(lin, nonlin, 2)).max() < 0.005
    assert np.abs(_rmsi_ratio(lin, nonlin, 0)).max() < 0.005
    assert validity.holds and validity.largest_tilt_force_error < 0.01


def test_ten_mm_cleat_is_flagged_by_the_bilinear_term(rigid_builtin):
    """The paper's cleat: z holds (within 3 %), x does not (the slope times the load change, which the
    linear F_x leaves out): the check says so, and its |dF_n beta| / |F_n0 beta| is the nonlinear run's.
    On the car with rigid joints (with the bushings the x error is +1 to +4 %: the wheels' recession
    compliance adds an x response the linear model has)."""
    builtin = rigid_builtin
    prep = ride.prepare(builtin, ride.RunSpec())
    sd = ride.execute(prep)
    nonlin = ride.postprocess(prep, sd, builtin)
    lin, validity = linear.simulate(builtin, prep.spec)
    assert np.abs(_rmsi_ratio(lin, nonlin, 2)).max() < 0.03
    assert _rmsi_ratio(lin, nonlin, 0).min() < -0.05
    assert not validity.holds and not validity.lifts
    assert validity.largest_tilt_force_error > linear.BILINEAR_MAX
    lm = linear.linearise(prep)
    du = lm.road_deviation()
    for j, c in lm.tilt_corners():  # the same ratio from the nonlinear run's own normal force
        fn = ride._sensor(prep.model, sd, f"tyre_load_{c}")[:, 0]
        beta = du[:, j]
        truth = np.max(np.abs((fn - lm.static_load_n[c]) * beta)) / np.max(np.abs(lm.static_load_n[c] * beta))
        assert validity.bilinear[c] == pytest.approx(truth, abs=0.03), c
    assert "does not hold" in validity.message() and "rigid ring" in validity.message()


def test_iso8608_on_the_ring_frequency_domain_matches_the_time_domain_run(builtin):
    """Class B at 60 km/h over 300 m (tools/linear_ring_check.py runs the 60 s of the issue): a_w from
    the PSD against the nonlinear run; the PSD's r.m.s. ratio |dF_n beta| / |F_n0 beta| (Isserlis)
    against the linear run's own time series of the same road."""
    prep, lm, fd, td = iso_runs.class_b_runs(builtin)
    iso_runs.assert_a_w_agree(fd, td)
    assert fd.validity.holds
    du = lm.road_deviation()
    sd = linear.response(lm, du)
    for j, c in lm.tilt_corners():
        dfn = ride._sensor(prep.model, sd, f"tyre_load_{c}")[:, 0] - lm.static_load_n[c]
        rms = np.sqrt(np.mean((dfn * du[:, j]) ** 2) / np.mean((lm.static_load_n[c] * du[:, j]) ** 2))
        assert fd.validity.bilinear[c] == pytest.approx(rms, rel=0.1), c


def test_linear_cli_takes_the_car_s_own_ring(cli):
    r = cli("linear", "--speed", "60", "--road", "iso8608:class=B", "--json")
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out["tyre"] == "rigid_ring" and "tilt_road_anchor_fl" in out["inputs"]
    val = out["validity"]
    assert val["holds"] is True and 0 < val["max_tilt_force_error"] < val["bilinear_threshold"]
    assert set(val["bilinear_ratio"]) == set(linear.CORNER_NAMES)


def test_design_matrix_linear_refuses_the_ring_in_one_line(cli, tmp_path):
    r = cli("design-matrix", "--kind", "ride", "--method", "linear", "--dps", "9", "-o", tmp_path / "m.csv",
            cwd=tmp_path)
    assert r.returncode == 2 and r.stdout == ""
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("ridesim: error: --method linear")
    assert "nonlinear one" in lines[0] and "--tyre envelope" in lines[0]
    assert not any(tmp_path.iterdir())


def test_linear_tyre_option_bad_value_is_one_line(cli, tmp_path):
    r = cli("linear", "--tyre", "bogus", "--json", cwd=tmp_path)
    assert r.returncode == 2 and r.stdout == ""
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("ridesim: error:") and "--tyre" in lines[0]
    assert "rigid_ring" in lines[0] and not any(tmp_path.iterdir())


def test_the_refusal_is_measured_the_ring_s_linear_matrix_misses_the_tolerance(builtin):
    """Why design-matrix --method linear refuses the ring: its front matrix (DPs 9, 12, the paper's bar)
    against the nonlinear one misses the 3 % of each row's largest element that the envelope tyre's
    meets (tests/test_linear.py); when this fails, the linear model carries the ring and the refusal
    (the rigid ring's linear_matrix_refusal) should go."""
    from ridesim.studies import design_ride, ride_matrix

    dps = design_ride.select_dps(builtin.axle("front"), [9, 12])
    plan = ride_matrix.ride_design_tasks(builtin, "front", spec={"road": "bar"}, dps=dps)
    lin = plan.assemble([linear.run_task(t) for t in plan.tasks])  # the refused path, run anyway
    nonlin = design_ride.ride_matrices(builtin, axles=("front",), spec={"road": "bar"}, dps={"front": dps},
                                       executor="serial", progress=False)["front"]
    err = np.abs(lin.matrix - nonlin.matrix) / np.abs(nonlin.matrix).max(axis=1, keepdims=True)
    assert err.max() > 0.03
    with pytest.raises(linear.LinearError, match="the linear ride matrix of rigid-ring tyres"):
        linear.ride_matrices(builtin, axles=("front",), spec={"road": "bar"}, dps={"front": dps}, workers=1,
                             progress=False)
