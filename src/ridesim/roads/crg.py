"""ASAM OpenCRG roads through pycrg: a ``.crg`` file as a two-track road, any road as a ``.crg`` file.

Reading (``crg:path=FILE.crg[,offset_m=D][,start_m=U]``): OpenCRG (the C library, through
pycrg) loads the file, applies its modifiers and evaluates the surface at (u, v): u along the
reference line, v lateral, positive to the left. The car drives along +u with its front axle
at u = start_m at t = 0 (default: the road's start u_min, 0 in most files): distance x (m)
of ridesim's roads is u - start_m, so an obstacle 50 m down a road is met after
50 m - start_m. Its centreline runs at
v = offset_m (default 0, the reference line), each wheel track at offset_m +- the axle's
half track (the y of its contact centre), left track at the larger v. Heights are the
surface elevation relative to the reference line's elevation at the road's start, so a
file's absolute altitude does not lift the car; slope and banking are kept. Before the
start and past the end the heights are held at the end values (like a CSV profile).

Writing (``ridesim road export``): the road is sampled every ``du`` from x = 0 on its two
tracks and written with ``pycrg.write`` (straight reference line, KRBI: single-precision
heights as OpenCRG keeps them anyway); the long sections sit at +-each axle's half track
(right track's heights at v < 0, left track's at v > 0) plus one 0.5 m outside, so
reading the file back at the same vehicle's tracks gives the sampled heights.
"""
from __future__ import annotations

import math
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ridesim import inputs
from ridesim.errors import UserError
from ridesim.files import atomic_path
from ridesim.roads.profiles import (BarCleat, CsvProfile, HaversineBump, Iso8608, Pothole, Road, RoadError, Step,
                                    _check_track)

#: The OpenCRG data formats (the ``#:`` line of ``$KD_DEFINITION``).
CRG_FORMATS = ("KRBI", "KDBI", "LRFI", "LDFI")
#: Largest CRG file read (bytes): a 1 km road every 1 mm on 10 long sections in text is ~200 MB.
MAX_CRG_BYTES = 1 << 30
#: Lateral position (m) of a track when no vehicle gives one (e.g. a plot of the raw road).
DEFAULT_HALF_TRACK_M = 0.77
#: Long sections written this far (m) outside the outermost track.
EXPORT_MARGIN_M = 0.5
#: Default sampling of an exported road (m): the run's own road sampling (road_input.ROAD_DX_M).
EXPORT_DU_M = 0.0025
#: Road written past the last feature of a bar, bump, step or pothole (m).
EXPORT_RUNOUT_M = 10.0


@dataclass(frozen=True)
class CrgRoad(Road):
    """An OpenCRG road file evaluated by OpenCRG (pycrg); see the module docstring."""

    path: str | os.PathLike
    offset_m: float = 0.0
    start_m: float | None = None  # u (m) of the front axle at t = 0; None: the road's start
    _dataset: object = field(init=False, repr=False, compare=False)
    _cp: object = field(init=False, repr=False, compare=False)
    _u: tuple = field(init=False, repr=False, compare=False)
    _v: tuple = field(init=False, repr=False, compare=False)
    _z0: float = field(init=False, repr=False, compare=False)

    def __post_init__(self):
        import pycrg

        path = Path(self.path)
        object.__setattr__(self, "path", path)
        if isinstance(self.offset_m, bool) or not isinstance(self.offset_m, (int, float)) \
                or not math.isfinite(self.offset_m):
            raise RoadError(f"offset_m must be a finite number (m, positive to the left), found {self.offset_m!r}")
        try:
            inputs.check_input_file(path, "OpenCRG road file", MAX_CRG_BYTES)  # no FIFO, device, folder
        except UserError as err:
            raise RoadError(str(err)) from None
        try:
            fmt = pycrg.read_header(path).data_format
            dataset = pycrg.DataSet.open(path)
        except (pycrg.OpenCRGError, OSError, UnicodeError, ValueError) as err:
            raise RoadError(f"{path}: not a readable OpenCRG file: {' '.join(str(err).split())}") from None
        if fmt not in CRG_FORMATS:  # OpenCRG itself would guess; a file that says something else is refused
            dataset.close()
            raise RoadError(f"{path}: $KD_DEFINITION data format #:{fmt}, expected one of "
                            f"{', '.join(CRG_FORMATS)}")
        cp = dataset.create_contact_point()
        u, v = dataset.u_range(), dataset.v_range()
        object.__setattr__(self, "_dataset", dataset)
        object.__setattr__(self, "_cp", cp)
        object.__setattr__(self, "_u", tuple(map(float, u)))
        object.__setattr__(self, "_v", tuple(map(float, v)))
        object.__setattr__(self, "_z0", float(dataset.grid().ref_z[0]))
        if not (np.isfinite(self._u).all() and self._u[1] > self._u[0]):
            raise RoadError(f"{path}: the road has no length (u {u[0]:g}..{u[1]:g} m)")
        if self.start_m is None:
            object.__setattr__(self, "start_m", self._u[0])
        elif isinstance(self.start_m, bool) or not isinstance(self.start_m, (int, float)) \
                or not self._u[0] <= self.start_m <= self._u[1]:
            raise RoadError(f"{path}: start_m: found {self.start_m!r}, expected the u of the front axle at t = 0 "
                            f"within the road, {self._u[0]:g}..{self._u[1]:g} m")

    def __reduce__(self):  # the pycrg handles cannot be pickled: reload the file
        return (CrgRoad, (str(self.path), self.offset_m, self.start_m))

    @property
    def length(self) -> float:
        """Length of the road ahead of the front axle's start (m): u_max - start_m."""
        return self._u[1] - self.start_m

    def lateral(self, track: str, half_track_m: float | None) -> float:
        """v (m, positive left) at which ``track`` runs for a vehicle of this half track (m)."""
        ht = DEFAULT_HALF_TRACK_M if half_track_m is None else float(half_track_m)
        v = self.offset_m + (ht if track == "left" else -ht)
        if not self._v[0] - 1e-9 <= v <= self._v[1] + 1e-9:
            raise RoadError(f"{self.path}: the {track} track runs at v = {v:+.3f} m (offset_m {self.offset_m:g}, "
                            f"half track {ht:.3f} m), outside the road's width v {self._v[0]:g}..{self._v[1]:g} m")
        return v

    def height(self, x, track: str, half_track_m: float | None = None) -> np.ndarray:
        """Height (m) of ``track`` at distances ``x`` (m) from the road's start; ``half_track_m``: see lateral."""
        _check_track(track)
        x = np.asarray(x, dtype=float)
        u = np.clip(self.start_m + x, self._u[0], self._u[1])
        z = self._cp.uv_to_z_many(u, np.full_like(u, self.lateral(track, half_track_m)))
        if not np.isfinite(z).all():
            raise RoadError(f"{self.path}: OpenCRG gives no height on the {track} track at "
                            f"x = {float(x[~np.isfinite(z)][0]):g} m")
        return z - self._z0

    def _track_height(self, x, track):
        return self.height(x, track)

    def describe(self):
        inc = self._dataset.increments()
        return (f"OpenCRG road {self.path} (u {self._u[0]:g}..{self._u[1]:g} m, start at u = {self.start_m:g} m, "
                f"du {inc[0] * 1e3:g} mm, width v {self._v[0]:g}..{self._v[1]:g} m, centreline at v = {self.offset_m:g} m)")


def extent_m(road: Road) -> float:
    """How far (m, from x = 0) a road has anything to export."""
    if isinstance(road, (BarCleat, HaversineBump, Pothole)):
        return road.position + road.length + EXPORT_RUNOUT_M
    if isinstance(road, Step):
        return road.position + EXPORT_RUNOUT_M
    if isinstance(road, Iso8608):
        return road.length
    if isinstance(road, CsvProfile):
        return max(float(road._x[-1]), 1.0)
    if isinstance(road, CrgRoad):
        return road.length
    raise RoadError(f"cannot tell the length of {road.describe()}; give it (length_m)")


def write_crg(road: Road, path, half_tracks_m=(DEFAULT_HALF_TRACK_M,), du_m: float = EXPORT_DU_M,
              length_m: float | None = None, comment: str = "") -> dict:
    """Write ``road`` as an OpenCRG file (atomically); returns what was written (u, v, sizes).

    ``half_tracks_m``: the tracks (m) of the vehicle it is for, one per axle; ``du_m`` the
    sampling along the road (m); ``length_m`` the road written (default: see extent_m).
    """
    import pycrg

    if not (math.isfinite(du_m) and 1e-4 <= du_m <= 1.0):
        raise RoadError(f"du: found {du_m * 1e3:g} mm, expected 0.1..1000 mm")
    length = extent_m(road) if length_m is None else float(length_m)
    if not (math.isfinite(length) and length >= 2 * du_m):
        raise RoadError(f"length: found {length:g} m, expected a finite length of at least two steps")
    n = int(math.floor(length / du_m + 1e-9)) + 1
    if n > 5_000_000:
        raise RoadError(f"{n} cross sections ({length:g} m every {du_m * 1e3:g} mm) is too many; "
                        "give a larger du or a shorter length")
    x = du_m * np.arange(n)
    hts = sorted({round(float(h), 6) for h in half_tracks_m})
    if not hts or hts[0] <= 0:
        raise RoadError(f"half tracks must be positive, found {half_tracks_m!r}")
    cols, v = [], []
    for h in [hts[-1] + EXPORT_MARGIN_M] + hts[::-1]:  # right side, outermost first (increasing v)
        v.append(-h)
        cols.append(_height(road, x, "right", h))
    for h in hts + [hts[-1] + EXPORT_MARGIN_M]:
        v.append(h)
        cols.append(_height(road, x, "left", h))
    z = np.column_stack(cols)
    lines = [f"ridesim road: {road.describe()}", f"sampled every {du_m * 1e3:g} mm from x = 0 m; right track at "
             "v < 0, left at v > 0 (m)"] + ([comment] if comment else [])
    with atomic_path(path) as tmp:
        try:
            pycrg.write(tmp, z, du=du_m, v=np.array(v), comment=[ln[:72] for ln in lines])
        except ValueError as err:
            raise RoadError(f"{path}: cannot write this road as OpenCRG: {err}") from None
    return {"path": str(path), "length_m": float(x[-1]), "du_m": du_m, "cross_sections": n,
            "v_m": [float(a) for a in v]}


def _height(road: Road, x: np.ndarray, track: str, half_track: float) -> np.ndarray:
    if isinstance(road, CrgRoad):
        return road.height(x, track, half_track)
    return road.height(x, track)
