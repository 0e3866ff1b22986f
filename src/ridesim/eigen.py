"""The symmetric generalized eigenproblem K v = lam M v (M positive definite) in numpy alone: what
scipy.linalg.eigh(k, m) gives, without importing scipy (~0.4 s) on a run's path."""
from __future__ import annotations

import numpy as np


def generalized_eigh(k: np.ndarray, m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(lam ascending, v with v^T M v = I, one column per mode) of K v = lam M v, through the
    Cholesky factor M = L L^T: (L^-1 K L^-T) y = lam y, v = L^-T y."""
    chol = np.linalg.cholesky(m)
    a = np.linalg.solve(chol, np.linalg.solve(chol, k).T)
    lam, y = np.linalg.eigh(0.5 * (a + a.T))
    return lam, np.linalg.solve(chol.T, y)
