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
