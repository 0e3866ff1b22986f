"""Sequential design (paper Eq. 9): dDP = -A^-1 FR on the regrouped DPs, with limits and step control.

Our reading of Eq. 9. The indices are I >= 0 and quadratic-like (Eq. 5 squares the deviation
C - Cbar), so Newton on the indices themselves (dI = A dDP = -I) halves the distance at best and
breaks down at the optimum, where A -> 0. We read the FR vector of Eq. 9 as each FR's signed
deviation from its target, which for a curve is the residual curve r = sqrt(w)(C - Cbar) on the
stroke grid (w: the trapezoid weights of Eq. 5 over trapz(Cbar^2), so sum(r^2) = sum of the
indices exactly), and A as its Jacobian over the new DPs. For a square problem with one
residual per FR this is exactly dDP = -A^-1 FR; for curves A^-1 becomes the least-squares
inverse: a Gauss-Newton step that minimises the sum of the indices. Two strategies:

* ``"sequence"`` (the paper's successive design): in the design order (the ordering that makes
  A closest to lower triangular) each FR in turn is solved by its own new DP given the moves
  already chosen for the DPs before it: forward substitution, i.e. Eq. 9 with the triangular
  part of A. Exact for a decoupled matrix; for a coupled one the upper part is ignored in the
  step and caught up by the next iteration.
* ``"simultaneous"``: the full Gauss-Newton step over all new DPs at once (Eq. 9 with all of A),
  with the move limits as bounds (bounded linear least squares).

Both: hardpoint move limits (default +-20 mm on every moved coordinate, relative to the start
design) are bounds on the new DPs (a new DP moves each member by weight * t, and groups do not
overlap); step control is backtracking (halving) until the sum of the FRs does not rise; a
trial design that cannot be assembled counts as a rise. The run stops at a tolerance (the sum
of FRs below ``ftol`` times its start value, or its relative decrease in one iteration below
``rtol``), when the limits bind (no decrease left without passing a limit), at ``max_iter``,
or when backtracking finds no descent; the result says which.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from ridesim.design.matrix import DesignMatrix, SdfSensitivity, axle_dps, fr_labels, moved_hardpoints, \
    sdf_sensitivities
from ridesim.errors import UserError
from ridesim.kinematics.linkage import AssemblyError
from ridesim.design.performance import DEFAULT_POINTS
from ridesim.vehicle.reader import Axle

DEFAULT_LIMIT_MM = 20.0
MAX_HALVINGS = 12


@dataclass(frozen=True)
class Evaluation:
    """A design problem at one point x (base-DP moves, mm).

    fr (m,): FR values (>= 0, minimised); residuals (K,) with sum(residuals^2) = sum(fr);
    jacobian (K, n) = d residuals / dx; fr_rows[i]: the residual rows of FR i.
    """

    fr: np.ndarray
    residuals: np.ndarray
    jacobian: np.ndarray
    fr_rows: tuple[slice, ...]

    @property
    def merit(self) -> float:
        return float(np.sum(self.fr))

    def design_matrix(self) -> np.ndarray:
        """A_ij = dFR_i/dx_j = 2 r_i . J_i,j (m, n)."""
        return np.array([2.0 * self.residuals[s] @ self.jacobian[s] for s in self.fr_rows])


class DesignProblem(Protocol):
    frs: tuple[str, ...]
    dps: tuple[str, ...]

    def evaluate(self, x: np.ndarray) -> Evaluation | None:
        """The problem at base-DP moves x (mm); None if that design cannot be built."""


class SdfProblem:
    """The SDF performance indices of one axle as a design problem over its base DPs."""

    def __init__(self, axle: Axle, dps=None, points: int = DEFAULT_POINTS):
        self.axle = axle
        self.dp_list = axle_dps(axle) if dps is None else tuple(dps)
        self.points = points
        self.frs = fr_labels(axle.frs)
        self.dps = tuple(d.label for d in self.dp_list)
        self.kind = "sdf"

    def axle_at(self, x) -> Axle:
        return self.axle.with_hardpoints(moved_hardpoints(self.axle, self.dp_list, x))

    def sensitivity(self, x) -> SdfSensitivity:
        return sdf_sensitivities(self.axle_at(x), self.dp_list, self.points)

    def evaluate(self, x) -> Evaluation | None:
        try:
            s = self.sensitivity(x)
        except AssemblyError:
            return None
        r, jac = s.residuals()
        n = len(s.travel)
        rows = tuple(slice(i * n, (i + 1) * n) for i in range(len(s.frs)))
        fr = np.array([np.sum(r[sl] ** 2) for sl in rows])
        if not (np.all(np.isfinite(fr)) and np.all(np.isfinite(jac))):
            return None
        return Evaluation(fr, r, jac, rows)


class LinearProblem:
    """Synthetic check: residual FR_i deviation r = A x + b (one per FR), FR_i = r_i^2.

    The design matrix at x is 2 diag(r) A: same pattern and ordering as A, signs as A where r > 0.
    """

    def __init__(self, a, b, frs=None, dps=None):
        self.a = np.asarray(a, float)
        self.b = np.asarray(b, float)
        m, n = self.a.shape
        self.frs = tuple(frs) if frs else tuple(f"FR{i + 1}" for i in range(m))
        self.dps = tuple(dps) if dps else tuple(f"DP{j + 1}" for j in range(n))
        self.kind = "synthetic"

    def evaluate(self, x) -> Evaluation:
        r = self.a @ np.asarray(x, float) + self.b
        return Evaluation(r**2, r, self.a.copy(), tuple(slice(i, i + 1) for i in range(len(r))))


def problem_matrix(problem: DesignProblem, x=None, axle: str = "", kind: str | None = None) -> DesignMatrix:
    """The design matrix of a problem at x (default: its start), as a DesignMatrix."""
    x = np.zeros(len(problem.dps)) if x is None else np.asarray(x, float)
    ev = problem.evaluate(x)
    if ev is None:
        raise UserError("the design cannot be assembled at the requested DPs")
    return DesignMatrix(kind or getattr(problem, "kind", "sdf"), axle, problem.frs, problem.dps, ev.design_matrix(),
                        "ift", ev.fr)


# --- the iteration ---------------------------------------------------------------------------------
@dataclass(frozen=True)
class Step:
    """One iteration: the new-DP values t and base moves x after it, its FRs and step control."""

    iteration: int
    t: np.ndarray
    x: np.ndarray
    fr: np.ndarray
    merit: float
    alpha: float  # accepted step fraction (1 = full Eq. 9 step); 0 for the start
    at_limit: tuple[str, ...]  # base DPs at their move limit after this step
    damping: float = 0.0  # Levenberg-Marquardt damping used (0: the plain Eq. 9 step)


@dataclass(frozen=True)
class SequentialResult:
    frs: tuple[str, ...]
    new_dps: tuple[str, ...]
    base_dps: tuple[str, ...]
    direction: np.ndarray  # (n, k)
    steps: tuple[Step, ...]
    stop: str  # 'tolerance' | 'limits' | 'max_iter' | 'no_descent'
    reason: str  # one sentence
    binding: tuple[str, ...]  # base DPs held by their limit at the end (the limit is what stops it)
    strategy: str
    limit_mm: float
    order: tuple[tuple[int, int], ...]  # (FR index, new-DP index) in design order
    meta: dict = field(default_factory=dict)

    @property
    def start(self) -> Step:
        return self.steps[0]

    @property
    def final(self) -> Step:
        return self.steps[-1]

    @property
    def iterations(self) -> int:
        return len(self.steps) - 1

    @property
    def reduction(self) -> float:
        """Relative drop of the sum of FRs, 0..1."""
        m0 = self.start.merit
        return 1.0 - self.final.merit / m0 if m0 > 0 else 0.0


def _bounds(direction: np.ndarray, x: np.ndarray, limit: float) -> tuple[np.ndarray, np.ndarray]:
    """Bounds on dt so that every moved coordinate stays within +-limit of the start."""
    n, k = direction.shape
    lo, hi = np.full(k, -np.inf), np.full(k, np.inf)
    for g in range(k):
        for i in np.flatnonzero(direction[:, g]):
            w = direction[i, g]
            a, b = (-limit - x[i]) / w, (limit - x[i]) / w
            a, b = min(a, b), max(a, b)
            lo[g], hi[g] = max(lo[g], a), min(hi[g], b)
    return np.minimum(lo, 0.0), np.maximum(hi, 0.0)


def _step_simultaneous(ev: Evaluation, jd: np.ndarray, lo: np.ndarray, hi: np.ndarray,
                       damping: float = 0.0) -> np.ndarray:
    """Bounded Gauss-Newton step: min ||r + J D dt||^2 (+ damping ||dt||^2), lo <= dt <= hi."""
    from scipy.optimize import lsq_linear

    a, b = jd, -ev.residuals
    if damping > 0:
        a = np.vstack([a, np.sqrt(damping) * np.eye(jd.shape[1])])
        b = np.concatenate([b, np.zeros(jd.shape[1])])
    dt = np.linalg.lstsq(a, b, rcond=None)[0]
    if np.all(dt >= lo) and np.all(dt <= hi):
        return dt
    return lsq_linear(a, b, bounds=(lo, hi), method="bvls", tol=1e-14).x


def _backtrack(problem, ev: Evaluation, d: np.ndarray, t: np.ndarray, dt: np.ndarray, halvings: int):
    """Halve the step until the sum of FRs does not rise: (alpha, evaluation), or (.., None)."""
    alpha = 1.0
    for _ in range(halvings + 1):
        trial = problem.evaluate(d @ (t + alpha * dt))
        if trial is not None and trial.merit <= ev.merit:
            return alpha, trial
        alpha *= 0.5
    return alpha, None


def _step_sequence(ev: Evaluation, jd: np.ndarray, lo: np.ndarray, hi: np.ndarray, order) -> np.ndarray:
    """Forward substitution in the design order: FR_(k) by DP'_(k) given DP'_(1..k-1)."""
    dt = np.zeros(jd.shape[1])
    for i, g in order:
        rows = ev.fr_rows[i]
        r = ev.residuals[rows] + jd[rows] @ dt  # dt[g] is still 0 here
        col = jd[rows, g]
        nn = col @ col
        if nn > 0:
            dt[g] = np.clip(-(col @ r) / nn, lo[g], hi[g])
    return dt


def _at_limit(x: np.ndarray, direction: np.ndarray, limit: float, labels) -> tuple[str, ...]:
    moved = np.any(direction != 0, axis=1)
    return tuple(labels[i] for i in np.flatnonzero(moved & (np.abs(x) >= limit - 1e-9)))


def sequential_design(problem: DesignProblem, direction, names=None, order=None, strategy: str = "simultaneous",
                      limit_mm: float = DEFAULT_LIMIT_MM, max_iter: int = 30, ftol: float = 1e-10,
                      rtol: float = 1e-6) -> SequentialResult:
    """Iterate Eq. 9 over the new DPs t (base moves x = D t) from the start design.

    direction: D (n base DPs x k new DPs); order: [(FR index, new-DP index), ...] in design
    order (needed by 'sequence'; default: FR i with new DP i); strategy: 'sequence' or
    'simultaneous'. FRs and the merit (their sum) are traced per iteration.
    """
    d = np.asarray(direction, float)
    n, k = d.shape
    if n != len(problem.dps):
        raise ValueError(f"direction has {n} rows for {len(problem.dps)} DPs")
    if strategy not in ("sequence", "simultaneous"):
        raise UserError(f"strategy must be 'sequence' or 'simultaneous', not {strategy!r}")
    if not limit_mm > 0:
        raise UserError(f"--limit-mm: found {limit_mm}, expected a positive move limit in mm")
    names = tuple(names) if names else tuple(f"DP{g + 1}'" for g in range(k))
    order = tuple(order) if order is not None else tuple((g, g) for g in range(min(k, len(problem.frs))))
    labels = problem.dps
    t = np.zeros(k)
    x = d @ t
    ev = problem.evaluate(x)
    if ev is None:
        raise UserError("the start design cannot be assembled over the study stroke")
    m0 = ev.merit
    steps = [Step(0, t.copy(), x.copy(), ev.fr.copy(), ev.merit, 0.0, ())]
    stop, reason = "max_iter", f"stopped after {max_iter} iterations"
    for it in range(1, max_iter + 1):
        if ev.merit <= ftol * m0:
            stop, reason = "tolerance", f"sum of FRs below {ftol:g} of its start value"
            break
        jd = ev.jacobian @ d
        lo, hi = _bounds(d, x, limit_mm)
        dt = _step_sequence(ev, jd, lo, hi, order) if strategy == "sequence" else _step_simultaneous(ev, jd, lo, hi)
        if not np.any(np.abs(dt) > 1e-12):
            if np.any(lo == 0) or np.any(hi == 0):
                stop, reason = "limits", "no move left within the limits"
            else:
                stop, reason = "tolerance", "the step vanished (a stationary point)"
            break
        damping = 0.0
        alpha, accepted = _backtrack(problem, ev, d, t, dt, MAX_HALVINGS)
        if accepted is None and strategy == "simultaneous":
            # Levenberg-Marquardt fallback: shorter, gradient-leaning steps within the bounds
            scale = float(np.mean(np.sum(jd**2, axis=0))) or 1.0
            for mu in scale * 10.0 ** np.arange(-6, 5):
                dt = _step_simultaneous(ev, jd, lo, hi, mu)
                alpha, accepted = _backtrack(problem, ev, d, t, dt, 2)
                if accepted is not None:
                    damping = float(mu)
                    break
        if accepted is None:
            stop, reason = "no_descent", (f"no descent along the Eq. 9 step after {MAX_HALVINGS} halvings"
                                          + (" nor along damped steps" if strategy == "simultaneous" else ""))
            break
        t = t + alpha * dt
        x = d @ t
        drop = (ev.merit - accepted.merit) / ev.merit if ev.merit > 0 else 0.0
        ev = accepted
        steps.append(Step(it, t.copy(), x.copy(), ev.fr.copy(), ev.merit, alpha, _at_limit(x, d, limit_mm, labels),
                          damping))
        if ev.merit <= ftol * m0:
            stop, reason = "tolerance", f"sum of FRs below {ftol:g} of its start value"
            break
        if drop < rtol:
            if _binding(ev, d, x, limit_mm, labels):
                stop, reason = "limits", (f"the sum of FRs stopped falling (relative drop {drop:.1e}) with DPs "
                                          "held at their move limits")
            else:
                stop, reason = "tolerance", f"relative drop of the sum of FRs below {rtol:g}"
            break
    binding = _binding(ev, d, x, limit_mm, labels)
    return SequentialResult(problem.frs, names, problem.dps, d, tuple(steps), stop, reason, binding, strategy,
                            float(limit_mm), order)


def _binding(ev: Evaluation, d: np.ndarray, x: np.ndarray, limit: float, labels) -> tuple[str, ...]:
    """Base DPs at their limit whose unbounded least-squares step would push past it."""
    at = [i for i in np.flatnonzero(np.any(d != 0, axis=1)) if abs(x[i]) >= limit - 1e-9]
    if not at:
        return ()
    jd = ev.jacobian @ d
    dt = np.linalg.lstsq(jd, -ev.residuals, rcond=None)[0]
    dx = d @ dt
    return tuple(labels[i] for i in at if dx[i] * np.sign(x[i]) > 1e-9)
