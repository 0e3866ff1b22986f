"""A tyre's vertical characteristic F_z(rho) (deflection rho in m, load in N) from its .tir keys.

- ``Quadratic``: MF 6.1+ F_z = (Q_FZ1 rho/R0 + Q_FZ2 (rho/R0)^2) FNOMIN. Without Q_FZ1 (PAC2002,
  MF 5.2, or an MF 6.x file giving VERTICAL_STIFFNESS) Q_FZ1 = sqrt((C_z R0/FNOMIN)^2 - 4 Q_FZ2),
  so that the slope at FNOMIN is VERTICAL_STIFFNESS C_z; Q_FZ2 = 0 is a linear spring.
- ``Curve``: a DEFLECTION_LOAD_CURVE table, interpolated by a monotone cubic (PCHIP) through
  the origin and the rows, extended past the last row along its end slope.
The speed, pressure, camber and force terms of the MF vertical force are not included
(tir.NOT_MODELLED names them when a file sets them).
"""
from __future__ import annotations

import math

import numpy as np


class Quadratic:
    """F_z(rho) = (q1 rho/R0 + q2 (rho/R0)^2) F0."""

    def __init__(self, r0: float, fz0: float, q1: float, q2: float):
        if q1 * q1 + 4.0 * q2 * 2.5 <= 0.0:
            raise ValueError(f"Q_FZ2 {q2:g} with Q_FZ1 {q1:g} gives a characteristic that stops rising below 2.5 "
                             "FNOMIN; expected Q_FZ1^2 + 10 Q_FZ2 > 0")
        self.r0, self.fz0, self.q1, self.q2 = r0, fz0, q1, q2

    @classmethod
    def from_stiffness(cls, r0: float, fz0: float, c_z: float, q2: float) -> "Quadratic":
        """The characteristic whose slope at F0 is c_z (N/m) (ValueError where q2 is too large for it)."""
        disc = (c_z * r0 / fz0) ** 2 - 4.0 * q2
        if disc <= 0:
            raise ValueError(f"Q_FZ2 {q2:g} is too large for VERTICAL_STIFFNESS {c_z:g} N/m: expected "
                             f"Q_FZ2 < (C_z R0/FNOMIN)^2 / 4 = {(c_z * r0 / fz0) ** 2 / 4:.4g}")
        return cls(r0, fz0, math.sqrt(disc), q2)

    def load(self, rho):
        x = np.maximum(np.asarray(rho, float), 0.0) / self.r0
        return (self.q1 * x + self.q2 * x * x) * self.fz0

    def deflection(self, fz: float) -> float:
        f = max(fz, 0.0) / self.fz0
        if self.q2 == 0.0:
            return self.r0 * f / self.q1
        return self.r0 * 2.0 * f / (self.q1 + math.sqrt(self._disc(f)))  # no cancellation

    def _disc(self, f: float) -> float:
        """q1^2 + 4 q2 f (f = F_z/F0), kept positive past where a softening law would stop rising."""
        return max(self.q1**2 + 4.0 * self.q2 * f, 1e-6 * self.q1**2)

    def stiffness(self, fz: float) -> float:
        """dF_z/drho (N/m) at load fz (N)."""
        return self.fz0 / self.r0 * math.sqrt(self._disc(max(fz, 0.0) / self.fz0))


class Curve:
    """A monotone deflection-load table (m, N), PCHIP through (0, 0) and its rows."""

    def __init__(self, deflection, load):
        from scipy.interpolate import PchipInterpolator

        d, f = np.asarray(deflection, float), np.asarray(load, float)
        if d[0] > 0.0:
            d, f = np.concatenate([[0.0], d]), np.concatenate([[0.0], f])
        self.d, self.f = d, f
        self._f_of_d = PchipInterpolator(d, f, extrapolate=False)
        self._slope = self._f_of_d.derivative()
        self._end = float(self._slope(d[-1]))

    def load(self, rho):
        r = np.asarray(rho, float)
        inside = self._f_of_d(np.clip(r, 0.0, self.d[-1]))
        return np.where(r > self.d[-1], self.f[-1] + self._end * (r - self.d[-1]), np.where(r < 0, 0.0, inside))

    def deflection(self, fz: float) -> float:
        if fz <= 0.0:
            return 0.0
        if fz >= self.f[-1]:
            return float(self.d[-1] + (fz - self.f[-1]) / self._end)
        from scipy.optimize import brentq

        return float(brentq(lambda r: float(self._f_of_d(r)) - fz, 0.0, self.d[-1], xtol=1e-14, rtol=1e-14))

    def stiffness(self, fz: float) -> float:
        return float(self._slope(self.deflection(fz))) if fz < self.f[-1] else self._end


def characteristic(tir: dict) -> Quadratic | Curve:
    """The characteristic a tyre's SI keys (tir.TirFile.used()) describe."""
    if "DEFLECTION_LOAD_CURVE" in tir:
        c = tir["DEFLECTION_LOAD_CURVE"]
        return Curve(c["DEFLECTION"], c["LOAD"])
    v, r0 = tir["VERTICAL"], tir["DIMENSION"]["UNLOADED_RADIUS"]
    if "Q_FZ1" in v:
        return Quadratic(r0, v["FNOMIN"], v["Q_FZ1"], v.get("Q_FZ2", 0.0))
    return Quadratic.from_stiffness(r0, v["FNOMIN"], v["VERTICAL_STIFFNESS"], v.get("Q_FZ2", 0.0))
