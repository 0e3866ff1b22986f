"""Test modes against the model's: point matching, MAC matrix, pairing, frequency errors.

Test nodes go to the nearest model body point (sensors and body-side hardpoints, or the FE
nodes they are mapped to) within a tolerance (mm); each distance is reported. The MAC matrix
(rows: test modes, columns: model modes) is taken over the translations at the matched points;
pairs are the one-to-one assignment of largest total MAC (Hungarian method), so the pairing
follows the shapes, not the order. A table of frequencies has no shapes: it pairs by order.
Errors: error_hz = model - test, error_pct = (model - test) / test in %.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import linear_sum_assignment

from ridesim import inputs
from ridesim.errors import UserError
from ridesim.bodies.free_modes import mac

DEFAULT_TOLERANCE_MM = 50.0  # as [body.flex] node_tolerance_mm


@dataclass(frozen=True)
class Match:
    node: int  # test node number
    point: str  # model point name
    distance_mm: float


def match_points(nodes_mm: dict[int, np.ndarray], node_ids: list[int], points_mm: dict[str, np.ndarray],
                 tolerance_mm: float, origin: str) -> list[Match]:
    """Each test node of ``node_ids`` -> its nearest model point, refused beyond ``tolerance_mm``."""
    names = list(points_mm)
    xyz = np.array([points_mm[n] for n in names])
    out = []
    for node in node_ids:
        d = np.linalg.norm(xyz - nodes_mm[node], axis=1)
        k = int(np.argmin(d))
        if d[k] > tolerance_mm:
            raise UserError(f"{origin}: test node {node} at {np.round(nodes_mm[node], 1).tolist()} mm is {d[k]:.1f} mm "
                            f"from the nearest model point ({names[k]}); expected within {tolerance_mm:g} mm "
                            "(--tolerance)")
        out.append(Match(node, names[k], float(d[k])))
    return out


def mac_matrix(test: np.ndarray, model: np.ndarray) -> np.ndarray:
    """MAC of every test shape (rows) with every model shape (columns); shapes (modes, ...)."""
    a, b = test.reshape(len(test), -1), model.reshape(len(model), -1)
    return np.array([[mac(x, y) for y in b] for x in a])


def pair(test_hz, model_hz, macs: np.ndarray | None = None) -> list[dict]:
    """Pairs (indices from 0 in the given order): by largest total MAC, or by order without shapes."""
    if macs is None:
        rows = cols = np.arange(min(len(test_hz), len(model_hz)))
    else:
        rows, cols = linear_sum_assignment(-macs)
    out = []
    for i, j in zip(rows, cols):
        t, m = float(test_hz[i]), float(model_hz[j])
        out.append({"test": int(i), "model": int(j), "test_hz": t, "model_hz": m, "error_hz": m - t,
                    "error_pct": 100.0 * (m - t) / t, "mac": None if macs is None else float(macs[i, j])})
    return out


def read_table(path) -> np.ndarray:
    """Test frequencies (Hz) from a plain table: one number per line, or CSV with a ``test_hz``
    column; ``#`` starts a comment."""
    import csv
    import io

    text = inputs.read_text(path, "table of test frequencies")
    lines = [ln.split("#", 1)[0].strip() for ln in text.splitlines()]
    lines = [ln for ln in lines if ln]
    if not lines:
        raise UserError(f"{path}: no frequencies; expected one test frequency (Hz) per line or a test_hz column")
    rows = list(csv.reader(io.StringIO("\n".join(lines))))
    head = [c.strip().lower() for c in rows[0]]
    col, body = (head.index("test_hz"), rows[1:]) if "test_hz" in head else (0, rows)
    if "test_hz" not in head and any(len(r) != 1 for r in rows):
        raise UserError(f"{path}: rows of several columns without a header naming test_hz; expected one number per "
                        "line or a CSV header with a test_hz column")
    out = []
    for n, r in enumerate(body, 2 if body is not rows else 1):
        try:
            f = float(r[col])
        except (ValueError, IndexError):
            raise UserError(f"{path}: row {n}: {inputs.shorten(','.join(r))}; expected a frequency in Hz") from None
        if not (np.isfinite(f) and f > 0):
            raise UserError(f"{path}: row {n}: frequency {f!r}; expected a positive number of Hz")
        out.append(f)
    if not out:
        raise UserError(f"{path}: no frequencies below the header; expected one row per test mode")
    return np.array(out)
