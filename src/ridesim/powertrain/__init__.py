"""The powertrain on its mounts: engine and gearbox as one rigid body on rubber mounts and
hydromounts with frequency-dependent stiffness (``[powertrain]``, docs/powertrain.md).

``MOUNTS``: mount model name (a mount's ``model``) -> the object that owns its keys, its closed
form and its MuJoCo part. The vehicle reader calls :func:`read`, the builder :func:`build`.
"""
from __future__ import annotations

from typing import Any

import numpy as np

from ridesim import schema
from ridesim.errors import UserError
from ridesim.powertrain import assembly, layout
from ridesim.powertrain.base import Mount, MountModel
from ridesim.powertrain.assembly import owns
from ridesim.powertrain.layout import Powertrain
from ridesim.registry import Registry

__all__ = ["MOUNTS", "Mount", "MountModel", "Powertrain", "build", "fit_step", "modes", "owns", "read", "sweep"]

MAX_MODE_W_DT = 1.0  # the powertrain's fastest mode on its mounts against the run's step
#: Mount model name -> its model.
MOUNTS: Registry[MountModel] = Registry.of_modules("mount model", __name__, ("rubber", "hydro"), "MODEL")


def read(rd: schema.Reader, doc: Any) -> Powertrain | None:
    """The vehicle file's [powertrain] table (None where it has none)."""
    return layout.read(rd, doc, MOUNTS)


def build(b, ch) -> None:
    """Builder hook (``b``: the builder, as ctx: ``v``, ``spec``, ``with_suspension`` and
    ``body``, the body's part, whose ``host(key, pos)`` a mount is fixed to): the core ``ch`` gives up the powertrain (the body
    alone too, so its modes are the car's structure's); the full car gets it on its mounts."""
    pt = getattr(b.v, "powertrain", None)
    if pt is None:
        return
    assembly.take_out(ch, pt.mass_kg, np.asarray(pt.cg_mm) * 1e-3, pt.inertia, b.v.origin)
    if b.with_suspension:
        assembly.add(b.spec, ch, pt, MOUNTS, b.body.host)


def fit_step(model, pt: Powertrain, step_s: float, origin: str) -> np.ndarray:
    """The mounts' internal states on a compiled car fit to the run's time step ``step_s`` (s):
    the Maxwell rates in place; returns the armature to add per DOF (nv, kg: the fluid columns'
    less their step's inertia), for the caller to add with the mass constants re-derived. Mounts
    so stiff that the powertrain's fastest mode (static rates) has w h >= MAX_MODE_W_DT are refused
    (the step cannot follow it: 2.4 diverged)."""
    armature = assembly.fit_step(model, [(m, MOUNTS[m.model]) for m in pt.mounts], step_s, origin)
    hz, names = layout.rigid_modes(pt.mass_matrix, layout.stiffness(pt, MOUNTS))
    if 2.0 * np.pi * hz[-1] * step_s >= MAX_MODE_W_DT:
        raise UserError(f"{origin}: powertrain.mounts: stiffness_n_per_mm gives the powertrain's {names[-1]} mode "
                        f"{hz[-1]:.0f} Hz, more than the {step_s * 1e3:g} ms step follows (2 pi f h < "
                        f"{MAX_MODE_W_DT:g}); expected softer mounts or a finer --timestep")
    return armature


def modes(model) -> list[dict]:
    """The powertrain's six modes on its mounts, body held, from a compiled car: [{"hz", "name"}]."""
    return assembly.modes(model)


def sweep(mount: Mount, axis: int = 2, freq_hz=assembly.RIG_FREQUENCIES_HZ) -> dict[str, list[float]]:
    """A mount's dynamic stiffness (N/mm) and loss angle (deg) over ``freq_hz``, closed form and rig."""
    model = MOUNTS[mount.model]
    k = model.stiffness(mount, axis, np.asarray(freq_hz, float))
    r = assembly.rig(mount, model, axis, freq_hz)
    return {"frequency_hz": [float(f) for f in freq_hz],
            "dynamic_stiffness_n_per_mm": [float(x) for x in np.abs(k) * 1e-3],
            "loss_angle_deg": [float(x) for x in np.degrees(np.angle(k))],
            "rig_dynamic_stiffness_n_per_mm": [float(x) for x in np.abs(r) * 1e-3],
            "rig_loss_angle_deg": [float(x) for x in np.degrees(np.angle(r))]}
