"""The run's constraint solver (ridesim.model.solver): PGS where the rows are few, Newton otherwise,
and the choice moves no result: the same run stepped with the other solver, sensor by sensor."""
from __future__ import annotations

import copy
from pathlib import Path

import mujoco
import numpy as np
import pytest

from ridesim.model import solver
from ridesim.ride import run as ride
from ridesim.vehicle import reader as vehicle

CARS = {"mcpherson+five_link": None,  # the built-in car: 8 rows on 108 DOFs
        "double_wishbone": Path(__file__).resolve().parents[1] / "docs" / "examples" / "sla_sedan.toml"}  # 20 on 49
AGREE = 1e-9  # max |difference| / max |value| of any sensor over the run (measured 7e-11, 1e-12)


@pytest.mark.parametrize("nv, nefc, pgs", [(108, 8, True), (61, 6, True), (49, 20, False), (150, 61, False),
                                           (108, 0, False), (64, 8, True), (63, 8, False)])
def test_pgs_where_the_rows_squared_fit_in_the_dofs(nv, nefc, pgs):
    assert solver.uses_pgs(nv, nefc) is pgs


@pytest.mark.parametrize("car", list(CARS))
def test_the_other_solver_steps_the_same_run(car):
    """The paper test's first 0.6 s (the bar under the front axle), stepped as prepared and again
    with the solver the rule did not pick (Newton's settings as the builder sets them, or PGS as
    solver.choose sets it): every sensor agrees within AGREE."""
    v = vehicle.load(CARS[car])
    prep = ride.prepare(v, ride.RunSpec(duration_s=0.6))
    picked = prep.model.opt.solver
    assert picked == (mujoco.mjtSolver.mjSOL_PGS if car == "mcpherson+five_link" else mujoco.mjtSolver.mjSOL_NEWTON)
    other = copy.deepcopy(prep.model)
    if picked == mujoco.mjtSolver.mjSOL_PGS:
        solver.use_newton(other.opt)
    else:
        other.opt.solver, other.opt.tolerance = mujoco.mjtSolver.mjSOL_PGS, solver.TOLERANCE
        other.opt.iterations = solver.PGS_ITERATIONS
    a = ride.execute(prep)
    b = ride.execute(ride.PreparedRun(**{**prep.__dict__, "model": other}))
    assert np.all(np.isfinite(a)) and np.all(np.isfinite(b))
    assert np.max(np.abs(a - b)) / np.max(np.abs(a)) < AGREE
    # each sensor against its own peak (velocities, loads, angles: 6e-8 measured, a near-zero
    # lateral velocity), and the run's figures themselves
    peak = np.maximum(np.max(np.abs(a), axis=0), 1e-3)
    assert np.max(np.max(np.abs(a - b), axis=0) / peak) < 1e-5
    # the figures: where PGS was picked, Newton's within 1e-8 (measured 1e-10); where Newton was
    # picked (20 rows), PGS converges more slowly, 7e-7 off in x (the reason it is not picked there)
    ra, rb = ride.postprocess(prep, a, v), ride.postprocess(prep, b, v)
    tol = 1e-8 if picked == mujoco.mjtSolver.mjSOL_PGS else 1e-5
    for axis in ("z", "x"):
        for p, want in ra.rmsi_mean(axis).items():
            assert abs(rb.rmsi_mean(axis)[p] / want - 1) < tol, (axis, p)


def test_the_linear_model_linearises_through_newton_and_leaves_the_run_as_it_was():
    """The built-in car steps with PGS; its linearisation goes through Newton on a copy, so the
    prepared run still steps with PGS afterwards (and gives the same record)."""
    from ridesim.linear import model as linear

    prep = ride.prepare(vehicle.load(None), ride.RunSpec(duration_s=0.3))
    before = ride.execute(prep)
    lm = linear.linearise(prep)
    assert prep.model.opt.solver == mujoco.mjtSolver.mjSOL_PGS and prep.model.opt.tolerance == solver.TOLERANCE
    assert np.array_equal(ride.execute(prep), before)
    newton = copy.copy(prep.model)  # the same run, its model set to Newton before: the same A, B, C, D
    solver.use_newton(newton.opt)
    lm_newton = linear.linearise(ride.PreparedRun(**{**prep.__dict__, "model": newton}))
    for m in ("A", "B", "C", "D"):
        assert np.array_equal(getattr(lm, m), getattr(lm_newton, m)), m


def test_a_run_steps_as_one_island_and_islands_move_no_result():
    """solver.choose turns MuJoCo's island discovery off (the car's constraints are one tree); the
    same run stepped with it on gives the same record (the built-in car: bitwise, measured)."""
    prep = ride.prepare(vehicle.load(None), ride.RunSpec(duration_s=0.6))
    assert prep.model.opt.disableflags & int(mujoco.mjtDisableBit.mjDSBL_ISLAND)
    islands = copy.copy(prep.model)
    islands.opt.disableflags &= ~int(mujoco.mjtDisableBit.mjDSBL_ISLAND)
    a = ride.execute(prep)
    b = ride.execute(ride.PreparedRun(**{**prep.__dict__, "model": islands}))
    assert np.all(np.isfinite(a)) and np.max(np.abs(a - b)) / np.max(np.abs(a)) < AGREE
