"""The exact static equilibrium (statics.py) against truths computed here: the car's own force
and moment balance, the same state from a cold and a warm start, the same state on the run's
model as on the flat-road one; and the block-lifted linear response against the step-by-step
recursion. The tyre is pinned to the envelope model."""
from __future__ import annotations

import mujoco
import numpy as np
import pytest

from ridesim.design import matrix as design_matrix
from ridesim.linear import model as linear
from ridesim.model import builder, statics
from ridesim.ride import run as ride

TYRE = "envelope"


@pytest.fixture(scope="module")
def car(builtin):
    return builtin.with_tyre_model(TYRE)


@pytest.fixture(scope="module")
def solved(car):
    """(model built with the solved preloads, data at the solved state, equilibrium)."""
    eq = statics.flat_road(car)
    spec, _ = builder.build(car, eq.preloads, textures=False)
    model = spec.compile()
    data = mujoco.MjData(model)
    data.qpos[:] = eq.qpos
    mujoco.mj_forward(model, data)
    return model, data, eq


def test_the_car_stands_still_at_zero_stroke_and_the_tyres_carry_its_weight(car, solved):
    model, data, eq = solved
    assert np.abs(data.qacc).max() < statics.STATIC_ACC_TOL  # rebuilt from the preloads: the same state
    assert max(abs(s) for s in statics.strokes_mm(model, data, car).values()) < 1e-6
    # force and moment balance about the CG, from MuJoCo's masses and the contact sites (independent of qacc)
    chassis = model.body("chassis").id
    weight = model.body_subtreemass[chassis] * builder.GRAVITY
    loads = np.array([eq.tyre_loads_n[c] for c, _, _ in builder.CORNERS])
    assert loads.sum() == pytest.approx(weight, rel=1e-9)
    x = np.array([data.site(f"contact_{c}").xpos[:2] for c, _, _ in builder.CORNERS])
    np.testing.assert_allclose(loads @ x / weight, data.subtree_com[chassis][:2], atol=1e-9)


def test_the_free_motions_stay_where_they_started(car, solved):
    """Nothing resists the car's position and heading on a flat road: Newton's minimum-norm steps
    leave them be, to the rounding their finite-difference columns hold (1e-9 of the largest
    column): with the powertrain's DOFs the built-in car drifts 4e-9 m in x and 1.3e-8 rad in
    heading, so 1e-8 m and 5e-8 rad; holding them outright kept a car on MF 6.1 rings from its
    equilibrium (test_tir_formats' mm twin)."""
    model, data, _ = solved
    spec, _ = builder.build(car, statics.first_estimate(car), textures=False)
    m0 = spec.compile()
    start = mujoco.MjData(m0)
    mujoco.mj_forward(m0, start)
    np.testing.assert_allclose(data.qpos[:2], start.qpos[:2], atol=1e-8)  # x, y
    heading = [np.arctan2(d.xmat[model.body("chassis").id][3], d.xmat[model.body("chassis").id][0]) for d in
               (data, start)]
    assert heading[0] == pytest.approx(heading[1], abs=5e-8)


@pytest.mark.usefixtures("own_caches")  # the moved car not yet solved, whatever ran before
def test_cold_and_warm_starts_find_one_state_and_the_run_model_the_same_bitwise(car):
    ax = car.axle("rear")
    dp = design_matrix.axle_dps(ax)[11]  # DP12, the rear matrix's largest column
    moved = car.with_axle(ax.with_hardpoints(design_matrix.moved_hardpoints(ax, (dp,), (1.0,))))
    ref = statics.flat_road(car)
    warm, cold = statics.flat_road(moved, ref), statics.flat_road(moved)
    np.testing.assert_allclose(warm.qpos, cold.qpos, atol=1e-9)
    for c in warm.preloads.spring_n:
        assert warm.preloads.spring_n[c] == pytest.approx(cold.preloads.spring_n[c], rel=1e-9)
    assert warm.preloads.spring_n["rl"] != pytest.approx(ref.preloads.spring_n["rl"], rel=1e-6)  # it did move
    prep = ride.prepare(moved, ride.RunSpec(tyre=TYRE, duration_s=0.5), car)  # solved on its own run model
    on_run_model = ride._EQUILIBRIA[ride._equilibrium_key(moved, car)]
    assert np.array_equal(on_run_model.qpos, warm.qpos) and on_run_model.preloads == warm.preloads
    assert np.array_equal(ride.equilibrium(car).qpos, ref.qpos)
    assert prep.model.ntex == 0  # a run that is not rendered compiles no textures


def test_a_state_that_is_not_static_is_one_clear_error(car, solved):
    model, _, _ = solved
    data = mujoco.MjData(model)  # the design position: the tyres not yet deflected
    mujoco.mj_forward(model, data)
    expect = (r"^<built-in paper-sedan>: axles\.\*\.spring, axles\.\*\.tyre, masses: the car is not at rest on a "
              r"flat road \(an acceleration of .* at joint '\w+', expected below 1e-06\); expected")
    with pytest.raises(statics.StaticsError, match=expect):
        statics.check_static(car, model, data)


def _step_by_step(lm, control):
    du = control[:, list(lm.inputs)] - lm.u0[list(lm.inputs)]
    x = np.zeros((len(du), lm.A.shape[0]))
    for k in range(len(du) - 1):
        x[k + 1] = lm.A @ x[k] + lm.B @ du[k] + lm.residual
    return lm.y0 + x @ lm.C.T + du @ lm.D.T


@pytest.mark.parametrize("road", ["bar", "iso8608:class=B,seed=3,length_m=20"])
def test_block_lifted_response_is_the_step_by_step_recursion(car, road):
    spec = ride.RunSpec(road=road, tyre=TYRE, duration_s=1.0037)  # not a whole number of blocks
    prep = ride.prepare(car, spec)
    lm = linear.linearise(prep)
    control = prep.control[0]
    ref, y = _step_by_step(lm, control), linear.response(lm, lm.deviation(control))
    scale = np.abs(ref - lm.y0).max(axis=0)
    assert scale[lm.sensor_rows("vel_driver")].max() > 1e-3  # the road moves the car
    assert np.all(np.abs(y - ref) <= 1e-9 * scale + 1e-15 * (1 + np.abs(lm.y0))), np.abs(y - ref).max(axis=0)
    rows = np.r_[lm.sensor_rows("tyre_load_rl"), lm.sensor_rows("vel_vip")]
    np.testing.assert_array_equal(linear.response(lm, lm.deviation(control), rows).shape, (prep.nstep, rows.size))
    np.testing.assert_allclose(linear.response(lm, lm.deviation(control), rows), y[:, rows], rtol=0, atol=1e-12)


def test_matrix_outputs_are_the_full_run_s_rmsi(car):
    prep = ride.prepare(car, ride.RunSpec(tyre=TYRE))
    lm = linear.linearise(prep)
    du = lm.deviation(prep.control[0])
    sd = linear.response(lm, du)
    full = ride.postprocess(prep, sd, car)
    lean = linear.matrix_outputs(lm)
    for p, x in full.rmsi_means().items():
        assert lean[f"rmsi_mean.{p}"] == pytest.approx(x, rel=1e-12)
    assert lean["max_tyre_load_drop"] == pytest.approx(linear.time_validity(lm, sd, du).largest, rel=1e-12)
