"""Measured channels: what a reader gives, and their mapping to the saved run's positions.

A channel maps to ``<position>_<axis>`` (``driver_z``, ...; the positions of the saved run,
axes x, y, z of the chassis frame) by its name, ``acc_<position>_<axis>`` as in the NPZ, or by a
mapping file: CSV with the header ``channel,position,axis,sign,unit`` (sign +1 or -1; unit
optional, overriding the file's). Units: m/s^2, mm/s^2 or g (9.80665 m/s^2); a channel without a
unit is taken as m/s^2.
"""
from __future__ import annotations

import csv
import io
import re
import sys
from dataclasses import dataclass

import numpy as np

from ridesim import inputs
from ridesim.errors import UserError
from ridesim.ride.run import POSITIONS

AXES = "xyz"
G = 9.80665  # m/s^2 per g (standard gravity)
UNITS = {"m/s^2": 1.0, "mm/s^2": 1e-3, "g": G}
MAP_COLUMNS = ("channel", "position", "axis", "sign", "unit")
NAME = re.compile(r"acc_(?P<position>[a-z]+)_(?P<axis>[xyz])")


@dataclass(frozen=True)
class Channel:
    """One measured record: name, time (s), values (in ``unit``), unit as the file gives it."""

    name: str
    t: np.ndarray
    x: np.ndarray
    unit: str = ""


def unit_factor(unit: str, origin: str) -> float:
    """SI factor (m/s^2 per unit) of an acceleration unit; ``origin`` names file and channel."""
    key = unit.strip().replace("\u00b2", "^2").replace(" ", "").replace("**", "^")
    key = re.sub(r"/s2$", "/s^2", key)
    if key == "":
        return 1.0
    if key.lower() in ("g", "g0", "gn"):
        return G
    if key in UNITS:
        return UNITS[key]
    raise UserError(f"{origin}: unit {inputs.shorten(unit)}; expected one of m/s^2, mm/s^2, g")


@dataclass(frozen=True)
class Mapping:
    """A measured channel's place: position key (``driver_z``), sign and unit (None: the file's)."""

    key: str
    sign: float = 1.0
    unit: str | None = None


def read_mapping(path) -> dict[str, Mapping]:
    """A mapping file: test channel name -> Mapping (see the module docstring)."""
    text = inputs.read_text(path, "channel mapping file")
    rows = [r for r in csv.reader(io.StringIO(text)) if r and not r[0].lstrip().startswith("#")]
    head = [c.strip().lower() for c in rows[0]] if rows else []
    if head[:4] != list(MAP_COLUMNS[:4]):
        raise UserError(f"{path}: header {inputs.shorten(','.join(head))}; expected channel,position,axis,sign[,unit]")
    out: dict[str, Mapping] = {}
    for n, row in enumerate(rows[1:], 2):
        cells = [c.strip() for c in row] + [""] * (len(MAP_COLUMNS) - len(row))
        channel, position, axis, sign, unit = cells[:5]
        where = f"{path}: row {n} (channel {inputs.shorten(channel)})"
        if position not in POSITIONS:
            raise UserError(f"{where}: position {inputs.shorten(position)}; expected one of {', '.join(POSITIONS)}")
        if axis.lower() not in AXES:
            raise UserError(f"{where}: axis {inputs.shorten(axis)}; expected x, y or z")
        if sign not in ("1", "+1", "-1"):
            raise UserError(f"{where}: sign {inputs.shorten(sign)}; expected +1 or -1")
        if unit:
            unit_factor(unit, where)
        if channel in out:
            raise UserError(f"{where}: channel listed twice; expected each test channel once")
        out[channel] = Mapping(f"{position}_{axis.lower()}", float(sign), unit or None)
    if not out:
        raise UserError(f"{path}: no rows; expected one row per test channel")
    return out


MIN_RATE_HZ = 160.0  # twice 80 Hz, the top of ISO 2631-1's frequency range (a_w, VDV)


def uniform(channel: Channel, origin: str) -> tuple[np.ndarray, np.ndarray, float]:
    """(t, x, h): the channel on a uniform grid at its mean step (linear interpolation of jitter)."""
    t, x = channel.t, channel.x
    where = f"{origin}: channel {channel.name!r}"
    if t.ndim != 1 or t.shape != x.shape or t.size < 3:
        raise UserError(f"{where}: {t.size} samples; expected at least 3, one time per value")
    if not (np.all(np.isfinite(t)) and np.all(np.isfinite(x))):
        raise UserError(f"{where}: non-finite time or value; expected finite numbers")
    if np.any(np.diff(t) <= 0):
        raise UserError(f"{where}: time does not increase at sample {int(np.argmax(np.diff(t) <= 0)) + 1}; "
                        "expected strictly increasing time")
    h = (t[-1] - t[0]) / (t.size - 1)
    if 1.0 / h < MIN_RATE_HZ:
        raise UserError(f"{where}: sampled at {1.0 / h:.4g} Hz; expected at least {MIN_RATE_HZ:g} Hz (the metrics "
                        "need 0.5-80 Hz: ISO 2631-1 a_w and VDV)")
    grid = t[0] + h * np.arange(t.size)
    return grid, np.interp(grid, t, x), h


def select(channels: list[Channel], origin: str, mapping: dict[str, Mapping] | None = None,
           map_origin: str = "") -> dict[str, tuple[Channel, float]]:
    """Position key (``driver_z``) -> (channel, factor to m/s^2 with the sign) of the channels
    that map: by the mapping when given (each channel it names must be in the file), else by name."""
    by_name = {c.name: c for c in channels}
    out: dict[str, tuple[Channel, float]] = {}
    if mapping is not None:
        for name, m in mapping.items():
            if name not in by_name:
                raise UserError(f"{map_origin}: channel {name!r} is not in {origin}; expected one of "
                                f"{inputs.shorten(sorted(by_name))}")
            c = by_name[name]
            unit = m.unit if m.unit is not None else c.unit
            out[_unique(out, m.key, name, map_origin)] = (c, m.sign * unit_factor(unit, f"{origin}: channel {name!r}"))
        return out
    ignored = []
    for c in channels:
        found = NAME.fullmatch(c.name)
        if found is None or found["position"] not in POSITIONS:
            ignored.append(c.name)
            continue
        key = f"{found['position']}_{found['axis']}"
        out[_unique(out, key, c.name, origin)] = (c, unit_factor(c.unit, f"{origin}: channel {c.name!r}"))
    if not out:
        raise UserError(f"{origin}: no channel matches a position (found {inputs.shorten(sorted(by_name))}); expected "
                        f"names acc_<position>_<x|y|z> with position one of {', '.join(POSITIONS)}, or a --map file")
    if ignored:
        print(f"correlate: {origin}: ignored the channels that match no position: {', '.join(ignored)}",
              file=sys.stderr)
    return out


def _unique(out: dict, key: str, name: str, origin: str) -> str:
    if key in out:
        raise UserError(f"{origin}: channels {out[key][0].name!r} and {name!r} both map to {key}; expected one each")
    return key
