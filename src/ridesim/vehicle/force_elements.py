"""Force elements of a corner: spring and damper curves, bump and rebound stops, bushings.

What the vehicle file says about them, validated (every error names the file and the key),
and the piecewise-linear algebra that the MJCF builder realises (``model/elements.py``).
Vehicle-file units: mm, N, m/s, N/mm, N s/m, N m/deg, N m s/deg.

Conventions (all on the spring/damper line of the template's ``spring_points``):
- ``spring.force_table_n = [[length_mm, force_n], ...]``: force against the spring's LENGTH
  between the template's spring points (as a spring tester measures it), compression
  positive, lengths increasing and forces strictly decreasing (a positive rate). The table
  is the spring as installed: its force at the design length is the preload (ridesim does
  not solve the preload of a table spring), so the wheel settles where the table puts it.
- ``damper.force_table_n = [[velocity_m_per_s, force_n], ...]``: the damper's extension
  velocity (bump negative, rebound positive) against its force (rebound positive: it
  resists extension), non-decreasing and zero at zero velocity.
- ``bump_stop`` / ``rebound_stop``: ``clearance_mm`` = the wheel stroke (mm, > 0) at which
  the stop touches (bump: at +clearance, rebound: at -clearance), and
  ``force_table_n = [[penetration_mm, force_n], ...]`` from [0, 0]: the stop's own
  deflection along the damper line against its force, both increasing.
- ``bushings.<joint>``: linear stiffness and damping of a body-side joint (the template's
  ``bushing_joints``: an arm's pivot, the strut top mount, a link); absent = rigid.
Beyond its last points a table continues along its end segments (linear extrapolation).
Their tables' keys are declared here (DAMPER, BUMP_STOP, REBOUND_STOP, BUSHING, :func:`bushings`).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from ridesim.schema import OPTIONAL, Field, Section

MAX_VELOCITY_M_PER_S = 20.0  # a damper table beyond this is in the wrong unit (mm/s?)
MAX_FORCE_N = 1e6
MAX_BUSH_N_PER_MM = 1e6  # also the most damping (N s/m) per axis
MAX_STOP_MM = 500.0  # a stop's clearance and penetration
SLOPE_TOL = 1e-9  # relative change of slope below which a table point is not a knee


@dataclass(frozen=True)
class Table:
    """A piecewise-linear curve y(x), linear beyond its end points."""

    x: tuple[float, ...]
    y: tuple[float, ...]

    def __call__(self, x) -> np.ndarray:
        xs, ys = np.array(self.x), np.array(self.y)
        x = np.asarray(x, dtype=float)
        y = np.interp(x, xs, ys)
        lo, hi = (ys[1] - ys[0]) / (xs[1] - xs[0]), (ys[-1] - ys[-2]) / (xs[-1] - xs[-2])
        y = np.where(x < xs[0], ys[0] + lo * (x - xs[0]), y)
        return np.where(x > xs[-1], ys[-1] + hi * (x - xs[-1]), y)

    def slope(self, x) -> np.ndarray:
        """dy/dx of the segment that holds x (the right-hand one at a knot)."""
        xs, ys = np.array(self.x), np.array(self.y)
        s = np.diff(ys) / np.diff(xs)
        i = np.clip(np.searchsorted(xs, np.asarray(x, dtype=float), side="right") - 1, 0, len(s) - 1)
        return s[i]

    def rows(self) -> list[list[float]]:
        return [[a, b] for a, b in zip(self.x, self.y)]


@dataclass(frozen=True)
class Stop:
    """Bump or rebound stop: contact at ``clearance_mm`` of wheel stroke; force vs penetration."""

    clearance_mm: float
    table: Table  # penetration (mm along the damper line) -> force (N)


@dataclass(frozen=True)
class Bushing:
    """Linear bushing of a body-side joint. Translational per vehicle axis (X, Y, Z);
    rotational (the lower arm only): conical, about the axis normal to the bush axis and
    the arm, the rotation that moves the ball joint."""

    translational_n_per_mm: tuple[float, float, float]
    translational_damping_ns_per_m: tuple[float, float, float] = (0.0, 0.0, 0.0)
    rotational_nm_per_deg: float | None = None
    rotational_damping_nms_per_deg: float = 0.0

    def along(self, u: np.ndarray) -> tuple[float, float]:
        """Stiffness (N/m) 1 / (u^T K^-1 u) and damping (N s/m) u^T C u along the unit vector u."""
        k = np.array(self.translational_n_per_mm) * 1e3
        c = np.array(self.translational_damping_ns_per_m)
        k_u = 1.0 / float(np.sum(u * u / k))
        return k_u, float(np.sum(u * u * c))

    def to_dict(self) -> dict[str, Any]:
        """The [bushings.<joint>] table as the exporter writes it (zero damping left out)."""
        rot = self.rotational_nm_per_deg
        return BUSHING.dump({
            "translational_n_per_mm": self.translational_n_per_mm,
            "translational_damping_ns_per_m": self.translational_damping_ns_per_m
            if any(self.translational_damping_ns_per_m) else None,
            "rotational_nm_per_deg": rot,
            "rotational_damping_nms_per_deg": self.rotational_damping_nms_per_deg or None if rot is not None else None,
        })


@dataclass(frozen=True)
class Ramp:
    """One term c * max(0, direction * (x - knot)) of a piecewise-linear sum."""

    knot: float
    c: float
    direction: float  # +1 or -1


def decompose(table: Table, x_ref: float) -> tuple[float, float, list[Ramp]]:
    """y(x) = y_ref + s_ref (x - x_ref) + sum of ramps, exactly, for all x.

    s_ref is the slope of the segment that holds x_ref: that part is realised as a
    passive (linear) element, each change of slope at a knot as one clamped ramp.
    """
    xs, ys = np.array(table.x), np.array(table.y)
    s = np.diff(ys) / np.diff(xs)
    r = int(np.clip(np.searchsorted(xs, x_ref, side="right") - 1, 0, len(s) - 1))
    ramps = []
    for j in range(1, len(xs) - 1):  # interior knot j sits between segments j-1 and j
        d = s[j] - s[j - 1]
        if abs(d) <= SLOPE_TOL * np.max(np.abs(s)):  # collinear points (to rounding): no knee
            continue
        if j > r:
            ramps.append(Ramp(float(xs[j]), float(d), 1.0))
        else:
            ramps.append(Ramp(float(xs[j]), float(d), -1.0))
    return float(table(x_ref)), float(s[r]), ramps


def damper_reference(table: Table) -> float:
    """Where the damper's passive (linear) part is taken: on the flatter of the two
    segments that meet at zero velocity (the knee there becomes one ramp)."""
    xs = np.array(table.x)
    segs = [(float(table.slope(0.5 * (a + b))), 0.5 * (a + b)) for a, b in zip(xs, xs[1:]) if a <= 0.0 <= b]
    return min(segs)[1]


def stop_ramps(stop: Stop, contact_length_mm: float, bump: bool) -> list[Ramp]:
    """Ramps in spring length L (mm) whose sum is the stop's force on the damper line
    (compression positive): bump acts for L < contact, rebound (pulling) for L > contact."""
    p, f = np.array(stop.table.x), np.array(stop.table.y)
    s = np.diff(f) / np.diff(p)
    out = []
    prev = 0.0
    for j in range(len(s)):
        d = s[j] - prev
        prev = s[j]
        if abs(d) <= SLOPE_TOL * np.max(np.abs(s)):
            continue
        if bump:  # force d * max(0, (contact - p_j) - L)
            out.append(Ramp(contact_length_mm - float(p[j]), float(d), -1.0))
        else:  # force -d * max(0, L - (contact + p_j))
            out.append(Ramp(contact_length_mm + float(p[j]), float(-d), 1.0))
    return out


def ramp_sum(ramps: list[Ramp], x) -> np.ndarray:
    x = np.asarray(x, dtype=float)
    return sum((r.c * np.maximum(0.0, r.direction * (x - r.knot)) for r in ramps), np.zeros_like(x))


# --- what the kinematics reports ------------------------------------------------------
def stop_lengths_mm(axle) -> dict[str, float]:
    """Spring length (mm) at which each stop of the axle touches (from the kinematics)."""
    out = {}
    for name, stop, sign in (("bump_stop", axle.bump_stop, 1.0), ("rebound_stop", axle.rebound_stop, -1.0)):
        if stop is not None:
            out[name] = float(axle.corner().curves(np.array([sign * stop.clearance_mm]), extras=True)
                              ["spring_length"][0])
    return out


def line_rate_n_per_mm(axle, length_mm) -> np.ndarray:
    """Rate (N/mm) of spring plus stops along the damper line at spring lengths ``length_mm``."""
    length = np.asarray(length_mm, dtype=float)
    sp = axle.spring
    rate = -sp.table.slope(length) if sp.table is not None else np.full_like(length, sp.rate_n_per_mm)
    contact = stop_lengths_mm(axle)
    for name, bump in (("bump_stop", True), ("rebound_stop", False)):
        stop = getattr(axle, name)
        if stop is not None:
            ramps = stop_ramps(stop, contact[name], bump)
            h = 1e-6
            rate = rate - (ramp_sum(ramps, length + h) - ramp_sum(ramps, length - h)) / (2 * h)
    return rate


def wheel_rate_n_per_mm(axle, curves: dict[str, np.ndarray]) -> np.ndarray:
    """Elastic wheel rate (N/mm) against stroke: (spring + stop rate) x motion ratio^2,
    at each stroke of the kinematic ``curves`` (tyre, bushings and the preload x dMR/ds
    term left out)."""
    return line_rate_n_per_mm(axle, curves["spring_length"]) * curves["motion_ratio"] ** 2


def with_wheel_rate(axle, curves: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """The kinematic curves plus ``wheel_rate`` (N/mm, per stroke) and ``static_wheel_rate``
    (at zero stroke, the design)."""
    out = dict(curves)
    out["wheel_rate"] = wheel_rate_n_per_mm(axle, curves)
    out["static_wheel_rate"] = wheel_rate_n_per_mm(axle, axle.corner().curves(np.zeros(1)))[0]
    return out


# --- the vehicle file's tables ----------------------------------------------------------
DAMPER = Section("axles.<axle>.damper", "A damper force curve on the spring line, instead of the spring's linear "
                 "damping_ns_per_m (which then is its flatter slope at zero velocity).", (
                     Field("force_table_n", "any", "force against the damper's extension velocity (bump < 0, "
                           "rebound > 0), rebound force positive",
                           expect="[[velocity_m_per_s, force_n], ...]: velocities increasing over bump and rebound, "
                           "forces non-decreasing through [0, 0]"),
                 ))


def _stop(side: str, at: str) -> Section:
    return Section(f"axles.<axle>.{side}_stop", f"A {side} stop on the damper line: it touches at {at} and pushes "
                   "with its own force curve.", (
                       Field("clearance_mm", "number", f"wheel stroke at which it touches ({at})", "mm", 0.0,
                             MAX_STOP_MM, strict_lo=True, why="inside the axle's travel (the targets' travel_mm)"),
                       Field("force_table_n", "any", "the stop's deflection along the damper line against its force",
                             expect="[[penetration_mm, force_n], ...] from [0, 0], both increasing"),
                   ))


BUMP_STOP = _stop("bump", "+clearance_mm")
REBOUND_STOP = _stop("rebound", "-clearance_mm")

_AXES = "a number (the same on X, Y, Z) or [x, y, z] (vehicle axes)"
BUSHING = Section("axles.<axle>.bushings.<joint>", "A linear bushing of a body-side joint: per vehicle axis, and "
                  "at an arm's pivot also conical (about the axis normal to the bush axis and the arm).", (
                      Field("translational_n_per_mm", "any", "stiffness", "N/mm", 0.0, MAX_BUSH_N_PER_MM,
                            strict_lo=True, why="a rigid joint: leave the bushing out",
                            expect=f"{_AXES}, stiffness > 0 and <= {MAX_BUSH_N_PER_MM:g} each"),
                      Field("translational_damping_ns_per_m", "any", "damping", "N s/m", 0.0, MAX_BUSH_N_PER_MM,
                            default=0.0, why="per vehicle axis", expect=f"{_AXES}, damping >= 0 and <= {MAX_BUSH_N_PER_MM:g} each"),
                      Field("rotational_nm_per_deg", "number", "conical stiffness (an arm's pivot only)", "N m/deg",
                            0.0, 1e7, strict_lo=True, default=OPTIONAL),
                      Field("rotational_damping_nms_per_deg", "number", "conical damping (with "
                            "rotational_nm_per_deg)", "N m s/deg", 0.0, 1e6, default=OPTIONAL),
                  ))
_TRANSLATIONAL = Section(BUSHING.path, BUSHING.doc, BUSHING.fields[:2])  # a link's or a strut mount's
_JOINT_DOC = {"arm": "an arm's pivot (both bushes together)", "mount": "the strut top mount (its bearing free)",
              "link": "an SS link's body end (only the stiffness along the link acts)"}


def bushings(joints: dict[str, str]) -> Section:
    """[bushings] of a template's body-side ``joints`` (name -> "arm", "mount" or "link"): a table
    per joint, each optional."""
    return Section("axles.<axle>.bushings", "Bushings of the body-side joints (a joint left out is rigid).", tuple(
        Field(name, "table", _JOINT_DOC[kind], default=OPTIONAL, section=BUSHING if kind == "arm" else _TRANSLATIONAL)
        for name, kind in joints.items()))


# --- reading the vehicle file ---------------------------------------------------------
def read_table(rd, d: dict, key: str, path: str, units: tuple[str, str], x_limit: float,
               increasing_y: bool | None, strict_y: bool = True) -> Table:
    """A [[x, y], ...] table: >= 2 finite rows, x strictly increasing, y monotonic as asked."""
    p = f"{path}.{key}"
    v = d[key]
    shape = f"a list of [{units[0]}, {units[1]}] pairs (at least 2)"
    if not isinstance(v, list) or len(v) < 2 or not all(isinstance(r, list) and len(r) == 2 for r in v):
        raise rd.fail(p, v, shape)
    rows = []
    for r in v:
        for x in r:
            if isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(float(x)):
                raise rd.fail(p, r, f"finite numbers in every row ({shape})")
        rows.append((float(r[0]), float(r[1])))
    xs, ys = zip(*rows)
    if any(abs(x) > x_limit for x in xs):
        raise rd.fail(p, v, f"{units[0]} within +-{x_limit:g} (is the unit {units[0].split('_', 1)[-1]}?)")
    if any(abs(y) > MAX_FORCE_N for y in ys):
        raise rd.fail(p, v, f"forces within +-{MAX_FORCE_N:g} N")
    for a, b in zip(rows, rows[1:]):
        if b[0] <= a[0]:
            raise rd.fail(p, [list(a), list(b)], f"{units[0]} strictly increasing from row to row")
        if increasing_y is not None:
            dy = (b[1] - a[1]) if increasing_y else (a[1] - b[1])
            if dy < 0 or (strict_y and dy == 0):
                word = {(True, True): "strictly increasing", (True, False): "non-decreasing",
                        (False, True): "strictly decreasing", (False, False): "non-increasing"}[increasing_y, strict_y]
                raise rd.fail(p, [list(a), list(b)], f"force {word} with {units[0]} (a monotonic curve)")
    return Table(tuple(xs), tuple(ys))


def read_damper(rd, d: dict, path: str) -> Table:
    """The [damper] table as DAMPER read it -> its force curve."""
    t = read_table(rd, d, "force_table_n", path, ("velocity_m_per_s", "force_n"), MAX_VELOCITY_M_PER_S,
                   increasing_y=True, strict_y=False)
    p = f"{path}.force_table_n"
    if not (t.x[0] < 0.0 < t.x[-1]):
        raise rd.fail(p, t.rows(), "velocities covering bump (< 0) and rebound (> 0)")
    f0, scale = float(t(0.0)), max(abs(y) for y in t.y)
    if abs(f0) > 1e-9 * scale:
        raise rd.fail(p, t.rows(), f"a curve through zero force at zero velocity (it gives {f0:g} N at 0 m/s)")
    if t.y[-1] <= 0.0 or t.y[0] >= 0.0:
        raise rd.fail(p, t.rows(), "a force that resists motion: negative in bump, positive in rebound")
    return t


def read_stop(rd, d: dict, path: str, travel_mm: tuple[float, ...], bump: bool) -> Stop:
    """A [bump_stop] or [rebound_stop] table as BUMP_STOP / REBOUND_STOP read it -> the stop,
    whose clearance lies inside the axle's travel (``travel_mm``)."""
    clearance = d["clearance_mm"]
    limit = travel_mm[-1] if bump else -travel_mm[0]
    if clearance >= limit:
        side = "bump" if bump else "rebound"
        raise rd.fail(f"{path}.clearance_mm", clearance, f"a clearance inside the axle's {side} travel "
                      f"(< {limit:g} mm, the targets' travel_mm)")
    t = read_table(rd, d, "force_table_n", path, ("penetration_mm", "force_n"), MAX_STOP_MM, increasing_y=True)
    if t.x[0] != 0.0 or t.y[0] != 0.0:
        raise rd.fail(f"{path}.force_table_n", t.rows()[0], "a first row [0, 0] (no force at first touch)")
    return Stop(clearance, t)


def read_bushings(rd, d: Any, path: str, joints: dict[str, str]) -> dict[str, Bushing]:
    """[bushings] of an axle -> joint -> bushing; ``joints``: the template's body-side joint ->
    "arm" (translations and the conical rotation), "mount" or "link" (translations only)."""
    for name, v in (d.items() if isinstance(d, dict) else ()):
        if joints.get(name, "arm") != "arm" and isinstance(v, dict) and (
                "rotational_nm_per_deg" in v or "rotational_damping_nms_per_deg" in v):
            what = "the strut top mount's bearing" if joints[name] == "mount" else "a ball-jointed link"
            raise rd.fail(f"{path}.{name}.rotational_nm_per_deg", v.get("rotational_nm_per_deg"),
                          f"no rotational stiffness here ({what} carries no moment); expected translational "
                          "stiffness only")
    out = {}
    for name, v in bushings(joints).read(rd, d, path).items():
        p = f"{path}.{name}"
        rot = v.get("rotational_nm_per_deg")
        if "rotational_damping_nms_per_deg" in v and rot is None:
            raise rd.fail(f"{p}.rotational_damping_nms_per_deg", v["rotational_damping_nms_per_deg"],
                          "rotational damping only with a rotational_nm_per_deg stiffness")
        k, c = (_axes(rd, v, BUSHING.field(key), p) for key in ("translational_n_per_mm",
                                                                "translational_damping_ns_per_m"))
        out[name] = Bushing(k, c, rot, v.get("rotational_damping_nms_per_deg", 0.0))
    return out


def _axes(rd, d: dict, f: Field, path: str) -> tuple[float, float, float]:
    """Field ``f`` of a bushing: a number (the same for X, Y, Z) or [x, y, z], within its bounds."""
    v = d[f.key]
    vals = [v] * 3 if isinstance(v, (int, float)) and not isinstance(v, bool) else v
    if not isinstance(vals, list) or len(vals) != 3:
        raise rd.fail(f"{path}.{f.key}", v, f.expected())
    out = []
    for x in vals:
        if isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(float(x)):
            raise rd.fail(f"{path}.{f.key}", v, f"finite numbers: {f.expected()}")
        if (x <= f.lo if f.strict_lo else x < f.lo) or x > f.hi:
            raise rd.fail(f"{path}.{f.key}", v, f"{f.expected()} ({f.why})" if f.why else f.expected())
        out.append(float(x))
    return tuple(out)
