"""Ride half of the axiomatic design study (paper Sections 4.3 and 5): ride design matrices,
the combined SDF + ride marks (Tables 17, 18), and the axiom 1 / axiom 2 designs (Figs. 8, 9).

Ride design matrix (Eq. 11, Tables 15, 16): A_ij = d(mean RMSI at position i)/dDP_j by central
differences of perturbed ride runs (:mod:`ridesim.studies.ride_matrix`), through any executor of
:mod:`ridesim.studies.sweep`. The FRs are the five positions of Table 13 in the order of docs/conventions.md (driver,
floor, steering, vip, passenger); the DPs are the axle's SDF DPs (paper numbering), so the
SDF and ride matrices share their columns.

Combined marks (Tables 17, 18). For each DP j, relative to each matrix's row maxima:

* ride-sensitive: |A_ride[i, j]| / max_k |A_ride[i, k]| >= ``ride_threshold`` for some position i;
* SDF-sensitive:  |A_sdf[i, j]|  / max_k |A_sdf[i, k]|  >= ``sdf_threshold`` for some SDF i;

mark A = ride only, B = SDF only, C = both, blank = neither. Defaults 0.1 and 0.1: the
"normal" threshold of :mod:`ridesim.design.axiomatic`, so "sensitive" is exactly "not weak" in the
classification tables. The paper's layout pairs column k of the SDF FRs with column k of
the ride FRs (toe/driver, camber/floor, ...); :class:`CombinedMarks` gives both the per-column
marks (that layout) and one mark per DP over all FRs. The DPs marked A overall are the ones
*decoupled from the SDFs*: the only ones axiom 2 may move.

Axiom 1 = the SDF sequential design of each axle (:func:`ridesim.design.sdf_study.sdf_study`).
Axiom 2 = from axiom 1, move only the A DPs (move limits, default +-20 mm from the original
design) to lower the objective (default: the mean over the five positions of the mean RMSI;
or one position). A few projected-gradient steps: the ride matrix over the A DPs at the
current point (central differences, as Eq. 11), the steepest-descent direction projected on
the move limits, and a line search of real ride runs along it (the full projected step, 1/2,
1/4). Every trial must keep each axle's SDF indices within the tolerance: the sum of the
axle's indices (the merit of the sequential design) ``sum_i I_i(axiom 2) <= (1 + sdf_tol)
sum_i I_i(axiom 1) + 1e-6`` (default sdf_tol 0.05: the SDFs at most 5 % worse than at axiom
1; the 1e-6 floor keeps an axle that axiom 1 brought to zero from freezing every move); a
trial that breaks it is shortened (halved) before it is run. The per-FR indices are
reported beside it.

Equilibrium noise: every car starts from its exact static state (:mod:`ridesim.model.statics`,
Newton's method to |qacc| < 1e-6 m/s^2), warm-started from a nearby car or not, so a cold and a
warm run of one car agree. The offset max_j |(f(+h) + f(-h))/2 - f(0)|, still reported as the
noise floor (it was the settling residue's size when cars were settled to a stroke tolerance),
is now the curvature of each FR over +-h; differences between designs smaller than it are taken
as not significant. Axiom 2's line search compares runs all warm-started from the axiom-1 car;
the per-design numbers of Fig. 9 are plain cold runs, as ``ridesim simulate --vehicle FILE``
gives them.

The generated body's suspension-mount lumps sit at a fixed offset from each wheel centre (not
a DP), so they do not move with the DPs.
"""
from __future__ import annotations

import sys
import time
from dataclasses import dataclass, field, replace

import numpy as np

from ridesim.studies import ride_matrix as rmx
from ridesim.studies import sweep
from ridesim.design.matrix import DP, DesignMatrix, axle_dps, fr_labels, moved_hardpoints
from ridesim.design.sequential import DEFAULT_LIMIT_MM
from ridesim.errors import UserError
from ridesim.inputs import shorten
from ridesim.kinematics.linkage import AssemblyError
from ridesim.design.performance import performance_index
from ridesim.ride.run import POSITIONS
from ridesim.vehicle.reader import Vehicle

RIDE_FRS = fr_labels(POSITIONS)
DEFAULT_STEP_MM = rmx.DEFAULT_STEP_MM  # 1 mm
RIDE_SENSITIVE = 0.1  # A: some |A_ride| >= 0.1 of its row max
SDF_SENSITIVE = 0.1  # B: some |A_sdf| >= 0.1 of its row max
SDF_TOLERANCE = 0.05  # axiom 2 may make an axle's sum of SDF indices at most 5 % worse than axiom 1
SDF_FLOOR = 1e-6  # ... plus this absolute allowance
MAX_DPS = 100  # --dps: more than any template has (30 at most)
AXIOM2_ITER = 2
OBJECTIVES = ("mean",) + tuple(POSITIONS)
MARKS = ("A", "B", "C", "")


def log(msg: str) -> None:
    print(msg, file=sys.stderr, flush=True)


def select_dps(axle, numbers=None, dp_set: str | None = None) -> tuple[DP, ...]:
    """The axle's DPs (paper numbering), optionally only those numbered in ``numbers``."""
    dps = axle_dps(axle, dp_set)
    if numbers is None:
        return dps
    numbers = list(numbers)
    by_num = {d.number: d for d in dps}
    bad = [n for n in numbers if n not in by_num]
    if bad:
        raise UserError(f"--dps: DP{bad[0]} is not a DP of the {axle.position} axle's "
                        f"{dp_set or axle.dp_set!r} set (DP1..DP{max(by_num)})")
    return tuple(by_num[n] for n in sorted(set(numbers)))


def parse_dp_numbers(spec: str | None):
    """'9,12,21' or '1-6,9' -> [9, 12, 21]; None -> None."""
    if spec is None:
        return None
    out = []
    for part in spec.replace(" ", "").replace("DP", "").split(","):
        if not part:
            continue
        try:
            if len(part) > 20:
                raise ValueError
            a, _, b = part.partition("-")
            a, b = int(a), int(b or a)
        except ValueError:
            raise UserError(f"--dps: cannot read {shorten(part)}; expected numbers like 9,12,21 or 1-6") from None
        if not 0 <= b - a < MAX_DPS:
            raise UserError(f"--dps: {part} is not a range of 1..{MAX_DPS} DPs (e.g. 1-6)")
        out += list(range(a, b + 1))
        if len(out) > MAX_DPS:
            raise UserError(f"--dps: more than {MAX_DPS} DPs given")
    if not out:
        raise UserError("--dps: no DPs given")
    return out


# --- ride design matrices ------------------------------------------------------------------
def _rmsi(res: dict, direction: str = "z") -> np.ndarray | None:
    if res["status"] != "ok":
        return None
    return np.array([res["outputs"][n] for n in rmx.ride_outputs(direction)[0]])


def _with_noise(dm: DesignMatrix, plan, results: list[dict]) -> DesignMatrix:
    """Add the warm-vs-cold equilibrium offset estimate to the matrix's meta."""
    by_key = {r["key"]: r for r in results}
    f0 = _rmsi(by_key[plan.tasks[0].key])
    offs = []
    for j in range(len(dm.dps)):
        fp, fm = _rmsi(by_key[plan.tasks[1 + 2 * j].key]), _rmsi(by_key[plan.tasks[2 + 2 * j].key])
        offs.append(np.abs(0.5 * (fp + fm) - f0))
    off = np.max(offs, axis=0) if offs else np.zeros(len(POSITIONS))
    return replace(dm, meta={**dm.meta, "equilibrium_offset": dict(zip(POSITIONS, map(float, off)))})


def ride_matrices(vehicle: Vehicle, axles=("front", "rear"), step_mm: float = DEFAULT_STEP_MM, spec=None,
                  dps: dict | None = None, executor: str = "processes", workers: int | None = None,
                  store: sweep.Store | None = None, progress: bool = True,
                  direction: str = "z") -> dict[str, DesignMatrix]:
    """Eq. 11 for each axle from one pool of runs (the unperturbed car runs once).

    ``dps``: {axle: DPs} to restrict the columns (default each axle's own set);
    ``direction``: the FRs' RMSI direction, z (the paper's), x or both.
    """
    plans = {a: rmx.ride_design_tasks(vehicle, a, step_mm, spec, dps=(dps or {}).get(a), direction=direction)
             for a in axles}
    tasks = [t for p in plans.values() for t in p.tasks]
    results = sweep.run_tasks(tasks, executor, workers, store, progress=progress,
                              label=f"ride matrix {'+'.join(axles)}")
    return {a: _with_noise(p.assemble(results), p, results) for a, p in plans.items()}


def ride_matrix(vehicle: Vehicle, axle: str, step_mm: float = DEFAULT_STEP_MM, spec=None, dps=None,
                executor: str = "processes", workers: int | None = None, store: sweep.Store | None = None,
                progress: bool = True, direction: str = "z") -> DesignMatrix:
    """The ride design matrix of one axle (5 positions, or 10 with both directions, x the axle's DPs)."""
    return ride_matrices(vehicle, (axle,), step_mm, spec, {axle: dps} if dps is not None else None, executor,
                         workers, store, progress, direction)[axle]


def _dp_objects(axle, labels) -> list[DP]:
    by_label = {d.label: d for d in axle_dps(axle, "all")}
    return [by_label[lab] for lab in labels]


# --- combined marks (Tables 17, 18) ------------------------------------------------------------
def _relative(a: np.ndarray) -> np.ndarray:
    m = np.max(np.abs(a), axis=1, keepdims=True)
    return np.divide(np.abs(a), m, out=np.zeros_like(a, dtype=float), where=m > 0)


def mark_of(ride: bool, sdf: bool) -> str:
    return "C" if ride and sdf else "A" if ride else "B" if sdf else ""


@dataclass(frozen=True)
class CombinedMarks:
    """A / B / C marks of each DP (rows) against the paired FRs (columns), and overall."""

    axle: str
    dps: tuple[str, ...]
    sdf_frs: tuple[str, ...]
    ride_frs: tuple[str, ...]
    marks: np.ndarray  # (n_dp, n_col) of 'A' | 'B' | 'C' | ''
    overall: tuple[str, ...]  # per DP over all FRs
    ride_rel: np.ndarray  # (n_ride, n_dp): |A| / row max
    sdf_rel: np.ndarray  # (n_sdf, n_dp): |A| / row max (of the full SDF matrix)
    ride_threshold: float
    sdf_threshold: float

    @property
    def columns(self) -> list[tuple[str | None, str | None]]:
        n = max(len(self.sdf_frs), len(self.ride_frs))
        return [(self.sdf_frs[k] if k < len(self.sdf_frs) else None,
                 self.ride_frs[k] if k < len(self.ride_frs) else None) for k in range(n)]

    @property
    def decoupled(self) -> tuple[str, ...]:
        """DPs sensitive to ride comfort and to no SDF (A overall): what axiom 2 may move."""
        return tuple(d for d, m in zip(self.dps, self.overall) if m == "A")

    def count(self) -> dict[str, int]:
        return {m or "blank": sum(1 for o in self.overall if o == m) for m in MARKS}

    def as_json(self) -> dict:
        return {"axle": self.axle, "dps": list(self.dps),
                "columns": [{"sdf": s, "ride": r} for s, r in self.columns],
                "marks": [list(r) for r in self.marks], "overall": list(self.overall),
                "decoupled": list(self.decoupled), "ride_threshold": self.ride_threshold,
                "sdf_threshold": self.sdf_threshold}


def combined_marks(sdf: DesignMatrix, ride: DesignMatrix, ride_threshold: float = RIDE_SENSITIVE,
                   sdf_threshold: float = SDF_SENSITIVE) -> CombinedMarks:
    """Mark each of the ride matrix's DPs A / B / C / blank (module notes).

    The SDF matrix may have more DPs than the ride one (a ride study of a subset): its row
    maxima are then taken over all its DPs, and the columns matched by label.
    """
    for name, t in (("ride threshold", ride_threshold), ("SDF threshold", sdf_threshold)):
        if not (np.isfinite(t) and 0.0 < t <= 1.0):
            raise UserError(f"{name}: found {t}, expected 0 < threshold <= 1 (relative to the row maximum)")
    missing = [d for d in ride.dps if d not in sdf.dps]
    if missing:
        raise UserError(f"combined marks: {missing[0]} is in the ride matrix but not in the SDF matrix")
    idx = [sdf.dps.index(d) for d in ride.dps]
    s_rel = _relative(sdf.matrix)[:, idx]
    r_rel = _relative(ride.matrix)
    s_sens, r_sens = s_rel >= sdf_threshold, r_rel >= ride_threshold
    n_col = max(len(sdf.frs), len(ride.frs))
    marks = np.full((len(ride.dps), n_col), "", dtype=object)
    for j in range(len(ride.dps)):
        for k in range(n_col):
            r = bool(r_sens[k, j]) if k < len(ride.frs) else False
            s = bool(s_sens[k, j]) if k < len(sdf.frs) else False
            marks[j, k] = mark_of(r, s)
    overall = tuple(mark_of(bool(r_sens[:, j].any()), bool(s_sens[:, j].any())) for j in range(len(ride.dps)))
    return CombinedMarks(ride.axle, ride.dps, sdf.frs, ride.frs, marks, overall, r_rel, s_rel,
                         float(ride_threshold), float(sdf_threshold))


# --- axiom 2 -------------------------------------------------------------------------------------
@dataclass(frozen=True)
class MovableDP:
    axle: str
    dp: DP

    @property
    def label(self) -> str:
        return f"{self.axle} {self.dp.label}"


def objective_weights(objective: str) -> np.ndarray:
    if objective == "mean":
        return np.full(len(POSITIONS), 1.0 / len(POSITIONS))
    if objective in POSITIONS:
        return np.array([1.0 if p == objective else 0.0 for p in POSITIONS])
    raise UserError(f"objective: found {objective!r}, expected one of {', '.join(OBJECTIVES)}")


@dataclass(frozen=True)
class Trial:
    x: np.ndarray
    t_mm: float  # step length along the normalised direction
    fr: np.ndarray | None  # mean RMSI per position, None if the run failed
    objective: float | None
    predicted: float  # linear prediction of the objective change
    sdf_shortened: bool  # the SDF tolerance shortened this step


@dataclass(frozen=True)
class Axiom2Step:
    iteration: int
    x: np.ndarray  # DP moves from axiom 1 at the start of the iteration (mm)
    fr: np.ndarray  # mean RMSI per position there (warm runs)
    objective: float
    matrix: np.ndarray  # (5, n) ride matrix over the movable DPs there
    gradient: np.ndarray  # (n,) d objective / d x
    direction: np.ndarray  # (n,) projected steepest descent, max |.| = 1 (zeros: none)
    trials: tuple[Trial, ...]
    accepted: int | None  # index of the accepted trial


def sdf_allowed(axiom1: np.ndarray, tol: float) -> float:
    """The largest sum of an axle's SDF indices axiom 2 may reach: (1 + tol) sum I(axiom 1) + floor."""
    return float((1.0 + tol) * np.sum(axiom1) + SDF_FLOOR)


@dataclass(frozen=True)
class SdfCheck:
    axle: str
    frs: tuple[str, ...]
    design: np.ndarray
    axiom1: np.ndarray
    axiom2: np.ndarray
    tol: float

    @property
    def allowed(self) -> float:
        """The largest sum of the axle's indices axiom 2 may reach."""
        return sdf_allowed(self.axiom1, self.tol)

    @property
    def ok(self) -> bool:
        return bool(np.sum(self.axiom2) <= self.allowed * (1 + 1e-12))


@dataclass(frozen=True)
class Axiom2Result:
    dps: tuple[str, ...]
    x: np.ndarray  # final moves from axiom 1 (mm)
    lower: np.ndarray
    upper: np.ndarray
    steps: tuple[Axiom2Step, ...]
    stop: str  # 'none' | 'limits' | 'no_descent' | 'stationary' | 'max_iter' | 'failed'
    reason: str
    objective: str
    start_fr: np.ndarray | None  # warm-consistent mean RMSI at axiom 1 (None if no DPs)
    final_fr: np.ndarray | None  # ... at axiom 2
    sdf: tuple[SdfCheck, ...] = ()
    meta: dict = field(default_factory=dict)

    @property
    def change(self) -> np.ndarray | None:
        """Relative change of each position's mean RMSI, axiom 1 -> axiom 2 (warm runs)."""
        if self.start_fr is None or self.final_fr is None:
            return None
        return self.final_fr / self.start_fr - 1.0

    def as_json(self) -> dict:
        out = {"dps": list(self.dps), "moves_mm": dict(zip(self.dps, map(float, self.x))), "stop": self.stop,
               "reason": self.reason, "objective": self.objective,
               "lower_mm": list(map(float, self.lower)), "upper_mm": list(map(float, self.upper)),
               "iterations": [{"iteration": s.iteration, "x_mm": list(map(float, s.x)), "objective": s.objective,
                               "rmsi_mean": dict(zip(POSITIONS, map(float, s.fr))),
                               "gradient": list(map(float, s.gradient)),
                               "trials": [{"t_mm": tr.t_mm, "x_mm": list(map(float, tr.x)),
                                           "objective": tr.objective, "predicted_change": tr.predicted,
                                           "sdf_shortened": tr.sdf_shortened} for tr in s.trials],
                               "accepted": s.accepted} for s in self.steps],
               "sdf_check": [{"axle": c.axle, "frs": list(c.frs), "design": list(map(float, c.design)),
                              "axiom1": list(map(float, c.axiom1)), "axiom2": list(map(float, c.axiom2)),
                              "sum_axiom1": float(np.sum(c.axiom1)), "sum_axiom2": float(np.sum(c.axiom2)),
                              "sum_allowed": c.allowed, "ok": c.ok} for c in self.sdf]}
        for k in ("start_fr", "final_fr"):
            v = getattr(self, k)
            out[k] = None if v is None else dict(zip(POSITIONS, map(float, v)))
        return out


class Axiom2Problem:
    """What the axiom-2 search needs: bounds, an SDF check and ride evaluations.

    ``ride(points)`` -> a list of mean-RMSI vectors (len(POSITIONS),) or None (failed run);
    ``sdf_ok(x)`` -> bool. Subclass or duck-type it (tests use a synthetic one).
    """

    labels: tuple[str, ...]
    lower: np.ndarray
    upper: np.ndarray

    def ride(self, points: list[np.ndarray]) -> list[np.ndarray | None]:
        raise NotImplementedError

    def sdf_ok(self, x: np.ndarray) -> bool:
        return True


class VehicleAxiom2Problem(Axiom2Problem):
    """Axiom 2 on a vehicle: move ``dps`` of the axiom-1 car; ride runs warm from it."""

    def __init__(self, start: Vehicle, design: Vehicle, dps: list[MovableDP], spec=None,
                 limit_mm: float = DEFAULT_LIMIT_MM, sdf_tol: float = SDF_TOLERANCE, executor: str = "processes",
                 workers: int | None = None, store: sweep.Store | None = None, progress: bool = True):
        if not (np.isfinite(limit_mm) and limit_mm > 0):
            raise UserError(f"move limit: found {limit_mm}, expected a positive number of mm")
        if not (np.isfinite(sdf_tol) and sdf_tol >= 0):
            raise UserError(f"SDF tolerance: found {sdf_tol}, expected a number >= 0")
        self.start, self.design, self.dps = start, design, list(dps)
        self.labels = tuple(d.label for d in self.dps)
        self.run = rmx.run_dict(spec)
        self.executor, self.workers, self.store, self.progress = executor, workers, store, progress
        self.sdf_tol = sdf_tol
        offset = np.array([start.axle(d.axle).hardpoints[d.dp.hardpoint][d.dp.coord]
                           - design.axle(d.axle).hardpoints[d.dp.hardpoint][d.dp.coord] for d in self.dps])
        self.offset = offset
        self.lower = -limit_mm - offset
        self.upper = limit_mm - offset
        self.axles = tuple(sorted({d.axle for d in self.dps}, key=("front", "rear").index))
        self.sdf_design = {a: self._indices(design, a) for a in self.axles}
        self.sdf_start = {a: self._indices(start, a) for a in self.axles}
        self.start_toml = start.to_toml()
        self.calls = 0

    @staticmethod
    def _indices(v: Vehicle, axle: str) -> np.ndarray:
        ix = performance_index(v.axle(axle))
        return np.array([ix[fr] for fr in v.axle(axle).frs])

    def vehicle_at(self, x) -> Vehicle:
        v = self.start
        x = np.asarray(x, float)
        for a in self.axles:
            sel = [k for k, d in enumerate(self.dps) if d.axle == a]
            ax = v.axle(a)
            v = v.with_axle(ax.with_hardpoints(moved_hardpoints(ax, [self.dps[k].dp for k in sel], x[sel])))
        return v

    def sdf_indices(self, x) -> dict[str, np.ndarray] | None:
        try:
            v = self.vehicle_at(x)
            return {a: self._indices(v, a) for a in self.axles}
        except (AssemblyError, UserError):
            return None

    def sdf_ok(self, x) -> bool:
        ix = self.sdf_indices(x)
        if ix is None:
            return False
        return all(np.sum(ix[a]) <= sdf_allowed(self.sdf_start[a], self.sdf_tol) for a in self.axles)

    def sdf_checks(self, x) -> tuple[SdfCheck, ...]:
        ix = self.sdf_indices(x)
        out = []
        for a in self.axles:
            frs = tuple(self.start.axle(a).frs)
            final = ix[a] if ix is not None else np.full(len(frs), np.inf)
            out.append(SdfCheck(a, frs, self.sdf_design[a], self.sdf_start[a], final, self.sdf_tol))
        return tuple(out)

    def ride(self, points):
        tasks = [sweep.Task(self.vehicle_at(p).to_toml(), self.run, self.start_toml, {"x_mm": list(map(float, p))})
                 for p in points]
        self.calls += len(tasks)
        res = sweep.run_tasks(tasks, self.executor, self.workers, self.store, progress=self.progress,
                              label="axiom 2 runs")
        return [_rmsi(r) for r in res]


def axiom2_search(problem: Axiom2Problem, objective: str = "mean", max_iter: int = AXIOM2_ITER,
                  step_mm: float = DEFAULT_STEP_MM, fractions=(1.0, 0.5, 0.25), max_shorten: int = 8
                  ) -> Axiom2Result:
    """Projected steepest descent on the movable DPs with a line search of real runs.

    Only the problem's DPs move (by construction: x has one entry per movable DP). Each
    iteration: central differences (+-step_mm) give the ride matrix and the gradient of the
    objective at x, and their pair means the objective at x (consistent with the trials: all
    warm runs); the direction is -gradient with the components that would pass a move limit
    set to zero; trials at ``fractions`` of the step that takes every component to its limit,
    each shortened (halved) until the SDF check passes; the best trial is accepted if it lowers
    the objective.
    """
    w = objective_weights(objective)
    n = len(problem.labels)
    lo, hi = np.asarray(problem.lower, float), np.asarray(problem.upper, float)
    if n == 0:
        return Axiom2Result((), np.zeros(0), lo, hi, (), "none", "no DP is decoupled from the SDFs (none marked A): "
                            "axiom 2 is axiom 1", objective, None, None)
    if max_iter < 1:
        raise UserError(f"axiom 2 iterations: found {max_iter}, expected >= 1")
    x = np.zeros(n)
    steps: list[Axiom2Step] = []
    fr_x: np.ndarray | None = None
    start_fr = None
    stop, reason = "max_iter", f"stopped after {max_iter} iteration(s)"
    eye = np.eye(n)
    for it in range(1, max_iter + 1):
        pts = [x + s * step_mm * eye[j] for j in range(n) for s in (1.0, -1.0)]
        fs = problem.ride(pts)
        a = np.zeros((len(w), n))
        ok = np.zeros(n, bool)
        centres = []
        for j in range(n):
            fp, fm = fs[2 * j], fs[2 * j + 1]
            if fp is not None and fm is not None:
                a[:, j] = (fp - fm) / (2 * step_mm)
                ok[j] = True
                centres.append(0.5 * (fp + fm))
        if not ok.any():
            stop, reason = "failed", "the ride runs around the current design failed"
            break
        if fr_x is None:
            fr_x = np.mean(centres, axis=0)
            start_fr = fr_x
        f_x = float(w @ fr_x)
        g = w @ a
        d = -g
        d[~ok] = 0.0
        tol = 1e-9
        d[(x >= hi - tol) & (d > 0)] = 0.0
        d[(x <= lo + tol) & (d < 0)] = 0.0
        if not np.any(d != 0):
            at = np.any((x >= hi - tol) | (x <= lo + tol))
            steps.append(Axiom2Step(it, x.copy(), fr_x, f_x, a, g, d, (), None))
            stop, reason = ("limits", "every DP the gradient would move further is at its move limit") if at else \
                ("stationary", "the gradient vanished")
            break
        d = d / np.max(np.abs(d))
        with np.errstate(divide="ignore", invalid="ignore"):
            reach = np.where(d > 0, (hi - x) / d, np.where(d < 0, (lo - x) / d, 0.0))
        t_full = float(np.max(reach))
        trials_x = []
        for frac in fractions:
            t = t_full * frac
            shortened = False
            for _ in range(max_shorten + 1):
                xt = np.clip(x + t * d, lo, hi)
                if problem.sdf_ok(xt):
                    break
                t *= 0.5
                shortened = True
            else:
                continue
            if not any(np.allclose(xt, y) for y, _, _ in trials_x):
                trials_x.append((xt, t, shortened))
        if not trials_x:
            steps.append(Axiom2Step(it, x.copy(), fr_x, f_x, a, g, d, (), None))
            stop, reason = "sdf", "every step along the descent direction breaks the SDF tolerance"
            break
        tf = problem.ride([xt for xt, _, _ in trials_x])
        trials = []
        for (xt, t, sh), fr in zip(trials_x, tf):
            trials.append(Trial(xt, float(t), fr, None if fr is None else float(w @ fr), float(g @ (xt - x)), sh))
        good = [k for k, tr in enumerate(trials) if tr.objective is not None]
        best = min(good, key=lambda k: trials[k].objective) if good else None
        if best is None or trials[best].objective >= f_x:
            steps.append(Axiom2Step(it, x.copy(), fr_x, f_x, a, g, d, tuple(trials), None))
            stop, reason = "no_descent", "no trial along the projected descent direction lowered the objective"
            break
        steps.append(Axiom2Step(it, x.copy(), fr_x, f_x, a, g, d, tuple(trials), best))
        x = trials[best].x.copy()
        fr_x = trials[best].fr
    checks = problem.sdf_checks(x) if hasattr(problem, "sdf_checks") else ()
    return Axiom2Result(tuple(problem.labels), x, lo, hi, tuple(steps), stop, reason, objective, start_fr, fr_x,
                        checks)


def movable_dps(vehicle: Vehicle, marks: dict[str, CombinedMarks]) -> list[MovableDP]:
    """The DPs marked A (decoupled from the SDFs) on each axle, as movable DPs."""
    out = []
    for a, cm in marks.items():
        for dp in _dp_objects(vehicle.axle(a), cm.decoupled):
            out.append(MovableDP(a, dp))
    return out


# --- the whole ride study ----------------------------------------------------------------------------
@dataclass
class RideStudy:
    """Everything the ride half found (for the report)."""

    vehicle: Vehicle
    sdf: dict  # axle -> design.Study (axiom 1)
    ride: dict[str, DesignMatrix]  # Tables 15, 16
    marks: dict[str, CombinedMarks]  # Tables 17, 18
    axiom1: Vehicle
    axiom2: Vehicle
    result: Axiom2Result
    rmsi: dict[str, dict[str, float]]  # design / axiom 1 / axiom 2 -> position -> cold-run mean RMSI
    noise: dict[str, float]
    settings: dict
    timings: dict[str, float] = field(default_factory=dict)
    rmsi_x: dict[str, dict[str, float]] = field(default_factory=dict)  # the same runs, x direction


def axiom_vehicles(vehicle: Vehicle, studies: dict) -> Vehicle:
    v = vehicle
    for s in studies.values():
        v = v.with_axle(s.new_axle)
    return replace(v, name=f"{vehicle.name}-axiom1")


def linear_prediction(matrix: dict[str, DesignMatrix], marks: dict[str, CombinedMarks], limit_mm: float,
                      objective: str = "mean") -> dict:
    """Where the marks' decoupled DPs would go on a linear model of ``matrix`` (to their limits,
    against the gradient) and the predicted change of each position's mean RMSI."""
    w = objective_weights(objective)
    moves, change = {}, np.zeros(len(POSITIONS))
    for a, cm in marks.items():
        dm = matrix[a]
        for d in cm.decoupled:
            col = dm.matrix[:, dm.dps.index(d)]
            dx = -limit_mm * np.sign(w @ col)
            moves[f"{a} {d}"] = float(dx)
            change += col * dx
    return {"moves_mm": moves, "change": dict(zip(POSITIONS, map(float, change)))}


def ride_study(vehicle: Vehicle, spec=None, step_mm: float = DEFAULT_STEP_MM, dps: dict | None = None,
               executor: str = "processes", workers: int | None = None, store: sweep.Store | None = None,
               ride_threshold: float = RIDE_SENSITIVE, sdf_threshold: float = SDF_SENSITIVE,
               limit_mm: float = DEFAULT_LIMIT_MM, sdf_tol: float = SDF_TOLERANCE, objective: str = "mean",
               max_iter: int = AXIOM2_ITER, groups: str = "default", progress: bool = True) -> RideStudy:
    """Axiom 1 (SDF studies), ride matrices, marks, axiom 2, Fig. 9 runs."""
    from ridesim.design import sdf_study as design

    objective_weights(objective)  # fail early on a bad name
    t0 = time.perf_counter()
    timings = {}
    run = rmx.run_dict(spec)
    log("ride study: axiom 1 (SDF sequential design of each axle)")
    studies = {a: design.sdf_study(vehicle.axle(a), groups, limit_mm=limit_mm) for a in ("front", "rear")}
    axiom1 = axiom_vehicles(vehicle, studies)
    timings["axiom 1"] = time.perf_counter() - t0
    t = time.perf_counter()
    log(f"ride study: ride design matrices (Eq. 11), step {step_mm:g} mm, runs of {run['duration_s']:g} s, "
        f"executor {executor}")
    rides = ride_matrices(vehicle, ("front", "rear"), step_mm, run, dps, executor, workers, store, progress)
    timings["ride matrices"] = time.perf_counter() - t
    marks = {a: combined_marks(studies[a].matrix, rides[a], ride_threshold, sdf_threshold) for a in rides}
    t = time.perf_counter()
    movable = movable_dps(vehicle, marks)
    log(f"ride study: axiom 2 over {len(movable)} decoupled DP(s): {', '.join(d.label for d in movable) or 'none'}")
    problem = VehicleAxiom2Problem(axiom1, vehicle, movable, run, limit_mm, sdf_tol, executor, workers, store,
                                   progress)
    result = axiom2_search(problem, objective, max_iter, step_mm)
    axiom2 = replace(problem.vehicle_at(result.x), name=f"{vehicle.name}-axiom2")
    timings["axiom 2"] = time.perf_counter() - t
    t = time.perf_counter()
    log("ride study: design, axiom 1 and axiom 2 as plain (cold) runs for Fig. 9")
    tasks = [sweep.Task(v.to_toml(), run, None, {"design": k}) for k, v in
             (("design", vehicle), ("axiom 1", axiom1), ("axiom 2", axiom2))]
    res = sweep.run_tasks(tasks, executor, workers, store, progress=progress, label="Fig. 9 runs")
    rmsi, rmsi_x = {}, {}
    for tk, r in zip(tasks, res):
        f = _rmsi(r)
        if f is None:
            raise UserError(f"the {tk.inputs['design']} run failed: {r['error']}")
        rmsi[tk.inputs["design"]] = dict(zip(POSITIONS, map(float, f)))
        rmsi_x[tk.inputs["design"]] = dict(zip(POSITIONS, map(float, _rmsi(r, "x"))))
    timings["Fig. 9 runs"] = time.perf_counter() - t
    noise = {p: max(rides[a].meta["equilibrium_offset"][p] for a in rides) for p in POSITIONS}
    settings = {"run": run, "step_mm": step_mm, "executor": executor, "workers": workers,
                "ride_threshold": ride_threshold, "sdf_threshold": sdf_threshold, "limit_mm": limit_mm,
                "sdf_tol": sdf_tol, "objective": objective, "max_iter": max_iter, "groups": groups,
                "dps": {a: [d.label for d in v] for a, v in (dps or {}).items()}, "axiom2_runs": problem.calls}
    timings["total"] = time.perf_counter() - t0
    return RideStudy(vehicle, studies, rides, marks, axiom1, axiom2, result, rmsi, noise, settings, timings, rmsi_x)


__all__ = [
    "RIDE_FRS", "RIDE_SENSITIVE", "SDF_SENSITIVE", "SDF_TOLERANCE", "DEFAULT_STEP_MM", "DEFAULT_LIMIT_MM",
    "AXIOM2_ITER", "OBJECTIVES", "ride_matrix", "ride_matrices", "select_dps", "parse_dp_numbers",
    "CombinedMarks", "combined_marks", "mark_of", "MovableDP", "Axiom2Problem", "VehicleAxiom2Problem",
    "Axiom2Result", "Axiom2Step", "Trial", "SdfCheck", "axiom2_search", "movable_dps", "objective_weights",
    "RideStudy", "ride_study", "axiom_vehicles",
    "linear_prediction",
]
