"""The default time step is set by accuracy, and a MuJoCo release that moves the physics fails here.

The built-in car (rigid ring, implicitfast) runs the paper's test at its own step and at a 4x finer
one; the mean RMSI in z and x at every position must agree within 1 % (the step study,
tools/step_study.py, docs/timestep.md, chose the default this way on MuJoCo 4.2). On MuJoCo 4.0.1
the same check failed by 3.7 % at 0.8 ms: this is the test that would have caught it.
"""
from __future__ import annotations

import numpy as np
import pytest

from ridesim.model import builder
from ridesim.ride import run as ride
from ridesim.tyres import TYRES

RMSI_TOLERANCE = 0.01
# The ring's longitudinal slip element is a first-order lag solved by implicit Euler, whose peak is
# first order in the step (measured on MuJoCo 4.2 with the bushings: -5.3 % at 0.8 ms, -5.2 % at 1.0 ms, against
# a 4x finer step; docs/timestep.md): the peak F_x is held to its measured error plus a margin,
# so a change in the slip element shows, while the RMSI above is held to 1 %.
PEAK_FX_TOLERANCE = 0.15


@pytest.fixture(scope="module")
def fine_run(builtin):
    return ride.simulate(builtin, ride.RunSpec(timestep_s=builder.timestep(builtin) / 4))


def test_the_default_step_is_the_rigid_ring_cars_own(default_run, builtin):
    prep, _, res = default_run
    assert res.spec["timestep_s"] == builder.timestep(builtin) == TYRES["rigid_ring"].timestep_s
    assert prep.model.opt.timestep == TYRES["rigid_ring"].timestep_s


@pytest.mark.parametrize("axis", [2, 0], ids=["z", "x"])
def test_default_step_rmsi_within_1pct_of_a_4x_finer_step(default_run, fine_run, axis):
    coarse, fine = default_run[2].rmsi_means(axis=axis), fine_run.rmsi_means(axis=axis)
    for p in ride.POSITIONS:
        assert abs(coarse[p] / fine[p] - 1.0) < RMSI_TOLERANCE, (p, coarse[p], fine[p])


def test_default_step_peak_fx_against_a_4x_finer_step(default_run, fine_run):
    coarse, fine = float(np.max(default_run[2].fx_n["fl"])), float(np.max(fine_run.fx_n["fl"]))
    assert fine > coarse > 0.0  # the lag of implicit Euler lowers the peak, it does not raise it
    assert coarse / fine - 1.0 > -PEAK_FX_TOLERANCE, (coarse, fine)
