"""The rigid-ring tyre in MjSpec: real DOFs and elements, no Python in the step loop.

Per wheel ``c`` (the rim is ``wheel_<c>``, spinning on its carrier):
- ``ring_<c>``: the belt's translation, slides ``ring_x_<c>`` / ``ring_z_<c>`` in the wheel
  plane with the rim-belt stiffness and damping (joint springs: Euler-implicit damping);
- ``belt_<c>``: the belt's spin (hinge ``belt_spin_<c>``, inertia BELT_IYY); the fixed
  tendon ``windup_<c>`` (belt minus rim angle) carries the rotational rim-belt spring;
- ``patch_<c>``: the contact patch's base, a near-massless spin DOF (``patch_spin_<c>``)
  tied to the belt by the contact stiffness K_x/sigma_c (fixed tendon ``relax_<c>``, as
  u = r_e x angle) and to the road by the slip damper K_x/V: actuator ``slip_<c>`` at the
  patch centre with gear (1, 0, 0, 0, -r_e, 0) in the world frame, whose velocity is the
  slip speed V_x - r_e Omega_y of the patch's bottom point and whose force acts there.
  Damper and spring in series are the first-order relaxation (time constant sigma_c / V).
  That damper on a near-massless DOF is stiff: the model uses the implicitfast integrator,
  which treats actuator damping implicitly. (Euler is implicit in joint damping only: an
  Euler patch would need an inertia of K_x r_e^2 dt / (2 V), 0.2 kg m^2 at 40 km/h; and
  splitting the damper into implicit joint damping on the patch plus an explicit rest still
  diverged where the damper's rotational part reaches a light DOF, the five-link carrier's
  rotation about the spin axis.)
- ``tyre_<c>``: the normal contact force, a push-only spring-damper (residual stiffness
  c_vr, VERTICAL_DAMPING) at the ring's centre ``contact_<c>``, measured and acting along the
  z axis of a mocap frame ``road_anchor_<c>`` (site transmission with refsite): the frame sits
  on the road's base plane below the wheel and turns with the effective slope, so its z axis
  is the effective plane's normal (rollout's mocap inputs: position and quaternion). The
  actuator's length is the ring centre's distance along that normal, its force's line passes
  through the ring's centre, as a round belt's does (no moment on the wheel or carrier), and
  ``ctrl`` adds the effective height along the normal (``normal_height``) and the part of its
  rate the actuator's velocity does not see (``normal_control``).
  F_n = c_vr (ctrl + r0 - length) - k length_dot, >= 0 (c_vr and k at the corner's static load).
- ``contact_cable_<c>`` (a nonlinear vertical characteristic only): the rest of the residual
  force's cubic a p + b p^2 + c p^3 (RingTyre.contact_polynomial; the actuator then has a/2):
  a pull-only spatial tendon (a MuJoCo cable, polynomial stiffness [a/2, b, c]) from the ring's
  centre up to the mocap site ``road_top_<c>``, TOP_M above the road anchor along its normal
  and raised with the effective height, so its stretch is the penetration p and it goes slack
  off the road. Its tension pulls the ring along the normal (within TOP_M / mm of it). (No large offsets in the model: the
  MJCF's 6-digit numbers keep the static load to a newton.)
"""
from __future__ import annotations

import mujoco
import numpy as np

from ridesim.tyres.base import tilted
from ridesim.tyres.ring_parameters import RingTyre

PATCH_IYY = 1e-3  # kg m^2: near-massless contact patch base (0.2 % of a belt)
TOP_M = 20.0  # m: the contact cable's upper end above the road (a 1 mm offset tilts it by 5e-5 rad)
SMALL_INERTIA = 1e-5  # kg m^2 of bodies that only translate


def plane_axes(a: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Longitudinal and vertical unit axes of the wheel plane (spin axis a, carrier frame)."""
    ex = np.array([1.0, 0.0, 0.0]) - a[0] * a
    ex /= np.linalg.norm(ex)
    ez = np.array([0.0, 0.0, 1.0]) - a[2] * a - ex[2] * ex
    return ex, ez / np.linalg.norm(ez)


def slip_damping(ring: RingTyre, fz: float, speed_mps: float) -> float:
    """Slip damper K_x / V (N s/m) at static load fz (N) and speed (m/s)."""
    return ring.slip_stiffness(fz) / max(speed_mps, 0.1)


def add(spec: mujoco.MjSpec, carrier, wheel_joint: str, c: str, ring: RingTyre, fz: float, a: np.ndarray,
        anchor_world: np.ndarray, speed_mps: float) -> None:
    """Add corner c's ring, belt, patch, springs, slip and normal actuators to ``spec``.

    ``carrier``: the body the rim spins on (origin = wheel centre); ``a``: spin axis in the
    carrier frame; ``fz``: static load (N) for K_x, sigma_c, r_e; ``anchor_world``: the
    world position of the contact point at design (the anchor starts there, on the flat
    road z = 0, level).
    """
    ex, ez = plane_axes(a)
    r_e = ring.rolling_radius(fz)
    rb = carrier.add_body(name=f"ring_{c}")
    for name, axis in (("x", ex), ("z", ez)):
        j = rb.add_joint(name=f"ring_{name}_{c}", type=mujoco.mjtJoint.mjJNT_SLIDE, axis=axis)
        j.stiffness, j.damping = [ring.c_belt, 0.0, 0.0], [ring.k_belt, 0.0, 0.0]
    rb.explicitinertial = True
    rb.mass, rb.ipos, rb.inertia = ring.belt_mass, [0.0, 0.0, 0.0], [SMALL_INERTIA] * 3
    rb.add_site(name=f"contact_{c}", pos=[0.0, 0.0, 0.0], size=[0.01] * 3, rgba=[0.9, 0.2, 0.2, 1])  # ring centre
    belt = rb.add_body(name=f"belt_{c}")
    belt.add_joint(name=f"belt_spin_{c}", type=mujoco.mjtJoint.mjJNT_HINGE, axis=a)
    belt.explicitinertial = True
    belt.mass, belt.ipos, belt.inertia = 1e-3, [0.0, 0.0, 0.0], list(ring.belt_inertia)
    patch = rb.add_body(name=f"patch_{c}")
    patch.add_joint(name=f"patch_spin_{c}", type=mujoco.mjtJoint.mjJNT_HINGE, axis=a)
    patch.explicitinertial = True
    patch.mass, patch.ipos, patch.inertia = 1e-3, [0.0, 0.0, 0.0], [0.5 * PATCH_IYY, PATCH_IYY, 0.5 * PATCH_IYY]
    patch.add_site(name=f"patch_centre_{c}", size=[0.005] * 3)

    windup = spec.add_tendon(name=f"windup_{c}")
    windup.wrap_joint(f"belt_spin_{c}", 1.0)
    windup.wrap_joint(wheel_joint, -1.0)
    windup.stiffness, windup.damping, windup.springlength = [ring.c_windup, 0, 0], [ring.k_windup, 0, 0], [0.0, 0.0]
    relax = spec.add_tendon(name=f"relax_{c}")
    relax.wrap_joint(f"patch_spin_{c}", 1.0)
    relax.wrap_joint(f"belt_spin_{c}", -1.0)
    k_patch = ring.slip_stiffness(fz) / ring.relaxation_length(fz)
    relax.stiffness, relax.springlength = [k_patch * r_e**2, 0.0, 0.0], [0.0, 0.0]

    slip = spec.add_actuator(name=f"slip_{c}", trntype=mujoco.mjtTrn.mjTRN_SITE, target=f"patch_centre_{c}",
                             refsite="road_origin", gear=[1.0, 0.0, 0.0, 0.0, -r_e, 0.0])
    slip.gaintype, slip.biastype = mujoco.mjtGain.mjGAIN_FIXED, mujoco.mjtBias.mjBIAS_AFFINE
    slip.gainprm[0] = 0.0  # no control: force = -c_d x slip speed
    slip.biasprm[:3] = [0.0, 0.0, -slip_damping(ring, fz, speed_mps)]

    anchor = spec.worldbody.add_body(name=f"road_anchor_{c}", mocap=True, pos=[anchor_world[0], anchor_world[1], 0.0])
    anchor.add_site(name=f"road_anchor_{c}", size=[0.01] * 3, group=5)
    act = spec.add_actuator(name=f"tyre_{c}", trntype=mujoco.mjtTrn.mjTRN_SITE, target=f"contact_{c}",
                            refsite=f"road_anchor_{c}", gear=[0.0, 0.0, 1.0, 0.0, 0.0, 0.0])
    act.gaintype, act.biastype = mujoco.mjtGain.mjGAIN_FIXED, mujoco.mjtBias.mjBIAS_AFFINE
    c_vr = ring.c_residual(fz) if ring.is_linear else 0.5 * ring.contact_polynomial[0]
    act.gainprm[0] = c_vr
    act.biasprm[:3] = [c_vr * ring.r0, -c_vr, -ring.k_z(fz)]
    act.forcelimited = True
    act.forcerange = [0.0, 1e6]
    if not ring.is_linear:
        top = spec.worldbody.add_body(name=f"road_top_{c}", mocap=True, pos=[anchor_world[0], anchor_world[1], TOP_M])
        top.add_site(name=f"road_top_{c}", size=[0.01] * 3, group=5)
        cable = spec.add_tendon(name=f"contact_cable_{c}")
        cable.wrap_site(f"contact_{c}")
        cable.wrap_site(f"road_top_{c}")
        _, b, c3 = ring.contact_polynomial
        cable.stiffness, cable.springlength = [c_vr, b, c3], [0.0, TOP_M - ring.r0]


def add_sensors(spec: mujoco.MjSpec, c: str) -> None:
    """What ``forces`` reads: the normal force, the slip force and the normal's direction, and
    the contact cable's length where there is one."""
    if any(t.name == f"contact_cable_{c}" for t in spec.tendons):
        spec.add_sensor(name=f"contact_cable_{c}", type=mujoco.mjtSensor.mjSENS_TENDONPOS,
                        objtype=mujoco.mjtObj.mjOBJ_TENDON, objname=f"contact_cable_{c}")
    for name, kind, obj, target in ((f"tyre_load_{c}", mujoco.mjtSensor.mjSENS_ACTUATORFRC,
                                     mujoco.mjtObj.mjOBJ_ACTUATOR, f"tyre_{c}"),
                                    (f"slip_force_{c}", mujoco.mjtSensor.mjSENS_ACTUATORFRC,
                                     mujoco.mjtObj.mjOBJ_ACTUATOR, f"slip_{c}"),
                                    (f"road_normal_{c}", mujoco.mjtSensor.mjSENS_FRAMEZAXIS,
                                     mujoco.mjtObj.mjOBJ_SITE, f"road_anchor_{c}")):
        spec.add_sensor(name=name, type=kind, objtype=obj, objname=target)


def forces(model: mujoco.MjModel, sd: np.ndarray, c: str) -> tuple[np.ndarray, np.ndarray]:
    """Vertical and longitudinal (positive forward) road force on corner c's tyre (N) at each
    row of sensordata ``sd``, as MuJoCo applied them: the normal force along the anchor frame's
    actual z axis, plus the slip force along X."""
    def col(name, n):
        a = model.sensor(name).adr[0]
        return sd[:, a:a + n]
    normal = col(f"tyre_load_{c}", 1)[:, 0] + cable_tension(model, sd, c)
    u = col(f"road_normal_{c}", 3)
    fz = normal * u[:, 2]
    fx = -(col(f"slip_force_{c}", 1)[:, 0] + normal * u[:, 0])  # the road's push along +X is rearward
    return fz, fx


def cable_tension(model: mujoco.MjModel, sd: np.ndarray, c: str) -> np.ndarray:
    """The contact cable's tension (N) at each row of sensordata (zero without a cable)."""
    if mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_TENDON, f"contact_cable_{c}") < 0:
        return np.zeros(sd.shape[0])
    t = model.tendon(f"contact_cable_{c}")
    x = np.maximum(sd[:, model.sensor(f"contact_cable_{c}").adr[0]] - model.tendon_lengthspring[t.id, 1], 0.0)
    b, c3 = model.tendon_stiffnesspoly[t.id]
    return np.maximum(model.tendon_stiffness[t.id] * x + b * x**2 + c3 * x**3, 0.0)


def set_anchors(model: mujoco.MjModel, control: np.ndarray, c: str, x0: np.ndarray, distance: np.ndarray,
                height: np.ndarray, slope: np.ndarray) -> None:
    """Fill corner c's mocap columns of a run's inputs ``control`` (ctrl, then mocap positions and
    quaternions): the road anchor (``anchor_path``) and, with a contact cable, its upper end TOP_M
    plus the effective height (along the normal, ``normal_height``) above it along the normal."""
    nu, nm = model.nu, model.nmocap
    pos, quat = anchor_path(x0, distance, slope)
    names = [(f"road_anchor_{c}", pos)]
    if mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, f"road_top_{c}") >= 0:
        r0 = free_radius(model, c)
        normal = np.column_stack([slope, np.zeros_like(slope), np.ones_like(slope)]) / np.sqrt(1 + slope**2)[:, None]
        names.append((f"road_top_{c}", pos + (TOP_M + normal_height(height, slope, r0))[:, None] * normal))
    for name, p in names:
        k = int(model.body(name).mocapid[0])
        control[:, nu + 3 * k:nu + 3 * k + 3], control[:, nu + 3 * nm + 4 * k:nu + 3 * nm + 4 * k + 4] = p, quat


def anchor_path(x0: np.ndarray, distance: np.ndarray, slope: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Mocap anchor poses of one wheel over a run: positions (N, 3) and quaternions (N, 4).

    ``x0``: the anchor's world position at rest (the wheel's contact point on the base plane
    z = 0); ``distance``: how far the wheel has travelled forward (-X, m) at each step;
    ``slope``: the effective forward slope (-) there. The frame is turned about Y by
    beta = atan(s), so its z axis is the effective plane's upward normal (s, 0, 1)/sqrt(1+s^2)
    in world axes (X rearward): a rising road tilts the force rearward, retarding.
    """
    pos = np.empty((distance.size, 3))
    pos[:, 0] = x0[0] - distance
    pos[:, 1] = x0[1]
    pos[:, 2] = 0.0
    return pos, tilted(np.arctan(slope))


def normal_height(height: np.ndarray, slope: np.ndarray, r0: float) -> np.ndarray:
    """The normal actuator's control (m): the effective height along the plane's normal, less
    r0 (1 - cos beta), so the penetration is that of the ring's lowest point measured along the
    normal, cos(beta) (r0 - (z_centre - w)), the one the cams' effective height goes with,
    while the force's line passes through the ring's centre (no moment on the wheel)."""
    nz = 1.0 / np.sqrt(1.0 + slope**2)
    return height * nz - r0 * (1.0 - nz)


def normal_control(height: np.ndarray, rate: np.ndarray, slope: np.ndarray, speed_mps: float, r0: float,
                   k_over_c: float) -> np.ndarray:
    """The normal actuator's control (m): ``normal_height`` plus the part of the penetration
    rate MuJoCo's damper cannot see, (k/c) cos(beta) (dw/dt - V s).

    The damper acts on the actuator's velocity, the ring centre's velocity along the normal;
    the anchor frame's motion is an input, not a DOF, so the velocity reads the effective plane
    as fixed in space: a road rate V s (forward speed V, effective slope s). The penetration's
    true rate has the effective height's rate dw/dt instead (both times cos(beta)). Over a short
    obstacle the tandem cams' slope is not the height's gradient (the 10 mm bar: |dw/dt - V s|
    up to 1.5 m/s at 40 km/h, ~200 N of damping force), so the difference goes in as control,
    as the radial tyre's rate term does."""
    nz = 1.0 / np.sqrt(1.0 + slope**2)
    return normal_height(height, slope, r0) + k_over_c * nz * (rate - speed_mps * slope)


def free_radius(model: mujoco.MjModel, c: str) -> float:
    """r_n (m) of corner c's ring, from its normal actuator (bias c_vr r_n): r0 for a linear tyre."""
    i = model.actuator(f"tyre_{c}").id
    return float(model.actuator_biasprm[i, 0] / model.actuator_gainprm[i, 0])
