"""What a body source is, and what it may ask of the model layer.

A body source (the vehicle file's ``[body.flex] source``) is one ``BodySource`` registered in
``ridesim.bodies.BODIES``. It owns its ``[body.flex]`` keys (``section``, read into its frozen
settings dataclass), the body's rigid properties for the statics (``rigid``), its part of the
MJCF (``part``: the builder calls it with itself as ``b``), its free-free modes and how they are
shown. Where it must build or compile a model (the lumped body's coupling tuning, the FE body's
node axes, the model's time step) it calls back the ``Models`` it is handed: the builder module
(ridesim.model.builder), which this package never imports.
"""
from __future__ import annotations

import json
from abc import ABC, abstractmethod
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np

from ridesim.errors import UserError

if TYPE_CHECKING:
    import mujoco

    from ridesim import schema
    from ridesim.bodies.free_modes import PointShapes
    from ridesim.vehicle.reader import Vehicle

MM = 1e-3  # mm -> m, the vehicle file's length unit in MuJoCo's (ridesim.vehicle.reader.MM; this package sits below it)
# a sensor point's elastic velocity (m/s, body axes), where a body source reads it off its DOFs
# instead of carrying the point on a body of its own (an FE sensor on the core: fe_ritz)
ELASTIC_VELOCITY = "elastic_vel_{point}_{axis}"


def elastic_velocity_sensors(model: mujoco.MjModel, point: str) -> list[str]:
    """The three ELASTIC_VELOCITY sensors (x, y, z) of ``point`` in a compiled model; [] if none."""
    import mujoco

    names = [ELASTIC_VELOCITY.format(point=point, axis=a) for a in "xyz"]
    return names if mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SENSOR, names[0]) >= 0 else []


class Models(Protocol):
    """What a body source asks of the model layer; ridesim.model.builder is one."""

    CORNERS: tuple[tuple[str, str, float], ...]  # (corner, axle, sign): ("fl", "front", -1.0), ...
    EQ_SOLREF: tuple[float, float]  # the equality constraints' solref and solimp
    EQ_SOLIMP: tuple[float, ...]

    def timestep(self, vehicle: Vehicle) -> float:
        """The full car's own time step (s)."""

    def body_points(self, vehicle: Vehicle) -> dict[str, tuple[str, np.ndarray]]:
        """Body-side hardpoints of every corner and the sensors: key -> (label, position in m)."""

    def build(self, vehicle: Vehicle, *, textures: bool = True) -> tuple[mujoco.MjSpec, Build]:
        """The full car's spec and its builder."""

    def build_body_only(self, vehicle: Vehicle, tuning: bool = False) -> tuple[mujoco.MjSpec, Build]:
        """The body alone (``tuning``: as the body's own tuning measures it)."""


class Build(Protocol):
    """The builder of one MjSpec, as a body part sees it."""

    v: Vehicle
    spec: mujoco.MjSpec
    with_suspension: bool  # the full car (else the body alone)
    tuning: bool  # the body alone as its tuning measures it (the lumps without their couplings)
    models: Models
    body: Part

    def _body_origin(self, body) -> np.ndarray:
        """Design position (m, body frame) of a body's parent frame."""


class Part(ABC):
    """A body source's part of one MjSpec, in the order the builder calls it."""

    def world(self) -> None:
        """What goes into the world before the ``chassis`` body (so its DOFs come first)."""

    @abstractmethod
    def core(self) -> tuple[float, np.ndarray, np.ndarray]:
        """The rigid core on the free joint: mass (kg), CG (m) and inertia about it (kg m^2, 3 x 3)."""

    @abstractmethod
    def add(self, chassis) -> None:
        """The body's elastic part under the core, with the sensor sites ``sensor_<position>``."""

    @abstractmethod
    def mount(self, axle_name: str, side: str, corner: str) -> tuple[Any, np.ndarray]:
        """What a corner's parts hang on, and its origin (mm, body frame) their positions are taken from."""

    def finish(self) -> None:
        """What needs the whole car in place (called after the corners)."""

    @abstractmethod
    def host(self, key: str, pos_m: np.ndarray):
        """The body under the core that the body point ``key`` (``"powertrain.<mount>"``, at
        ``pos_m``, body frame) is fixed to: the nearest lump, or the point's FE node body."""


@dataclass(frozen=True)
class ModesTable:
    """A body's modes as the report shows them: column headers, rows of cells, caption, how many
    columns are left-aligned, and a note under the table (or None)."""

    headers: list[str]
    rows: list[list]
    caption: str
    left: int
    note: str | None = None


class BodySource(ABC):
    """One body source. ``name``: its ``[body.flex] source``; ``section``: its keys;
    ``carries_seats``: whether ``[seats]`` can stand on it (a seat stands on a body lump)."""

    name: str
    title: str
    section: schema.Section
    carries_seats: bool

    @abstractmethod
    def read(self, rd: schema.Reader, d: dict, path: str, sensors: tuple[str, ...]) -> Any:
        """The ``[body.flex]`` table ``d`` (at ``path``) read into this source's settings;
        ``sensors``: the vehicle's sensor positions (some bodies carry them)."""

    @abstractmethod
    def rigid(self, vehicle: Vehicle) -> tuple[float, np.ndarray, np.ndarray]:
        """The body's mass (kg), CG (mm) and inertia about the CG (kg m^2, 3 x 3), for the statics."""

    def prepare(self, vehicle: Vehicle, models: Models) -> None:
        """Read and map what the body needs from outside the vehicle file, so a body that cannot be
        used is refused before any work (nothing to do for a body the file holds)."""

    @abstractmethod
    def check(self, vehicle: Vehicle, models: Models) -> None:
        """What the vehicle file must allow before any model is built (the core less the body's
        point masses is a rigid body)."""

    @abstractmethod
    def part(self, b: Build) -> Part:
        """This body's part of the spec that ``b`` builds (cheap: the work is in the part's calls)."""

    @abstractmethod
    def mount_mm(self, vehicle: Vehicle, axle_name: str, side: str) -> np.ndarray:
        """Where a quarter car's corner hangs from the body (mm, body frame)."""

    @abstractmethod
    def modes(self, vehicle: Vehicle, models: Models) -> list:
        """The generated body's free-free modes (compiled, as MuJoCo has them) against the body's own targets."""

    @abstractmethod
    def point_shapes(self, vehicle: Vehicle, models: Models) -> PointShapes:
        """The elastic modes of ``modes`` at the sensors and body-side hardpoints."""

    @abstractmethod
    def modes_text(self, modes: list) -> str:
        """``modes`` as ``ridesim modal`` prints them (a heading and a table)."""

    @abstractmethod
    def modes_table(self, modes: list) -> ModesTable:
        """``modes`` as the report's Table 14 section shows them."""

    @abstractmethod
    def export_arrays(self, vehicle: Vehicle, models: Models) -> dict[str, np.ndarray]:
        """The body's free-free modes in the FE body NPZ layout (``ridesim body export-npz``)."""


def body_key(vehicle: Vehicle) -> dict:
    """The vehicle's [body] as plain data (its flex settings as their table), for cache keys."""
    b = vehicle.body
    return {"mass_kg": b.mass_kg, "cg_mm": b.cg_mm, "inertia_kgm2": b.inertia_kgm2, "flex": b.flex.to_dict(),
            "visual": None if b.visual is None else (b.visual.mesh, b.visual.units)}


def cache_key(*parts) -> str:
    """One string for a per-process cache from plain data (dict keys sorted)."""
    return json.dumps(parts, sort_keys=True, default=str)


def core_less(vehicle: Vehicle, m_tot: float, cg: np.ndarray, i_tot: np.ndarray, m_l: np.ndarray,
              p_l: np.ndarray) -> tuple[float, np.ndarray, np.ndarray]:
    """The core: the body (m_tot kg, cg m, i_tot about cg) less the point masses m_l (kg) at p_l (m)."""
    b = vehicle.body
    m0 = m_tot - m_l.sum()
    if m0 <= 0.1 * m_tot:
        raise UserError(f"{vehicle.origin}: body.mass_kg: found {m_tot:g} kg, expected more than "
                        f"{m_l.sum() / 0.9:.0f} kg (the body's lumped masses alone are {m_l.sum():.0f} kg)")
    c0 = (m_tot * cg - m_l @ p_l) / m0
    i0 = i_tot.copy()
    for m, p in zip(np.append(m_l, m0), np.vstack([p_l, c0])):
        d = p - cg
        i0 -= m * (d @ d * np.eye(3) - np.outer(d, d))
    i0 = 0.5 * (i0 + i0.T)
    e = np.linalg.eigvalsh(i0)  # ascending; MuJoCo needs positive inertias with A + B >= C
    if e[0] <= 1e-6 * e[2] or e[0] + e[1] < e[2]:
        raise UserError(f"{vehicle.origin}: body.inertia_kgm2: found {list(b.inertia_kgm2)}, expected more than "
                        "the lumped masses (mounts, seats, sensors) give about the CG; check it and sensors.*_mm")
    return m0, c0, i0
