"""The lumped body tuned to the paper's Table 14 (``[body.flex] source = "lumps"``, the default).

The sprung mass is a rigid core (the ``chassis`` body on the free joint) plus lumps at
meaningful places (suspension mounts, seats, floor, steering column, engine, front and rear
ends): bodies ``lump_<name>``, each on a vertical slide ``flex_<name>`` relative to the core,
coupled by the fixed tendons ``body_mode_<j>`` whose stiffness and damping give the body the
target free-free modes (coupling.py, tuned on the body-only model's mass matrix from MuJoCo).
Body-side hardpoints and the sensor sites ``sensor_<position>`` are on lumps; a seat
(ridesim.seats) stands on its sensor's lump.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import mujoco
import numpy as np

from ridesim import schema
from ridesim.bodies import coupling as cp
from ridesim.bodies.base import MM, BodySource, Build, Models, Part, body_key, cache_key, core_less
from ridesim.paper.body_modes import TARGETS, target_hz
from ridesim.seats import layout as seat

if TYPE_CHECKING:
    from ridesim.vehicle.reader import Vehicle

NAME = "lumps"
MOUNT_INBOARD_MM = 320.0  # suspension-mount lumps: inboard of the wheel centre ...
MOUNT_ABOVE_MM = 150.0  # ... and above it (about the centroid of the paper car's mounts)
MOUNTS = ("front_left_mount", "front_right_mount", "rear_left_mount", "rear_right_mount")

LUMP = schema.Section("body.flex.lumps", "One lumped mass of the body (`[[body.flex.lumps]]`).", (
    schema.Field("name", "string", "its name (unique): a sensor position's name (driver, floor, steering, vip, "
                 "passenger) puts it at that sensor; the corners hang on front_left_mount, front_right_mount, "
                 "rear_left_mount and rear_right_mount"),
    schema.Field("mass_kg", "number", "its mass", unit="kg", lo=0.0, hi=5000.0, strict_lo=True),
    schema.Field("pos_mm", "vector", "its position (body frame); none for a sensor's lump", unit="mm",
                 default=schema.OPTIONAL),
))
SECTION = schema.Section("body.flex", "The lumped body: lumps on vertical slides under a rigid core, coupled so "
                         "that the body's free-free modes are Table 14's.", (
    schema.Field("target", "choice", "the Table 14 column the body is tuned to: the modal test or the paper's "
                 "model", choices=TARGETS),
    schema.Field("damping_ratio", "number", "modal damping ratio of every body mode", lo=0.0, hi=0.5),
    schema.Field("source", "choice", "the body source", choices=(NAME,), default=NAME),
    schema.Field("lumps", "tables", "the lumps (none listed: the built-in layout, placed on the car's wheel "
                 "centres and sensors)", default=schema.OPTIONAL, section=LUMP),
))


@dataclass(frozen=True)
class ListedLump:
    """A ``[[body.flex.lumps]]`` entry; ``pos_mm`` None: it sits at the sensor of its name."""

    name: str
    mass_kg: float
    pos_mm: tuple[float, float, float] | None = None

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {"name": self.name, "mass_kg": self.mass_kg}
        if self.pos_mm is not None:
            out["pos_mm"] = list(self.pos_mm)
        return out


@dataclass(frozen=True)
class LumpedFlex:
    """``[body.flex]`` of the lumped body: the Table 14 column it is tuned to, its modal damping
    ratio and its lumps (None: the built-in layout)."""

    target: str
    damping_ratio: float
    source: str = NAME
    lumps: tuple[ListedLump, ...] | None = None

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {"target": self.target, "damping_ratio": self.damping_ratio, "source": self.source}
        if self.lumps is not None:
            out["lumps"] = [lump.to_dict() for lump in self.lumps]
        return out


@dataclass(frozen=True)
class Lump:
    """A lumped mass of the body: name, position (mm, body frame), mass (kg)."""

    name: str
    pos_mm: tuple[float, float, float]
    mass_kg: float


def _mount_mm(axle, sign: float) -> tuple[float, float, float]:
    # Inboard of and above the wheel centre: a place set by the car, not by the DPs, so
    # moving a body-side hardpoint moves its site on the lump, never the body's mass.
    m = np.array(axle.hardpoints["wheel_centre"]) + np.array([0.0, -MOUNT_INBOARD_MM, MOUNT_ABOVE_MM])
    return (m[0], sign * m[1], m[2])


def default_mount_mm(vehicle: Vehicle, axle_name: str, side: str) -> tuple[float, float, float]:
    """The built-in layout's suspension mount of one side of an axle (mm, body frame)."""
    return _mount_mm(vehicle.axle(axle_name), -1.0 if side == "left" else 1.0)


def layout(vehicle: Vehicle) -> list[Lump]:
    """Lumps for a vehicle: ``[[body.flex.lumps]]`` of its file (a sensor lump sits at its
    sensor), or, for a file that lists none, the built-in layout placed on its wheel centres
    and sensors (the layout the built-in file lists).

    Masses are our assumption (about 40 % of the sprung mass). Suspension mounts sit
    inboard of and above each wheel centre (the body-side hardpoints are sites on them);
    the five sensor lumps at the sensor positions; the rear-left seat mirrors the VIP seat.
    """
    listed = vehicle.body.flex.lumps
    if listed is not None:
        return [Lump(l.name, l.pos_mm if l.pos_mm is not None else vehicle.sensors[l.name], l.mass_kg)
                for l in listed]
    front, rear = vehicle.axle("front"), vehicle.axle("rear")
    xf, xr = front.hardpoints["wheel_centre"][0], rear.hardpoints["wheel_centre"][0]
    s = vehicle.sensors
    lumps = []
    for side, sign in (("left", -1.0), ("right", 1.0)):
        lumps.append(Lump(f"front_{side}_mount", _mount_mm(front, sign), 45.0))
        lumps.append(Lump(f"rear_{side}_mount", _mount_mm(rear, sign), 40.0))
        lumps.append(Lump(f"front_{side}_end", (xf - 650.0, sign * 550.0, 250.0), 20.0))
        lumps.append(Lump(f"rear_{side}_end", (xr + 750.0, sign * 550.0, 400.0), 20.0))
    vip = s["vip"]
    lumps += [
        # the engine, or with a [powertrain] on its mounts the cross-member its roll restrictors hang on
        Lump("engine", (xf - 150.0, 0.0, 350.0), 140.0 if getattr(vehicle, "powertrain", None) is None else 20.0),
        Lump("driver", s["driver"], 25.0),
        Lump("passenger", s["passenger"], 25.0),
        Lump("vip", vip, 25.0),
        Lump("rear_left_seat", (vip[0], -vip[1], vip[2]), 25.0),
        Lump("floor", s["floor"], 30.0),
        Lump("steering", s["steering"], 12.0),
    ]
    return lumps


def core_inertial(vehicle: Vehicle, lumps: list[Lump]) -> tuple[float, np.ndarray, np.ndarray]:
    """Mass, CG (m) and full inertia (about its CG) of the core so the body totals hold with the
    lumps and the seats' occupants (ridesim.seats: the body-only model of the modal tuning is the
    structure without them, as a body is tested; the full car carries them on their seats)."""
    b = vehicle.body
    m_s, p_s = seat.point_masses(vehicle)
    m_l = np.concatenate([[l.mass_kg for l in lumps], m_s])
    p_l = np.vstack([[np.asarray(l.pos_mm, float) * MM for l in lumps], p_s])
    return core_less(vehicle, b.mass_kg, np.asarray(b.cg_mm, float) * MM, np.diag(b.inertia_kgm2), m_l, p_l)


class LumpedPart(Part):
    """The lumps under the core and, unless the build is the tuning's, their modal tendons."""

    def __init__(self, source: LumpedSource, b: Build):
        self.source, self.b = source, b
        self.lumps = layout(b.v)
        self.bodies: dict[str, mujoco.MjsBody] = {}
        self.coupling: cp.ModalCoupling | None = None  # set by add(), unless b.tuning

    def core(self):
        return core_inertial(self.b.v, self.lumps)

    def add(self, chassis) -> None:
        for lump in self.lumps:
            self._lump(chassis, lump)
        if not self.b.tuning:
            self.coupling = self.source.coupling(self.b.v, self.b.models)
            self._modal_tendons()

    def host(self, key: str, pos_m: np.ndarray):
        return min(self.bodies.values(), key=lambda b: float(np.linalg.norm(np.asarray(b.pos, float) - pos_m)))

    def mount(self, axle_name: str, side: str, corner: str):
        name = f"{axle_name}_{side}_mount"
        return self.bodies[name], next(np.array(l.pos_mm) for l in self.lumps if l.name == name)

    def _lump(self, ch, lump: Lump) -> None:
        b = ch.add_body(name=f"lump_{lump.name}", pos=np.asarray(lump.pos_mm, float) * MM)
        b.add_joint(name=f"flex_{lump.name}", type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[0, 0, 1])
        b.explicitinertial = True
        b.mass, b.ipos, b.inertia = lump.mass_kg, [0.0, 0.0, 0.0], [1e-3, 1e-3, 1e-3]
        b.add_geom(type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[0.03, 0, 0], rgba=[0.9, 0.8, 0.2, 1],
                   contype=0, conaffinity=0, group=2)
        if lump.name in self.b.v.sensors:
            b.add_site(name=f"sensor_{lump.name}", size=[0.02] * 3, rgba=[0.1, 0.9, 0.1, 1])
        if self.b.with_suspension:
            seat.add(self.b.spec, self.b.v, lump.name, b)  # the seat and occupant standing on this lump, if any
        self.bodies[lump.name] = b

    def _modal_tendons(self) -> None:
        c = self.coupling
        for j in range(len(c.stiffness)):
            t = self.b.spec.add_tendon(name=f"body_mode_{j + 1}")
            t.stiffness = [c.stiffness[j], 0.0, 0.0]
            t.damping = [c.damping[j], 0.0, 0.0]
            t.springlength = [0.0, 0.0]
            for lump, coef in zip(self.lumps, c.coefficients[j]):
                t.wrap_joint(f"flex_{lump.name}", coef)


_COUPLINGS: dict[str, cp.ModalCoupling] = {}


class LumpedSource(BodySource):
    name = NAME
    title = "lumped masses on a rigid core, tuned to the paper's Table 14"
    section = SECTION
    carries_seats = True

    def read(self, rd: schema.Reader, d: dict, path: str, sensors: tuple[str, ...]) -> LumpedFlex:
        out = SECTION.read(rd, d, path)
        if "lumps" in out:
            out["lumps"] = _listed(rd, out["lumps"], f"{path}.lumps", sensors)
        return LumpedFlex(**out)

    def rigid(self, vehicle: Vehicle):
        b = vehicle.body
        return b.mass_kg, np.asarray(b.cg_mm, float), np.diag(b.inertia_kgm2)

    def check(self, vehicle: Vehicle, models: Models) -> None:
        core_inertial(vehicle, layout(vehicle))

    def part(self, b: Build) -> LumpedPart:
        return LumpedPart(self, b)

    def mount_mm(self, vehicle: Vehicle, axle_name: str, side: str) -> np.ndarray:
        name = f"{axle_name}_{side}_mount"
        return np.asarray(next(l.pos_mm for l in layout(vehicle) if l.name == name), float)

    def coupling(self, vehicle: Vehicle, models: Models) -> cp.ModalCoupling:
        """The lump couplings tuned on the body-only model's mass matrix (from MuJoCo).

        Cached per process on what the body model depends on (body data, sensors, wheel
        centres, the seats' and the powertrain's masses its core gives up), so DP perturbations of a study share one coupling.
        """
        key = cache_key(body_key(vehicle), vehicle.sensors,
                        [vehicle.axle(a).hardpoints["wheel_centre"] for a in ("front", "rear")],
                        {p: s.mass_kg for p, s in vehicle.seats.items()},
                        vehicle.powertrain and vehicle.powertrain.to_dict())
        if key not in _COUPLINGS:
            _COUPLINGS[key] = _tune(vehicle, models)
        return _COUPLINGS[key]

    # the modes (lumped_modes: scipy, imported when they are asked for, not to read a vehicle file)
    def modes(self, vehicle: Vehicle, models: Models) -> list:
        from ridesim.bodies import lumped_modes

        return lumped_modes.body_modes(vehicle, models)

    def point_shapes(self, vehicle: Vehicle, models: Models):
        from ridesim.bodies import lumped_modes

        return lumped_modes.point_shapes(vehicle, models)

    def modes_text(self, modes: list) -> str:
        from ridesim.bodies import lumped_modes

        return lumped_modes.text(modes)

    def modes_table(self, modes: list):
        from ridesim.bodies import lumped_modes

        return lumped_modes.table(modes)

    def export_arrays(self, vehicle: Vehicle, models: Models) -> dict[str, np.ndarray]:
        from ridesim.bodies import lumped_modes

        return lumped_modes.npz_arrays(vehicle, models)


def _tune(vehicle: Vehicle, models: Models) -> cp.ModalCoupling:
    spec, b = models.build_body_only(vehicle, tuning=True)
    model = spec.compile()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    m_full = np.zeros((model.nv, model.nv))
    mujoco.mj_fullM(model, data, m_full)
    flex = vehicle.body.flex
    target = np.array(target_hz(flex.target))
    front, rear = vehicle.axle("front"), vehicle.axle("rear")
    shapes = cp.intended_shapes(b.body.lumps, front.hardpoints["wheel_centre"][0], rear.hardpoints["wheel_centre"][0])
    return cp.design(m_full, shapes, target, flex.damping_ratio)


def _listed(rd: schema.Reader, lumps: list[dict], path: str, sensors: tuple[str, ...]) -> tuple[ListedLump, ...]:
    """The read ``[[body.flex.lumps]]``, checked: unique names, a sensor's lump at its sensor
    (no pos_mm), any other with its pos_mm, the four mounts and one lump per sensor present."""
    out, seen = [], set()
    for i, lump in enumerate(lumps):
        p = f"{path}[{i}]"
        name = lump["name"]
        if name in seen:
            raise rd.fail(f"{p}.name", name, "a lump name (a string, unique)")
        seen.add(name)
        if name in sensors and "pos_mm" in lump:
            raise rd.error(f"{rd.origin}: {p}.pos_mm: the {name} lump sits at sensors.{name}_mm; expected no pos_mm here")
        if name not in sensors and "pos_mm" not in lump:
            raise rd.error(f"{rd.origin}: {p}.pos_mm: missing; expected the lump's position [x, y, z] in mm")
        out.append(ListedLump(name, lump["mass_kg"], lump.get("pos_mm")))
    required = MOUNTS + tuple(sensors)
    for name in required:
        if name not in seen:
            raise rd.error(f"{rd.origin}: {path}: no lump named {name!r}; expected the four suspension mounts "
                           f"and one lump per sensor ({', '.join(required)})")
    return tuple(out)


SOURCE = LumpedSource()
