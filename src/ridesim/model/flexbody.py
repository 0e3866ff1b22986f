"""Flexible body as modal-coupled lumped masses, tuned to the paper's Table 14.

The sprung mass is a rigid core (the ``chassis`` body on the free joint) plus lumps at
meaningful places (suspension mounts, seats, floor, steering column, engine, front and
rear ends), each on a vertical slide relative to the core. With the core's rigid
motion condensed out (Schur complement of the free-free mass matrix, M_eff), the
lumps' stiffness is built as

    K = M_eff Phi diag(w^2) Phi^T M_eff,

where Phi is an M_eff-orthonormal basis whose first seven columns are the intended
mode shapes (torsion / bending polynomials over the lump layout, in Table 14 order)
and the rest span the complement, placed at ``STIFF_MODE_HZ``. Each column becomes
one fixed tendon (coefficients M_eff phi_j = the modal coordinate, stiffness w_j^2,
damping 2 zeta w_j), so the body's modes and its modal damping are exact in MuJoCo.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

TABLE14 = (
    # mode, shape, test Hz, paper model (ADAMS) Hz
    (1, "1st torsion", 22.10, 22.60),
    (2, "1st bending", 24.04, 24.13),
    (3, "torsion", 27.88, 27.05),
    (4, "torsion", 35.42, 34.41),
    (5, "torsion", 42.30, 43.38),
    (6, "rear torsion", 47.90, 51.39),
    (7, "rear torsion", 56.72, 63.66),
)
STIFF_MODE_HZ = 110.0  # where the lumps' remaining (untargeted) modes are placed
MOUNT_INBOARD_MM = 320.0  # suspension-mount lumps: inboard of the wheel centre ...
MOUNT_ABOVE_MM = 150.0  # ... and above it (about the centroid of the paper car's mounts)


@dataclass(frozen=True)
class Lump:
    """A lumped mass of the body: name, position (mm, body frame), mass (kg)."""

    name: str
    pos_mm: tuple[float, float, float]
    mass_kg: float


def layout(vehicle) -> list[Lump]:
    """Lumps for a vehicle: ``[[body.flex.lumps]]`` of its file (a sensor lump sits at its
    sensor), or, for a file that lists none, the built-in layout placed on its wheel centres
    and sensors (the layout the built-in file lists).

    Masses are our assumption (about 40 % of the sprung mass). Suspension mounts sit
    inboard of and above each wheel centre (the body-side hardpoints are sites on them);
    the five sensor lumps at the sensor positions; the rear-left seat mirrors the VIP seat.
    """
    listed = vehicle.body.flex.get("lumps")
    if listed is not None:
        return [Lump(l["name"], l["pos_mm"] if "pos_mm" in l else vehicle.sensors[l["name"]], l["mass_kg"])
                for l in listed]
    front, rear = vehicle.axle("front"), vehicle.axle("rear")
    xf, xr = front.hardpoints["wheel_centre"][0], rear.hardpoints["wheel_centre"][0]

    def mount(axle) -> np.ndarray:
        # Inboard of and above the wheel centre: a place set by the car, not by the DPs, so
        # moving a body-side hardpoint moves its site on the lump, never the body's mass.
        wc = np.array(axle.hardpoints["wheel_centre"])
        return wc + np.array([0.0, -MOUNT_INBOARD_MM, MOUNT_ABOVE_MM])

    fm, rm = mount(front), mount(rear)
    s = vehicle.sensors
    lumps = []
    for side, sign in (("left", -1.0), ("right", 1.0)):
        lumps.append(Lump(f"front_{side}_mount", (fm[0], sign * fm[1], fm[2]), 45.0))
        lumps.append(Lump(f"rear_{side}_mount", (rm[0], sign * rm[1], rm[2]), 40.0))
        lumps.append(Lump(f"front_{side}_end", (xf - 650.0, sign * 550.0, 250.0), 20.0))
        lumps.append(Lump(f"rear_{side}_end", (xr + 750.0, sign * 550.0, 400.0), 20.0))
    vip = s["vip"]
    lumps += [
        Lump("engine", (xf - 150.0, 0.0, 350.0), 140.0),
        Lump("driver", s["driver"], 25.0),
        Lump("passenger", s["passenger"], 25.0),
        Lump("vip", vip, 25.0),
        Lump("rear_left_seat", (vip[0], -vip[1], vip[2]), 25.0),
        Lump("floor", s["floor"], 30.0),
        Lump("steering", s["steering"], 12.0),
    ]
    return lumps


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


def mac(a: np.ndarray, b: np.ndarray) -> float:
    """Modal assurance criterion of two shape vectors (1 = same shape)."""
    return float((a @ b) ** 2 / ((a @ a) * (b @ b)))
