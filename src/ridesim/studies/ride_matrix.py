"""Ride design matrix (paper Eq. 11): A_ij = d mean RMSI_i / d DP_j from perturbed ride runs.

FR_i = the mean RMSI (Eq. 10) at position i (paper Table 13: driver, floor, steering, VIP,
passenger; m/s^2); DP_j = a hardpoint coordinate of the right corner (mm; the left corner
mirrors it, as in the SDF matrix). Central differences over +-``step_mm``:

    A_ij = (RMSI_i(DP_j + h) - RMSI_i(DP_j - h)) / 2h      (m/s^2 per mm)

Each perturbed car is one :class:`ridesim.studies.sweep.Task` whose equilibrium is warm-started from
the unperturbed car's (``reference_toml``), so the 2 x n runs are independent and go through
any executor of :mod:`ridesim.studies.sweep`; the unperturbed car is one more run (the FR values).

    tasks, assemble = ride_design_tasks(vehicle, "front", 1.0)
    dm = assemble(sweep.run_tasks(tasks, "processes"))      # a DesignMatrix, kind "ride"

(``design_ride.ride_matrix`` / ``ride_matrices`` do this for one or both axles.)
"""
from __future__ import annotations

from typing import Callable, NamedTuple

import numpy as np

from ridesim.studies import sweep
from ridesim.design.matrix import DP, DesignMatrix, axle_dps, fr_labels, moved_hardpoints
from ridesim.errors import UserError
from ridesim.model.builder import SENSOR_POSITIONS
from ridesim.vehicle.reader import Vehicle

DEFAULT_STEP_MM = 1.0
UNITS = "m/s^2/mm"
DIRECTIONS = ("z", "x", "both")


def ride_outputs(direction: str = "z") -> tuple[list[str], tuple[str, ...]]:
    """Sweep output names and FR labels of the ride FRs: mean RMSI in z (Table 13), in x, or both."""
    if direction not in DIRECTIONS:
        raise UserError(f"--direction: found {direction!r}, expected one of {', '.join(DIRECTIONS)}")
    axes = {"z": ("",), "x": ("_x",), "both": ("", "_x")}[direction]
    names = [f"rmsi_mean{a}.{p}" for a in axes for p in SENSOR_POSITIONS]
    frs = [p + (" x" if a else " z" if direction == "both" else "") for a in axes for p in SENSOR_POSITIONS]
    return names, fr_labels(frs)


class RidePlan(NamedTuple):
    """The runs of one ride design matrix and how to assemble it from their results."""

    tasks: list[sweep.Task]
    assemble: Callable[[list[dict]], DesignMatrix]


def run_dict(spec) -> dict:
    """RunSpec fields of a spec given as None (the default), a dict or a RunSpec."""
    from ridesim.ride.run import RunSpec

    if spec is None:
        spec = RunSpec()
    elif isinstance(spec, dict):
        spec = RunSpec(**spec)
    return spec.as_dict()


def ride_design_tasks(vehicle: Vehicle, axle: str, step_mm: float = DEFAULT_STEP_MM, spec=None,
                      dp_set: str | None = None, dps=None, direction: str = "z") -> RidePlan:
    """Tasks (first the unperturbed car, then +h and -h per DP) and the assembler.

    ``spec``: the run (a RunSpec or its dict; default the paper's bar test); ``dp_set`` /
    ``dps``: which DPs (default the axle's own set, paper numbering); ``direction``: FRs in
    z (the paper's), x or both (see :func:`ride_outputs`).
    """
    names, frs = ride_outputs(direction)
    if axle not in vehicle.axles:
        raise UserError(f"axle: found {axle!r}, expected front or rear")
    if not (np.isfinite(step_mm) and step_mm > 0):
        raise UserError(f"ride design matrix step: found {step_mm}, expected a positive step in mm")
    ax = vehicle.axle(axle)
    dps: tuple[DP, ...] = axle_dps(ax, dp_set) if dps is None else tuple(dps)
    run = run_dict(spec)
    ref = vehicle.to_toml()
    centre = sweep.Task(ref, run, None, {"axle": axle, "dp": "", "delta_mm": 0.0})
    tasks = [centre]
    for dp in dps:
        for sgn in (1.0, -1.0):
            moved = vehicle.with_axle(ax.with_hardpoints(moved_hardpoints(ax, (dp,), (sgn * step_mm,))))
            tasks.append(sweep.Task(moved.to_toml(), run, ref, {"axle": axle, "dp": dp.label,
                                                                "delta_mm": sgn * step_mm}))
    keys = [t.key for t in tasks]

    def assemble(results: list[dict]) -> DesignMatrix:
        by_key = {r["key"]: r for r in results}
        missing = [k for k in keys if k not in by_key]
        if missing:
            raise UserError(f"ride design matrix ({axle}): {len(missing)} of its {len(keys)} runs have no result")
        failed = [(t.inputs, by_key[t.key]["error"]) for t in tasks if by_key[t.key]["status"] != "ok"]
        if failed:
            (inp, err), n = failed[0], len(failed)
            what = f"{inp['dp']} {inp['delta_mm']:+g} mm" if inp["dp"] else "the unperturbed car"
            raise UserError(f"ride design matrix ({axle}): {n} run(s) failed, first {what}: {err}")

        def rmsi(k):
            out = by_key[k]["outputs"]
            return np.array([out[n] for n in names])

        a = np.empty((len(names), len(dps)))
        for j in range(len(dps)):
            a[:, j] = (rmsi(keys[1 + 2 * j]) - rmsi(keys[2 + 2 * j])) / (2.0 * step_mm)
        return DesignMatrix("ride", axle, frs, tuple(d.label for d in dps), a, "fd",
                            rmsi(keys[0]), UNITS, {"step_mm": step_mm, "run": run, "runs": len(keys),
                                                   "direction": direction,
                                                   "wall_s": float(sum(by_key[k]["wall_s"] for k in keys))})

    return RidePlan(tasks, assemble)

