"""The seats of a vehicle: reading ``[seats.<position>]``, the builder's hook, and SEAT.

Positions: ``POSITIONS`` (the body points a seat can stand on; its floor point is that sensor's
lump). Models: ``MODELS`` (name -> class with ``KEYS``, ``mass_kg``, ``add``). The occupants and
seat frames are part of the body the vehicle file states (body.mass_kg, cg_mm and inertia_kgm2
are those of the loaded body): their masses are taken out of the body's rigid core
(``point_masses``), so the car weighs what the file says and its static loads do not change.

SEAT (ISO 10326-1: 100 x a_w on the seat surface / a_w on the floor beneath it) is a run's
metric: ``ride.RunResult.seats``.
"""
from __future__ import annotations

import difflib
import math

import numpy as np

from ridesim import inputs
from ridesim.errors import UserError
from ridesim.seats.cushion import CushionSeat

POSITIONS = ("driver", "passenger", "vip")
MODELS = {"cushion": CushionSeat}


class SeatError(UserError):
    """A [seats] table that cannot be read; the message names the file and key."""


def read(origin: str, doc) -> dict:
    """``{position: seat}`` from the vehicle file's [seats] table (None: no seats)."""
    if doc is None:
        return {}
    if not isinstance(doc, dict):
        raise SeatError(f"{origin}: seats: found {inputs.shorten(doc)}, expected a table of [seats.<position>]")
    out = {}
    for pos, d in doc.items():
        if pos not in POSITIONS:
            close = difflib.get_close_matches(str(pos), POSITIONS, n=1)
            hint = f" (did you mean {close[0]!r}?)" if close else ""
            raise SeatError(f"{origin}: seats.{pos}: unknown seat position{hint}; expected one of "
                            f"{', '.join(POSITIONS)}")
        out[pos] = _seat(origin, f"seats.{pos}", d)
    return out


def _seat(origin: str, path: str, d):
    if not isinstance(d, dict):
        raise SeatError(f"{origin}: {path}: found {inputs.shorten(d)}, expected a table")
    name = d.get("model")
    if not isinstance(name, str) or name not in MODELS:  # a list or table would not even hash
        raise SeatError(f"{origin}: {path}.model: found {inputs.shorten(name)}, expected one of {', '.join(MODELS)}")
    cls = MODELS[name]
    keys = cls.KEYS
    values = {}
    for key in d:
        if key == "model":
            continue
        if key not in keys:
            close = difflib.get_close_matches(key, list(keys), n=1)
            hint = f" (did you mean {close[0]!r}?)" if close else ""
            raise SeatError(f"{origin}: {path}.{key}: unknown key{hint}; expected one of model, {', '.join(keys)}")
    for key, (lo, hi, unit, what) in keys.items():
        if key not in d:
            raise SeatError(f"{origin}: {path}: missing key {key!r} ({what}, {unit}, {lo:g}..{hi:g})")
        v = d[key]
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or not lo <= v <= hi:
            raise SeatError(f"{origin}: {path}.{key}: found {inputs.shorten(v)}, expected a number in "
                            f"{lo:g}..{hi:g} {unit} ({what})")
        values[key] = float(v)
    return cls(**values)


def point_masses(vehicle) -> tuple[np.ndarray, np.ndarray]:
    """The seats' masses (kg) and their floor points (m, body frame) for the core to give up."""
    seats = getattr(vehicle, "seats", {}) or {}
    m = np.array([s.mass_kg for s in seats.values()])
    p = np.array([np.asarray(vehicle.sensors[pos], float) * 1e-3 for pos in seats]).reshape(-1, 3)
    return m, p


def add(spec, vehicle, lump_name: str, lump_body) -> None:
    """Builder hook: the seat standing on the sensor lump ``lump_name``, if the vehicle has one there."""
    seat = (getattr(vehicle, "seats", {}) or {}).get(lump_name)
    if seat is not None:
        seat.add(spec, lump_body, lump_name)


def position_of(body_name: str) -> str | None:
    """The seat position a body of a seat's MjSpec part belongs to (seat_<p>, occupant_<p>), or None."""
    for prefix in ("seat_", "occupant_"):
        if body_name.startswith(prefix) and body_name.removeprefix(prefix) in POSITIONS:
            return body_name.removeprefix(prefix)
    return None
