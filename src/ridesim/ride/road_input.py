"""Road input of a run: the height (its rate, and its slope) under each tyre against time.

Each wheel travels the road at the run's constant speed (held by the chassis servo),
so the road under corner c at time t is at distance d_c(t) = v t - (x_c - x_front),
x along the car. The height and slope there are what the axle's tyre model makes of the
road (its ``enveloping``: tandem cams of tyres/cams.py, or the raw profile and its
gradient), at the corner's static load where the model needs one. These series are the
tyre inputs (controls and road frames, ride.run_inputs): no Python in the step loop.
"""
from __future__ import annotations

import json
import threading
from collections import OrderedDict
from dataclasses import dataclass

import numpy as np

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


def enveloping(vehicle: Vehicle, axle: str, track: str = "left"):
    """What an axle's tyre model makes of the road on one track (its ``enveloping``, at that
    corner's static load where it needs one): f(x, h) -> (height, slope)."""
    from ridesim.model.builder import static_load

    tyre = vehicle.axle(axle).tyre
    return tyre.kind.enveloping(tyre, lambda: static_load(vehicle, axle, track))


def effective_heights(vehicle: Vehicle, road: roads.Road, d: np.ndarray, road_key: str | None = None
                      ) -> dict[tuple[str, str], tuple[np.ndarray, np.ndarray]]:
    """Effective height (m) and forward slope (-) each (axle, track) feels on the distance grid d (m).

    ``road_key``: a text that identifies ``road`` (its spec); given, each profile is
    computed once per (road, enveloping, grid) in this process and reused (the
    profile is a pure function of these, so the numbers are the same; arrays read-only).
    """
    out, done = {}, []  # done: (enveloping, heights, profile) of this call (a road alike on both tracks: once)
    for axle in ("front", "rear"):
        half_track = float(si(vehicle.axle(axle).design_contact_mm[1]))  # where a CRG road is read
        for track in roads.TRACKS:
            env = enveloping(vehicle, axle, track)
            key = None if road_key is None else (road_key, env, d[0], d[-1], d.size, track)
            hs = _PROFILES.get(key) if key is not None else None
            if hs is None:
                h = np.asarray(road.height(d, track, half_track), dtype=float)
                hs = next((p for e, g, p in done if e == env and np.array_equal(g, h)), None)
                if hs is None:
                    hs = env(d, h)
                    done.append((env, h, hs))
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
