"""Free-free modes of a compiled body model, from MuJoCo itself, and their shapes at the body's points.

Mass matrix from MuJoCo (mj_fullM); stiffness by central differences of MuJoCo's passive
forces (qfrc_passive) in the slide coordinates; generalised eigenproblem K v = w^2 M v, on the
null space of the model's tendon equalities where it has any (the FE body's node constraints).
"""
from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np
import scipy.linalg

FD_STEP_M = 1e-6


def mass_and_stiffness(model: mujoco.MjModel) -> tuple[np.ndarray, np.ndarray]:
    """M (nv x nv) from MuJoCo and K by central differences of qfrc_passive (slide DOFs)."""
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    m = np.zeros((model.nv, model.nv))
    mujoco.mj_fullM(model, data, m)
    k = np.zeros((model.nv, model.nv))
    for j in range(model.njnt):
        if int(model.jnt_type[j]) not in (int(mujoco.mjtJoint.mjJNT_SLIDE), int(mujoco.mjtJoint.mjJNT_HINGE)):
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


def constrained_modes(model: mujoco.MjModel, eq_tendons: list[int]) -> tuple[np.ndarray, np.ndarray]:
    """Free-free modes of a compiled model whose tendon equalities (``eq_tendons``, linear
    in the slide and hinge DOFs) hold exactly: M, K and the constraint Jacobian G from MuJoCo (G and
    K by central differences of tendon lengths and passive forces), then
    T^T K T y = w^2 T^T M T y on the null space T of G. Returns (w^2, shapes in qvel space)."""
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    m = np.zeros((model.nv, model.nv))
    mujoco.mj_fullM(model, data, m)
    k = np.zeros((model.nv, model.nv))
    g = np.zeros((len(eq_tendons), model.nv))
    for j in range(model.njnt):
        if int(model.jnt_type[j]) not in (int(mujoco.mjtJoint.mjJNT_SLIDE), int(mujoco.mjtJoint.mjJNT_HINGE)):
            continue
        qa, da = model.jnt_qposadr[j], model.jnt_dofadr[j]
        cols, lens = [], []
        for sgn in (1.0, -1.0):
            mujoco.mj_resetData(model, data)
            data.qpos[qa] += sgn * FD_STEP_M
            mujoco.mj_forward(model, data)
            cols.append(data.qfrc_passive.copy())
            lens.append(data.ten_length[eq_tendons].copy())
        k[:, da] = -(cols[0] - cols[1]) / (2 * FD_STEP_M)
        g[:, da] = (lens[0] - lens[1]) / (2 * FD_STEP_M)
    t = scipy.linalg.null_space(g)
    w2, y = scipy.linalg.eigh(t.T @ (0.5 * (k + k.T)) @ t, t.T @ m @ t)
    return w2, t @ y


def mac(a: np.ndarray, b: np.ndarray) -> float:
    """Modal assurance criterion of two shape vectors (1 = same shape)."""
    return float((a @ b) ** 2 / ((a @ a) * (b @ b)))


@dataclass(frozen=True)
class PointShapes:
    """The body's elastic modes at its points, vehicle frame.

    ``points_mm``: point name ("sensors.driver", "fl.strut_top", ...) -> (x, y, z) in mm;
    ``hz``: (M,) frequencies; ``shapes``: (M, P, 3) displacements (dx, dy, dz) in chassis
    axes, mass-normalised (phi^T M phi = 1 over the whole body model, so in m per sqrt(kg)),
    points in the order of ``points_mm``."""

    points_mm: dict[str, np.ndarray]
    hz: np.ndarray
    shapes: np.ndarray

    def as_json(self) -> tuple[dict, list[dict]]:
        """``"points"`` ({name: [x, y, z] mm}) and per mode its ``"shape"`` ({name: [dx, dy, dz]})."""
        names = list(self.points_mm)
        points = {n: [float(c) for c in self.points_mm[n]] for n in names}
        shapes = [{n: [float(c) for c in s[k]] for k, n in enumerate(names)} for s in self.shapes]
        return points, shapes


def shapes_at(model: mujoco.MjModel, points: dict[str, tuple[str, np.ndarray]], carriers: dict[str, str],
              vecs: np.ndarray) -> np.ndarray:
    """(M, P, 3): each mode (a column of ``vecs``, qvel space) at each point (key -> (label, position
    in m, body frame)), the point moving with its carrier body (mj_jac at the point), in chassis axes."""
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    ch = data.body("chassis")
    rot = ch.xmat.reshape(3, 3)
    jac = []
    for key, body in carriers.items():
        jp = np.zeros((3, model.nv))
        mujoco.mj_jac(model, data, jp, None, ch.xpos + rot @ points[key][1], model.body(body).id)
        jac.append(rot.T @ jp)  # displacement in chassis axes per qvel
    return np.einsum("pin,nm->mpi", np.stack(jac), vecs)


def point_shapes(points: dict[str, tuple[str, np.ndarray]], hz: np.ndarray, shapes: np.ndarray) -> PointShapes:
    """PointShapes of ``shapes`` (M, P, 3) at ``points`` (key -> (label, position in m))."""
    return PointShapes({k: 1e3 * p for k, (_, p) in points.items()}, hz, shapes)
