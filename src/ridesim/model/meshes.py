"""Visual meshes (trimesh) for the generated model: tyre torus, body shell. No collision."""
from __future__ import annotations

from functools import lru_cache

import numpy as np
import trimesh

from ridesim.vehicle.reader import si


def _stl(mesh: trimesh.Trimesh) -> bytes:
    return mesh.export(file_type="stl")


@lru_cache(maxsize=8)  # the same few sizes for every car of a study
def tyre(radius_m: float, width_m: float) -> tuple[str, bytes]:
    """Torus-like tyre around the Y (spin) axis; file name encodes its size (mm)."""
    tube = 0.5 * width_m
    mesh = trimesh.creation.torus(major_radius=radius_m - tube, minor_radius=tube, major_sections=48,
                                  minor_sections=16)
    mesh.apply_transform(trimesh.transformations.rotation_matrix(np.pi / 2, [1, 0, 0]))
    return f"tyre_{round(radius_m * 1e3)}x{round(width_m * 1e3)}.stl", _stl(mesh)


def body_shell(vehicle) -> tuple[str, bytes]:
    """A rounded box spanning the wheelbase with overhangs, at the body's height, in the body frame."""
    xf = vehicle.axle("front").hardpoints["wheel_centre"][0]
    xr = vehicle.axle("rear").hardpoints["wheel_centre"][0]
    return _shell(float(xf), float(xr), float(vehicle.axle("front").hardpoints["wheel_centre"][1]))


@lru_cache(maxsize=8)
def _shell(xf: float, xr: float, half_track: float) -> tuple[str, bytes]:
    length, width, height = (xr - xf) + 1900.0, 2.0 * half_track + 150.0, 1000.0
    centre = np.array([(xf + xr) / 2.0 + 100.0, 0.0, 550.0])
    lower = trimesh.creation.box(extents=si([length, width, 0.55 * height]))
    lower.apply_translation(si(centre + [0.0, 0.0, -0.22 * height]))
    cabin = trimesh.creation.box(extents=si([0.5 * length, 0.9 * width, 0.45 * height]))
    cabin.apply_translation(si(centre + [150.0, 0.0, 0.28 * height]))
    shell = trimesh.util.concatenate([lower, cabin])
    return "body_shell.stl", _stl(shell)
