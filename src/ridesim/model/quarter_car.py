"""Quarter car: one corner of the generated vehicle under a sprung mass on a vertical slide.

For validating the corner's dynamics against the linear two-degree-of-freedom model. The
corner (links, joints, equalities, spring, damper, wheel, tyre actuator ``tyre_<c>``) is
built by the same builder code as the full car (``builder._Builder``); only the body is
replaced: a rigid ``chassis`` on the vertical slide ``heave`` (no pitch, so the body frame
is the hardpoint frame and the design contact point touches the road plane z = 0), with
the corner's body-side mount a rigid child body of it. Solver settings are those of the full car.
"""
from __future__ import annotations

from dataclasses import dataclass

import mujoco

from ridesim import bodies, tyres
from ridesim.model import builder, statics
from ridesim.vehicle.reader import Vehicle, si

MOUNT_MASS_KG = 0.1  # welded to the chassis (part of the sprung mass)


@dataclass(frozen=True)
class QuarterCarInfo:
    corner: str
    axle: str
    sprung_kg: float  # chassis + mount: everything on the heave slide except the corner's parts
    preload_n: float  # spring preload at design
    chassis_z_m: float  # chassis origin height at design (contact point on z = 0)


def corner_sprung_kg(vehicle: Vehicle, corner: str) -> float:
    """The body mass a corner carries statically (its static load less its unsprung mass)."""
    axle = dict((c, a) for c, a, _ in builder.CORNERS)[corner]
    return statics.corner_loads(vehicle)[corner] / builder.GRAVITY - statics.unsprung_kg(vehicle, axle)


def build_quarter_car(vehicle: Vehicle, corner: str = "fr", sprung_kg: float | None = None,
                      preload_n: float | None = None):
    """Spec and info of the quarter car for ``corner`` (fl, fr, rl, rr).

    ``sprung_kg`` defaults to the corner's share of the body; ``preload_n`` to the sprung
    weight over the design motion ratio (the wheel then sits near zero stroke), or for a
    spring force table to the table's force at the installed length. The tyre is the radial
    spring of the envelope model, whatever the vehicle's (the 2-DOF model has no belt; the
    rigid ring is checked on its own rig, tyre_rig.py).
    """
    vehicle = vehicle.with_tyre_model(tyres.SPRING.name)
    corners = {c: (a, sign) for c, a, sign in builder.CORNERS}
    if corner not in corners:
        raise ValueError(f"corner: found {corner!r}, expected one of {', '.join(corners)}")
    axle_name, sign = corners[corner]
    axle = vehicle.axle(axle_name)
    if sprung_kg is None:
        sprung_kg = corner_sprung_kg(vehicle, corner)
    if preload_n is None and axle.spring.table is not None:
        preload_n = axle.spring.preload_n  # a force table fixes its own preload
    if preload_n is None:
        mr = statics.design_motion_ratio(axle)
        preload_n = sprung_kg * builder.GRAVITY / mr
    b = builder._Builder(vehicle, with_suspension=False, preloads=builder.Preloads({corner: float(preload_n)}))
    ref = builder.build_body_only(vehicle)[0]  # the full car's solver settings
    s = b.spec
    s.modelname = f"{ref.modelname}_quarter_{corner}"
    s.compiler.degree = False
    s.compiler.inertiafromgeom = mujoco.mjtInertiaFromGeom.mjINERTIAFROMGEOM_FALSE
    s.meshdir = "assets"
    for name in ("timestep", "integrator", "solver", "iterations", "tolerance", "gravity"):
        setattr(s.option, name, getattr(ref.option, name))
    b._road()
    # chassis: no pitch; the corner's design contact point on z = 0
    z0 = -float(si(axle.design_contact_mm)[2])
    ch = s.worldbody.add_body(name="chassis", pos=[0.0, 0.0, z0])
    ch.add_joint(name="heave", type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[0, 0, 1])
    ch.explicitinertial = True
    body_kg = sprung_kg - MOUNT_MASS_KG
    if body_kg <= 0:
        raise ValueError(f"sprung_kg: found {sprung_kg!r}, expected more than {MOUNT_MASS_KG} kg")
    ch.mass, ch.ipos, ch.inertia = body_kg, [0.0, 0.0, 0.0], [1.0, 1.0, 1.0]
    side = "left" if sign < 0 else "right"
    pos_mm = bodies.of(vehicle).mount_mm(vehicle, axle_name, side)  # where the car's corner hangs from its body
    mount = ch.add_body(name=f"lump_{axle_name}_{side}_mount", pos=si(pos_mm))
    b.mount_origins_mm[mount.name] = pos_mm
    mount.explicitinertial = True
    mount.mass, mount.ipos, mount.inertia = MOUNT_MASS_KG, [0.0, 0.0, 0.0], [1e-4, 1e-4, 1e-4]
    b.corner(mount, corner, axle, sign)
    s.add_sensor(name="heave", type=mujoco.mjtSensor.mjSENS_JOINTPOS, objtype=mujoco.mjtObj.mjOBJ_JOINT,
                 objname="heave")
    s.add_sensor(name=f"wheel_pos_{corner}", type=mujoco.mjtSensor.mjSENS_FRAMEPOS,
                 objtype=mujoco.mjtObj.mjOBJ_SITE, objname=f"wheel_centre_{corner}",
                 reftype=mujoco.mjtObj.mjOBJ_XBODY, refname="chassis")
    s.add_sensor(name=f"tyre_load_{corner}", type=mujoco.mjtSensor.mjSENS_ACTUATORFRC,
                 objtype=mujoco.mjtObj.mjOBJ_ACTUATOR, objname=f"tyre_{corner}")
    s.assets = dict(b.assets)
    return s, QuarterCarInfo(corner, axle_name, float(sprung_kg), float(preload_n), z0)
