"""Rigid statics: the static tyre loads from the CG of all masses, before any model is built.

Below the builder (which needs a corner's static load for a rigid-ring tyre) and the
statics (which start their Newton solve from these loads): the body's mass and CG come from
its source (ridesim.bodies), nothing here compiles a model.
"""
from __future__ import annotations

from ridesim import bodies
from ridesim.errors import UserError
from ridesim.vehicle.reader import Vehicle

GRAVITY = 9.81


class StaticsError(UserError):
    """The vehicle cannot stand at its design position."""


def unsprung_kg(vehicle: Vehicle, axle_name: str) -> float:
    return vehicle.axle(axle_name).masses.unsprung_kg


def corner_loads(vehicle: Vehicle) -> dict[str, float]:
    """Static tyre loads (N) per corner from the CG of all masses: fore-aft by the lever rule,
    left-right on each axle by the CG's lateral offset y over the axle's track t (the right
    wheel carries (1 + 2 y / t) / 2 of its axle; each axle's load taken at the CG's y)."""
    xf = vehicle.axle("front").hardpoints["wheel_centre"][0]
    xr = vehicle.axle("rear").hardpoints["wheel_centre"][0]
    mb, cg_mm, _ = bodies.of(vehicle).rigid(vehicle)
    muf, mur = unsprung_kg(vehicle, "front"), unsprung_kg(vehicle, "rear")
    m_tot = mb + 2 * muf + 2 * mur
    x_cg = (mb * cg_mm[0] + 2 * muf * xf + 2 * mur * xr) / m_tot
    if not xf < x_cg < xr:
        raise StaticsError(f"{vehicle.origin}: body.cg_mm: the vehicle's CG (x = {x_cg:.0f} mm) must lie between the axles "
                           f"({xf:.0f}..{xr:.0f} mm) for the car to stand on four wheels")
    w = m_tot * GRAVITY
    front = 0.5 * w * (xr - x_cg) / (xr - xf)
    rear = 0.5 * w - front
    y_cg = mb * cg_mm[1] / m_tot  # the unsprung masses sit symmetrically
    out = {}
    for axle_name, load in (("front", front), ("rear", rear)):
        shift = 2.0 * y_cg / (2.0 * vehicle.axle(axle_name).hardpoints["wheel_centre"][1])
        if not abs(shift) < 0.9:
            raise StaticsError(f"{vehicle.origin}: body.cg_mm: the vehicle's CG (y = {y_cg:.0f} mm) must lie well "
                               f"inside the {axle_name} track for the car to stand on four wheels")
        out[axle_name[0] + "l"], out[axle_name[0] + "r"] = load * (1.0 - shift), load * (1.0 + shift)
    return out


def static_load(vehicle: Vehicle, axle_name: str, side: str = "left") -> float:
    """Static tyre load (N) of the ``side`` ("left" | "right") wheel of an axle, from rigid
    statics (corner_loads)."""
    return corner_loads(vehicle)[axle_name[0] + side[0]]
