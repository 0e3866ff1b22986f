"""The lumps' modal couplings, tuned to target free-free modes (the lumped body, lumped.py).

With the core's rigid motion condensed out (Schur complement of the free-free mass matrix,
M_eff), the lumps' stiffness is built as

    K = M_eff Phi diag(w^2) Phi^T M_eff,

where Phi is an M_eff-orthonormal basis whose first seven columns are the intended
mode shapes (torsion / bending polynomials over the lump layout, in Table 14 order)
and the rest span the complement, placed at ``STIFF_MODE_HZ``. Each column becomes
one fixed tendon (coefficients M_eff phi_j = the modal coordinate, stiffness w_j^2,
damping 2 zeta w_j), so the body's modes and its modal damping are exact in MuJoCo.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from ridesim.bodies.lumped import Lump

STIFF_MODE_HZ = 110.0  # where the lumps' remaining (untargeted) modes are placed


def intended_shapes(lumps: list[Lump], x_front: float, x_rear: float) -> np.ndarray:
    """Raw vertical mode shapes (n_lumps x 7) in Table 14 order, before orthonormalising.

    xi: position along the body (-1 front axle, +1 rear axle); eta: lateral (+ right).
    Torsion = eta * f(xi) (a twist varying along the body); bending = f(xi).
    """
    x = np.array([l.pos_mm[0] for l in lumps])
    y = np.array([l.pos_mm[1] for l in lumps])
    xi = (x - 0.5 * (x_front + x_rear)) / (0.5 * (x_rear - x_front))
    eta = y / 600.0
    rear = np.clip(xi - 0.3, 0.0, None)
    return np.stack(
        [
            eta * xi,                      # 1st torsion: front and rear twist in opposition
            xi**2 - 0.5,                   # 1st bending: ends against the middle
            eta * (xi**2 - 0.5),           # torsion with two nodes
            eta * (xi**3 - 0.8 * xi),      # torsion, three nodes
            eta * (xi**4 - 0.9 * xi**2),   # torsion, four nodes
            eta * rear**2,                 # rear torsion: twist of the rear end
            eta * rear**2 * (xi - 1.1),    # rear torsion with a node between rear mounts and rear end
        ],
        axis=1,
    )


def effective_mass(m_full: np.ndarray, n_rigid: int = 6) -> np.ndarray:
    """Schur complement of the rigid DOFs: the lumps' mass with the core condensed out."""
    mrr, mrq = m_full[:n_rigid, :n_rigid], m_full[:n_rigid, n_rigid:]
    return m_full[n_rigid:, n_rigid:] - mrq.T @ np.linalg.solve(mrr, mrq)


def m_orthonormal(shapes: np.ndarray, m: np.ndarray) -> np.ndarray:
    """Gram-Schmidt in the M metric, keeping column order; completes to a full basis."""
    n = m.shape[0]
    candidates = np.concatenate([shapes, np.eye(n)], axis=1)
    basis: list[np.ndarray] = []
    for v in candidates.T:
        w = v.astype(float).copy()
        for _ in range(2):
            for b in basis:
                w -= b * (b @ m @ w)
        norm = np.sqrt(w @ m @ w)
        if norm > 1e-8 * np.sqrt(v @ m @ v + 1e-300):
            basis.append(w / norm)
        if len(basis) == n:
            break
    if len(basis) < shapes.shape[1]:
        raise ValueError("the intended body mode shapes are linearly dependent on this lump layout")
    return np.stack(basis, axis=1)


@dataclass(frozen=True)
class ModalCoupling:
    """What the builder needs: per fixed tendon, joint coefficients, stiffness, damping."""

    coefficients: np.ndarray  # (n_modes_total, n_lumps): row j = M_eff phi_j
    stiffness: np.ndarray  # (n_modes_total,) N/m per unit modal coordinate = w_j^2
    damping: np.ndarray  # (n_modes_total,) = 2 zeta w_j
    basis: np.ndarray  # Phi (n_lumps, n_modes_total)
    target_hz: np.ndarray  # (7,)


# Gram-Schmidt keeps the first shapes it is given exactly: the global torsion and bending,
# then the two rear torsions (whose locality defines them); the generic torsions 3-5 absorb
# the orthogonalisation.
ORTHONORMALISE_ORDER = (0, 1, 5, 6, 2, 3, 4)


def design(m_full: np.ndarray, shapes: np.ndarray, target_hz, damping_ratio: float) -> ModalCoupling:
    """Stiffness and damping couplings that give the body the target free-free modes."""
    m_eff = effective_mass(m_full)
    order = list(ORTHONORMALISE_ORDER)
    phi = m_orthonormal(shapes[:, order], m_eff)
    phi[:, order] = phi[:, : len(order)].copy()
    hz = np.full(phi.shape[1], STIFF_MODE_HZ)
    hz[: len(target_hz)] = target_hz
    w = 2.0 * np.pi * hz
    return ModalCoupling((m_eff @ phi).T, w**2, 2.0 * damping_ratio * w, phi, np.asarray(target_hz, float))
