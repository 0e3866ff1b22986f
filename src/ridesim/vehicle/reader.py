"""Vehicle file (TOML) -> validated, immutable ``Vehicle``; the built-in paper sedan.

Units are in the key names (mm, kg, deg, N/mm, N s/m, kg m^2). The keys are declared once,
in vehicle/fields.py (and force_elements.py): reading and exporting go through those sections.
Every error names the file, the key path, what was found and what was expected, as one
``VehicleError``.
Conversion between the file's units and SI happens here only: :func:`si`, :func:`si_rate`
and :func:`to_mm` (used by the MJCF builder, statics and ride runs).
"""
from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass, field, replace
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np

from ridesim import bodies, inputs, schema, tyres
from ridesim.vehicle import fields, force_elements as fe
from ridesim.vehicle.fields import SENSOR_NAMES
from ridesim.errors import UserError
from ridesim.kinematics.linkage import AssemblyError, Linkage
from ridesim.kinematics.sdf import SDF_NAMES, Corner, spin_axis_from_alignment
from ridesim.templates import TEMPLATES, Masses, Template
from ridesim.tyres import TYRES, Tyre

BUILTIN_NAME = "paper-sedan"
MM = 1e-3  # the one mm -> m factor


def si(mm):
    """mm (scalar or array) -> m."""
    return np.asarray(mm, dtype=float) * MM


def si_rate(n_per_mm: float) -> float:
    """Spring rate N/mm -> N/m."""
    return float(n_per_mm) / MM


def to_mm(m):
    """m (scalar or array) -> mm: for reporting SI results in the vehicle file's unit."""
    return np.asarray(m, dtype=float) / MM


class VehicleError(UserError):
    """A vehicle file that cannot be used; the message says where and why."""


@dataclass(frozen=True)
class Visual:
    """[body.visual]: the body's look in a video only (model/visuals.py): ``mesh`` (STL, OBJ,
    glTF/GLB or PLY, vehicle frame; its absolute path), ``units`` of its coordinates ("mm" or "m")."""

    mesh: str
    units: str = "mm"


@dataclass(frozen=True)
class Body:
    """[body]: the sprung body as a whole. ``mass_kg``; ``cg_mm`` (vehicle frame);
    ``inertia_kgm2`` (principal, about the CG: roll, pitch, yaw); ``flex``: how it flexes, as
    the body source read it; ``visual``: a mesh for videos, or None."""

    mass_kg: float
    cg_mm: tuple[float, float, float]
    inertia_kgm2: tuple[float, float, float]
    flex: dict[str, Any]
    visual: Visual | None = None


@dataclass(frozen=True)
class Spring:
    """Linear coil spring and damper. The preload at design is given (``preload_n``),
    follows from a free length (``free_length_mm``, then preload = rate x (free - installed
    length between the template's spring points)), or, with neither, is solved so that
    the wheel sits at zero stroke under the static load.

    With a force table (``table``: length mm -> force N, see force_elements.py) the rate
    is the table's at the design length and the preload its force there; with a damper
    table (``Axle.damper``) ``damping_ns_per_m`` is the flatter slope at zero velocity."""

    rate_n_per_mm: float
    damping_ns_per_m: float
    preload_n: float | None = None
    free_length_mm: float | None = None
    table: fe.Table | None = None


@dataclass(frozen=True)
class AntiRollBar:
    """Torsion bar across an axle, mounted on the body with its axis along Y.

    ``rate_nm_per_deg``: torque per degree of twist between the bar's two lever arms (at
    the bar, both arms turned against each other). Right corner points (the left mirrors):
    ``pivot_mm`` on the bar axis where the lever leaves it; ``link_upper_mm`` the lever end
    (drop link top); ``link_lower_mm`` the drop link bottom on ``attach`` (an SR arm of the
    template, e.g. ``lower_arm``, or ``carrier``). The drop link is an SS link.
    """

    rate_nm_per_deg: float
    attach: str
    pivot_mm: tuple[float, float, float]
    link_upper_mm: tuple[float, float, float]
    link_lower_mm: tuple[float, float, float]


@dataclass(frozen=True)
class Targets:
    """Desired curves (Eq. 5): values at ``travel_mm``, linear in between."""

    travel_mm: tuple[float, ...]
    curves: dict[str, tuple[float, ...]]  # FR name -> values

    def at(self, fr: str, travel) -> np.ndarray:
        return np.interp(np.asarray(travel, float), self.travel_mm, self.curves[fr])


@dataclass(frozen=True)
class Axle:
    position: str  # 'front' | 'rear'
    template: Template
    hardpoints: dict[str, tuple[float, float, float]]  # right corner, mm
    static_toe_deg: float
    static_camber_deg: float
    dp_set: str
    masses: Masses
    spring: Spring
    tyre: Tyre
    targets: Targets
    damper: fe.Table | None = None  # velocity m/s -> force N (rebound +)
    bump_stop: fe.Stop | None = None
    rebound_stop: fe.Stop | None = None
    bushings: dict[str, fe.Bushing] = field(default_factory=dict)  # body-side joint -> bushing
    anti_roll_bar: AntiRollBar | None = None

    @property
    def frs(self) -> tuple[str, ...]:
        """The SDF functional requirements of this axle (paper Table 7)."""
        return axle_frs(self.template, self.position)

    @property
    def design_radius_mm(self) -> float:
        """Design height of the wheel centre above the tyre contact point."""
        return self.hardpoints["wheel_centre"][2] - self.hardpoints["tyre_contact"][2]

    @property
    def design_contact_mm(self) -> np.ndarray:
        """Contact centre at design: the lowest point of the wheel circle (docs/conventions.md (frames, SDFs))."""
        p = self.__dict__.get("_design_contact_mm")  # the axle is immutable: solved once, a copy each time
        if p is None:
            c = self.corner()
            p = c.contact_centre(c.linkage.design_poses(np.zeros(1)), c.spin_axis0[None])[0]
            object.__setattr__(self, "_design_contact_mm", p)
        return p.copy()

    def corner(self) -> Corner:
        hp = {k: np.array(v) for k, v in self.hardpoints.items() if k != "tyre_contact"}
        return Corner(
            Linkage(self.template, hp),
            self.position,
            spin_axis_from_alignment(self.static_toe_deg, self.static_camber_deg),
            self.design_radius_mm,
        )

    def with_hardpoints(self, changes: dict[str, tuple[float, float, float]]) -> "Axle":
        hp = dict(self.hardpoints)
        hp.update(changes)
        return replace(self, hardpoints=hp)


@dataclass(frozen=True)
class Vehicle:
    name: str
    body: Body
    axles: dict[str, Axle]
    sensors: dict[str, tuple[float, float, float]]
    seats: dict[str, Any] = field(default_factory=dict)  # position -> seat (ridesim.seats)
    powertrain: Any = None  # ridesim.powertrain.Powertrain, or None: no [powertrain]
    source: str = field(default="", compare=False)  # TOML text it was read from, if any
    origin: str = field(default="<vehicle>", compare=False)  # where it came from, for messages
    folder: Path | None = field(default=None, compare=False)  # where its relative file names are found

    def axle(self, position: str) -> Axle:
        return self.axles[position]

    def with_axle(self, axle: Axle) -> "Vehicle":
        axles = dict(self.axles)
        axles[axle.position] = axle
        return replace(self, axles=axles, source="")

    def with_tyre_model(self, model: str) -> "Vehicle":
        """The same car with every tyre's model replaced (``--tyre``)."""
        kind = TYRES.get(model, "tyre model")
        v = self
        for ax in self.axles.values():
            tyre = ax.tyre.with_kind(kind, f"{self.origin}: axles.{ax.position}.tyre", VehicleError)
            if tyre is not ax.tyre:
                v = v.with_axle(replace(ax, tyre=tyre))
        return v

    def to_dict(self) -> dict[str, Any]:
        """Plain data in the vehicle-file layout (for TOML export), written through fields.VEHICLE."""
        body = fields.BODY.values_of(self.body)
        body["flex"] = self.body.flex.to_dict()
        return fields.VEHICLE.dump({
            "name": self.name, "body": body, "axles": {pos: _axle_dict(ax) for pos, ax in self.axles.items()},
            "sensors": {f"{k}_mm": v for k, v in self.sensors.items()},
            "seats": {p: seat.to_dict() for p, seat in self.seats.items()} or None,
            "powertrain": None if self.powertrain is None else self.powertrain.to_dict(),
        })

    def to_toml(self) -> str:
        import tomli_w

        return tomli_w.dumps(self.to_dict())


def _axle_dict(ax: Axle) -> dict[str, Any]:
    """An axle's values by fields.AXLE's keys (the exporter)."""
    sp = ax.spring
    if sp.table is not None:
        spring: dict[str, Any] = {"force_table_n": sp.table.rows()}
    else:
        spring = {"rate_n_per_mm": sp.rate_n_per_mm, "free_length_mm": sp.free_length_mm,
                  "preload_n": sp.preload_n if sp.free_length_mm is None else None}
    if ax.damper is None:
        spring["damping_ns_per_m"] = sp.damping_ns_per_m
    stops = {name: None if stop is None else {"clearance_mm": stop.clearance_mm, "force_table_n": stop.table.rows()}
             for name, stop in (("bump_stop", ax.bump_stop), ("rebound_stop", ax.rebound_stop))}
    bar = ax.anti_roll_bar
    return {
        "suspension": ax.template.name, "hardpoints": ax.hardpoints, "static_toe_deg": ax.static_toe_deg,
        "static_camber_deg": ax.static_camber_deg, "dp_set": ax.dp_set, "masses": ax.masses.to_dict(),
        "spring": spring,
        "damper": None if ax.damper is None else {"force_table_n": ax.damper.rows()},
        "tyre": _tyre_dict(ax.tyre),
        "targets": {"travel_mm": ax.targets.travel_mm,
                    **{fields.TARGET_KEYS[fr]: v for fr, v in ax.targets.curves.items()}},
        **stops,
        "bushings": {k: b.to_dict() for k, b in ax.bushings.items()} or None,
        "anti_roll_bar": None if bar is None else fields.ANTI_ROLL_BAR.values_of(bar),
    }


def _tyre_dict(t: Tyre) -> dict[str, Any]:
    """The tyre table, self-contained: the .tir keys inline (no property file to find)."""
    out = {"model": t.model, "free_radius_mm": t.free_radius_mm, "stiffness_n_per_mm": t.stiffness_n_per_mm,
           "damping_ns_per_m": t.damping_ns_per_m, "width_mm": t.width_mm}
    if t.tir is not None:
        out["tir"] = schema.plain(t.tir)
    return out


def axle_frs(template: Template, position: str) -> tuple[str, ...]:
    """FRs of an axle: all five SDFs on a steered (front) axle with a steering axis, else
    toe, camber and wheelbase change (a fixed-toe rear has no steering to judge)."""
    return SDF_NAMES if template.steering_axis is not None and position == "front" else SDF_NAMES[:3]


# --- reading and validation ------------------------------------------------------------
class _Reader(schema.Reader):
    """schema.Reader for a vehicle file: VehicleError, and the bounds of the masses (which
    their reading gives no bounds of its own)."""

    def __init__(self, origin: str, base_dir: Path | None = None):
        super().__init__(origin, base_dir, VehicleError, _bound)


def _bound(path: str) -> tuple[float, float, str] | None:
    """axles.<axle>.masses.<key>: fields.MASS or fields.MASS_INERTIA."""
    parts = path.split(".")
    if len(parts) != 4 or parts[0] != "axles" or parts[2] != "masses":
        return None
    f = fields.MASS_INERTIA if parts[3].endswith("_kgm2") else fields.MASS
    return f.lo, f.hi, f.unit


def _describe(key: str) -> str:
    """What a missing tyre key must be."""
    return "a value in mm" if key.endswith("_mm") else "a value"


def load(path: str | Path | None = None, defaulted: list | None = None) -> Vehicle:
    """Read and validate a vehicle file; None gives the built-in paper sedan. ``defaulted``
    (a list) receives (key path, default) of each key the file leaves at its default."""
    if path is None:
        data = resources.files("ridesim").joinpath("data")
        text = data.joinpath("paper_sedan.toml").read_text()
        return parse(text, f"<built-in {BUILTIN_NAME}>", Path(str(data)), defaulted)
    p = Path(path)
    try:
        text = inputs.read_text(p, "TOML vehicle file")
    except UserError as e:
        raise VehicleError(str(e)) from None
    return parse(text, str(p), p.parent, defaulted)


def parse(text: str, origin: str = "<vehicle>", base_dir: Path | None = None,
          defaulted: list | None = None) -> Vehicle:
    """Parse TOML text into a validated Vehicle (``origin`` names it in errors; relative
    ``property_file`` names are found in ``base_dir``; ``defaulted`` as for :func:`load`)."""
    try:
        doc = inputs.parse_toml(text, origin)
    except UserError as e:
        raise VehicleError(str(e)) from None
    rd = _Reader(origin, base_dir)
    top = fields.VEHICLE.read(rd, doc, "")
    body = _body(rd, top["body"])
    axles = {pos: _axle(rd, top["axles"][pos], f"axles.{pos}", pos) for pos in fields.AXLES}
    sensors = {s: top["sensors"][f"{s}_mm"] for s in SENSOR_NAMES}
    from ridesim import powertrain
    from ridesim.seats import layout as seat

    seats = seat.read(origin, top.get("seats"))
    vehicle = Vehicle(top["name"], body, axles, sensors, seats, powertrain.read(rd, top.get("powertrain")),
                      source=text, origin=origin, folder=base_dir)
    _check_assembly(origin, vehicle)
    bodies.check(rd, vehicle)
    if defaulted is not None:
        defaulted.extend(rd.defaulted)
    return vehicle


def _body(rd: _Reader, b: dict[str, Any]) -> Body:
    """[body] as fields.BODY read it; the flex table read by its body source (ridesim.bodies)."""
    visual = b.get("visual")
    if visual is not None:
        visual = Visual(rd.file(visual["mesh"]), visual["units"])
    return Body(b["mass_kg"], b["cg_mm"], b["inertia_kgm2"], bodies.read(rd, b["flex"], SENSOR_NAMES), visual)


MESH_UNITS = ("mm", "m")


def _axle(rd: _Reader, d: dict[str, Any], path: str, position: str) -> Axle:
    """[axles.<axle>] as fields.AXLE read it; the tables that depend on its template read here."""
    kind = d["suspension"]
    tpl = TEMPLATES[kind]
    hps = fields.hardpoints(tpl).read(rd, d["hardpoints"], f"{path}.hardpoints")
    for n, x in hps.items():
        if x[1] <= 0:
            raise rd.fail(f"{path}.hardpoints.{n}", list(x), "the right corner (y > 0 mm)")
    _check_geometry(rd, tpl, hps, f"{path}.hardpoints")
    masses = tpl.read_masses(rd, d["masses"], f"{path}.masses")
    damper = fe.read_damper(rd, d["damper"], f"{path}.damper") if "damper" in d else None
    spring = _spring(rd, d["spring"], f"{path}.spring", tpl, hps, damper)
    tyre = tyres.read(rd, d["tyre"], f"{path}.tyre", masses)
    tyre.kind.check_axle(rd, tyre, masses, hps["wheel_centre"][2] - hps["tyre_contact"][2], path)
    targets = _targets(rd, d["targets"], f"{path}.targets", axle_frs(tpl, position))
    stops = {name: fe.read_stop(rd, d[name], f"{path}.{name}", targets.travel_mm, name == "bump_stop")
             for name in ("bump_stop", "rebound_stop") if name in d}
    bushings = fe.read_bushings(rd, d["bushings"], f"{path}.bushings", tpl.bushing_joints) if "bushings" in d else {}
    bar = _anti_roll_bar(rd, d["anti_roll_bar"], f"{path}.anti_roll_bar", tpl) if "anti_roll_bar" in d else None
    return Axle(position, tpl, hps, d["static_toe_deg"], d["static_camber_deg"], d["dp_set"], masses, spring,
                tyre, targets, damper,
                stops.get("bump_stop"), stops.get("rebound_stop"), bushings, bar)


def _anti_roll_bar(rd: _Reader, d: Any, path: str, tpl: Template) -> AntiRollBar:
    """[anti_roll_bar]: fields.ANTI_ROLL_BAR with attach one of the template's bodies, then its geometry."""
    bodies = ("carrier",) + tuple(j.name for j in tpl.joints if j.kind == "SR")
    v = fields.ANTI_ROLL_BAR.replace("attach", choices=bodies).read(rd, d, path)
    points = ("pivot_mm", "link_upper_mm", "link_lower_mm")
    pivot, upper, lower = (v[k] for k in points)
    for k, x in zip(points, (pivot, upper, lower)):
        if x[1] <= 0:
            raise rd.fail(f"{path}.{k}", list(x), "the right corner (y > 0 mm)")
    lever = np.array(upper) - np.array(pivot)
    if math.hypot(lever[0], lever[2]) < 10.0:
        raise rd.fail(f"{path}.link_upper_mm", list(upper), "a lever end >= 10 mm from the bar axis (the line "
                      "through pivot_mm along Y)")
    link = np.subtract(upper, lower)
    if np.linalg.norm(link) < 1.0:
        raise rd.fail(f"{path}.link_lower_mm", list(lower), "a drop link >= 1 mm long (link_upper_mm to "
                      "link_lower_mm)")
    swing = np.cross([0.0, 1.0, 0.0], lever)  # where the lever end moves as the bar turns
    if abs(link @ swing) < 0.1 * np.linalg.norm(link) * np.linalg.norm(swing):
        raise rd.fail(f"{path}.link_lower_mm", list(lower), "a drop link that turns the lever (it lies along "
                      "the lever, where the lever cannot follow the wheel)")
    return AntiRollBar(v["rate_nm_per_deg"], v["attach"], pivot, upper, lower)


def export_files(v: Vehicle, path: str | Path) -> list[tuple[Path, str]]:
    """What exporting ``v`` to ``path`` writes: the .tir files its text names relative to
    itself (copied beside ``path`` when they are elsewhere), then the vehicle file."""
    text = export_text(v)
    out = []
    if text == v.source:
        folder = Path(path).resolve().parent
        for name, src in property_files(v).items():
            if (folder / name).resolve() != Path(src).resolve():
                raw = inputs.read_bytes(src, "tyre property file", max_bytes=4 << 20)
                try:
                    out.append((folder / name, raw.decode("utf-8")))
                except UnicodeDecodeError:  # an older Latin-1 .tir, as tir.read takes it
                    out.append((folder / name, raw.decode("latin-1")))
    return out + [(Path(path), text)]


def property_files(v: Vehicle) -> dict[str, str]:
    """Relative property-file names in the vehicle's own text -> where they were read from."""
    out = {}
    doc = tomllib.loads(v.source) if v.source else {}
    for pos, ax in v.axles.items():
        name = doc.get("axles", {}).get(pos, {}).get("tyre", {}).get("property_file")
        if isinstance(name, str) and not Path(name).is_absolute() and ax.tyre.property_file:
            out[name] = ax.tyre.property_file
    return out


def _spring(rd: _Reader, d: dict, path: str, tpl: Template, hps: dict, damper: fe.Table | None) -> Spring:
    """[spring] as fields.SPRING read it: a rate or a force table, the damping or a damper table."""
    if damper is None and "damping_ns_per_m" not in d:
        raise VehicleError(f"{rd.origin}: {path}.damping_ns_per_m: missing; expected a linear damping in N s/m "
                           f"(or a [{path.removesuffix('.spring')}.damper] force_table_n)")
    if damper is not None and "damping_ns_per_m" in d:
        raise VehicleError(f"{rd.origin}: {path}.damping_ns_per_m: given with a damper force table; expected "
                           "one of the two")
    if damper is not None:
        damping = float(damper.slope(fe.damper_reference(damper)))
    else:
        damping = d["damping_ns_per_m"]
    if "force_table_n" in d:
        return _spring_table(rd, d, path, tpl, hps, damping)
    if "rate_n_per_mm" not in d:
        raise VehicleError(f"{rd.origin}: {path}.rate_n_per_mm: missing; expected a spring rate in N/mm "
                           "(or force_table_n = [[length_mm, force_n], ...])")
    rate = d["rate_n_per_mm"]
    if "preload_n" in d and "free_length_mm" in d:
        raise VehicleError(f"{rd.origin}: {path}: both preload_n and free_length_mm given; expected at most one")
    if "free_length_mm" in d:
        free = d["free_length_mm"]
        installed = float(np.linalg.norm(np.subtract(*(hps[p] for p in tpl.spring_points))))
        if free < installed:
            raise rd.fail(f"{path}.free_length_mm", free, f"at least the installed length {installed:.1f} mm "
                          "(the spring would pull at design)")
        return Spring(rate, damping, rate * (free - installed), free)
    return Spring(rate, damping, d.get("preload_n"))


def _spring_table(rd: _Reader, d: dict, path: str, tpl: Template, hps: dict, damping: float) -> Spring:
    """Spring from its force against length; it fixes the rate and preload at design."""
    for other in ("rate_n_per_mm", "preload_n", "free_length_mm"):
        if other in d:
            raise VehicleError(f"{rd.origin}: {path}.{other}: given with force_table_n; expected one of the two "
                               "(the table fixes the rate and the preload)")
    table = fe.read_table(rd, d, "force_table_n", path, ("length_mm", "force_n"), 5000.0, increasing_y=False)
    installed = float(np.linalg.norm(np.subtract(*(hps[p] for p in tpl.spring_points))))
    p = f"{path}.force_table_n"
    if not table.x[0] <= installed <= table.x[-1]:
        raise rd.fail(p, table.rows(), f"spring lengths covering the installed length {installed:.1f} mm "
                      f"(between the {tpl.spring_points[0]} and {tpl.spring_points[1]} hardpoints at design)")
    preload = float(table(installed))
    if preload <= 0.0:
        raise rd.fail(p, table.rows(), f"a compressive force at the installed length {installed:.1f} mm "
                      f"(the table gives {preload:g} N there)")
    return Spring(float(-table.slope(installed)), damping, preload, None, table)


def _targets(rd: _Reader, d: Any, path: str, frs: tuple[str, ...]) -> Targets:
    """[targets] of an axle with functional requirements ``frs`` (fields.targets)."""
    v = fields.targets(frs).read(rd, d, path)
    tr = v["travel_mm"]
    if not 2 <= len(tr) <= fields.MAX_TARGET_POINTS:
        raise rd.fail(f"{path}.travel_mm", list(tr), f"a list of 2..{fields.MAX_TARGET_POINTS} strokes in mm")
    if any(b <= a for a, b in zip(tr, tr[1:])):
        raise rd.fail(f"{path}.travel_mm", list(tr), "strictly increasing strokes")
    curves = {}
    for fr in frs:
        key = fields.TARGET_KEYS[fr]
        curves[fr] = v[key]
        if len(curves[fr]) != len(tr):
            raise rd.fail(f"{path}.{key}", list(curves[fr]), f"a list of {len(tr)} numbers (one per travel_mm)")
        if not any(curves[fr]):
            raise rd.fail(f"{path}.{key}", list(curves[fr]), "a desired curve that is not identically zero "
                          "(the performance index, Eq. 5, divides by its square)")
    return Targets(tr, curves)


def _check_geometry(rd: _Reader, tpl: Template, hps: dict, path: str) -> None:
    """Zero-length links, coincident bush axis points, a tyre below the wheel centre."""
    for j in tpl.joints:
        pts = [np.array(hps[p]) for p in j.points]
        if j.kind == "SR":
            if np.linalg.norm(pts[2] - pts[1]) < 1.0:
                raise VehicleError(f"{rd.origin}: {path}.{j.points[2]}: bush axis points of the {j.label} "
                                   f"coincide with {j.points[1]} ({list(hps[j.points[2]])}); expected two "
                                   f"distinct points (>= 1 mm apart)")
            h = (pts[2] - pts[1]) / np.linalg.norm(pts[2] - pts[1])
            arm = pts[0] - pts[1]
            if np.linalg.norm(arm - h * (arm @ h)) < 1.0:
                raise VehicleError(f"{rd.origin}: {path}.{j.points[0]}: the {j.label} ball joint lies on its "
                                   f"bush axis; expected an arm length >= 1 mm")
        elif np.linalg.norm(pts[1] - pts[0]) < 1.0:
            raise VehicleError(f"{rd.origin}: {path}.{j.points[1]}: the {j.label} has zero length "
                               f"({list(hps[j.points[0]])} to {list(hps[j.points[1]])}); expected >= 1 mm")
    radius = hps["wheel_centre"][2] - hps["tyre_contact"][2]
    if radius < 100.0:
        raise rd.fail(f"{path}.tyre_contact", list(hps["tyre_contact"]),
                      "a contact point >= 100 mm below the wheel centre (the wheel radius)")


def _check_assembly(origin: str, v: Vehicle) -> None:
    """The linkage must be non-singular at design and assemble over +-20 mm."""
    for pos, ax in v.axles.items():
        corner = ax.corner()
        lk = corner.linkage
        _, jac = lk.residuals(lk.design_poses(np.zeros(1)))
        if np.linalg.cond(jac[0]) > 1e10:
            raise VehicleError(f"{origin}: axles.{pos}.hardpoints: the {ax.template.title} linkage is singular "
                               "at the design position (its joints do not fix the carrier for a given stroke)")
        try:
            lk.solve(np.array([-20.0, 20.0]))
        except AssemblyError as e:
            raise VehicleError(f"{origin}: axles.{pos}.hardpoints: {e}; expected hardpoints whose linkage "
                               "assembles over -20..+20 mm of wheel travel") from None


def export_text(v: Vehicle) -> str:
    """TOML text of a vehicle: its own source (comments kept) when that still describes it."""
    if v.source and parse(v.source, v.origin, v.folder) == v:
        return v.source
    return v.to_toml()
