"""MuJoCo realisation of the force elements (curves, stops, bushings; see force_elements.py).

Everything stays inside MuJoCo's own step, so runs go through ``mujoco.rollout`` with no
Python callback:
- A curve on the spring/damper line is split (``force_elements.decompose``) into a linear
  part, kept where the linear spring and damper already are (the strut slide's or the
  spring tendon's stiffness and damping: the Euler integrator treats that damping
  implicitly, and a linear table gives exactly today's model), plus one ramp per change of
  slope. Each ramp is an actuator on the same joint or tendon with no gain and an affine
  bias ``c (l - knot)`` in the length l (or its velocity), clamped by its force range to
  one sign: that is ``c max(0, l - knot)`` exactly. Stops are ramps only (no force until
  the clearance is used up).
- A bushing on a body-side joint is compliance as extra DOFs with joint stiffness and
  damping: three slides along the vehicle axes in front of the lower arm's hinge or the
  strut's top-mount ball, and one hinge for the arm's conical stiffness (about the axis
  normal to the bush axis and the arm: the rotation that moves the ball joint). A ball-jointed link (tie rod, five-link links) carries only axial force, so
  its bushing is the link made elastic: its tendon gets the stiffness along the link
  (1 / u^T K^-1 u) instead of the length equality.
Names: actuators ``spring_knee_<c>_<i>``, ``damper_knee_<c>_<i>``, ``bump_stop_<c>_<i>``,
``rebound_stop_<c>_<i>``; joints ``<joint>_bush_{x,y,z}_<c>``, ``<joint>_bush_cone_<c>``.
"""
from __future__ import annotations

import math

import mujoco
import numpy as np

from ridesim.vehicle import force_elements as fe
from ridesim.vehicle.reader import MM, Axle

FORCE_LIMIT_N = 1e10  # the clamp's open side
NO_GAIN = 1e-12  # N per unit ctrl (the control of these actuators is always 0)


def _ramp_actuator(spec, name: str, trn: tuple, ramp: fe.Ramp, velocity: bool) -> None:
    """f = ramp.c * max(0, direction * (x - knot)), x = the actuator's length or velocity."""
    kind, target, gear = trn
    act = spec.add_actuator(name=name, trntype=kind, target=target, gear=[gear, 0, 0, 0, 0, 0])
    act.gaintype, act.biastype = mujoco.mjtGain.mjGAIN_FIXED, mujoco.mjtBias.mjBIAS_AFFINE
    # ctrl stays 0, so the gain does nothing; a zero gain would make MuJoCo read a
    # positive velocity coefficient as a position actuator's damping ratio (and zero it)
    act.gainprm[0] = NO_GAIN
    slope = ramp.c * ramp.direction
    act.biasprm[:3] = [-slope * ramp.knot, 0.0 if velocity else slope, slope if velocity else 0.0]
    act.forcelimited = True
    act.forcerange = [0.0, FORCE_LIMIT_N] if ramp.c > 0 else [-FORCE_LIMIT_N, 0.0]


def line_elements(spec, c: str, axle: Axle, trn: tuple, length_offset_m: float) -> None:
    """Spring-table knees, damper-table knees and stops on the spring/damper line.

    ``trn`` = (transmission type, joint or tendon name, gear) whose actuator length is
    l = L - ``length_offset_m`` (L the spring length, m) and grows as the spring extends.
    """
    sp = axle.spring
    if sp.table is not None:
        installed = float(np.linalg.norm(np.subtract(*(axle.hardpoints[p] for p in axle.template.spring_points))))
        _, _, ramps = fe.decompose(sp.table, installed)
        _length_ramps(spec, f"spring_knee_{c}", trn, ramps, length_offset_m)
    if axle.damper is not None:
        _, _, ramps = fe.decompose(axle.damper, fe.damper_reference(axle.damper))
        for i, r in enumerate(ramps):  # the damper resists: force on l = -F(dl/dt)
            _ramp_actuator(spec, f"damper_knee_{c}_{i}", trn, fe.Ramp(r.knot, -r.c, r.direction), velocity=True)
    contact = fe.stop_lengths_mm(axle)
    for name in ("bump_stop", "rebound_stop"):
        stop = getattr(axle, name)
        if stop is not None:
            ramps = fe.stop_ramps(stop, contact[name], bump=name == "bump_stop")
            _length_ramps(spec, f"{name}_{c}", trn, ramps, length_offset_m)


def _length_ramps(spec, prefix: str, trn: tuple, ramps: list[fe.Ramp], offset_m: float) -> None:
    """Ramps given in spring length (mm, N/mm), as actuators in l (m, N/m)."""
    for i, r in enumerate(ramps):
        _ramp_actuator(spec, f"{prefix}_{i}", trn, fe.Ramp(r.knot * MM - offset_m, r.c / MM, r.direction),
                       velocity=False)


def bushing_slides(body, joint: str, c: str, bushing: fe.Bushing) -> None:
    """Three elastic slides along the vehicle axes (add before the joint's own rotation)."""
    for k, ax in enumerate(np.eye(3)):
        j = body.add_joint(name=f"{joint}_bush_{'xyz'[k]}_{c}", type=mujoco.mjtJoint.mjJNT_SLIDE, axis=ax)
        j.stiffness = [bushing.translational_n_per_mm[k] / MM, 0.0, 0.0]
        j.damping = [bushing.translational_damping_ns_per_m[k], 0.0, 0.0]


def bushing_cone(body, joint: str, c: str, bushing: fe.Bushing, bush_axis: np.ndarray, arm: np.ndarray) -> None:
    """The elastic conical rotation of an arm's pivot that moves its ball joint: about the
    axis normal to both the bush axis and the arm (pivot -> ball). The other conical
    rotation, about the arm's own line, moves no hardpoint and stays rigid. None: rigid."""
    if bushing.rotational_nm_per_deg is None:
        return
    axis = np.cross(bush_axis, arm)
    axis /= np.linalg.norm(axis)
    per_rad = 180.0 / math.pi
    j = body.add_joint(name=f"{joint}_bush_cone_{c}", type=mujoco.mjtJoint.mjJNT_HINGE, axis=axis)
    j.stiffness = [bushing.rotational_nm_per_deg * per_rad, 0.0, 0.0]
    j.damping = [bushing.rotational_damping_nms_per_deg * per_rad, 0.0, 0.0]


def elastic_links(model: mujoco.MjModel) -> np.ndarray:
    """Mask of the model's tendons that are elastic links (spatial, sprung, not a spring)."""
    spatial = np.array([model.wrap_type[model.tendon_adr[i]] == mujoco.mjtWrap.mjWRAP_SITE
                        for i in range(model.ntendon)], dtype=bool)
    names = [model.tendon(i).name for i in range(model.ntendon)]
    return spatial & (model.tendon_stiffness > 0) & ~np.array([n.startswith("spring_") for n in names], bool)


def elastic_link(tendon, bushing: fe.Bushing, inner_m: np.ndarray, outer_m: np.ndarray) -> None:
    """A ball-jointed link on a bushing: the tendon's stiffness and damping along the link."""
    d = outer_m - inner_m
    length = float(np.linalg.norm(d))
    k, damp = bushing.along(d / length)
    tendon.stiffness = [k, 0.0, 0.0]
    tendon.damping = [damp, 0.0, 0.0]
    tendon.springlength = [length, length]


def stiffness_matrix(model: mujoco.MjModel, qpos: np.ndarray) -> np.ndarray:
    """Stiffness (nv x nv) of the passive and actuator forces at ``qpos``, constraints left
    out: central differences of MuJoCo's own generalised forces."""
    q0, h = np.array(qpos, dtype=float), 1e-6
    stiff = np.zeros((model.nv, model.nv))
    d = mujoco.MjData(model)
    for i in range(model.nv):
        for s in (1.0, -1.0):
            dq = np.zeros(model.nv)
            dq[i] = s * h
            d.qpos[:] = q0
            mujoco.mj_integratePos(model, d.qpos, dq, 1)
            mujoco.mj_fwdPosition(model, d)
            mujoco.mj_fwdVelocity(model, d)
            mujoco.mj_fwdActuation(model, d)
            stiff[:, i] -= s * (d.qfrc_passive + d.qfrc_actuator) / (2 * h)
    return stiff


def patch_dofs(model: mujoco.MjModel) -> np.ndarray:
    """Mask of the rigid rings' contact-patch DOFs (``patch_spin_<c>``), which a mode analysis
    condenses out statically: the near-massless patch spin on the contact spring is a ~1.9 kHz
    undamped mode, but that spring is in series with the slip damper that implicitfast
    integrates implicitly, so the mode is overdamped and stable at any step."""
    return np.array([model.joint(model.dof_jntid[i]).name.startswith("patch_spin_") for i in range(model.nv)],
                    dtype=bool)
