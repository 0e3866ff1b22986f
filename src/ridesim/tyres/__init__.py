"""Tyre models: each one object (base.TyreModel) that owns its [tyre] keys, checks, MJCF part,
integrator and step, road input, forces and warnings; ``TYRES`` lists them. The builder, the
runs, the linear model and the CLI's choices read the registry and call the tyre's ``kind``;
a new model is its own module plus its name in ``TYRES``' list. The .tir reader (tir), the vertical
characteristic (vertical), the rigid ring's parameters (ring_parameters) and MuJoCo elements
(ring_mjcf) and the tandem-cam enveloping (cams) are the models' shared parts.

No module here imports MuJoCo at import time (``ridesim --help`` reads the registry).
"""
from __future__ import annotations

from typing import Any

from ridesim.registry import Registry
from ridesim.tyres.base import Tyre, TyreModel, frame_tilt, read_model, stepping, tilted

__all__ = ["DEFAULT", "SPRING", "TYRES", "Tyre", "TyreModel", "built", "frame_tilt", "read", "stepping", "tilted"]

#: Tyre model name (the vehicle file's [tyre] ``model``, ``--tyre``) -> its model.
TYRES: Registry[TyreModel] = Registry.of_modules("tyre model", __name__, ("rigid_ring", "envelope", "point"), "TYRE")
#: The model of a [tyre] table without ``model``.
DEFAULT = TYRES["envelope"]
#: The radial spring with no DOFs of its own, for studies that want it whatever the car's (the quarter car).
SPRING = TYRES["envelope"]


def read(rd, d: Any, path: str, masses: dict) -> Tyre:
    """The [tyre] table at ``path`` read by the model it names (``masses``: the axle's)."""
    return read_model(rd, d, path, TYRES, DEFAULT).read(rd, d, path, masses)


def built(model, c: str) -> TyreModel:
    """The model whose elements corner ``c`` of a compiled MuJoCo model carries (models built alike
    take the same inputs)."""
    return next(k for k in TYRES.values() if k.built_on(model, c))
