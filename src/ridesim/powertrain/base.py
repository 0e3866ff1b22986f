"""What every mount model shares: the mount's data, the model protocol and its MuJoCo parts.

A mount acts along its three axes (the columns of ``Mount.axes``: the mount frame in vehicle
axes), each axis an independent one-dimensional element between the powertrain and the body.
An element's deflection is a linear combination of joint coordinates (``terms``: joint name
-> coefficient, m per unit of that joint), written as a fixed tendon, so the same element
serves the car (powertrain joints less the body point's) and the mount rig (one slide).
Internal states (a Maxwell node, a hydromount's fluid column) are slide joints with their
inertia as joint armature only: they carry no mass of the car and feel no gravity.

At a run's time step h an internal state's elements are fit to the step (``fit_step``):
MuJoCo's step (implicitfast, Euler) takes a joint's damper c at the step's end velocity and
its springs at the start position, which to first order adds c h / 2 of inertia to the
state; on the built-in mounts that moved |K*| by up to 2 % at 0.8 ms (the hydromount, 12-14 Hz)
and put the paper test's z RMSI at 0.8 ms 1.08 % from a 4x finer step's, over the 1 % allowed
(docs/timestep.md; 0.81 % fit). Fit, the rig measures K* within 0.07 % at 0.8 ms.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import mujoco
import numpy as np

from ridesim import schema

AXES = "xyz"
INTERNAL_PREFIX = "mount_"  # every mount tendon's, internal state's body's and joint's name starts so
NODE_ARMATURE_KG = 1e-6  # a massless node's inertia (its damper is implicit in MuJoCo's step)
NODE_BODY_KG = 1e-9  # the body that carries an internal joint (MuJoCo needs a mass; its weight compensated)


@dataclass(frozen=True)
class Mount:
    """One mount: where it sits on the body (mm, vehicle frame), its static rates along its
    own axes (N/mm), the mount frame (extrinsic x-y-z degrees from vehicle axes), a viscous
    damping on each axis (N s/m), its model's name and that model's own parameters."""

    name: str
    position_mm: tuple[float, float, float]
    stiffness_n_per_mm: tuple[float, float, float]
    axes_deg: tuple[float, float, float]
    damping_ns_per_m: float
    model: str
    params: Any

    @property
    def axes(self) -> np.ndarray:
        """3 x 3, column a = the mount's axis a in vehicle axes: extrinsic rotations about x, y
        then z by ``axes_deg`` (scipy's ``Rotation.from_euler("xyz", axes_deg, degrees=True)``)."""
        return euler_xyz(self.axes_deg)

    def to_dict(self) -> dict[str, Any]:
        out = {"name": self.name, "model": self.model, "position_mm": list(self.position_mm),
               "stiffness_n_per_mm": list(self.stiffness_n_per_mm), "axes_deg": list(self.axes_deg),
               "damping_ns_per_m": self.damping_ns_per_m}
        out.update({k: list(v) if isinstance(v, tuple) else v for k, v in self.params.to_dict().items()})
        return out


def euler_xyz(deg) -> np.ndarray:
    """The matrix of extrinsic rotations about x, y, then z by ``deg`` (degrees): Rz Ry Rx."""
    a, b, c = np.radians(np.asarray(deg, float))
    rx = np.array([[1.0, 0.0, 0.0], [0.0, np.cos(a), -np.sin(a)], [0.0, np.sin(a), np.cos(a)]])
    ry = np.array([[np.cos(b), 0.0, np.sin(b)], [0.0, 1.0, 0.0], [-np.sin(b), 0.0, np.cos(b)]])
    rz = np.array([[np.cos(c), -np.sin(c), 0.0], [np.sin(c), np.cos(c), 0.0], [0.0, 0.0, 1.0]])
    return rz @ ry @ rx


class MountModel:
    """A mount model (one object in ``powertrain.MOUNTS``). Subclasses give ``name``, ``title``,
    ``section`` (their own keys) and the methods below; rates are N/m, frequencies Hz."""

    name: str
    title: str
    section: schema.Section

    def params(self, values: dict[str, Any], rd: schema.Reader, path: str, mount: dict[str, Any]) -> Any:
        """The model's typed parameters from its keys' values (``mount``: the common keys), checked."""
        raise NotImplementedError

    def stiffness(self, mount: Mount, axis: int, freq_hz) -> np.ndarray:
        """Closed-form complex dynamic stiffness K*(f) (N/m) along ``axis`` (0, 1, 2)."""
        raise NotImplementedError

    def static_rate(self, mount: Mount, axis: int) -> float:
        """K*(0) (N/m): what the mount carries a static load with."""
        return float(self.stiffness(mount, axis, np.zeros(1)).real[0])

    def add_axis(self, spec: mujoco.MjSpec, mount: Mount, axis: int, terms: dict[str, float],
                 static_m: float) -> None:
        """The MuJoCo elements along ``axis``: deflection = sum terms[j] q_j; ``static_m``: the
        deflection under the static load, so the element carries that load at q = 0."""
        raise NotImplementedError

    def settle_s(self, mount: Mount) -> float:
        """How long the slowest internal state takes to forget where it started (s)."""
        return 0.0

    def fit_step(self, model: mujoco.MjModel, mount: Mount, step_s: float, origin: str) -> dict[str, float]:
        """Fit the compiled ``model``'s internal states of ``mount`` to the time step ``step_s``
        (s), so that the step integrates them as their closed form: tendon rates are set in
        place; returns the armature (kg) to add per joint name (the caller re-derives the mass
        constants). ``origin``: the vehicle file, for an error."""
        return {}


def tag(mount: Mount, axis: int) -> str:
    return f"{INTERNAL_PREFIX}{mount.name}_{AXES[axis]}"


def spring(spec: mujoco.MjSpec, name: str, terms: dict[str, float], k: float, c: float = 0.0,
           static_m: float = 0.0) -> None:
    """Fixed tendon ``name`` = sum terms[j] q_j with stiffness k (N/m) and damping c (N s/m),
    pushing k x static_m at zero length (its share of the static load)."""
    t = spec.add_tendon(name=name)
    t.stiffness, t.damping = [k, 0.0, 0.0], [c, 0.0, 0.0]
    t.springlength = [-static_m, -static_m]
    for joint, coef in terms.items():
        if coef != 0.0:
            t.wrap_joint(joint, float(coef))


def internal(spec: mujoco.MjSpec, name: str, armature: float = NODE_ARMATURE_KG, damping: float = 0.0,
             stiffness: float = 0.0, static_m: float = 0.0) -> str:
    """An internal state: a slide ``name`` on a near-massless body of its own, with inertia
    ``armature`` (kg), damping to its own rest (N s/m, implicit in the step) and a spring to
    zero (N/m, pushing as at ``static_m``). Returns the joint's name. The body's weight is
    compensated (gravcomp): else a Maxwell spring would carry it at rest (1e-10 m at 1e-6 kg),
    and the rate a step fit gives it would move the state that the statics solved. The body hangs
    on the world, not on the car: a scalar state with no mass of its own needs no frame that
    moves, and off the car's tree its DOF leaves the mass matrix's sparsity alone (the built-in
    car's: 1057 -> 943 entries; its step ~1 % cheaper, paired in one process)."""
    b = spec.worldbody.add_body(name=name, gravcomp=1.0)
    b.explicitinertial = True
    b.mass, b.ipos, b.inertia = NODE_BODY_KG, [0.0, 0.0, 0.0], [NODE_BODY_KG * 1e-3] * 3
    j = b.add_joint(name=name, type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[0.0, 0.0, 1.0], armature=armature)
    j.damping = [damping, 0.0, 0.0]
    j.stiffness = [stiffness, 0.0, 0.0]
    j.springref = -static_m
    return name


def kelvin(freq_hz, k: float, c: float) -> np.ndarray:
    """K* of a spring k (N/m) beside a damper c (N s/m)."""
    return k + 2j * np.pi * np.asarray(freq_hz, float) * c
