"""Road input of a run: the height (and its rate) under each tyre against time.

Each wheel travels the road at the run's constant speed (held by the chassis servo),
so the road under corner c at time t is at distance d_c(t) = v t - (x_c - x_front),
x along the car. The height there is the tyre's effective profile (tandem elliptical
cam envelope of tyre.py, the axle's own tyre radius) or, for the point follower, the
raw profile. These series are the tyre actuators' controls: no Python in the step loop.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ridesim import roads, tyre
from ridesim.vehicle import Vehicle, si

ROAD_DX_M = 0.0025  # sampling of the road before enveloping
CORNER_TRACKS = {"fl": ("front", "left"), "fr": ("front", "right"), "rl": ("rear", "left"), "rr": ("rear", "right")}


@dataclass(frozen=True)
class RoadInput:
    """Per corner: road height (m) and rate (m/s) at each step time t (s)."""

    road: roads.Road
    t: np.ndarray
    height: dict[str, np.ndarray]
    rate: dict[str, np.ndarray]


def corner_offset_m(vehicle: Vehicle, corner: str) -> float:
    """How far behind the front contact point a corner's contact point is (m)."""
    axle = CORNER_TRACKS[corner][0]
    xf = vehicle.axle("front").hardpoints["tyre_contact"][0]
    return float(si(vehicle.axle(axle).hardpoints["tyre_contact"][0] - xf))


def effective_heights(vehicle: Vehicle, road: roads.Road, d: np.ndarray, model: str) -> dict[tuple[str, str], np.ndarray]:
    """Heights each (axle, track) feels on the distance grid d (m)."""
    out = {}
    for axle in ("front", "rear"):
        radius = float(si(vehicle.axle(axle).tyre.free_radius_mm))
        for track in roads.TRACKS:
            h = np.asarray(road.height(d, track), dtype=float)
            if model == "envelope":
                h = tyre.effective_profile(d, h, tyre.TandemCamParams(radius=radius))[0]
            out[(axle, track)] = h
    return out


def road_input(vehicle: Vehicle, road_spec, speed_mps: float, t: np.ndarray, model: str) -> RoadInput:
    road = roads.road_from_spec(road_spec)
    behind = max(corner_offset_m(vehicle, c) for c in CORNER_TRACKS) + 1.0
    d = np.arange(-behind, speed_mps * t[-1] + 1.0 + ROAD_DX_M, ROAD_DX_M)
    heights = effective_heights(vehicle, road, d, model)
    h_out, r_out = {}, {}
    for c, key in CORNER_TRACKS.items():
        dc = speed_mps * t - corner_offset_m(vehicle, c)
        h_out[c] = np.interp(dc, d, heights[key])
        r_out[c] = np.interp(dc, d, np.gradient(heights[key], d)) * speed_mps
    return RoadInput(road, t, h_out, r_out)
