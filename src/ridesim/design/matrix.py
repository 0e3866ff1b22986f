"""Design matrices (paper Eqs. 6 and 11): A_ij = dFR_i/dDP_j, and the raw SDF sensitivities.

A :class:`DesignMatrix` is plain data (FR labels, DP labels, the matrix) whatever its kind,
so the classification, sequence and report code (:mod:`ridesim.design.axiomatic`,
:mod:`ridesim.design.sequential`, :mod:`ridesim.reports.design_tables`) take an SDF matrix (built
here) and a ride matrix (from perturbed ride runs, :mod:`ridesim.studies.ride_matrix`) alike.

SDF matrix (Eq. 6): FR_i = the performance index I_i of Eq. 5 (dimensionless), DP_j = a
hardpoint coordinate of the right corner (mm, the left corner mirrors it), so A is in 1/mm.
Two methods:

* ``"fd"``: central finite differences of :func:`ridesim.design.performance.performance_index` on
  perturbed hardpoints, (I(DP + h) - I(DP - h)) / 2h (a full re-solve per perturbation).
* ``"ift"``: exact derivative through the implicit-function theorem. At each stroke point
  dq/dDP = -Phi_q^-1 Phi_DP (one factorisation of the Newton-Raphson Jacobian per stroke
  point, all DPs at once, no re-solve; :meth:`ridesim.kinematics.linkage.Linkage.pose_sensitivity`),
  then dC/dDP = dC/dq dq/dDP + dC/dDP|q (:meth:`ridesim.kinematics.sdf.Corner.sensitivities`), then
  dI/dDP = 2 trapz((C - Cbar) dC/dDP) / trapz(Cbar^2), the exact derivative of the
  trapezoidal Eq. 5 on the same stroke grid. Phi_DP and the SDF partials are analytic
  (written-out chain rule, including how link lengths, bush axes and the strut axis move
  with their hardpoints); no numerical partials are used.
"""
from __future__ import annotations

import csv
import io
from dataclasses import dataclass, field

import numpy as np
from numpy import trapezoid  # scipy.integrate.trapezoid's arithmetic, without scipy's import

from ridesim.errors import UserError
from ridesim.design.performance import DEFAULT_POINTS, index_from_curves, performance_index, study_travel
from ridesim.templates import dp_label
from ridesim.vehicle.reader import Axle

DEFAULT_STEP_MM = 0.05  # central differences: max rel. error vs IFT ~2e-5 here (O(h^2); 8e-5 at 0.1 mm)
CONVERGENCE_STEPS_MM = (1.0, 0.3, 0.1, 0.03, 0.01, 0.003)


# --- labels ------------------------------------------------------------------------------
@dataclass(frozen=True)
class DP:
    """One base design parameter: a coordinate (0 = x, 1 = y, 2 = z) of a named hardpoint."""

    number: int
    hardpoint: str
    coord: int

    @property
    def label(self) -> str:
        return f"DP{self.number} {dp_label(self.hardpoint, self.coord)}"


def axle_dps(axle: Axle, dp_set: str | None = None) -> tuple[DP, ...]:
    """The axle's DPs in the paper's numbering (``dp_set`` defaults to the axle's own)."""
    return tuple(DP(n, name, c) for n, name, c in axle.template.dp_list(dp_set or axle.dp_set))


def fr_labels(frs) -> tuple[str, ...]:
    """'FR1 toe', 'FR2 camber', ... (paper Table 7 numbering; Table 13 for ride positions)."""
    return tuple(f"FR{i + 1} {fr}" for i, fr in enumerate(frs))


def hardpoint_tangents(coords, names) -> dict[str, np.ndarray]:
    """Unit tangents of hardpoint coordinates, one direction per (name, coordinate index).

    Returns {name: (M, 3)} for every name in ``names`` (zeros where a direction does not move
    that point), M = len(coords): the ``tangents`` argument of
    :meth:`ridesim.kinematics.linkage.Linkage.hardpoint_jacobian` and :meth:`ridesim.kinematics.sdf.Corner.sensitivities`.
    """
    out = {n: np.zeros((len(coords), 3)) for n in names}
    for m, (name, c) in enumerate(coords):
        if name not in out:
            raise KeyError(f"unknown hardpoint {name!r}")
        out[name][m, c] = 1.0
    return out


def moved_hardpoints(axle: Axle, dps, x_mm) -> dict[str, tuple[float, float, float]]:
    """Hardpoints of ``axle`` with each DP moved by x_mm[j] (mm); only the moved points."""
    out: dict[str, np.ndarray] = {}
    for dp, dx in zip(dps, np.asarray(x_mm, float)):
        if dx == 0.0:
            continue
        pt = out.setdefault(dp.hardpoint, np.array(axle.hardpoints[dp.hardpoint], float))
        pt[dp.coord] += dx
    return {k: tuple(float(c) for c in v) for k, v in out.items()}


# --- the matrix as data ----------------------------------------------------------------------
@dataclass(frozen=True)
class DesignMatrix:
    """A_ij = dFR_i/dDP_j at one design. Rows: ``frs``; columns: ``dps`` (labels).

    ``kind``: 'sdf' or 'ride'; ``fr_values``: the FRs at the design (optional; for SDFs the
    indices); ``units``: of the elements; ``method``: how it was computed.
    """

    kind: str
    axle: str
    frs: tuple[str, ...]
    dps: tuple[str, ...]
    matrix: np.ndarray
    method: str = ""
    fr_values: np.ndarray | None = None
    units: str = "1/mm"
    meta: dict = field(default_factory=dict, compare=False)

    def __post_init__(self) -> None:
        a = np.asarray(self.matrix, float)
        if a.shape != (len(self.frs), len(self.dps)):
            raise ValueError(f"matrix shape {a.shape} does not match {len(self.frs)} FRs x {len(self.dps)} DPs")
        object.__setattr__(self, "matrix", a)

    @property
    def shape(self) -> tuple[int, int]:
        return self.matrix.shape

    def as_json(self) -> dict:
        """the output contract of docs/conventions.md: {"frs": [...], "dps": [...], "matrix": [[...]]} (rows = FRs)."""
        return {"frs": list(self.frs), "dps": list(self.dps), "matrix": self.matrix.tolist()}

    def to_csv(self) -> str:
        buf = io.StringIO()
        w = csv.writer(buf)
        w.writerow([f"FR \\ DP ({self.units})"] + list(self.dps))
        for fr, row in zip(self.frs, self.matrix):
            w.writerow([fr] + [f"{x:.12g}" for x in row])
        return buf.getvalue()

    def to_dataframe(self):
        """The matrix as a pandas DataFrame (index: FR labels, columns: DP labels)."""
        import pandas as pd

        return pd.DataFrame(self.matrix, index=pd.Index(self.frs, name="FR"), columns=pd.Index(self.dps, name="DP"))

    def columns(self, idx) -> "DesignMatrix":
        idx = list(idx)
        return DesignMatrix(self.kind, self.axle, self.frs, tuple(self.dps[j] for j in idx),
                            self.matrix[:, idx], self.method, self.fr_values, self.units, dict(self.meta))


# --- SDF sensitivities (implicit function) ------------------------------------------------------
@dataclass(frozen=True)
class SdfSensitivity:
    """SDF curves and their exact DP derivatives on the study's stroke grid.

    travel (N,) mm; curves / targets: {fr: (N,)}; dcurves: {fr: (N, n)} = dC/dDP_j per stroke
    point, in the FR's unit per mm of DP (deg/mm or mm/mm).
    """

    axle: Axle
    dps: tuple[DP, ...]
    travel: np.ndarray
    curves: dict[str, np.ndarray]
    targets: dict[str, np.ndarray]
    dcurves: dict[str, np.ndarray]

    @property
    def frs(self) -> tuple[str, ...]:
        return self.axle.frs

    def indices(self) -> np.ndarray:
        """Eq. 5 of each FR (the same numbers as :func:`performance_index`)."""
        d = index_from_curves(self.axle, self.travel, self.curves)
        return np.array([d[fr] for fr in self.frs])

    def _weights(self, fr: str) -> np.ndarray:
        """w_k with sum_k w_k f_k = trapz(f) / trapz(Cbar^2) on the grid."""
        s = self.travel
        w = np.zeros_like(s)
        ds = np.diff(s)
        w[:-1] += ds / 2.0
        w[1:] += ds / 2.0
        return w / trapezoid(self.targets[fr] ** 2, s)

    def index_gradient(self) -> np.ndarray:
        """A = dI_i/dDP_j (m, n): Eq. 5 differentiated through the IFT sensitivities."""
        rows = []
        for fr in self.frs:
            w = self._weights(fr)
            rows.append(2.0 * (w * (self.curves[fr] - self.targets[fr])) @ self.dcurves[fr])
        return np.array(rows)

    def to_csv(self) -> str:
        """Long table: travel_mm, fr, dp, value (the curve), target, dC/dDP (unit per mm)."""
        buf = io.StringIO()
        w = csv.writer(buf)
        w.writerow(["travel_mm", "fr", "dp", "value", "target", "sensitivity_per_mm"])
        for fr in self.frs:
            for k, s in enumerate(self.travel):
                for j, dp in enumerate(self.dps):
                    w.writerow([f"{s:.6g}", fr, dp.label, f"{self.curves[fr][k]:.12g}", f"{self.targets[fr][k]:.12g}",
                                f"{self.dcurves[fr][k, j]:.12g}"])
        return buf.getvalue()

    def residuals(self) -> tuple[np.ndarray, np.ndarray]:
        """Weighted residual curves r (m*N,) and their Jacobian (m*N, n) with sum(r^2) = sum(I).

        r = sqrt(w_k) (C - Cbar)(s_k) per FR, stacked FR-major; the least-squares form of the
        indices that Gauss-Newton works on.
        """
        r, jac = [], []
        for fr in self.frs:
            sw = np.sqrt(self._weights(fr))
            r.append(sw * (self.curves[fr] - self.targets[fr]))
            jac.append(sw[:, None] * self.dcurves[fr])
        return np.concatenate(r), np.vstack(jac)


def sdf_sensitivities(axle: Axle, dps=None, points: int = DEFAULT_POINTS) -> SdfSensitivity:
    """Solve the corner once on the study grid and differentiate every SDF curve w.r.t. DPs."""
    dps = axle_dps(axle) if dps is None else tuple(dps)
    travel = study_travel(axle, points)
    corner = axle.corner()
    poses = corner.solve(travel)
    curves = corner.factors(poses, extras=False)
    tangents = hardpoint_tangents([(d.hardpoint, d.coord) for d in dps], axle.template.names)
    sens = corner.sensitivities(poses, tangents)
    frs = axle.frs
    return SdfSensitivity(
        axle, dps, travel,
        {fr: curves[fr] for fr in frs},
        {fr: axle.targets.at(fr, travel) for fr in frs},
        {fr: sens[fr] for fr in frs},
    )


def _matrix(axle: Axle, dps, a: np.ndarray, method: str, values: np.ndarray, **meta) -> DesignMatrix:
    return DesignMatrix("sdf", axle.position, fr_labels(axle.frs), tuple(d.label for d in dps), a, method,
                        values, "1/mm", meta)


def ift_design_matrix(axle: Axle, dps=None, points: int = DEFAULT_POINTS) -> DesignMatrix:
    """Eq. 6 by the implicit-function theorem (exact derivative of the discrete Eq. 5)."""
    s = sdf_sensitivities(axle, dps, points)
    return _matrix(axle, s.dps, s.index_gradient(), "ift", s.indices(), points=points)


def fd_design_matrix(axle: Axle, step_mm: float = DEFAULT_STEP_MM, dps=None,
                     points: int = DEFAULT_POINTS) -> DesignMatrix:
    """Eq. 6 by central finite differences of the performance index (re-solve per DP)."""
    if not (np.isfinite(step_mm) and step_mm > 0.0):
        raise UserError(f"finite-difference step: found {step_mm}, expected a positive step in mm")
    dps = axle_dps(axle) if dps is None else tuple(dps)
    frs = axle.frs
    a = np.empty((len(frs), len(dps)))
    for j, dp in enumerate(dps):
        vals = []
        for sgn in (1.0, -1.0):
            moved = axle.with_hardpoints(moved_hardpoints(axle, (dp,), (sgn * step_mm,)))
            ix = performance_index(moved, points)
            vals.append(np.array([ix[fr] for fr in frs]))
        a[:, j] = (vals[0] - vals[1]) / (2.0 * step_mm)
    base = performance_index(axle, points)
    return _matrix(axle, dps, a, "fd", np.array([base[fr] for fr in frs]), step_mm=step_mm, points=points)


def sdf_design_matrix(axle: Axle, method: str = "ift", step_mm: float = DEFAULT_STEP_MM, dps=None,
                      points: int = DEFAULT_POINTS) -> DesignMatrix:
    """The SDF design matrix of an axle (front 5 x 21, rear 3 x 27; 3 x 30 with dp_set 'all')."""
    if method == "ift":
        return ift_design_matrix(axle, dps, points)
    if method == "fd":
        return fd_design_matrix(axle, step_mm, dps, points)
    raise UserError(f"method must be 'fd' or 'ift', not {method!r}")


# --- agreement and step convergence -----------------------------------------------------------
def relative_difference(a: np.ndarray, b: np.ndarray, floor: float = 1e-3) -> np.ndarray:
    """|a - b| / |b| elementwise where |b| > floor * (row max |b|); NaN elsewhere."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    rowmax = np.max(np.abs(b), axis=1, keepdims=True)
    mask = np.abs(b) > floor * rowmax
    out = np.full(b.shape, np.nan)
    out[mask] = np.abs(a - b)[mask] / np.abs(b)[mask]
    return out


@dataclass(frozen=True)
class StepCheck:
    step_mm: float
    max_rel_vs_ift: float  # over elements above 1e-3 of the row max
    max_rel_vs_previous: float  # change from the previous (larger) step; NaN for the first


def step_convergence(axle: Axle, steps_mm=CONVERGENCE_STEPS_MM, dps=None, points: int = DEFAULT_POINTS,
                     floor: float = 1e-3) -> list[StepCheck]:
    """How the finite-difference matrix changes with the step, against the exact (IFT) one.

    Central differences converge as O(h^2) until round-off (about eps * I / h) takes over; the
    table shows where that happens for this axle.
    """
    exact = ift_design_matrix(axle, dps, points).matrix
    out, prev = [], None
    for h in steps_mm:
        a = fd_design_matrix(axle, h, dps, points).matrix
        vs_prev = np.nanmax(relative_difference(a, prev, floor)) if prev is not None else float("nan")
        out.append(StepCheck(float(h), float(np.nanmax(relative_difference(a, exact, floor))), float(vs_prev)))
        prev = a
    return out
