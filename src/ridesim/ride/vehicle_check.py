"""``ridesim vehicle check``: everything a later command would refuse, run once on the vehicle,
so that a file it accepts runs every command with its default options.

Beyond the reader's own checks (types, bounds, geometry, assembly over +-20 mm): the model
checks (the lumps fit the body, the car stands, the springs carry it), the performance index
of both axles (index, design), the kinematic sweep over the default travel (kinematics), the
flat-road equilibrium, the generated MJCF as written and read back (generate), the body's
free-free modes (modal) and the default ride test (simulate: the 10 mm bar at 40 km/h, 3 s).
"""
from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from ridesim.errors import UserError
from ridesim.vehicle.reader import Vehicle

DEFAULT_TRAVEL_MM = (-80.0, 80.0, 41)  # kinematics' default --travel


@dataclass
class CheckReport:
    steps: list[str]
    wall_s: float
    rmsi_mean: dict[str, float]


def check(v: Vehicle, ride_test: bool = True) -> CheckReport:
    """Raise UserError (naming file and key) on the first thing a command would refuse."""
    import mujoco

    from ridesim.model import modal
    from ridesim.ride import run as ride
    from ridesim.model import compiled as vehicle_model
    from ridesim.design.performance import performance_index

    t0 = time.perf_counter()
    steps = []
    vehicle_model.check(v)
    steps.append("model")
    if v.body.visual is not None:
        from ridesim.model import visuals

        visuals.check(v)  # as `ridesim render` reads it
        steps.append("body mesh")
    travel = np.linspace(*DEFAULT_TRAVEL_MM[:2], DEFAULT_TRAVEL_MM[2])
    for pos, ax in v.axles.items():
        try:
            ax.corner().curves(travel)
        except UserError as e:
            raise UserError(f"{v.origin}: axles.{pos}.hardpoints: {e}; expected a linkage that moves over the "
                            f"default travel {DEFAULT_TRAVEL_MM[0]:g}..{DEFAULT_TRAVEL_MM[1]:g} mm") from None
        performance_index(ax)
    steps.append("kinematics and index")
    eq = ride.equilibrium(v)
    vm = vehicle_model.build_vehicle_model(v, equilibrium=eq)
    try:
        mujoco.MjModel.from_xml_string(vm.spec.to_xml(), {f"assets/{k}": b for k, b in vm.assets.items()})
    except ValueError as e:
        raise UserError(f"{v.origin}: the generated MJCF does not load back ({' '.join(str(e).split())})") from None
    steps.append("equilibrium and MJCF")
    modal.modes(v)  # as `ridesim modal` does
    steps.append("body modes")
    rmsi = {}
    if ride_test:
        rmsi = ride.simulate(v, ride.RunSpec()).rmsi_means()
        steps.append("default ride run")
    return CheckReport(steps, time.perf_counter() - t0, rmsi)
