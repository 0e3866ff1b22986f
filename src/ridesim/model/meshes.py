"""Visual meshes for the generated model: tyre torus, body shell (binary STL). No collision.

Made with numpy: the same vertices and triangles as trimesh.creation's torus and boxes (a run
builds its model with them, and importing trimesh and the scipy it pulls in took ~0.5 s of
each run's start-up); tests/test_mjcf.py compares them with trimesh's."""
from __future__ import annotations

from functools import lru_cache

import numpy as np

from ridesim.vehicle.reader import si

_STL_RECORD = np.dtype([("normal", "<f4", 3), ("vertices", "<f4", (3, 3)), ("attr", "<u2")])
# trimesh.creation.box's corners (unit cube, -0.5..0.5) and triangles (outward)
_BOX_CORNERS = np.array([[i >> 2 & 1, i >> 1 & 1, i & 1] for i in range(8)], dtype=float) - 0.5
_BOX_FACES = np.array([[1, 3, 0], [4, 1, 0], [0, 3, 2], [2, 4, 0], [1, 7, 3], [5, 1, 4], [5, 7, 1], [3, 7, 2],
                       [6, 4, 2], [2, 7, 6], [6, 5, 4], [7, 5, 6]])


def stl(vertices: np.ndarray, faces: np.ndarray) -> bytes:
    """Binary STL of a triangle mesh (vertices in m, faces as vertex indices, outward)."""
    tri = vertices[faces]
    normal = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    rec = np.zeros(len(faces), dtype=_STL_RECORD)
    rec["normal"], rec["vertices"] = normal / np.linalg.norm(normal, axis=1, keepdims=True) + 0.0, tri  # no -0
    return bytes(80) + np.uint32(len(faces)).tobytes() + rec.tobytes()


def torus(major_m: float, minor_m: float, major_sections: int, minor_sections: int) -> tuple[np.ndarray, np.ndarray]:
    """(vertices, faces) of a torus around Z: rings of ``minor_sections`` vertices (from the
    outer equator, counter-clockwise about the tube) at ``major_sections`` angles."""
    phi = np.linspace(0.0, 2 * np.pi, minor_sections + 1)[:-1]
    theta = np.linspace(0.0, 2 * np.pi, major_sections + 1)[:-1]
    radius, height = major_m + minor_m * np.cos(phi), minor_m * np.sin(phi)
    around = np.column_stack((np.cos(theta), np.sin(theta)))
    vertices = np.column_stack((np.repeat(around, minor_sections, axis=0) * np.tile(radius, major_sections)[:, None],
                                np.tile(height, major_sections)))
    j = np.arange(minor_sections)
    jn = (j + 1) % minor_sections
    ahead = j + minor_sections  # the same vertex on the next ring
    quad = np.stack([np.stack([j, ahead, jn], 1), np.stack([jn, ahead, jn + minor_sections], 1)], 1).reshape(-1, 3)
    faces = (quad[None] + (np.arange(major_sections) * minor_sections)[:, None, None]).reshape(-1, 3) % len(vertices)
    return vertices, faces


def _box(extents_m, centre_m) -> tuple[np.ndarray, np.ndarray]:
    return _BOX_CORNERS * np.asarray(extents_m, dtype=float) + np.asarray(centre_m, dtype=float), _BOX_FACES


@lru_cache(maxsize=8)  # the same few sizes for every car of a study
def tyre(radius_m: float, width_m: float) -> tuple[str, bytes]:
    """Torus-like tyre around the Y (spin) axis; file name encodes its size (mm)."""
    tube = 0.5 * width_m
    v, f = torus(radius_m - tube, tube, 48, 16)
    c, s = np.cos(np.pi / 2), np.sin(np.pi / 2)  # its axis from Z to Y: +90 deg about X
    v = np.column_stack((v[:, 0], c * v[:, 1] - s * v[:, 2], s * v[:, 1] + c * v[:, 2]))
    return f"tyre_{round(radius_m * 1e3)}x{round(width_m * 1e3)}.stl", stl(v, f)


def body_shell(vehicle) -> tuple[str, bytes]:
    """A rounded box spanning the wheelbase with overhangs, at the body's height, in the body frame."""
    xf = vehicle.axle("front").hardpoints["wheel_centre"][0]
    xr = vehicle.axle("rear").hardpoints["wheel_centre"][0]
    return _shell(float(xf), float(xr), float(vehicle.axle("front").hardpoints["wheel_centre"][1]))


@lru_cache(maxsize=8)
def _shell(xf: float, xr: float, half_track: float) -> tuple[str, bytes]:
    length, width, height = (xr - xf) + 1900.0, 2.0 * half_track + 150.0, 1000.0
    centre = np.array([(xf + xr) / 2.0 + 100.0, 0.0, 550.0])
    lower = _box(si([length, width, 0.55 * height]), si(centre + [0.0, 0.0, -0.22 * height]))
    cabin = _box(si([0.5 * length, 0.9 * width, 0.45 * height]), si(centre + [150.0, 0.0, 0.28 * height]))
    vertices = np.vstack([lower[0], cabin[0]])
    return "body_shell.stl", stl(vertices, np.vstack([lower[1], cabin[1] + len(lower[0])]))
