"""Free-free modes of the generated body, computed from the compiled MjModel itself.

Mass matrix from MuJoCo (mj_fullM); stiffness by central differences of MuJoCo's
passive forces (qfrc_passive) in the lump coordinates; generalised eigenproblem
K v = w^2 M v. Each elastic mode is named from its own shape, not its order: torsion
or bending by its left/right antisymmetry, "rear" when most of its kinetic energy is
in the rear of the body, "1st" for the lowest of its kind; and its modal assurance
criterion (MAC) against the intended shapes of flexbody.py is reported.
"""
from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np
import scipy.linalg

from ridesim.model import builder, flexbody
from ridesim.vehicle.reader import Vehicle

FD_STEP_M = 1e-6


REAR_SHARE_MIN = 0.5  # a torsion mode is "rear" when this share of its kinetic energy is behind
REAR_XI = 0.6  # ... the lumps past this point (xi: -1 front axle, +1 rear axle): rear mounts and end


@dataclass(frozen=True)
class Mode:
    mode: int
    shape: str  # named from the mode's own measures (symmetry, where its energy is)
    matched_mode: int  # the intended Table 14 shape it matches best (MAC)
    mac: float
    antisymmetry: float  # 1 = left/right antisymmetric (torsion), 0 = symmetric (bending)
    rear_share: float  # share of modal kinetic energy in the rear of the body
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


def _lump_modes(vehicle: Vehicle):
    """Model, builder state, w^2 and mass-normalised shapes (qvel space, v^T M v = 1) of the
    lumped body, and the indices of its seven lowest elastic modes (Table 14's count)."""
    model, b = body_model(vehicle)
    m, k = mass_and_stiffness(model)
    w2, vecs = scipy.linalg.eigh(k, m)
    order = np.argsort(w2)
    w2, vecs = w2[order], vecs[:, order]
    elastic = np.flatnonzero(w2 > (2 * np.pi * 1.0) ** 2)[: len(flexbody.TABLE14)]
    return model, b, w2, vecs, elastic


def body_modes(vehicle: Vehicle) -> list[Mode]:
    """The seven lowest elastic free-free modes of the generated body."""
    model, b, w2, vecs, elastic = _lump_modes(vehicle)
    dofs = lump_dofs(model, b.lumps)
    intended = b.coupling.basis[:, : len(flexbody.TABLE14)]
    masses = np.array([l.mass_kg for l in b.lumps])
    xf, xr = (vehicle.axle(a).hardpoints["wheel_centre"][0] for a in ("front", "rear"))
    rear = (np.array([l.pos_mm[0] for l in b.lumps]) - 0.5 * (xf + xr)) / (0.5 * (xr - xf)) > REAR_XI
    out, seen = [], set()
    for n, i in enumerate(elastic):
        shape = vecs[dofs, i]
        macs = [flexbody.mac(shape, intended[:, j]) for j in range(intended.shape[1])]
        best = int(np.argmax(macs))
        anti = antisymmetry(shape, b.lumps)
        energy = masses * shape**2
        rear_share = float(energy[rear].sum() / energy.sum())
        kind = "torsion" if anti > 0.5 else "bending"
        label = f"1st {kind}" if kind not in seen else ("rear " + kind if rear_share >= REAR_SHARE_MIN else kind)
        seen.add(kind)
        row = flexbody.TABLE14[n]
        out.append(Mode(n + 1, label, best + 1, float(macs[best]), anti, rear_share,
                        float(np.sqrt(w2[i]) / (2 * np.pi)), row[2], row[3]))
    return out


def antisymmetry(shape: np.ndarray, lumps) -> float:
    """Mass-weighted share of the mirrored lump pairs' motion that is antisymmetric."""
    pos = {tuple(np.round(l.pos_mm, 6)): k for k, l in enumerate(lumps)}
    num = den = 0.0
    for k, l in enumerate(lumps):
        j = pos.get((round(l.pos_mm[0], 6), round(-l.pos_mm[1], 6), round(l.pos_mm[2], 6)))
        if j is None or j == k:
            continue
        num += l.mass_kg * (shape[k] - shape[j]) ** 2
        den += 2.0 * l.mass_kg * (shape[k] ** 2 + shape[j] ** 2)
    return num / den if den > 0 else 0.0


# --- FE body ---------------------------------------------------------------------------
@dataclass(frozen=True)
class FEMode:
    mode: int  # the FE file's mode number
    fe_hz: float
    model_hz: float  # from the compiled body model (constrained eigenproblem)
    mac: float  # model shape vs FE shape: translations at the attachment and sensor nodes along their slides
    damping_ratio: float


def constrained_modes(model: mujoco.MjModel, eq_tendons: list[int]) -> tuple[np.ndarray, np.ndarray]:
    """Free-free modes of a compiled model whose tendon equalities (``eq_tendons``, linear
    in the slide DOFs) hold exactly: M, K and the constraint Jacobian G from MuJoCo (G and
    K by central differences of tendon lengths and passive forces), then
    T^T K T y = w^2 T^T M T y on the null space T of G. Returns (w^2, shapes in qvel space)."""
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    m = np.zeros((model.nv, model.nv))
    mujoco.mj_fullM(model, data, m)
    k = np.zeros((model.nv, model.nv))
    g = np.zeros((len(eq_tendons), model.nv))
    for j in range(model.njnt):
        if model.jnt_type[j] != mujoco.mjtJoint.mjJNT_SLIDE:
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


def _fe_model_modes(vehicle: Vehicle):
    """Model, builder state, w^2 and shapes (qvel space) of the FE body's compiled model, and
    the indices of its elastic modes."""
    from ridesim.model import fe_modal

    spec, b = builder.build_body_only(vehicle)
    model = spec.compile()
    eq_tendons = [model.eq_obj1id[i] for i in range(model.neq) if model.eq_type[i] == mujoco.mjtEq.mjEQ_TENDON]
    w2, shapes = constrained_modes(model, eq_tendons)
    elastic = np.flatnonzero(w2 > (2 * np.pi * fe_modal.fe_body.RIGID_MODE_HZ) ** 2)
    return model, b, w2, shapes, elastic


def fe_modes(vehicle: Vehicle) -> list[FEMode]:
    """Each kept FE mode against the generated body's own (compiled) free-free modes."""
    from ridesim.model import fe_modal

    model, b, w2, shapes, elastic = _fe_model_modes(vehicle)
    plan = b.fe
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    rot = data.body("chassis").xmat.reshape(3, 3)
    jac = []
    for k, axes in b.node_axes.items():
        jp = np.zeros((3, model.nv))
        mujoco.mj_jacBody(model, data, jp, None, model.body(plan.node_name(k)).id)
        jac.append(axes @ rot.T @ jp)  # node displacement along its slides (body axes) per qvel
    jac = np.vstack(jac)
    kept = plan.kept
    fe_shapes = fe_modal.node_shapes(kept, b.node_axes)
    out = []
    for j in range(len(kept.mode_id)):
        i = elastic[j]
        model_shape = jac @ shapes[:, i]
        fe_shape = fe_shapes[:, j]
        out.append(FEMode(int(kept.mode_id[j]), float(kept.freq_hz[j]), float(np.sqrt(w2[i]) / (2 * np.pi)),
                          flexbody.mac(model_shape, fe_shape), float(kept.damping_ratio[j])))
    return out


# --- shapes at the body points (sensors and body-side hardpoints) ------------------------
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


def _carriers(vehicle: Vehicle, b) -> dict[str, str]:
    """Point name -> the body it moves with in the body-only model: a sensor's lump or a
    corner's mount lump, or, for an FE body, the node body the point is mapped to."""
    from ridesim.model import fe_modal

    out = {}
    for key in fe_modal.body_points(vehicle):
        if b.fe is not None:
            out[key] = b.fe.node_name(b.fe.point_node[key])
        elif key.startswith("sensors."):
            out[key] = f"lump_{key.split('.', 1)[1]}"
        else:
            corner = key.split(".", 1)[0]
            axle_name, sign = next((a, s) for c, a, s in builder.CORNERS if c == corner)
            out[key] = b._mount(axle_name, "left" if sign < 0 else "right", corner).name
    return out


def point_shapes(vehicle: Vehicle) -> PointShapes:
    """The elastic modes of ``body_modes`` (or ``fe_modes`` for an FE body) at the sensors and
    body-side hardpoints: each point moves with its carrier body (mj_jac at the point); for an FE
    body, the FE file's mass-normalised translations at the point's node."""
    from ridesim.model import fe_modal

    model, b, w2, vecs, elastic = (_fe_model_modes if fe_modal.is_fe(vehicle) else _lump_modes)(vehicle)
    if b.fe is not None:
        elastic = elastic[: len(b.fe.kept.mode_id)]
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    ch = data.body("chassis")
    rot = ch.xmat.reshape(3, 3)
    points = fe_modal.body_points(vehicle)
    jac = []
    for key, body in _carriers(vehicle, b).items():
        jp = np.zeros((3, model.nv))
        mujoco.mj_jac(model, data, jp, None, ch.xpos + rot @ points[key][1], model.body(body).id)
        jac.append(rot.T @ jp)  # displacement in chassis axes per qvel
    jac = np.stack(jac)  # (P, 3, nv)
    shapes = np.einsum("pin,nm->mpi", jac, vecs[:, elastic])
    if b.fe is not None:
        # the FE file's own shapes at the mapped nodes, in the sign of the model's: the model's modes
        # are these (fe_modes, MAC 1.000) but it moves a node only along the slides its parts need
        fe = np.stack([[b.fe.kept.phi[j][b.fe.point_node[k], :3] for k in points] for j in range(len(elastic))])
        shapes = fe * np.sign(np.einsum("mpi,mpi->m", fe, shapes))[:, None, None]
    return PointShapes({k: 1e3 * p for k, (_, p) in points.items()}, np.sqrt(w2[elastic]) / (2 * np.pi), shapes)
