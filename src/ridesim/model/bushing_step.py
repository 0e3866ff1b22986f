"""Stiff bushings at the run's step: each bushing mode too fast for the step is given the
inertia that puts it where the step integrates it accurately (mass scaling), instead of being
refused; the step shrinks only where that would bring a mode down into the ride band.

MuJoCo's joint and tendon stiffness are explicit in its step (implicitfast and Euler treat
damping implicitly, not stiffness), so a mode of frequency w (rad/s) is integrated accurately
only while w h is small. A light part on stiff bushes (the 3.5 kg lower arm swinging about
its ball joint on its pivot bushes: 236 Hz with the force-element example's values) is far above the
ride band (ISO 2631 weights to 80 Hz), and what the ride sees of it is the static compliance,
not the mode. Measured on the paper test (x RMSI, the 0.8 ms step against a 4x finer one, on
the built-in car with the example's bushings but the front tie rod's): unfitted (fastest mode
w h = 1.42), the bushing modes' integration error moves x by +6.7 % (with the tie rod's too;
+8 % with the front lower arm alone, w h = 1.19); fitted, the added inertia moves x the other
way: -1.3 % at ACCURATE_OMEGA_DT = 0.6, -2.4 % at 0.5, +0.5 % at 0.75, +1.7 % at 0.9, +3.5 %
at 1.05 (z within 0.8 % for all). 0.75 is where the two nearly cancel on that car: another
car's error can be larger (a 1-2 % class).

The modes are those of the constrained car (the equality constraints' null space; the rigid
ring's contact patch condensed out, ``elements.patch_dofs``), linearised at the state
given. A bushing mode is one with most of its strain energy in bushings (joint stiffness of
``*_bush_*`` joints, the stiffness of elastic links). The leading one above w_t =
ACCURATE_OMEGA_DT / h gets armature (the bushing DOFs' own inertia: kg on a slide or a link,
kg m^2 on the cone hinge) on each bushing that strains in it, in proportion to its stiffness,
so that the mode moves to w_t; repeated until no bushing mode is above w_t. Armature has no
weight, so the statics and every static result are unchanged; it adds inertia only to the
bushing's own deflection (as the rubber's and sleeve's mass do, here larger).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np

from ridesim.eigen import generalized_eigh
from ridesim.model import elements

ACCURATE_OMEGA_DT = 0.75  # w h of the fastest bushing mode: 149 Hz at the ring's 0.8 ms step (see above)
BAND_FLOOR_HZ = 100.0  # a scaled mode stays above this (ISO 2631's weighting ends at 80 Hz)
ENERGY_SHARE = 0.5  # a mode with more of its strain energy in bushings is a bushing mode
PARTICIPATION = 0.01  # a bushing with less of that mode's bushing energy is left as it is
MAX_ROUNDS = 60
# what mj_setConst derives from the inertia besides dof_M0: the constraints' and actuators'
# scaling, kept as compiled
SOFTNESS = ("body_invweight0", "dof_invweight0", "tendon_invweight0", "actuator_acc0")


@dataclass(frozen=True)
class Fit:
    """What ``fit`` did: the fastest bushing mode before and after (Hz), the step it is fit
    to (s), the inertia it added per joint or link name (kg, or kg m^2 for a hinge)."""

    step_s: float
    before_hz: float
    after_hz: float
    added: dict[str, float]

    def describe(self) -> str:
        return (f"fastest bushing mode {self.before_hz:.0f} Hz, above the {self.step_s * 1e3:g} ms step's accurate "
                f"{ACCURATE_OMEGA_DT / self.step_s / (2 * math.pi):.0f} Hz: bushing inertia added "
                f"({', '.join(f'{k} {v:.3g}' for k, v in sorted(self.added.items()))}), now {self.after_hz:.0f} Hz")


def add_armature(model: mujoco.MjModel, dofs: np.ndarray, tendons: np.ndarray) -> None:
    """Add armature (nv and ntendon arrays) to ``model`` and re-derive its mass constants
    (mj_setConst: MuJoCo 4.2 reads a DOF's armature from ``dof_M0``), keeping the constraints'
    softness as compiled (the inverse weights that scale it), so the statics do not move."""
    model.dof_armature[:] += dofs
    model.tendon_armature[:] += tendons
    kept = {name: getattr(model, name).copy() for name in SOFTNESS}
    mujoco.mj_setConst(model, mujoco.MjData(model))
    for name, value in kept.items():
        getattr(model, name)[:] = value


def accurate_step(omega: float) -> float:
    """The largest step (s) that integrates a mode of ``omega`` rad/s accurately."""
    return ACCURATE_OMEGA_DT / omega


def largest_scalable_step() -> float:
    """Beyond this step (s) the accurate frequency falls below BAND_FLOOR_HZ: mass scaling
    would bring a bushing mode into the ride band, so the step must shrink instead."""
    return accurate_step(2 * math.pi * BAND_FLOOR_HZ)


def _bushing_elements(model: mujoco.MjModel) -> tuple[np.ndarray, np.ndarray]:
    """DOF indices of the bushing joints, tendon indices of the elastic links."""
    dofs = np.array([model.jnt_dofadr[j] for j in range(model.njnt)
                     if "_bush_" in model.joint(j).name and model.jnt_stiffness[j] > 0], dtype=int)
    return dofs, np.flatnonzero(elements.elastic_links(model))


def _dense(data: mujoco.MjData, model: mujoco.MjModel) -> tuple[np.ndarray, np.ndarray]:
    """Dense equality-constraint Jacobian and tendon Jacobian at ``data``'s state."""
    j = np.zeros((data.nefc, model.nv))
    if data.nefc:
        if mujoco.mj_isSparse(model):
            mujoco.mju_sparse2dense(j, data.efc_J, data.efc_J_rownnz, data.efc_J_rowadr, data.efc_J_colind)
        else:
            j[:] = data.efc_J.reshape(data.nefc, model.nv)
    eq = data.efc_type == mujoco.mjtConstraint.mjCNSTR_EQUALITY
    ten = np.zeros((model.ntendon, model.nv))
    if model.ntendon:
        mujoco.mju_sparse2dense(ten, data.ten_J, model.ten_J_rownnz, model.ten_J_rowadr, model.ten_J_colind)
    return j[eq], ten


class _Modes:
    """The constrained car's modes at one state, with the mass matrix re-read after armature
    changes (stiffness, Jacobians and the null space do not depend on it)."""

    def __init__(self, model: mujoco.MjModel, qpos: np.ndarray | None):
        self.model = model
        self.data = mujoco.MjData(model)
        if qpos is not None:
            self.data.qpos[:] = qpos
        mujoco.mj_forward(model, self.data)
        stiff = elements.stiffness_matrix(model, self.data.qpos)
        patch = elements.patch_dofs(model)
        self.keep = ~patch
        k = stiff[np.ix_(self.keep, self.keep)]
        if patch.any():
            k = k - stiff[np.ix_(self.keep, patch)] @ np.linalg.pinv(stiff[np.ix_(patch, patch)]) @ stiff[np.ix_(patch, self.keep)]
        j_eq, self.ten_j = _dense(self.data, model)
        j_eq = j_eq[:, self.keep]
        if len(j_eq):
            _, sv, vt = np.linalg.svd(j_eq)
            rank = int(np.sum(sv > 1e-9 * sv.max()))
            self.null = vt[rank:].T
        else:
            self.null = np.eye(int(self.keep.sum()))
        self.k = 0.5 * (k + k.T)
        self.dofs, self.tendons = _bushing_elements(model)

    def element_energy(self, v: np.ndarray) -> np.ndarray:
        """Strain energy (x2) of each bushing element (joints, then links) in the full-space shape v."""
        m = self.model
        joints = m.jnt_stiffness[m.dof_jntid[self.dofs]] * v[self.dofs] ** 2
        links = m.tendon_stiffness[self.tendons] * (self.ten_j[self.tendons] @ v) ** 2
        return np.concatenate([joints, links])

    def fastest(self) -> tuple[float, np.ndarray, float]:
        """(omega rad/s, full-space shape, bushing energy share) of the fastest bushing mode;
        omega 0 when none."""
        mass = np.zeros((self.model.nv, self.model.nv))
        mujoco.mj_fullM(self.model, self.data, mass)
        n = self.null
        kn, mn = n.T @ self.k @ n, n.T @ mass[np.ix_(self.keep, self.keep)] @ n
        w, vec = generalized_eigh(0.5 * (kn + kn.T), 0.5 * (mn + mn.T))
        for i in np.argsort(-w):
            full = np.zeros(self.model.nv)
            full[self.keep] = n @ vec[:, i]
            total = float(full[self.keep] @ self.k @ full[self.keep])
            share = float(self.element_energy(full).sum()) / total if total > 0 else 0.0
            if share > ENERGY_SHARE:
                return math.sqrt(max(float(w[i]), 0.0)), full, share
        return 0.0, np.zeros(self.model.nv), 0.0


def fit(model: mujoco.MjModel, step_s: float, qpos: np.ndarray | None = None) -> Fit | None:
    """Give ``model``'s bushings the armature that brings every bushing mode to at most
    ACCURATE_OMEGA_DT / ``step_s`` (in place, on the compiled model). None: nothing to do
    (no bushing, or all slow enough). ``step_s`` must not exceed ``largest_scalable_step()``."""
    modes = _Modes(model, qpos)
    if not (len(modes.dofs) or len(modes.tendons)):
        return None
    target = ACCURATE_OMEGA_DT / step_s
    omega, shape, share = modes.fastest()
    before = omega
    if omega <= target:
        return None
    stiffness = np.concatenate([model.jnt_stiffness[model.dof_jntid[modes.dofs]], model.tendon_stiffness[modes.tendons]])
    added = np.zeros(len(stiffness))
    for _ in range(MAX_ROUNDS):
        if omega <= target * 1.005:
            break
        energy = modes.element_energy(shape)
        part = energy > PARTICIPATION * energy.sum()
        # a_i = c k_i on the bushings that strain in this mode: sum a_i (J_i v)^2 = v^T M v (w^2/w_t^2 - 1)
        c = (1.0 / target**2 - 1.0 / omega**2) / share
        step = np.where(part, c * stiffness, 0.0)
        added += step
        dof, ten = np.zeros(model.nv), np.zeros(model.ntendon)
        dof[modes.dofs], ten[modes.tendons] = step[:len(modes.dofs)], step[len(modes.dofs):]
        add_armature(model, dof, ten)
        mujoco.mj_forward(model, modes.data)
        omega, shape, share = modes.fastest()
    names = [model.joint(model.dof_jntid[d]).name for d in modes.dofs] + [model.tendon(t).name for t in modes.tendons]
    return Fit(step_s, before / (2 * math.pi), omega / (2 * math.pi),
               {n: float(a) for n, a in zip(names, added) if a > 0})
