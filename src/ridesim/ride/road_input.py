"""Road input of a run: the height (its rate, and its slope) under each tyre against time.

Each wheel travels the road at the run's constant speed (held by the chassis servo),
so the road under corner c at time t is at distance d_c(t) = v t - (x_c - x_front),
x along the car. The height there is the tyre's effective profile (tandem elliptical
cam envelope of tyre.py: for ``envelope`` circular cams of the axle's tyre radius, for
``rigid_ring`` the .tir file's elliptical cams at the static load) or, for the point
follower, the raw profile; the slope is the cams' effective forward slope (the raw
gradient for the point follower). These series are the tyre inputs (controls and, for
the rigid ring, the anchors of its normal force): no Python in the step loop.
"""
from __future__ import annotations

import json
import threading
from collections import OrderedDict
from dataclasses import dataclass

import numpy as np

from ridesim.ride import tyre
from ridesim import roads
from ridesim.roads.crg import CrgRoad
from ridesim.vehicle.reader import Vehicle, si

ROAD_DX_M = 0.0025  # sampling of the road before enveloping
CORNER_TRACKS = {"fl": ("front", "left"), "fr": ("front", "right"), "rl": ("rear", "left"), "rr": ("rear", "right")}


@dataclass(frozen=True)
class RoadInput:
    """Per corner: road height (m), its rate (m/s) and forward slope (-) at each step time t (s)."""

    road: roads.Road
    t: np.ndarray
    height: dict[str, np.ndarray]
    rate: dict[str, np.ndarray]
    slope: dict[str, np.ndarray]


def corner_offset_m(vehicle: Vehicle, corner: str) -> float:
    """How far behind the front contact point a corner's contact point is (m)."""
    axle = CORNER_TRACKS[corner][0]
    xf = vehicle.axle("front").design_contact_mm[0]
    return float(si(vehicle.axle(axle).design_contact_mm[0] - xf))


def cam_params(vehicle: Vehicle, axle: str, track: str = "left") -> tyre.TandemCamParams:
    """The tandem cams of an axle's tyre model on one track: circles of the free radius
    (``envelope``) or the .tir file's ellipses at that corner's static load (``rigid_ring``)."""
    t = vehicle.axle(axle).tyre
    radius = float(si(t.free_radius_mm))
    if t.model != "rigid_ring":
        return tyre.TandemCamParams(radius=radius)
    from ridesim.model.builder import static_load

    a, b, c_exp, l_s = t.ring().cams(static_load(vehicle, axle, track))
    return tyre.TandemCamParams(radius=radius, a=a, b=b, c_exp=c_exp, l_s=l_s)


def effective_heights(vehicle: Vehicle, road: roads.Road, d: np.ndarray, road_key: str | None = None
                      ) -> dict[tuple[str, str], tuple[np.ndarray, np.ndarray]]:
    """Effective height (m) and forward slope (-) each (axle, track) feels on the distance grid d (m).

    ``road_key``: a text that identifies ``road`` (its spec); given, each profile is
    computed once per (road, cams, grid, model) in this process and reused (the
    profile is a pure function of these, so the numbers are the same; arrays read-only).
    """
    out = {}
    for axle in ("front", "rear"):
        model = vehicle.axle(axle).tyre.model
        half_track = float(si(vehicle.axle(axle).design_contact_mm[1]))  # where a CRG road is read
        for track in roads.TRACKS:
            cams = cam_params(vehicle, axle, track)
            key = None if road_key is None else (road_key, cams, d[0], d[-1], d.size, track, model)
            hs = _PROFILES.get(key) if key is not None else None
            if hs is None:
                h = np.asarray(road.height(d, track, half_track), dtype=float)
                hs = tyre.point_follower(d, h) if model == "point" else tyre.effective_profile(d, h, cams)
                if key is not None:
                    hs = _PROFILES.put(key, hs)
            out[(axle, track)] = hs
    return out


class _ProfileCache:
    """A small LRU of enveloped road profiles (thread-safe; values made read-only)."""

    def __init__(self, size: int = 32):
        self.size, self.items, self.lock = size, OrderedDict(), threading.Lock()

    def get(self, key):
        with self.lock:
            h = self.items.get(key)
            if h is not None:
                self.items.move_to_end(key)
            return h

    def put(self, key, hs: tuple[np.ndarray, ...]) -> tuple[np.ndarray, ...]:
        hs = tuple(np.array(h, dtype=float) for h in hs)
        for h in hs:
            h.flags.writeable = False
        with self.lock:
            self.items[key] = hs
            while len(self.items) > self.size:
                self.items.popitem(last=False)
        return hs

    def clear(self) -> None:
        with self.lock:
            self.items.clear()


_PROFILES = _ProfileCache()


def _road_key(road_spec, road: roads.Road) -> str | None:
    """A cache key for a road spec; None for a road read from a file (the file may change)."""
    if isinstance(road, (roads.CsvProfile, CrgRoad)) or isinstance(road_spec, roads.Road):
        return None
    try:
        return json.dumps(road_spec, sort_keys=True) if isinstance(road_spec, dict) else f"str:{road_spec}"
    except (TypeError, ValueError):
        return None


def road_input(vehicle: Vehicle, road_spec, speed_mps: float, t: np.ndarray) -> RoadInput:
    """Each corner's road input at the step times t (s), by its axle's tyre model; ``road_spec``:
    a spec (str, dict) or a Road."""
    road = road_spec if isinstance(road_spec, roads.Road) else roads.road_from_spec(road_spec)
    behind = max(corner_offset_m(vehicle, c) for c in CORNER_TRACKS) + 1.0
    d = np.arange(-behind, speed_mps * t[-1] + 1.0 + ROAD_DX_M, ROAD_DX_M)
    profiles = effective_heights(vehicle, road, d, _road_key(road_spec, road))
    h_out, r_out, s_out = {}, {}, {}
    for c, key in CORNER_TRACKS.items():
        dc = speed_mps * t - corner_offset_m(vehicle, c)
        h, slope = profiles[key]
        h_out[c] = np.interp(dc, d, h)
        r_out[c] = np.interp(dc, d, np.gradient(h, d)) * speed_mps
        s_out[c] = np.interp(dc, d, slope)
    return RoadInput(road, t, h_out, r_out, s_out)
