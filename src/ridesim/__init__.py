"""ridesim: full-vehicle ride simulation and axiomatic suspension design on MuJoCo.

The Python API (the ``ridesim`` command calls the same functions; docs/api.md):

Vehicles
    load_vehicle(path=None) -> Vehicle          a vehicle file (TOML); None: the built-in paper sedan
    export_vehicle(path, vehicle=None)          write a vehicle as an editable TOML file
Kinematics
    kinematic_curves(vehicle, axle, travel_mm) -> Curves   SDF curves against wheel travel (numpy, .to_dataframe())
    performance_index(vehicle, axle) -> dict    Eq. 5 index of each SDF against the targets
    roll_stiffness(vehicle, axle) -> dict       springs' and anti-roll bar's roll rates at design
Ride runs
    simulate(vehicle, road, speed_kph, duration_s, **options) -> Run
                                                a run: .rmsi_mean(), .comfort(), .metrics(), .arrays (numpy),
                                                .to_dataframe() (pandas), .save(path)
    load_run(path) -> Run                       a saved run (.npz)
    run_spec(road, speed_kph, duration_s, **options) -> RunSpec
Roads
    road(spec) -> Road                          a road profile: .height(x_m, "left")
    export_road(spec, path, vehicle=None)       any road as an OpenCRG (.crg) file
Design
    compute_design_matrix(vehicle, kind="sdf"|"ride", axle) -> DesignMatrix   .frs, .dps, .matrix, .to_dataframe()
    run_sweep(study=None, params=..., outputs=...) -> Sweep           .table (pandas), .sensitivities()

Errors in what you pass raise UserError (a ValueError) with a message naming the file,
key or argument. Units are in the names (mm, kph, s); conventions: docs/conventions.md.
(The verbs in kinematic_curves, compute_design_matrix and run_sweep keep these names apart
from the package ridesim.kinematics and the modules ridesim.design.matrix and ridesim.studies.sweep.)
"""
from typing import TYPE_CHECKING

from ridesim.errors import UserError

__version__ = "0.1.0"

__all__ = [
    "POSITIONS", "Curves", "Run", "Sweep", "UserError", "compute_design_matrix", "export_road", "export_vehicle",
    "kinematic_curves", "load_run", "load_vehicle", "performance_index", "road", "roll_stiffness", "run_spec",
    "run_sweep", "simulate",
    "__version__",
]

if TYPE_CHECKING:  # for type checkers and the API reference; at run time the names load on first use
    from ridesim.api import (POSITIONS, Curves, Run, Sweep, compute_design_matrix, export_road, export_vehicle,
                             kinematic_curves, load_run, load_vehicle, performance_index, road, roll_stiffness,
                             run_spec, run_sweep, simulate)


def __getattr__(name: str):
    """The API names, imported on first use: ``ridesim`` (the command) starts without numpy, so a
    Ctrl-C while it loads reaches its handler instead of a traceback."""
    if name in __all__:
        from ridesim import api

        value = getattr(api, name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'ridesim' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
