"""Free-free modes of the generated body, from the compiled MjModel itself.

The body's source (ridesim.bodies) computes them on the body-only model that the builder
gives it: the lumped body's against Table 14, an FE body's against its file's (MAC at the
attachment nodes); here they are asked for by vehicle.
"""
from __future__ import annotations

import numpy as np

from ridesim import bodies
from ridesim.bodies.fe_modes import write_npz
from ridesim.bodies.free_modes import PointShapes
from ridesim.model import builder
from ridesim.vehicle.reader import Vehicle


def modes(vehicle: Vehicle) -> list:
    """The generated body's free-free modes against its source's targets (``bodies.of(vehicle).modes``)."""
    return bodies.of(vehicle).modes(vehicle, builder)


def point_shapes(vehicle: Vehicle) -> PointShapes:
    """The elastic modes of ``modes`` at the sensors and body-side hardpoints (vehicle frame)."""
    return bodies.of(vehicle).point_shapes(vehicle, builder)


def export_npz(vehicle: Vehicle, path) -> dict[str, np.ndarray]:
    """Write the body's free-free modes as an FE body NPZ file (``ridesim body export-npz``); the arrays."""
    arrays = bodies.of(vehicle).export_arrays(vehicle, builder)
    write_npz(path, arrays)
    return arrays
