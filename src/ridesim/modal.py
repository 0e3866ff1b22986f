"""Free-free modes of the generated body, computed from the compiled MjModel itself.

Mass matrix from MuJoCo (mj_fullM); stiffness by central differences of MuJoCo's
passive forces (qfrc_passive) in the lump coordinates; generalised eigenproblem
K v = w^2 M v. Each elastic mode's shape is named by its best modal assurance
criterion (MAC) against the intended shapes of flexbody.py, not by its order.
"""
from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np
import scipy.linalg

from ridesim.mjcf import builder, flexbody
from ridesim.vehicle import Vehicle

FD_STEP_M = 1e-6


@dataclass(frozen=True)
class Mode:
    mode: int
    shape: str  # intended Table 14 shape this mode matches best
    matched_mode: int  # which Table 14 mode that is
    mac: float
    model_hz: float
    test_hz: float
    paper_model_hz: float


def body_model(vehicle: Vehicle) -> tuple[mujoco.MjModel, builder._Builder]:
    """The generated body alone (core + lumps + modal tendons), compiled."""
    coupling = builder.modal_coupling(vehicle)
    spec, b = builder.build_body_only(vehicle, coupling)
    return spec.compile(), b


def lump_dofs(model: mujoco.MjModel, lumps) -> np.ndarray:
    return np.array([model.jnt_dofadr[model.joint(f"flex_{l.name}").id] for l in lumps])


def mass_and_stiffness(model: mujoco.MjModel) -> tuple[np.ndarray, np.ndarray]:
    """M (nv x nv) from MuJoCo and K by central differences of qfrc_passive (slide DOFs)."""
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    m = np.zeros((model.nv, model.nv))
    mujoco.mj_fullM(model, data, m)
    k = np.zeros((model.nv, model.nv))
    for j in range(model.njnt):
        if model.jnt_type[j] != mujoco.mjtJoint.mjJNT_SLIDE:
            continue
        qa, da = model.jnt_qposadr[j], model.jnt_dofadr[j]
        cols = []
        for sgn in (1.0, -1.0):
            mujoco.mj_resetData(model, data)
            data.qpos[qa] += sgn * FD_STEP_M
            mujoco.mj_forward(model, data)
            cols.append(data.qfrc_passive.copy())
        k[:, da] = -(cols[0] - cols[1]) / (2 * FD_STEP_M)
    return m, 0.5 * (k + k.T)


def body_modes(vehicle: Vehicle) -> list[Mode]:
    """The seven lowest elastic free-free modes of the generated body."""
    model, b = body_model(vehicle)
    m, k = mass_and_stiffness(model)
    w2, vecs = scipy.linalg.eigh(k, m)
    order = np.argsort(w2)
    w2, vecs = w2[order], vecs[:, order]
    elastic = np.flatnonzero(w2 > (2 * np.pi * 1.0) ** 2)[: len(flexbody.TABLE14)]
    dofs = lump_dofs(model, b.lumps)
    intended = b.coupling.basis[:, : len(flexbody.TABLE14)] if b.coupling is not None else None
    out = []
    for n, i in enumerate(elastic):
        shape = vecs[dofs, i]
        macs = [flexbody.mac(shape, intended[:, j]) for j in range(intended.shape[1])]
        best = int(np.argmax(macs))
        row = flexbody.TABLE14[n]
        out.append(Mode(n + 1, flexbody.TABLE14[best][1], best + 1, float(macs[best]),
                        float(np.sqrt(w2[i]) / (2 * np.pi)), row[2], row[3]))
    return out
