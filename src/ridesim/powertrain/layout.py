"""``[powertrain]`` and its ``[[powertrain.mounts]]``: reading, checks and the rigid-body statics.

The powertrain (engine and gearbox) is one rigid body: ``mass_kg``, ``cg_mm`` and
``inertia_kgm2`` about its CG in vehicle axes (``inertia_products_kgm2`` = the tensor's
off-diagonal entries [Ixy, Ixz, Iyz], as MuJoCo's fullinertia; default 0). It is part of the
sprung mass the vehicle file's [body] states: the builder takes it out of the body's core, so
the car's mass, CG and inertia do not change. Each mount joins it to the body at
``position_mm`` (the same point on both at design).

Small motions u (m) and theta (rad) of the powertrain about its CG deflect mount i along its
axis a by s = a . u + (r_i x a) . theta (r_i: mount point less CG): the rows of T_i, and the
body-held stiffness is K = sum_i T_i^T diag(k_i) T_i with the mounts' static rates.
"""
from __future__ import annotations

import itertools
import re

from dataclasses import dataclass
from typing import Any

import numpy as np

from ridesim import schema
from ridesim.eigen import generalized_eigh
from ridesim.powertrain.base import Mount, MountModel
from ridesim.registry import Registry

MAX_MOUNT_REACH_MM = 1500.0  # a mount this far from the unit's CG is not on it (a 2 m long truck engine: ~1 m)
MIN_MOUNTS = 3
LINE_TOLERANCE_MM = 1.0  # mounts closer than this to one line are "in a line"
FREE_MODE_HZ = 0.5  # a rigid-body mode on the mounts below this is "unrestrained"
DOF_NAMES = ("fore-aft", "lateral", "bounce", "roll", "pitch", "yaw")  # x, y, z, rx, ry, rz

MOUNT_FIELDS = (
    schema.Field("name", "string", "the mount's name (unique; `ridesim mount NAME`)"),
    schema.Field("model", "choice", "the mount model (see below)"),
    schema.Field("position_mm", "vector", "where it joins the body and the powertrain (design)", "mm", lo=-1e4,
                 hi=1e4),
    schema.Field("stiffness_n_per_mm", "vector", "static rates along the mount's x, y, z axes (a hydromount's: "
                 "its main rubber's)", "N/mm", lo=0.0, hi=1e5),
    schema.Field("axes_deg", "vector", "the mount frame: extrinsic x-y-z rotation from vehicle axes "
                 "(scipy Rotation.from_euler('xyz', ..., degrees=True))", "deg", lo=-360.0, hi=360.0,
                 default=(0.0, 0.0, 0.0)),
    schema.Field("damping_ns_per_m", "number", "viscous damping along each axis", "N s/m", lo=0.0, hi=1e5),
)
SECTION = schema.Section("powertrain", "Engine and gearbox as a rigid body on its mounts (part of [body]'s mass).", (
    schema.Field("mass_kg", "number", "powertrain mass", "kg", lo=1.0, hi=2000.0),
    schema.Field("cg_mm", "vector", "its CG", "mm", lo=-1e4, hi=1e4),
    schema.Field("inertia_kgm2", "inertia", "Ixx, Iyy, Izz about its CG, vehicle axes", "kg m^2", lo=0.0, hi=1e4,
                 strict_lo=True),
    schema.Field("inertia_products_kgm2", "vector", "Ixy, Ixz, Iyz (the tensor's entries)", "kg m^2", lo=-1e4,
                 hi=1e4, default=(0.0, 0.0, 0.0)),
    schema.Field("mounts", "any", "a list of [[powertrain.mounts]] tables (below)"),
))


@dataclass(frozen=True)
class Powertrain:
    mass_kg: float
    cg_mm: tuple[float, float, float]
    inertia_kgm2: tuple[float, float, float]
    inertia_products_kgm2: tuple[float, float, float]
    mounts: tuple[Mount, ...]

    @property
    def inertia(self) -> np.ndarray:
        """3 x 3 about the CG (kg m^2)."""
        (ixx, iyy, izz), (ixy, ixz, iyz) = self.inertia_kgm2, self.inertia_products_kgm2
        return np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])

    @property
    def mass_matrix(self) -> np.ndarray:
        """6 x 6 in (u, theta) about the CG."""
        m = np.zeros((6, 6))
        m[:3, :3] = self.mass_kg * np.eye(3)
        m[3:, 3:] = self.inertia
        return m

    def mount(self, name: str) -> Mount:
        return next(m for m in self.mounts if m.name == name)

    def to_dict(self) -> dict[str, Any]:
        return {"mass_kg": self.mass_kg, "cg_mm": list(self.cg_mm), "inertia_kgm2": list(self.inertia_kgm2),
                "inertia_products_kgm2": list(self.inertia_products_kgm2),
                "mounts": [m.to_dict() for m in self.mounts]}


def transform(pt: Powertrain, mount: Mount) -> np.ndarray:
    """T (3 x 6): the mount's deflections along its axes (m) per (u m, theta rad) at the CG."""
    r = (np.asarray(mount.position_mm) - np.asarray(pt.cg_mm)) * 1e-3
    a = mount.axes
    return np.hstack([a.T, np.cross(r, a.T)])


def stiffness(pt: Powertrain, models: Registry[MountModel]) -> np.ndarray:
    """The body-held 6 x 6 stiffness on the mounts' static rates (N/m, N m/rad)."""
    k = np.zeros((6, 6))
    for m in pt.mounts:
        t = transform(pt, m)
        rates = [models[m.model].static_rate(m, a) for a in range(3)]
        k += t.T @ np.diag(rates) @ t
    return k


def static_deflection(pt: Powertrain, models: Registry[MountModel], gravity) -> np.ndarray:
    """(u, theta) of the powertrain under ``gravity`` (m/s^2, body frame) with the body held."""
    f = np.concatenate([pt.mass_kg * np.asarray(gravity, float), np.zeros(3)])
    return np.linalg.solve(stiffness(pt, models), f)


def rigid_modes(m: np.ndarray, k: np.ndarray) -> tuple[np.ndarray, list[str]]:
    """Undamped modes of a 6-DOF (u, theta) body: Hz ascending and names, each mode the
    direction (DOF_NAMES) that holds most of its kinetic energy, no name twice (the best of the
    720 assignments). numpy only: reading a vehicle file does not import scipy (~0.4 s)."""
    lam, vec = generalized_eigh(k, m)
    share = np.abs(vec * (m @ vec)).T  # mode x DOF
    share /= share.sum(axis=1, keepdims=True)
    perms = np.array(list(itertools.permutations(range(len(DOF_NAMES)))))
    best = perms[np.argmax(share[np.arange(len(DOF_NAMES)), perms].sum(axis=1))]
    names = [DOF_NAMES[c] for c in best]
    return np.sqrt(np.clip(lam, 0.0, None)) / (2.0 * np.pi), names


def read(rd: schema.Reader, doc: Any, models: Registry[MountModel]) -> Powertrain | None:
    """The [powertrain] table (None: the car has none), checked."""
    if doc is None:
        return None
    values = SECTION.read(rd, doc, "powertrain")
    raw = values["mounts"]
    if not isinstance(raw, list) or not all(isinstance(t, dict) for t in raw):
        raise rd.fail("powertrain.mounts", raw, "a list of [[powertrain.mounts]] tables")
    mounts = tuple(_mount(rd, t, f"powertrain.mounts[{i}]", models) for i, t in enumerate(raw))
    pt = Powertrain(values["mass_kg"], values["cg_mm"], values["inertia_kgm2"], values["inertia_products_kgm2"],
                    mounts)
    _check(rd, pt, models)
    return pt


def _mount(rd: schema.Reader, d: Any, path: str, models: Registry[MountModel]) -> Mount:
    if not isinstance(d, dict) or "model" not in d:
        raise rd.fail(f"{path}.model", d.get("model") if isinstance(d, dict) else d,
                      "one of " + ", ".join(repr(n) for n in models.names()))
    model = models[rd.choice(d, "model", path, models.names())]
    values = schema.Section(path, "", MOUNT_FIELDS + model.section.fields).replace(
        "model", choices=models.names()).read(rd, d, path)
    common = {f.key: values[f.key] for f in MOUNT_FIELDS}
    own = {f.key: values[f.key] for f in model.section.fields}
    return Mount(**common, params=model.params(own, rd, path, common))


def _check(rd: schema.Reader, pt: Powertrain, models: Registry[MountModel]) -> None:
    """Enough mounts, not in a line, unique names, every rigid-body mode restrained, a real inertia."""
    e = np.linalg.eigvalsh(pt.inertia)
    if e[0] <= 0 or e[0] + e[1] < e[2] * (1 - 1e-9):
        raise rd.fail("powertrain.inertia_products_kgm2", list(pt.inertia_products_kgm2),
                      f"products that leave a rigid body's inertia (principal {', '.join(f'{x:.4g}' for x in e)} "
                      "kg m^2: each positive and at most the sum of the other two)")
    names = [m.name for m in pt.mounts]
    for i, n in enumerate(names):
        if not re.fullmatch(r"[A-Za-z0-9_]+", n):
            raise rd.fail(f"powertrain.mounts[{i}].name", n, "a name of letters, digits and _ (it names the mount's "
                          "MuJoCo elements and `ridesim mount NAME`)")
        if n in names[:i]:
            raise rd.fail(f"powertrain.mounts[{i}].name", n, "a name no other mount has")
    cg = np.asarray(pt.cg_mm, float)
    for i, m in enumerate(pt.mounts):
        if np.linalg.norm(np.asarray(m.position_mm, float) - cg) > MAX_MOUNT_REACH_MM:
            raise rd.fail(f"powertrain.mounts[{i}].position_mm", list(m.position_mm),
                          f"a mount within {MAX_MOUNT_REACH_MM:g} mm of the powertrain's cg_mm {list(pt.cg_mm)}")
    if len(pt.mounts) < MIN_MOUNTS:
        raise rd.fail("powertrain.mounts", f"{len(pt.mounts)} mount(s)", f"at least {MIN_MOUNTS} mounts (fewer "
                      "leave a rigid-body mode of the powertrain unrestrained)")
    p = np.array([m.position_mm for m in pt.mounts])
    sv = np.linalg.svd(p - p.mean(axis=0), compute_uv=False)
    if sv[1] < LINE_TOLERANCE_MM:
        raise rd.fail("powertrain.mounts", "position_mm of every mount on one line",
                      "mounts not all in a line (they leave the roll about that line unrestrained)")
    hz, names6 = rigid_modes(pt.mass_matrix, stiffness(pt, models))
    if hz[0] < FREE_MODE_HZ:
        raise rd.fail("powertrain.mounts", f"rates that give the {names6[0]} mode {hz[0]:.3g} Hz",
                      f"mount rates (stiffness_n_per_mm) that restrain every rigid-body mode of the powertrain "
                      f"(each above {FREE_MODE_HZ:g} Hz)")
