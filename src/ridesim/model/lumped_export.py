"""``ridesim body export-npz``: the lumped body's free-free modes in the FE body NPZ format.

The nodes are the core (node 1, at its CG, with its full inertia tensor: the diagonal in
``inertia_kgm2``, the products in ``inertia_products_kgm2``) and the lumps (nodes 2..,
in the vehicle file's order). The modes are those of the compiled body model (mass from
``mj_fullM``, stiffness from MuJoCo's passive forces), six rigid ones included; the shapes
are each node's displacement and rotation in body axes per unit modal coordinate, so
phi^T M phi = I with the nodal masses and inertias written beside them (SI).
"""
from __future__ import annotations

import mujoco
import numpy as np
import scipy.linalg

from ridesim.errors import UserError
from ridesim.files import atomic_path
from ridesim.vehicle.reader import Vehicle, to_mm


def arrays(vehicle: Vehicle) -> dict[str, np.ndarray]:
    from ridesim.model import modal
    from ridesim.model import fe_modal

    if fe_modal.is_fe(vehicle):
        raise UserError(f"{vehicle.origin}: body.flex.source: found 'fe', expected a lumped body to export (this "
                        f"body already is a file: {vehicle.body.flex['modes_file']})")
    model, b = modal.body_model(vehicle)
    m, k = modal.mass_and_stiffness(model)
    w2, vecs = scipy.linalg.eigh(k, m)  # vecs^T M vecs = I
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    rot = data.body("chassis").xmat.reshape(3, 3)
    core = model.body("chassis").id
    bodies = [core] + [model.body(f"lump_{l.name}").id for l in b.lumps]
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
    zeta = np.where(freq < 1.0, 0.0, vehicle.body.flex["damping_ratio"])
    return {"node_id": np.arange(1, n + 1, dtype=np.int64), "xyz_mm": to_mm(xyz),
            "mass_kg": model.body_mass[bodies].copy(), "inertia_kgm2": inertia[:, [0, 1, 2], [0, 1, 2]].copy(),
            "inertia_products_kgm2": np.stack([inertia[:, 0, 1], inertia[:, 0, 2], inertia[:, 1, 2]], axis=1),
            "freq_hz": freq, "phi": phi, "damping_ratio": zeta}


def write(path, arrs: dict[str, np.ndarray]) -> None:
    with atomic_path(path, suffix=".npz") as tmp:
        with open(tmp, "wb") as fh:
            np.savez(fh, **arrs)
