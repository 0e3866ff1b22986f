"""Table 14 of the paper: the body's free-free modes, measured (modal test) and modelled (ADAMS).

The lumped body (``ridesim.bodies``) is tuned to one of its two frequency columns, the one the
vehicle file's ``[body.flex] target`` names.
"""
from __future__ import annotations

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
#: The frequency columns of TABLE14 (after mode and shape), as ``[body.flex] target`` names them.
TARGETS = ("test", "paper_model")


def target_hz(target: str) -> tuple[float, ...]:
    """Table 14's frequencies (Hz) of the column ``target`` (one of TARGETS), in mode order."""
    col = 2 + TARGETS.index(target)
    return tuple(row[col] for row in TABLE14)
