"""Performance index of one FR (paper Eq. 5) against the vehicle file's desired curves.

I = integral (C - Cbar)^2 dz / integral Cbar^2 dz over the study's wheel-stroke range,
by the trapezoidal rule on the stroke grid. I = 0 means the curve is the desired one.
"""
from __future__ import annotations

import numpy as np
from numpy import trapezoid  # scipy.integrate.trapezoid's arithmetic, without importing scipy at start-up

from ridesim.errors import UserError
from ridesim.vehicle.reader import Axle

DEFAULT_POINTS = 41


class UndefinedIndexError(UserError):
    """The index is undefined (a target curve identically zero)."""


def study_travel(axle: Axle, points: int = DEFAULT_POINTS) -> np.ndarray:
    """Stroke grid (mm) of the study: the span of the target curves."""
    tr = axle.targets.travel_mm
    return np.linspace(tr[0], tr[-1], points)


def index_from_curves(axle: Axle, travel: np.ndarray, curves: dict[str, np.ndarray]) -> dict[str, float]:
    """Eq. 5 for each of the axle's FRs, given the computed curves on ``travel``."""
    out = {}
    for fr in axle.frs:
        target = axle.targets.at(fr, travel)
        denom = trapezoid(target**2, travel)
        if not denom > 0.0:
            raise UndefinedIndexError(
                f"axles.{axle.position}.targets: the {fr} target curve is identically zero over "
                f"{travel[0]:g}..{travel[-1]:g} mm, so Eq. 5 divides by zero; give a non-zero desired curve"
            )
        out[fr] = float(trapezoid((curves[fr] - target) ** 2, travel) / denom)
    return out


def performance_index(axle: Axle, points: int = DEFAULT_POINTS) -> dict[str, float]:
    """Eq. 5 of every FR of the axle at its design hardpoints."""
    travel = study_travel(axle, points)
    return index_from_curves(axle, travel, axle.corner().curves(travel, extras=False))
