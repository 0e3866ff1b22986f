"""The constraint solver a run steps with: MuJoCo's PGS where the car's constraint rows are few
against its DOFs, else Newton; both converged to the same answer.

The cars' constraints are their linkages' closures (equality rows: a McPherson corner's ball
joint and tie rod, 4 rows; a double wishbone's 7-10; an FE body's node ties) and nothing else
(no contacts). Newton factorises the Hessian M + J'DJ (nv x nv, sparse) every step, whatever
the row count; PGS sweeps the rows of the dual (nefc x nefc, after nefc solves with M's own
factor). Measured on this round's cars (2 cores; rollout, us per step, Newton | PGS): built-in
car on rings (nv 108, 8 rows) 94 | 70, on the envelope tyre (nv 92) 77 | 49;
sedan_force_elements (nv 61, 6 rows) 59 | 45; sla_sedan (nv 49, 20 rows) 40 | 45; the tests'
FE frame car (nv 135, 46 rows) 145 | 202. The rule nefc^2 <= nv picks the faster one on each.

Both solve the same convex problem; PGS, stopped at TOLERANCE (no further improvement in
double precision) within PGS_ITERATIONS, matches Newton's record of the built-in car's bar run
to 7e-11 of the record's largest value (a tyre load; 6e-8 of the smallest sensor's own peak), its
mean RMSI to 1e-10: the choice moves no result. Statics and the linear model use Newton (the
builder's setting); only the stepping switches solver.

A run also steps without MuJoCo's island discovery (mjDSBL_ISLAND): a car's constraint rows all
lie in its one kinematic tree, so the islands found every step are that tree and the
unconstrained internal states, and the solve over all DOFs at once is the same problem.
Measured paired in one process (alternated rollouts, median of 9 ratios): the built-in car 0.976x
a step, its record bitwise the same; the tests' FE frame car (Newton, 46 rows) 0.944x, its record
within 1.5e-12 of the largest value. The linear model, made on a copy of a prepared run's model,
keeps it (its A moves by 1e-14); the statics keep the builder's setting, islands on.
"""
from __future__ import annotations

import mujoco

TOLERANCE = 1e-16  # PGS stops when a sweep improves its cost by less than this (relative)
PGS_ITERATIONS = 100  # sweeps at most (11 on the built-in car, 37 on sla_sedan's 20 rows)
NEWTON_TOLERANCE = 1e-10  # the builder's Newton settings (statics, linear model, and runs with many rows)
NEWTON_ITERATIONS = 50


def use_newton(opt) -> None:
    """Set an MjOption (a spec's or a compiled model's) to the builder's Newton solver."""
    opt.solver = mujoco.mjtSolver.mjSOL_NEWTON
    opt.iterations = NEWTON_ITERATIONS
    opt.tolerance = NEWTON_TOLERANCE


def uses_pgs(nv: int, nefc: int) -> bool:
    """Whether PGS is the cheaper solve for ``nefc`` constraint rows on ``nv`` DOFs."""
    return 0 < nefc and nefc * nefc <= nv


def choose(model: mujoco.MjModel, data: mujoco.MjData) -> None:
    """Set ``model``'s solver for stepping from its rows at ``data``'s state (after mj_forward),
    and step it as one island."""
    model.opt.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_ISLAND)
    if uses_pgs(model.nv, int(data.nefc)):
        model.opt.solver = mujoco.mjtSolver.mjSOL_PGS
        model.opt.tolerance = TOLERANCE
        model.opt.iterations = PGS_ITERATIONS
    else:
        use_newton(model.opt)
