"""The powertrain's MuJoCo parts: in the car (the builder's hook), on a mount rig, and its modes.

In the car, body ``powertrain`` hangs under the ``chassis`` core at its CG on slides
``powertrain_x|y|z`` and hinges ``powertrain_rx|ry|rz`` (body axes), and the core gives up
its mass and inertia. Each mount axis is a fixed tendon over those joints less the joints
of the body point it is fixed to (the lump or FE node body nearest to ``position_mm``
that moves on slides, else the core), each preloaded with its share of the static load so
that the design position is at rest.
"""
from __future__ import annotations

import mujoco
import numpy as np

from ridesim.errors import UserError
from ridesim.powertrain.base import INTERNAL_PREFIX, Mount, MountModel
from ridesim.powertrain.layout import Powertrain, rigid_modes, static_deflection, transform
from ridesim.registry import Registry

BODY = "powertrain"  # its rigid body, under the core
JOINTS = ("powertrain_x", "powertrain_y", "powertrain_z", "powertrain_rx", "powertrain_ry", "powertrain_rz")
RIG_AMPLITUDE_M = 1e-4  # each sine of the rig's drive
RIG_STEPS_PER_CYCLE = 200  # at the highest frequency
RIG_BASE_HZ = 0.5  # every rig frequency is a multiple of this (one period holds whole cycles of all)
RIG_FREQUENCIES_HZ = (0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0, 13.0, 14.0, 15.0,
                      16.0, 18.0, 20.0, 25.0, 30.0, 35.0, 40.0, 45.0, 50.0)
RIG_MAX_SETTLE_S = 20.0
FD_STEP = 1e-6  # m or rad: the central difference of the mounts' forces


def owns(body_name: str) -> bool:
    """Whether a car's body of this name is the powertrain's: its rigid body or a mount's internal state."""
    return body_name == BODY or body_name.startswith(INTERNAL_PREFIX)


def _inertia6(m: np.ndarray) -> list[float]:
    return [m[0, 0], m[1, 1], m[2, 2], m[0, 1], m[0, 2], m[1, 2]]


def take_out(ch, mass: float, cg_m, inertia: np.ndarray, origin: str) -> None:
    """The core ``ch`` (an MjsBody with explicit inertial) less a rigid body of ``mass`` (kg) at
    ``cg_m`` (core frame) with ``inertia`` about it (kg m^2): the powertrain."""
    m0, c0 = float(ch.mass), np.array(ch.ipos, float)
    f = np.array(ch.fullinertia, float)
    i0 = np.array([[f[0], f[3], f[4]], [f[3], f[1], f[5]], [f[4], f[5], f[2]]])
    cp = np.asarray(cg_m, float)
    m1 = m0 - mass
    if m1 <= 0.1 * m0:
        raise UserError(f"{origin}: powertrain.mass_kg: found {mass:g} kg, expected less than {0.9 * m0:.0f} kg (what "
                        "the body's core holds once its lumps are placed; the powertrain is part of body.mass_kg)")
    c1 = (m0 * c0 - mass * cp) / m1

    def shift(d):
        return d @ d * np.eye(3) - np.outer(d, d)

    i1 = i0 + m0 * shift(c0 - c1) - inertia - mass * shift(cp - c1)
    i1 = 0.5 * (i1 + i1.T)
    e = np.linalg.eigvalsh(i1)
    if e[0] <= 1e-6 * e[2] or e[0] + e[1] < e[2]:
        raise UserError(f"{origin}: powertrain.inertia_kgm2: expected less than the body's core holds about the "
                        "powertrain's CG (the powertrain is part of body.inertia_kgm2)")
    ch.mass, ch.ipos, ch.fullinertia = m1, c1, _inertia6(i1)


def add(spec: mujoco.MjSpec, ch, pt: Powertrain, models: Registry[MountModel], host) -> None:
    """Body ``powertrain`` under the core ``ch`` and every mount; ``host(key, pos_m)``: the body
    under the core (at its design position) that the mount's body point is fixed to."""
    cg = np.asarray(pt.cg_mm, float) * 1e-3
    body = ch.add_body(name=BODY, pos=cg)
    body.explicitinertial = True
    body.mass, body.ipos, body.fullinertia = pt.mass_kg, [0.0, 0.0, 0.0], _inertia6(pt.inertia)
    for k, name in enumerate(JOINTS):
        kind = mujoco.mjtJoint.mjJNT_SLIDE if k < 3 else mujoco.mjtJoint.mjJNT_HINGE
        body.add_joint(name=name, type=kind, axis=np.eye(3)[k % 3])
    half = np.sqrt(np.clip(1.5 / pt.mass_kg * (np.trace(pt.inertia) - 2 * np.diag(pt.inertia)), 1e-4, None))
    body.add_geom(name="powertrain_shape", type=mujoco.mjtGeom.mjGEOM_BOX, size=half, rgba=[0.35, 0.37, 0.4, 1],
                  contype=0, conaffinity=0, group=1)  # the box of its inertia, drawn only
    rot = np.zeros(9)
    mujoco.mju_quat2Mat(rot, np.asarray(ch.quat, float))
    gravity = rot.reshape(3, 3).T @ np.asarray(spec.option.gravity, float)
    u_static = static_deflection(pt, models, gravity)
    for mount in pt.mounts:
        p = np.asarray(mount.position_mm, float) * 1e-3
        body.add_site(name=f"mount_{mount.name}", pos=p - cg, size=[0.015] * 3, rgba=[0.9, 0.4, 0.1, 1])
        moves = host_motion(host(f"powertrain.{mount.name}", p), p)
        t = transform(pt, mount)
        static = t @ u_static
        for a in range(3):
            axis = mount.axes[:, a]
            terms = dict(zip(JOINTS, t[a]))
            for name, d in moves:
                terms[name] = terms.get(name, 0.0) - float(axis @ d)
            models[mount.model].add_axis(spec, mount, a, terms, float(static[a]))


def host_motion(host, p: np.ndarray) -> list[tuple[str, np.ndarray]]:
    """How point ``p`` (m, core frame) fixed to ``host`` moves per unit of each of the host's
    elastic joints: (joint name, displacement in m per m or rad), to first order: a slide moves
    it along its axis, a hinge (an FE node's rotation) by axis x (p - host origin)."""
    out = []
    for j in host.joints:
        axis = np.asarray(j.axis, float) / np.linalg.norm(j.axis)
        if j.type == mujoco.mjtJoint.mjJNT_SLIDE:
            out.append((j.name, axis))
        elif j.type == mujoco.mjtJoint.mjJNT_HINGE:
            out.append((j.name, np.cross(axis, p - np.asarray(host.pos, float))))
    return out


def fit_step(model: mujoco.MjModel, mounts, step_s: float, origin: str) -> np.ndarray:
    """The internal states of ``mounts`` ((Mount, MountModel) pairs) on a compiled ``model`` fit
    to the time step ``step_s`` (MountModel.fit_step: rates in place); returns the armature to
    add per DOF (nv; kg), which needs the mass constants re-derived (mj_setConst)."""
    out = np.zeros(model.nv)
    for mount, mount_model in mounts:
        for joint, armature in mount_model.fit_step(model, mount, step_s, origin).items():
            out[model.jnt_dofadr[model.joint(joint).id]] += armature
    return out


def modes(model: mujoco.MjModel) -> list[dict]:
    """The powertrain's rigid-body modes with the body held, from a compiled car: mass from
    mj_fullM, stiffness a central difference of the passive forces over the powertrain's and
    the mounts' internal joints (those statically condensed: the mounts' static rates).
    ``[{"hz", "name"}]`` ascending."""
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    pt = [int(model.jnt_dofadr[model.joint(n).id]) for n in JOINTS]
    inner = [int(model.jnt_dofadr[j]) for j in range(model.njnt) if model.joint(j).name.startswith(INTERNAL_PREFIX)]
    dofs = pt + inner
    qadr = {int(model.jnt_dofadr[j]): int(model.jnt_qposadr[j]) for j in range(model.njnt)}
    k = np.zeros((len(dofs), len(dofs)))
    q0 = data.qpos.copy()
    for c, dof in enumerate(dofs):
        f = []
        for h in (FD_STEP, -FD_STEP):
            data.qpos[:] = q0
            data.qpos[qadr[dof]] += h
            mujoco.mj_forward(model, data)
            f.append(data.qfrc_passive[dofs].copy())
        k[:, c] = -(f[0] - f[1]) / (2 * FD_STEP)
    data.qpos[:] = q0
    mujoco.mj_forward(model, data)
    m = np.zeros((model.nv, model.nv))
    mujoco.mj_fullM(model, data, m)
    k = 0.5 * (k + k.T)
    n = len(pt)
    kc = k[:n, :n] - k[:n, n:] @ np.linalg.solve(k[n:, n:], k[n:, :n]) if inner else k
    hz, names = rigid_modes(m[np.ix_(pt, pt)], kc)
    return [{"hz": float(f), "name": name} for f, name in zip(hz, names)]


def rig(mount: Mount, model: MountModel, axis: int = 2, freq_hz=RIG_FREQUENCIES_HZ,
        step_s: float | None = None) -> np.ndarray:
    """The mount on a MuJoCo rig: the body side held, the powertrain side driven along ``axis``
    by a sum of sines (one at each frequency, each a multiple of RIG_BASE_HZ), the force on it
    read in steady state; per frequency the force's Fourier component over the drive's =
    the complex dynamic stiffness (N/m). A linear element answers each sine as alone. At the
    step ``step_s`` (default RIG_STEPS_PER_CYCLE at the highest frequency), fit to it as in a run."""
    f = np.asarray(freq_hz, float)
    if np.any(np.abs(f / RIG_BASE_HZ - np.round(f / RIG_BASE_HZ)) > 1e-9):
        raise ValueError(f"rig frequencies must be multiples of {RIG_BASE_HZ} Hz")
    spec = mujoco.MjSpec()
    spec.option.timestep = step_s if step_s is not None else 1.0 / (f.max() * RIG_STEPS_PER_CYCLE)
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_EULER
    spec.option.gravity = [0.0, 0.0, 0.0]
    top = spec.worldbody.add_body(name="rig_top")
    top.explicitinertial = True
    top.mass, top.ipos, top.inertia = 1.0, [0.0, 0.0, 0.0], [1e-3] * 3
    top.add_joint(name="rig_top", type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[0.0, 0.0, 1.0])
    model.add_axis(spec, mount, axis, {"rig_top": 1.0}, 0.0)
    m = spec.compile()
    m.dof_armature[:] += fit_step(m, [(mount, model)], m.opt.timestep, "<mount rig>")
    d = mujoco.MjData(m)
    mujoco.mj_setConst(m, d)
    dt, period = m.opt.timestep, 1.0 / RIG_BASE_HZ
    settle = dt * np.ceil(min(model.settle_s(mount), RIG_MAX_SETTLE_S) / dt)  # then one period: whole cycles
    t = np.arange(int(round((settle + period) / dt))) * dt
    w = 2 * np.pi * f
    phase = np.pi * np.arange(len(f)) ** 2 / len(f)  # Schroeder phases: a low crest factor
    x = RIG_AMPLITUDE_M * np.sin(np.outer(t, w) + phase).sum(axis=1)
    v = RIG_AMPLITUDE_M * (w * np.cos(np.outer(t, w) + phase)).sum(axis=1)
    force = np.empty(len(t))
    q, qd, fp = d.qpos, d.qvel, d.qfrc_passive
    for n in range(len(t)):
        q[0], qd[0] = x[n], v[n]
        mujoco.mj_step(m, d)  # the forces are those of the state at t[n] (then the step)
        force[n] = -fp[0]
    keep = t >= settle - 1e-12
    basis = np.exp(-1j * np.outer(t[keep], w))
    return (force[keep] @ basis) / (x[keep] @ basis)
