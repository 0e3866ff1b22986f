"""Axiomatic-design reading of a design matrix: classification, type, grouping, ordering.

Works on any :class:`ridesim.design.matrix.DesignMatrix` (SDF now, ride later): nothing here
knows what the FRs are.

Classification (the paper's Tables 8, 9, 15, 16): each element relative to its row maximum
|A_ij| / max_j |A_ij| is *strong* at or above ``STRONG`` (0.5), *normal* at or above
``NORMAL`` (0.1), *weak* below; the sign is the element's. Rows are compared to their own
maximum because FRs differ in scale (the toe index is a thousand times the caster index here).

Matrix type (paper Table 4): by shape and rank, FRs < DPs is a *redundant* design, FRs > DPs
*under-determined* (more DPs needed); a square matrix is *uncoupled* (diagonal),
*decoupled* (triangular) or *coupled*, judged on the strong/normal pattern (weak elements
count as zero) under the best row/column ordering.

Grouping into new DPs (Tables 10 and 11): a new DP moves its member coordinates together by
``equal moves``: every member by the same number of mm, each with a sign (the weights are +-1).
Unless given, a member's sign is the sign of its element in the row of the FR the group is
meant for, so the members' effects on that FR add up instead of cancelling (moving both
tie-rod ends up by the same amount barely changes toe; moving them in opposite directions
changes the tie-rod angle). User groups may give any weights (a direction vector, mm per
unit of the new DP).

Ordering: over all row and column permutations (exhaustive up to 7 x 7, else a pairing by
assignment and a greedy order), the one whose row-normalised matrix has the smallest strictly
upper part, measured as ||strict upper||_F / ||whole||_F (0 = exactly lower triangular).
The design order is that row order: FR first in the order is designed first with its paired DP.
"""
from __future__ import annotations

import itertools
import re
from dataclasses import dataclass

import numpy as np

from ridesim.design.matrix import DesignMatrix
from ridesim.errors import UserError
from ridesim.paper import sdf_design

STRONG = 0.5
NORMAL = 0.1
EXHAUSTIVE_MAX = 7
SYMBOL = {"strong": "X", "normal": "o", "weak": "0"}  # the paper's (x), (/), 0


# --- classification ---------------------------------------------------------------------
def normalised(a: np.ndarray) -> np.ndarray:
    """Each row divided by its maximum |element| (a zero row stays zero)."""
    a = np.asarray(a, float)
    m = np.max(np.abs(a), axis=1, keepdims=True)
    return np.divide(a, m, out=np.zeros_like(a), where=m > 0)


@dataclass(frozen=True)
class Classification:
    """strength[i, j] in {'strong', 'normal', 'weak'}; sign[i, j] in {-1, 0, +1}."""

    strength: np.ndarray
    sign: np.ndarray
    relative: np.ndarray  # |A_ij| / row max
    strong: float
    normal: float

    def mark(self, i: int, j: int) -> str:
        """'-X', '+o', ' 0' ...: sign and the paper's symbol."""
        s = "-" if self.sign[i, j] < 0 else "+" if self.sign[i, j] > 0 else " "
        return s + SYMBOL[self.strength[i, j]]

    def nonweak(self) -> np.ndarray:
        return self.strength != "weak"


def classify(a, strong: float = STRONG, normal: float = NORMAL) -> Classification:
    """Strong / normal / weak with sign, relative to each row's maximum |A_ij|."""
    if not 0.0 < normal < strong <= 1.0:
        raise UserError(f"thresholds: expected 0 < normal < strong <= 1, found normal={normal}, strong={strong}")
    a = a.matrix if isinstance(a, DesignMatrix) else np.asarray(a, float)
    rel = np.abs(normalised(a))
    strength = np.where(rel >= strong, "strong", np.where(rel >= normal, "normal", "weak"))
    return Classification(strength.astype(object), np.sign(a).astype(int), rel, strong, normal)


def dominant_dps(dm: DesignMatrix, strong: float = STRONG) -> dict[str, list[tuple[str, float]]]:
    """Per FR, the DPs whose element is strong, largest first, as (DP label, signed relative)."""
    rel = normalised(dm.matrix)
    out = {}
    for i, fr in enumerate(dm.frs):
        idx = [j for j in np.argsort(-np.abs(rel[i])) if abs(rel[i, j]) >= strong]
        out[fr] = [(dm.dps[j], float(rel[i, j])) for j in idx]
    return out


# --- matrix type (Table 4) ------------------------------------------------------------------
@dataclass(frozen=True)
class MatrixType:
    shape: str  # 'square' | 'redundant' | 'under-determined'
    coupling: str | None  # square only: 'uncoupled' | 'decoupled' | 'coupled'
    rank: int
    m: int
    n: int

    def describe(self) -> str:
        base = f"{self.m} FRs x {self.n} DPs, rank {self.rank}"
        if self.shape == "redundant":
            return f"redundant design (FRs < DPs; {base}): choose or group the dominant DPs to get a square matrix"
        if self.shape == "under-determined":
            return f"under-determined (FRs > DPs; {base}): more DPs are needed"
        text = {"uncoupled": "uncoupled (diagonal: each FR set by its own DP)",
                "decoupled": "decoupled (triangular: solvable in sequence)",
                "coupled": "coupled (no ordering makes it triangular)"}[self.coupling]
        sing = "" if self.rank == self.m else f"; singular (rank {self.rank} < {self.m})"
        return f"{text}; square, {base}{sing}"


def numerical_rank(a: np.ndarray, rtol: float = 1e-9) -> int:
    a = normalised(a)
    if a.size == 0:
        return 0
    s = np.linalg.svd(a, compute_uv=False)
    return int(np.sum(s > rtol * max(s[0], 1e-300)))


def matrix_type(a, strong: float = STRONG, normal: float = NORMAL) -> MatrixType:
    """Table 4: shape (redundant / under-determined) or, if square, the coupling pattern."""
    a = a.matrix if isinstance(a, DesignMatrix) else np.asarray(a, float)
    m, n = a.shape
    rank = numerical_rank(a)
    if m < n:
        return MatrixType("redundant", None, rank, m, n)
    if m > n:
        return MatrixType("under-determined", None, rank, m, n)
    return MatrixType("square", coupling_pattern(classify(a, strong, normal).nonweak()), rank, m, n)


def coupling_pattern(nonzero: np.ndarray) -> str:
    """'uncoupled' if some ordering makes the pattern diagonal, 'decoupled' if triangular."""
    nz = np.asarray(nonzero, bool)
    n = nz.shape[0]
    # diagonal: every row and column has exactly one nonzero
    if np.all(nz.sum(axis=0) == 1) and np.all(nz.sum(axis=1) == 1):
        return "uncoupled"
    # triangular with a full diagonal: peel a row with a single nonzero, drop its column, repeat
    rows, cols = list(range(n)), list(range(n))
    while rows:
        sub = nz[np.ix_(rows, cols)]
        single = [k for k in range(len(rows)) if sub[k].sum() == 1]
        if not single:
            return "coupled"
        k = single[0]
        c = cols[int(np.flatnonzero(sub[k])[0])]
        rows.pop(k)
        cols.remove(c)
    return "decoupled"


# --- grouping into new DPs ---------------------------------------------------------------------
@dataclass(frozen=True)
class Group:
    """A new DP: base DP numbers moved together (equal moves with signs, or given weights).

    ``fr``: the FR number (1-based) the group is meant for; its row sets the members' signs
    when ``weights`` is None. ``definition``: words for the report.
    """

    name: str
    members: tuple[int, ...]
    weights: tuple[float, ...] | None = None
    fr: int | None = None
    definition: str = ""


# Paper Tables 10 and 11 (new DPs), with the FR each is paired with in Eqs. 7 and 8.
PAPER_GROUPS: dict[str, tuple[Group, ...]] = {name: tuple(Group(**g) for g in groups)
                                              for name, groups in sdf_design.NEW_DPS.items()}


def dp_number(label: str) -> int:
    m = re.match(r"DP(\d+)\b", label)
    if not m:
        raise ValueError(f"not a base DP label: {label!r}")
    return int(m.group(1))


@dataclass(frozen=True)
class Grouping:
    """New DPs as a direction matrix D (n base DPs x k new DPs): x_base = D t."""

    groups: tuple[Group, ...]  # with weights resolved
    names: tuple[str, ...]
    direction: np.ndarray
    base_dps: tuple[str, ...]

    def describe(self, g: int) -> str:
        grp = self.groups[g]
        terms = []
        for num, w in zip(grp.members, grp.weights):
            lab = next(d for d in self.base_dps if dp_number(d) == num)
            coef = "+" if w == 1 else "-" if w == -1 else f"{w:+g}*"
            terms.append(f"{coef}{lab}")
        fr = f" (for FR{grp.fr})" if grp.fr else ""
        return f"{grp.name} = {' '.join(terms)}{fr}" + (f": {grp.definition}" if grp.definition else "")

    def apply(self, dm: DesignMatrix) -> DesignMatrix:
        """The matrix over the new DPs, A' = A D (exact: directional derivatives)."""
        if dm.dps != self.base_dps:
            raise ValueError("grouping was built for other DPs")
        return DesignMatrix(dm.kind, dm.axle, dm.frs, self.names, dm.matrix @ self.direction, dm.method,
                            dm.fr_values, dm.units, {**dm.meta, "grouping": [self.describe(g) for g in
                                                                              range(len(self.groups))]})


def resolve_groups(groups, dm: DesignMatrix) -> Grouping:
    """Check the groups against the matrix's DPs, fix the signs, build D."""
    numbers = [dp_number(d) for d in dm.dps]
    seen: dict[int, str] = {}
    out, cols = [], []
    for grp in groups:
        if not grp.members:
            raise UserError(f"group {grp.name}: no DPs")
        for num in grp.members:
            if num not in numbers:
                raise UserError(f"group {grp.name}: DP{num} is not one of this axle's DPs "
                                f"(DP{min(numbers)}..DP{max(numbers)})")
            if num in seen:
                raise UserError(f"group {grp.name}: DP{num} is already in {seen[num]}; groups must not overlap")
            seen[num] = grp.name
        if grp.fr is not None and not 1 <= grp.fr <= len(dm.frs):
            raise UserError(f"group {grp.name}: FR{grp.fr} does not exist (FR1..FR{len(dm.frs)})")
        if grp.weights is not None:
            if len(grp.weights) != len(grp.members) or not all(np.isfinite(grp.weights)) or not any(grp.weights):
                raise UserError(f"group {grp.name}: expected one finite weight per DP, not all zero")
            weights = tuple(float(w) for w in grp.weights)
            fr = grp.fr
        else:
            fr = grp.fr if grp.fr is not None else _best_fr(dm, [numbers.index(n) for n in grp.members])
            row = dm.matrix[fr - 1]
            weights = tuple(1.0 if row[numbers.index(n)] >= 0 else -1.0 for n in grp.members)
        d = np.zeros(len(numbers))
        for num, w in zip(grp.members, weights):
            d[numbers.index(num)] = w
        out.append(Group(grp.name, tuple(grp.members), weights, fr, grp.definition))
        cols.append(d)
    names = tuple(g.name for g in out)
    if len(set(names)) != len(names):
        raise UserError("groups: duplicate names")
    return Grouping(tuple(out), names, np.array(cols).T, dm.dps)


def _best_fr(dm: DesignMatrix, cols: list[int]) -> int:
    """The FR on which these DPs act most strongly (row-normalised, summed)."""
    rel = np.abs(normalised(dm.matrix))[:, cols].sum(axis=1)
    return int(np.argmax(rel)) + 1


def dominant_groups(dm: DesignMatrix) -> tuple[Group, ...]:
    """One DP per FR: the assignment maximising the sum of row-normalised |A_ij| (FRs <= DPs)."""
    from scipy.optimize import linear_sum_assignment

    rel = np.abs(normalised(dm.matrix))
    if rel.shape[0] > rel.shape[1]:
        raise UserError(f"{rel.shape[0]} FRs but only {rel.shape[1]} DPs: cannot give each FR its own DP")
    rows, cols = linear_sum_assignment(-rel)
    return tuple(Group(f"DP{i + 1}'", (dp_number(dm.dps[j]),), fr=i + 1,
                       definition=f"dominant DP of {dm.frs[i]}") for i, j in zip(rows, cols))


_TERM = re.compile(r"^([+-]?)(?:(\d+(?:\.\d*)?|\.\d+)\*)?DP(\d+)$")


def parse_groups(spec: str) -> tuple[Group, ...]:
    """'DP3-DP6; DP20; DP12+DP15' -> groups. Terms: [sign][weight*]DPn; ';' separates new DPs.

    A group with no explicit sign or weight on any term gets signs from its FR's row (see the
    module notes); otherwise the given signs and weights are the direction vector. A trailing
    '@FRk' names the FR the group is meant for (default: where it acts most).
    """
    groups = []
    for k, part in enumerate(p.strip() for p in spec.split(";")):
        if not part:
            continue
        fr = None
        if "@" in part:
            part, _, frs = part.partition("@")
            m = re.fullmatch(r"\s*FR(\d+)\s*", frs)
            if not m:
                raise UserError(f"--groups: found {frs!r} after '@', expected FRk")
            fr = int(m.group(1))
        terms = re.findall(r"[+-]?[^+-]+", part.replace(" ", ""))
        members, weights, explicit = [], [], False
        for t in terms:
            m = _TERM.match(t)
            if not m:
                raise UserError(f"--groups: cannot read {t!r}; expected terms like DP3, -DP6, 0.5*DP7 joined by "
                                "+ or -, groups separated by ';'")
            sign = -1.0 if m.group(1) == "-" else 1.0
            w = float(m.group(2)) if m.group(2) else 1.0
            explicit |= bool(m.group(2)) or m.group(1) == "-"
            members.append(int(m.group(3)))
            weights.append(sign * w)
        groups.append(Group(f"DP{len(groups) + 1}'", tuple(members), tuple(weights) if explicit else None, fr))
    if not groups:
        raise UserError("--groups: no groups given")
    return tuple(groups)


# --- ordering ------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Ordering:
    """Row (FR) and column (DP) order closest to lower triangular.

    measure = ||strict upper||_F / ||A||_F of the row-normalised, reordered matrix.
    """

    rows: tuple[int, ...]
    cols: tuple[int, ...]
    measure: float
    min_diagonal: float  # smallest |diagonal| of the row-normalised reordered matrix
    exhaustive: bool

    def reorder(self, dm: DesignMatrix) -> DesignMatrix:
        a = dm.matrix[np.ix_(self.rows, self.cols)]
        vals = dm.fr_values[list(self.rows)] if dm.fr_values is not None else None
        return DesignMatrix(dm.kind, dm.axle, tuple(dm.frs[i] for i in self.rows),
                            tuple(dm.dps[j] for j in self.cols), a, dm.method, vals, dm.units, dict(dm.meta))


def upper_measure(a: np.ndarray) -> float:
    """||strict upper||_F / ||A||_F of the row-normalised matrix."""
    r = normalised(a)
    tot = np.sum(r**2)
    return float(np.sqrt(np.sum(np.triu(r, 1) ** 2) / tot)) if tot > 0 else 0.0


def best_ordering(a, exhaustive_max: int = EXHAUSTIVE_MAX) -> Ordering:
    """Search the row and column orders that make a square matrix closest to lower triangular."""
    a = a.matrix if isinstance(a, DesignMatrix) else np.asarray(a, float)
    n, m = a.shape
    if n != m:
        raise UserError(f"ordering needs a square matrix; this one is {n} x {m} (group the DPs first)")
    sq = normalised(a) ** 2
    total = sq.sum()
    if n <= exhaustive_max:
        perms = np.array(list(itertools.permutations(range(n))))
        best_u, cands = np.inf, []
        for rp in perms:
            s = sq[rp]
            above = np.vstack([np.zeros(n), np.cumsum(s, axis=0)[:-1]])  # above[j, c] = sum_{i<j} s[i, c]
            upper = above[np.arange(n), perms].sum(axis=1)  # column perms: sum_j above[j, C_j]
            u = upper.min()
            if u < best_u - 1e-12 * total:
                best_u, cands = u, []
            if u <= best_u + 1e-12 * total:
                for ci in np.flatnonzero(upper <= best_u + 1e-12 * total):
                    cands.append((tuple(rp), tuple(perms[ci])))
        cands = [c for c in cands if _upper(sq, c) <= best_u + 1e-12 * total]
        rows, cols = max(cands, key=lambda c: np.min(np.sqrt(sq[list(c[0]), list(c[1])])))
        exhaustive = True
    else:
        rows, cols = _greedy_ordering(sq)
        exhaustive = False
    r = normalised(a)[np.ix_(rows, cols)]
    return Ordering(tuple(int(i) for i in rows), tuple(int(j) for j in cols), upper_measure(a[np.ix_(rows, cols)]),
                    float(np.min(np.abs(np.diag(r)))), exhaustive)


def _upper(sq: np.ndarray, c) -> float:
    return float(np.triu(sq[np.ix_(c[0], c[1])], 1).sum())


def _greedy_ordering(sq: np.ndarray):
    """Pair FRs and DPs by assignment, then repeatedly take the FR least coupled to the rest."""
    from scipy.optimize import linear_sum_assignment

    _, pair = linear_sum_assignment(-np.sqrt(sq))
    left, rows = list(range(len(sq))), []
    while left:
        # cost of putting row i next: its mass on the paired columns of the rows still left
        cost = [sum(sq[i, pair[k]] for k in left if k != i) for i in left]
        i = left[int(np.argmin(cost))]
        rows.append(i)
        left.remove(i)
    return rows, [int(pair[i]) for i in rows]


@dataclass(frozen=True)
class DesignOrder:
    steps: tuple[tuple[str, str], ...]  # (FR label, new DP name) in design order
    ordering: Ordering


def design_order(dm: DesignMatrix, ordering: Ordering | None = None) -> DesignOrder:
    """The order that the (nearly) triangular matrix allows: first row first."""
    ordering = ordering or best_ordering(dm)
    return DesignOrder(tuple((dm.frs[i], dm.dps[j]) for i, j in zip(ordering.rows, ordering.cols)), ordering)


PAPER_ORDER = sdf_design.DESIGN_ORDER  # paper Table 12, by FR number


def paper_order_labels(template_name: str, frs: tuple[str, ...]) -> tuple[str, ...]:
    return tuple(frs[k - 1] for k in PAPER_ORDER.get(template_name, ()))


__all__ = [
    "STRONG", "NORMAL", "Classification", "classify", "dominant_dps", "MatrixType", "matrix_type",
    "coupling_pattern", "Group", "PAPER_GROUPS", "Grouping", "resolve_groups", "dominant_groups",
    "parse_groups", "Ordering", "upper_measure", "best_ordering", "DesignOrder", "design_order",
    "PAPER_ORDER", "paper_order_labels",
]
