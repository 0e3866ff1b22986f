"""The lumped body's free-free modes, from its compiled body-only model: against Table 14, at the
body points, and as an FE body NPZ (``ridesim body export-npz``).

Each elastic mode is named from its own shape, not its order: torsion or bending by its
left/right antisymmetry, "rear" when most of its kinetic energy is in the rear of the body,
"1st" for the lowest of its kind; and its modal assurance criterion (MAC) against the intended
shapes (coupling.py) is reported.

The NPZ's nodes are the core (node 1, at its CG, with its full inertia tensor: the diagonal in
``inertia_kgm2``, the products in ``inertia_products_kgm2``) and the lumps (nodes 2.., in the
vehicle file's order). Its modes are those of the compiled body model (mass from ``mj_fullM``,
stiffness from MuJoCo's passive forces), six rigid ones included; the shapes are each node's
displacement and rotation in body axes per unit modal coordinate, so phi^T M phi = I with the
nodal masses and inertias written beside them (SI).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import mujoco
import numpy as np
import scipy.linalg

from ridesim.bodies.base import MM, Models, ModesTable
from ridesim.bodies.free_modes import PointShapes, mac, mass_and_stiffness, point_shapes as _point_shapes, shapes_at
from ridesim.paper.body_modes import TABLE14

if TYPE_CHECKING:
    from ridesim.vehicle.reader import Vehicle

REAR_SHARE_MIN = 0.5  # a torsion mode is "rear" when this share of its kinetic energy is behind
REAR_XI = 0.6  # ... the lumps past this point (xi: -1 front axle, +1 rear axle): rear mounts and end
ELASTIC_HZ = 1.0  # modes above this are elastic (the six rigid ones sit at ~0 Hz)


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

    def row(self) -> dict:
        """The mode as ``ridesim modal --json`` gives it."""
        return {"mode": self.mode, "name": self.shape, "test_hz": self.test_hz, "paper_model_hz": self.paper_model_hz,
                "model_hz": self.model_hz, "mac": self.mac, "antisymmetry": self.antisymmetry,
                "rear_energy_share": self.rear_share}


def body_model(vehicle: Vehicle, models: Models):
    """The generated body alone (core + lumps + modal tendons), compiled, and its builder."""
    spec, b = models.build_body_only(vehicle)
    return spec.compile(), b


def lump_dofs(model: mujoco.MjModel, lumps) -> np.ndarray:
    return np.array([model.jnt_dofadr[model.joint(f"flex_{l.name}").id] for l in lumps])


def _lump_modes(vehicle: Vehicle, models: Models):
    """Model, builder, w^2 and mass-normalised shapes (qvel space, v^T M v = 1) of the lumped
    body, and the indices of its seven lowest elastic modes (Table 14's count)."""
    model, b = body_model(vehicle, models)
    m, k = mass_and_stiffness(model)
    w2, vecs = scipy.linalg.eigh(k, m)
    order = np.argsort(w2)
    w2, vecs = w2[order], vecs[:, order]
    elastic = np.flatnonzero(w2 > (2 * np.pi * ELASTIC_HZ) ** 2)[: len(TABLE14)]
    return model, b, w2, vecs, elastic


def body_modes(vehicle: Vehicle, models: Models) -> list[Mode]:
    """The seven lowest elastic free-free modes of the generated body."""
    model, b, w2, vecs, elastic = _lump_modes(vehicle, models)
    lumps = b.body.lumps
    dofs = lump_dofs(model, lumps)
    intended = b.body.coupling.basis[:, : len(TABLE14)]
    masses = np.array([l.mass_kg for l in lumps])
    xf, xr = (vehicle.axle(a).hardpoints["wheel_centre"][0] for a in ("front", "rear"))
    rear = (np.array([l.pos_mm[0] for l in lumps]) - 0.5 * (xf + xr)) / (0.5 * (xr - xf)) > REAR_XI
    out, seen = [], set()
    for n, i in enumerate(elastic):
        shape = vecs[dofs, i]
        macs = [mac(shape, intended[:, j]) for j in range(intended.shape[1])]
        best = int(np.argmax(macs))
        anti = antisymmetry(shape, lumps)
        energy = masses * shape**2
        rear_share = float(energy[rear].sum() / energy.sum())
        kind = "torsion" if anti > 0.5 else "bending"
        label = f"1st {kind}" if kind not in seen else ("rear " + kind if rear_share >= REAR_SHARE_MIN else kind)
        seen.add(kind)
        row = TABLE14[n]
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


def point_shapes(vehicle: Vehicle, models: Models) -> PointShapes:
    """The modes of ``body_modes`` at the sensors (on their lumps) and the body-side hardpoints
    (on their corner's mount lump)."""
    model, b, w2, vecs, elastic = _lump_modes(vehicle, models)
    points = models.body_points(vehicle)
    corners = {c: (a, "left" if s < 0 else "right") for c, a, s in models.CORNERS}
    carriers = {}
    for key in points:
        group, name = key.split(".", 1)
        if group == "sensors":
            carriers[key] = f"lump_{name}"
        else:
            carriers[key] = b.body.mount(*corners[group], group)[0].name
    return _point_shapes(points, np.sqrt(w2[elastic]) / (2 * np.pi), shapes_at(model, points, carriers, vecs[:, elastic]))


def text(modes: list[Mode]) -> str:
    """The modes against Table 14, as ``ridesim modal`` prints them."""
    lines = ["Free-free body modes of the generated model (cf. paper Table 14)",
             f"{'mode':>4}  {'shape':14} {'antisym':>7} {'rear':>5} {'MAC':>6} {'test Hz':>8} {'paper Hz':>9} "
             f"{'ridesim Hz':>11} {'vs test':>8} {'vs paper':>9}"]
    for m in modes:
        lines.append(f"{m.mode:4d}  {m.shape:14} {m.antisymmetry:7.3f} {m.rear_share:5.2f} {m.mac:6.3f} "
                     f"{m.test_hz:8.2f} {m.paper_model_hz:9.2f} "
                     f"{m.model_hz:11.2f} {100 * (m.model_hz / m.test_hz - 1):+7.2f}% "
                     f"{100 * (m.model_hz / m.paper_model_hz - 1):+8.2f}%")
    return "\n".join(lines)


def table(modes: list[Mode]) -> ModesTable:
    """The modes beside the paper's Table 14, for the report."""
    rows = [[m.mode, m.shape, f"{m.antisymmetry:.3f}", f"{m.rear_share:.2f}", f"{m.mac:.3f}", f"{m.test_hz:.2f}",
             f"{m.paper_model_hz:.2f}", f"{m.model_hz:.2f}",
             f"{100 * (m.model_hz / m.test_hz - 1):+.2f} %", f"{m.paper_model_hz - m.test_hz:+.2f}"] for m in modes]
    return ModesTable(
        ["mode", "shape (ours, from the mode's own measures)", "antisymmetry", "rear energy share",
         "MAC vs intended", "test Hz (paper)", "ADAMS Hz (paper)", "ridesim Hz",
         "ridesim vs test", "ADAMS - test Hz (paper)"], rows,
        "Table 14: free-free body modes of the generated model (MuJoCo mass matrix and stiffness) beside the "
        "paper's test and MSC/ADAMS values", 2,
        "Our body is a lumped-mass body whose modal coupling is tuned to the paper's test frequencies "
        "(vehicle file 'body.flex'), not a NASTRAN model: agreement with the test column is by construction, "
        "the check is that MuJoCo's own eigenvalues of the compiled model reproduce it.")


def npz_arrays(vehicle: Vehicle, models: Models) -> dict[str, np.ndarray]:
    """The body's free-free modes, rigid ones included, in the FE body NPZ layout (module docstring)."""
    model, b = body_model(vehicle, models)
    m, k = mass_and_stiffness(model)
    w2, vecs = scipy.linalg.eigh(k, m)  # vecs^T M vecs = I
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    rot = data.body("chassis").xmat.reshape(3, 3)
    core = model.body("chassis").id
    bodies = [core] + [model.body(f"lump_{l.name}").id for l in b.body.lumps]
    n = len(bodies)
    phi = np.zeros((len(w2), n, 6))
    inertia = np.zeros((n, 3, 3))
    for i, bid in enumerate(bodies):
        jp, jr = np.zeros((3, model.nv)), np.zeros((3, model.nv))
        mujoco.mj_jacBodyCom(model, data, jp, jr, bid)
        phi[:, i, :3] = (rot.T @ jp @ vecs).T
        phi[:, i, 3:] = (rot.T @ jr @ vecs).T
        r_i = rot.T @ data.ximat[bid].reshape(3, 3)  # inertial frame in body axes
        inertia[i] = r_i @ np.diag(model.body_inertia[bid]) @ r_i.T
    xyz = np.array([rot.T @ (data.xipos[bid] - data.xpos[core]) for bid in bodies])
    freq = np.sqrt(np.clip(w2, 0.0, None)) / (2 * np.pi)
    zeta = np.where(freq < ELASTIC_HZ, 0.0, vehicle.body.flex.damping_ratio)
    return {"node_id": np.arange(1, n + 1, dtype=np.int64), "xyz_mm": np.asarray(xyz, float) / MM,
            "mass_kg": model.body_mass[bodies].copy(), "inertia_kgm2": inertia[:, [0, 1, 2], [0, 1, 2]].copy(),
            "inertia_products_kgm2": np.stack([inertia[:, 0, 1], inertia[:, 0, 2], inertia[:, 1, 2]], axis=1),
            "freq_hz": freq, "phi": phi, "damping_ratio": zeta}
