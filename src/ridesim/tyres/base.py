"""The tyre an axle carries (``Tyre``), read from its [tyre] table, and what every tyre model is (``TyreModel``).

A tyre model is one object in ``TYRES`` (tyres/__init__.py) that owns everything about itself:
its [tyre] keys (``section``), the checks of a tyre read with it, its MJCF part (``build``, with
the builder as ``ctx``), the integrator and time step its car needs, its road input (``enveloping``,
``control``, ``set_road_frame``), the forces a run reads back (``forces``), its rolling radius, its
warnings and its place in the linear model (``linear_matrix_refusal``). Every model reads the same
[tyre] table: an optional .tir property file, [tyre.tir] overrides and the four numbers below.

The builder as ``ctx`` (duck-typed): ``spec`` (the MjSpec), ``speed_mps``, ``v`` (the Vehicle),
``si(mm)`` / ``si_rate(n_per_mm)`` (the vehicle file's units to SI), ``contact_offset(axle, sign)``
(the design contact point in the carrier frame, m), ``contact_world(axle, sign)`` (in world, m) and
``static_load(axle, sign)`` (N).
"""
from __future__ import annotations

import math
import sys
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from importlib import resources
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from ridesim import schema
from ridesim.errors import UserError
from ridesim.tyres import tir as tirfile
from ridesim.tyres.ring_parameters import RingTyre

if TYPE_CHECKING:
    from ridesim.templates import Masses

BELT_IYY_SHARE = 0.6  # an estimated belt spin inertia is at most this share of the wheel's (TNO example: 0.66 of the tyre's)
INTEGRATORS = ("euler", "implicitfast")  # MuJoCo integrators, least implicit first (a car takes the most any tyre needs)
_WARNED: set[str] = set()

#: The four numbers of [tyre]: key -> (.tir section, key, factor to SI). With a property file they
#: are the file's unless the vehicle file gives them (then they override it).
TIR_KEYS = {
    "free_radius_mm": ("DIMENSION", "UNLOADED_RADIUS", 1e-3),
    "stiffness_n_per_mm": ("VERTICAL", "VERTICAL_STIFFNESS", 1e3),
    "damping_ns_per_m": ("VERTICAL", "VERTICAL_DAMPING", 1.0),
    "width_mm": ("DIMENSION", "WIDTH", 1e-3),
}
NUMBERS = (
    schema.Field("free_radius_mm", "number", "free (unloaded) radius", "mm", 100.0, 1500.0, schema.OPTIONAL),
    schema.Field("stiffness_n_per_mm", "number", "vertical stiffness (at FNOMIN)", "N/mm", 10.0, 1e4, schema.OPTIONAL),
    schema.Field("damping_ns_per_m", "number", "vertical damping", "N s/m", 0.0, 1e5, schema.OPTIONAL),
    schema.Field("width_mm", "number", "section width", "mm", 50.0, 1000.0, schema.OPTIONAL),
)
FIELDS = (
    schema.Field("model", "string", "the tyre model (docs/tyres.md); default: the registry's default",
                 default=schema.OPTIONAL),
    schema.Field("property_file", "any", "the name of an MF-Tyre/MF-Swift .tir file (looked up beside the "
                 "vehicle file, then among ridesim's own)", default=schema.OPTIONAL),
    schema.Field("tir", "any", "[tyre.tir]: .tir keys by section, over the property file's (docs/tyre-files.md)",
                 default=schema.OPTIONAL),
    *NUMBERS,
)


@dataclass(frozen=True)
class Tyre:
    """One axle's tyre: its model (``kind``), the four numbers (the property file's unless the
    vehicle file gives them) and the .tir keys ridesim uses (``tir``, by section, SI)."""

    free_radius_mm: float
    stiffness_n_per_mm: float
    damping_ns_per_m: float
    width_mm: float
    kind: "TyreModel"
    tir: dict[str, dict[str, float]] | None = None
    property_file: str | None = field(default=None, compare=False)  # where ``tir`` came from
    estimated: dict[str, float] = field(default_factory=dict, compare=False)  # keys the file lacked (tir.ESTIMATES)
    not_modelled: dict[str, float] = field(default_factory=dict, compare=False)  # keys set but not modelled

    @property
    def model(self) -> str:
        """The model's name (the vehicle file's ``model``)."""
        return self.kind.name

    @property
    def free_radius_m(self) -> float:
        return self.free_radius_mm * TIR_KEYS["free_radius_mm"][2]

    def estimates(self) -> dict[str, float]:
        """The estimated .tir keys this tyre's model runs on."""
        return self.kind.estimates(self)

    def ring(self) -> RingTyre:
        """The rigid-ring parameters of the .tir keys (needs ``tir``)."""
        if self.tir is None:
            raise UserError("the rigid_ring tyre needs a property_file (.tir) or a [tyre.tir] table")
        return RingTyre(self.tir)

    def warn(self, where: str) -> None:
        """The model's warning lines (once per process, however often the car is loaded)."""
        origin = self.property_file or where
        lines = self.kind.notes(self, origin) + (
            [tirfile.not_modelled_note(origin, self.not_modelled)] if self.not_modelled else [])
        for line in lines:
            if line not in _WARNED:
                _WARNED.add(line)
                print(line, file=sys.stderr)

    def with_kind(self, kind: "TyreModel", where: str, error: type[UserError] = UserError) -> "Tyre":
        """The same tyre on another model (``--tyre``), checked and warned as read."""
        if kind == self.kind:
            return self
        kind.require(self, where, error)
        out = replace(self, kind=kind)
        out.warn(where)
        return out


@dataclass(frozen=True)
class TyreModel:
    """A tyre model: ``name`` (the vehicle file's ``model``), ``summary`` (one line for --help and
    the docs), the integrator (one of INTEGRATORS) and time step (s) a car with it runs at.
    Objects compare by their fields, so a copy (a worker process's) is the same model."""

    name: str
    summary: str
    integrator: str = "euler"
    timestep_s: float = 0.0005
    linear_matrix_refusal: str | None = None  # why the linear ride matrix refuses this model, if it does

    # --- the vehicle file ----------------------------------------------------------------
    @property
    def section(self) -> schema.Section:
        """The [tyre] table this model reads."""
        return schema.Section("axles.<axle>.tyre", f"the tyre: {self.summary}", FIELDS)

    def read(self, rd: schema.Reader, d: Any, path: str, masses: Masses) -> Tyre:
        """[tyre] at ``path``: an optional .tir property file and [tyre.tir] overrides, then the four
        numbers (which override the file's). An estimated BELT_IYY is held to BELT_IYY_SHARE of the
        wheel's spin inertia (``masses``: the axle's; the wheel includes the tyre)."""
        sec = self.section
        given = sec.read(rd, d, path)
        tir, source, estimated, not_modelled = None, None, {}, {}
        if "property_file" in d:
            name = d["property_file"]
            p = find_property_file(rd, name, f"{path}.property_file")
            source = str(p)
            f = tirfile.read(p)
            tir, estimated, not_modelled = f.used(), dict(f.estimated), dict(f.not_modelled)
        if "tir" in d:
            tir = _overrides(rd, d["tir"], f"{path}.tir", tir, estimated)
        values = {}
        for f in NUMBERS:
            tsec, tkey, factor = TIR_KEYS[f.key]
            if f.key in given:
                values[f.key] = given[f.key]
                if tir is not None:
                    v = float(f"{values[f.key] * factor:.12g}")  # unit change without a rounding trail
                    if tkey == "VERTICAL_STIFFNESS" and not math.isclose(v, tir[tsec].get(tkey, -1.0), rel_tol=1e-9):
                        tir["VERTICAL"].pop("Q_FZ1", None)  # another stiffness replaces the file's characteristic
                        tir.pop("DEFLECTION_LOAD_CURVE", None)
                    tir[tsec][tkey] = v
            elif tir is not None:
                values[f.key] = float(f"{tir[tsec][tkey] / factor:.12g}")
                if not f.lo <= values[f.key] <= f.hi:
                    raise rd.fail(f"{path}.{f.key}", values[f.key], f"a number in {f.lo:g}..{f.hi:g} (from "
                                  f"{source or 'tir'} [{tsec}] {tkey})")
            else:
                what = "a value in mm" if f.key.endswith("_mm") else "a value"
                raise rd.error(f"{rd.origin}: {path}.{f.key}: missing; expected {what} (or a property_file that "
                               "gives it)")
        if tir is not None and "BELT_IYY" in estimated:
            cap = float(f"{BELT_IYY_SHARE * masses.wheel_inertia_kgm2[1]:.4g}")
            if tir["INERTIA"]["BELT_IYY"] > cap:
                tir["INERTIA"]["BELT_IYY"] = estimated["BELT_IYY"] = cap
        tyre = Tyre(values["free_radius_mm"], values["stiffness_n_per_mm"], values["damping_ns_per_m"],
                    values["width_mm"], self, tir, source, estimated, not_modelled)
        self.require(tyre, f"{rd.origin}: {path}.model", rd.error)
        if tir is not None:
            tirfile.check_vertical(tir, f"{rd.origin}: {path}.tir")
            tyre.warn(f"{rd.origin}: {path}")
        return tyre

    def check_axle(self, rd: schema.Reader, tyre: Tyre, masses: Masses, design_radius_mm: float, path: str) -> None:
        """The tyre on its axle (``path``): a rim inside it that keeps a physical mass and inertia, a free
        radius near the design radius (wheel centre above tyre_contact, mm)."""
        if tyre.tir is not None:
            tyre.ring().check(rd.origin, masses.wheel_kg, masses.wheel_inertia_kgm2, path)
        tp = f"{path}.tyre"
        if not abs(tyre.free_radius_mm - design_radius_mm) <= 150.0:
            raise rd.fail(f"{tp}.free_radius_mm", tyre.free_radius_mm, f"a free radius within 150 mm of the design "
                          f"radius {design_radius_mm:g} mm (wheel centre above tyre_contact)")
        if tyre.width_mm > tyre.free_radius_mm - 10.0:
            raise rd.fail(f"{tp}.width_mm", tyre.width_mm, f"at most the free radius less 10 mm "
                          f"({tyre.free_radius_mm - 10:g} mm), so that a rim fits")

    def require(self, tyre: Tyre, where: str, error: type[UserError]) -> None:
        """What this model needs of a tyre's keys (raises ``error`` naming ``where``); nothing here."""

    def notes(self, tyre: Tyre, origin: str) -> list[str]:
        """Warning lines on a tyre read with this model."""
        return []

    def estimates(self, tyre: Tyre) -> dict[str, float]:
        """The estimated .tir keys this model runs on (none here)."""
        return {}

    # --- the model ------------------------------------------------------------------------
    def build(self, ctx, car, wheel, c: str, axle, sign: float, a: np.ndarray) -> None:
        """Add corner ``c``'s tyre to ``ctx.spec``: ``car`` the body the rim ``wheel`` spins on (hinge
        ``wheel_spin_<c>``, spin axis ``a`` in the carrier frame), ``axle`` its Axle, ``sign`` -1 left."""
        raise NotImplementedError

    def add_sensors(self, spec, c: str) -> None:
        """The sensors ``forces`` reads."""
        raise NotImplementedError

    def built_on(self, model, c: str) -> bool:
        """Whether corner ``c`` of a compiled model carries this model's elements."""
        raise NotImplementedError

    def rolling_radius(self, tyre: Tyre, design_radius_m: float, load: Callable[[], float]) -> float:
        """Radius (m) a free wheel rolls at (``load``: the corner's static load, N): the design radius here."""
        return design_radius_m

    # --- a run's road input and what it reads back ---------------------------------------------
    def enveloping(self, tyre: Tyre, load: Callable[[], float]) -> Callable:
        """What the tyre makes of the road: f(x, h) -> (height, slope) on a uniform grid x (m), hashable
        (a cache key); ``load`` gives the corner's static load (N)."""
        raise NotImplementedError

    def control(self, model, c: str, height: np.ndarray, rate: np.ndarray, slope: np.ndarray,
                speed_mps: float) -> np.ndarray:
        """The control of actuator ``tyre_<c>`` over a run from its road height (m), rate (m/s), slope (-)."""
        raise NotImplementedError

    def set_road_frame(self, model, control: np.ndarray, c: str, mocap_pos0: np.ndarray, distance: np.ndarray,
                       height: np.ndarray, slope: np.ndarray) -> None:
        """Fill corner c's mocap columns of a run's inputs (none here)."""

    def forces(self, model, sd: np.ndarray, c: str) -> tuple[np.ndarray, np.ndarray]:
        """Vertical load and longitudinal force (N, positive forward) on corner c's tyre at each row of
        sensordata ``sd``."""
        raise NotImplementedError


def read_model(rd: schema.Reader, d: Any, path: str, registry, default: TyreModel) -> TyreModel:
    """The model a [tyre] table names (``registry``: TYRES), ``default`` without ``model``."""
    if isinstance(d, dict) and "model" in d:
        return registry[rd.choice(d, "model", path, registry.names())]
    return default


def _overrides(rd: schema.Reader, d: Any, path: str, tir: dict | None, estimated: dict) -> dict:
    """[tyre.tir]: the property file's keys (``tir``, or none) with these over them; every key ridesim
    reads must then be there (or estimated: ``estimated`` gets the estimates)."""
    tir = {sec: dict(keys) for sec, keys in (tir or {}).items()}
    over = rd.table(d, path, (), tirfile.SECTIONS)
    for sec, keys in over.items():
        rd.table(keys, f"{path}.{sec}", (), tirfile.section_keys(sec))
        if sec == "DEFLECTION_LOAD_CURVE":
            tir[sec] = tirfile.check_curve(keys, f"{rd.origin}: {path}")
            continue
        for key, v in keys.items():
            tir.setdefault(sec, {})[key] = tirfile.check_value(v, sec, key, f"{rd.origin}: {path}")
            estimated.pop(key, None)
    missing = [f"{sec}.{key}" for sec, key in tirfile.USED if key not in tir.get(sec, {})
               and key not in tirfile.ESTIMATES]
    if missing:
        raise rd.error(f"{rd.origin}: {path}.{missing[0]}: missing; expected every key ridesim reads "
                       "(or a property_file that gives them)")
    estimated.update(tirfile.estimates_for(tir))
    return tir


def find_property_file(rd: schema.Reader, name: Any, key: str) -> Path:
    """A relative name is looked up beside the vehicle file, then among ridesim's own tyre files."""
    if not isinstance(name, str) or not name.strip() or "\0" in name:
        raise rd.fail(key, name, "the name of an MF-Tyre/MF-Swift .tir file")
    p = Path(name)
    if p.is_absolute():
        return p
    builtin = Path(str(resources.files("ridesim").joinpath("data")))
    places = ([rd.base_dir] if rd.base_dir is not None else []) + [builtin]
    for folder in places:
        if (folder / p).exists():
            return folder / p
    raise rd.error(f"{rd.origin}: {key}: no file {name!r} in {' or '.join(str(f) for f in places)}; "
                   "expected an MF-Tyre/MF-Swift .tir file (a relative name is looked up beside the vehicle "
                   "file, then among ridesim's own tyre files)")


def stepping(kinds) -> tuple[str, float]:
    """The integrator and time step (s) of a car on these tyre models: the most implicit integrator
    any of them needs, at that model's step."""
    lead = max(kinds, key=lambda k: INTEGRATORS.index(k.integrator))
    return lead.integrator, lead.timestep_s


def k_over_c(model, c: str) -> float:
    """Damping over stiffness (s) of corner c's tyre actuator (its rate term's factor)."""
    i = model.actuator(f"tyre_{c}").id
    return float(model.actuator_biasprm[i, 2] / -model.actuator_gainprm[i, 0])


# --- road frames: mocap bodies a tyre's force acts in, tilted about Y by the road's slope -----------
def tilted(beta) -> np.ndarray:
    """The quaternions (..., 4) of frames tilted by beta (rad, any shape) about Y."""
    beta = np.asarray(beta, dtype=float)
    quat = np.zeros(beta.shape + (4,))
    quat[..., 0], quat[..., 2] = np.cos(0.5 * beta), np.sin(0.5 * beta)
    return quat


def frame_tilt(quat: np.ndarray) -> np.ndarray:
    """The tilt beta (rad) about Y of frame quaternions (..., 4) made by ``tilted``."""
    return 2.0 * np.arctan2(quat[..., 2], quat[..., 0])

