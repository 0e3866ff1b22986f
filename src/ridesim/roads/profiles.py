"""Road profiles: height h (m) of the left and right wheel tracks against distance x (m).

x increases in the direction of travel. Every road offers ``height(x, track)``
(vectorised, ``track`` is ``"left"`` or ``"right"``), ``sample(x0, x1, dx)`` and
``describe()``. Discrete features (bar cleat, haversine bump, step, pothole) span
both tracks; outside their extent the road is flat at 0 m (a step holds its end
value). :mod:`ridesim.roads.specs` builds a road from a TOML table or a CLI string.

The feature dataclasses call their vertical size ``rise`` (``depth`` for a
pothole) because ``height`` is the profile method every road shares.
"""
from __future__ import annotations

import abc
import math
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ridesim import inputs
from ridesim.errors import UserError
from ridesim.files import atomic_path

TRACKS = ("left", "right")

#: ISO 8608 displacement PSD Gd(n0) at n0 = 0.1 cycles/m, geometric mean of each class (m^3).
ISO8608_CLASS_GD = {
    "A": 16e-6,
    "B": 64e-6,
    "C": 256e-6,
    "D": 1024e-6,
    "E": 4096e-6,
    "F": 16384e-6,
    "G": 65536e-6,
    "H": 262144e-6,
}
#: Spatial-frequency band of an ISO 8608 realisation (cycles/m).
ISO8608_BAND = (0.011, 2.83)
#: Largest accepted feature height or depth (m): anything taller is not a ride input.
MAX_FEATURE_SIZE = 0.5
#: Largest ISO 8608 grid (points per track, 2 x 8 bytes each): 10 km at 5 mm; beyond is refused before allocation.
MAX_ROAD_POINTS = 2_000_000
#: Largest CSV road profile file (bytes).
MAX_CSV_BYTES = 64 << 20
#: Longest road spec string (characters).
MAX_SPEC_CHARS = 1000
#: Feature edges are inclusive within this distance (m), so grids that nominally hit an edge include it.
EDGE_TOLERANCE = 1e-9


class RoadError(UserError):
    """An invalid road: a feature size, ISO 8608 setting, CSV file or road spec the user gave."""


def _check_track(track: str) -> None:
    if track not in TRACKS:
        raise ValueError(f"track must be one of {TRACKS}, found {track!r}")


def _finite(owner: str, name: str, value: float) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float, np.floating, np.integer)):
        raise RoadError(f"{owner}.{name} must be a number, found {value!r}")
    value = float(value)
    if not math.isfinite(value):
        raise RoadError(f"{owner}.{name} must be finite, found {value!r}")
    return value


def _size(owner: str, name: str, value: float) -> None:
    """Check a feature height/depth (m): 0 < value <= MAX_FEATURE_SIZE."""
    value = _finite(owner, name, value)
    if not 0.0 < value <= MAX_FEATURE_SIZE:
        raise RoadError(f"{owner}.{name} must be > 0 m and <= {MAX_FEATURE_SIZE} m, found {value!r} m")


def _length(owner: str, name: str, value: float) -> None:
    if _finite(owner, name, value) <= 0.0:
        raise RoadError(f"{owner}.{name} must be > 0 m, found {value!r} m")


def _position(owner: str, name: str, value: float) -> None:
    if _finite(owner, name, value) < 0.0:
        raise RoadError(f"{owner}.{name} (distance from the road start) must be >= 0 m, found {value!r} m")


def _inside(x: np.ndarray, start: float, length: float) -> np.ndarray:
    """Mask of start <= x <= start + length (m), edges inclusive within EDGE_TOLERANCE."""
    return (x >= start - EDGE_TOLERANCE) & (x <= start + length + EDGE_TOLERANCE)


class Road(abc.ABC):
    """A two-track road profile."""

    def height(self, x, track: str, half_track_m: float | None = None) -> np.ndarray:
        """Road height (m) of ``track`` ('left' or 'right') at distances ``x`` (m).

        ``half_track_m``: the track's lateral distance from the car's centreline (m); only
        a road with a lateral profile (OpenCRG, :mod:`ridesim.roads.crg`) uses it.
        """
        _check_track(track)
        return self._track_height(np.asarray(x, dtype=float), track)

    def sample(self, x0: float, x1: float, dx: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Sample x0..x1 (m, x1 included when on the grid) every dx (m): returns x, h_left, h_right."""
        x0, x1, dx = (_finite("sample", n, v) for n, v in (("x0", x0), ("x1", x1), ("dx", dx)))
        if dx <= 0.0 or x1 <= x0:
            raise ValueError(f"sample needs dx > 0 and x1 > x0, found x0={x0}, x1={x1}, dx={dx} (m)")
        x = x0 + dx * np.arange(int(math.floor((x1 - x0) / dx + 1e-9)) + 1)
        return x, self.height(x, "left"), self.height(x, "right")

    def obstacles(self) -> tuple:
        """Solid obstacles across the road, for drawing: ((u_start, u_end) m, height m) each."""
        return ()

    @abc.abstractmethod
    def _track_height(self, x: np.ndarray, track: str) -> np.ndarray:
        """Height (m) at x (m, float array) for a validated track."""

    @abc.abstractmethod
    def describe(self) -> str:
        """One-line human-readable description."""


@dataclass(frozen=True)
class BarCleat(Road):
    """Rectangular bar across both tracks: h = rise (m) for position <= x <= position + length (m)."""

    rise: float = 0.010
    length: float = 0.010
    position: float = 5.0

    def __post_init__(self):
        _size("BarCleat", "rise", self.rise)
        _length("BarCleat", "length", self.length)
        _position("BarCleat", "position", self.position)

    def _track_height(self, x, track):
        return np.where(_inside(x, self.position, self.length), float(self.rise), 0.0)

    def obstacles(self):
        return (((self.position, self.position + self.length), self.rise),)

    def describe(self):
        return (f"bar cleat {self.rise * 1e3:g} mm high x {self.length * 1e3:g} mm long, "
                f"leading edge at {self.position:g} m")


@dataclass(frozen=True)
class HaversineBump(Road):
    """Bump h = rise * sin^2(pi (x - position) / length) (m) on position <= x <= position + length."""

    rise: float
    length: float
    position: float = 5.0

    def __post_init__(self):
        _size("HaversineBump", "rise", self.rise)
        _length("HaversineBump", "length", self.length)
        _position("HaversineBump", "position", self.position)

    def _track_height(self, x, track):
        bump = self.rise * np.sin(np.pi * (x - self.position) / self.length) ** 2
        return np.where(_inside(x, self.position, self.length), bump, 0.0)

    def describe(self):
        return (f"haversine bump {self.rise * 1e3:g} mm high x {self.length * 1e3:g} mm long, "
                f"starting at {self.position:g} m")


@dataclass(frozen=True)
class Step(Road):
    """Step across both tracks: h = 0 before position (m), rise (m; negative = step down) from it on."""

    rise: float
    position: float = 5.0

    def __post_init__(self):
        rise = _finite("Step", "rise", self.rise)
        if not 0.0 < abs(rise) <= MAX_FEATURE_SIZE:
            raise RoadError(f"Step.rise must be non-zero with |rise| <= {MAX_FEATURE_SIZE} m, found {rise!r} m")
        _position("Step", "position", self.position)

    def _track_height(self, x, track):
        return np.where(x >= self.position - EDGE_TOLERANCE, float(self.rise), 0.0)

    def describe(self):
        direction = "up" if self.rise > 0 else "down"
        return f"step {direction} {abs(self.rise) * 1e3:g} mm at {self.position:g} m"


@dataclass(frozen=True)
class Pothole(Road):
    """Rectangular pothole across both tracks: h = -depth (m) for position <= x <= position + length (m)."""

    depth: float
    length: float
    position: float = 5.0

    def __post_init__(self):
        _size("Pothole", "depth", self.depth)
        _length("Pothole", "length", self.length)
        _position("Pothole", "position", self.position)

    def _track_height(self, x, track):
        return np.where(_inside(x, self.position, self.length), -float(self.depth), 0.0)

    def describe(self):
        return (f"pothole {self.depth * 1e3:g} mm deep x {self.length * 1e3:g} mm long, "
                f"starting at {self.position:g} m")


@dataclass(frozen=True)
class Iso8608(Road):
    """ISO 8608 random road, Gd(n) = Gd(n0) (n/n0)^-w (m^3), on 0 <= x <= length (m).

    Realised as a sum of harmonics at n_k = k / length (cycles/m) with uniform
    random phases (inverse FFT on a periodic grid of spacing ~dx). Harmonic k
    carries the exact PSD integral over its cell [n_k - 1/(2 length), n_k + 1/(2 length)]
    clipped to ``band``, so the profile variance equals the PSD integral over
    ``band``. The right track is ``correlation * a + sqrt(1 - correlation^2) * b``
    for two independent realisations a (the left track) and b, so it has the same
    PSD. Heights are linearly interpolated between grid points and held at the end
    value outside [0, length]. Deterministic for a given seed.
    """

    road_class: str = "C"
    length: float = 100.0
    seed: int = 0
    correlation: float = 0.0
    dx: float = 0.01
    n0: float = 0.1
    w: float = 2.0
    _x: np.ndarray = field(init=False, repr=False, compare=False)
    _left: np.ndarray = field(init=False, repr=False, compare=False)
    _right: np.ndarray = field(init=False, repr=False, compare=False)

    def __post_init__(self):
        if not isinstance(self.road_class, str) or self.road_class.upper() not in ISO8608_CLASS_GD:
            raise RoadError(f"Iso8608.road_class must be one of {', '.join(ISO8608_CLASS_GD)}, "
                            f"found {self.road_class!r}")
        object.__setattr__(self, "road_class", self.road_class.upper())
        _length("Iso8608", "length", self.length)
        _length("Iso8608", "dx", self.dx)
        if (isinstance(self.seed, bool) or not isinstance(self.seed, (int, np.integer))
                or not 0 <= self.seed < 2**63):
            raise RoadError(f"Iso8608.seed must be an integer in 0..2^63-1, found {inputs.shorten(self.seed)}")
        if not 0.0 <= _finite("Iso8608", "correlation", self.correlation) <= 1.0:
            raise RoadError(f"Iso8608.correlation must be in [0, 1], found {self.correlation!r}")
        _length("Iso8608", "n0", self.n0)
        if _finite("Iso8608", "w", self.w) <= 0.0:
            raise RoadError(f"Iso8608.w (waviness) must be > 0, found {self.w!r}")
        if self.length / self.dx > MAX_ROAD_POINTS:
            raise RoadError(f"Iso8608 length={self.length:g} m at dx={self.dx:g} m is {self.length / self.dx:.3g} "
                            f"grid points; expected at most {MAX_ROAD_POINTS} (a longer dx or a shorter road)")
        if self.length / self.dx < 16:
            raise RoadError(f"Iso8608 needs length >= 16 dx, found length={self.length} m, dx={self.dx} m")
        n_lo, n_hi = self.band
        if n_lo >= n_hi:
            raise RoadError(f"Iso8608 with length={self.length} m and dx={self.dx} m cannot represent any "
                            f"of the band {ISO8608_BAND[0]}..{ISO8608_BAND[1]} cycles/m")
        self._generate()

    @property
    def _n_points(self) -> int:
        return int(round(self.length / self.dx))

    @property
    def band(self) -> tuple[float, float]:
        """Generated spatial-frequency band (cycles/m): ISO8608_BAND limited by road length and grid Nyquist."""
        dn = 1.0 / self.length
        top_harmonic = (self._n_points + 1) // 2 - 1  # strictly below Nyquist
        return max(ISO8608_BAND[0], 0.5 * dn), min(ISO8608_BAND[1], (top_harmonic + 0.5) * dn)

    def _psd_integral(self, n_lo: np.ndarray, n_hi: np.ndarray) -> np.ndarray:
        """Integral of Gd over [n_lo, n_hi] (m^2)."""
        gd0 = ISO8608_CLASS_GD[self.road_class]
        if math.isclose(self.w, 1.0):
            return gd0 * self.n0 * np.log(n_hi / n_lo)
        return gd0 * self.n0 ** self.w * (n_hi ** (1 - self.w) - n_lo ** (1 - self.w)) / (1 - self.w)

    def _generate(self) -> None:
        m = self._n_points
        dn = 1.0 / self.length
        n_lo, n_hi = self.band
        k = np.arange(1, (m + 1) // 2)
        cell_lo = np.clip((k - 0.5) * dn, n_lo, n_hi)
        cell_hi = np.clip((k + 0.5) * dn, n_lo, n_hi)
        amplitude = np.sqrt(2.0 * self._psd_integral(cell_lo, cell_hi))  # m
        phases = np.random.default_rng(self.seed).uniform(0.0, 2.0 * np.pi, size=(2, k.size))
        spectrum = np.zeros((2, m // 2 + 1), dtype=complex)
        spectrum[:, k] = 0.5 * m * amplitude * np.exp(1j * phases)
        a, b = np.fft.irfft(spectrum, n=m, axis=1)
        rho = float(self.correlation)
        right = a if rho == 1.0 else rho * a + math.sqrt(1.0 - rho * rho) * b
        object.__setattr__(self, "_x", np.arange(m + 1) * (self.length / m))
        object.__setattr__(self, "_left", np.append(a, a[0]))  # periodic closure at x = length
        object.__setattr__(self, "_right", np.append(right, right[0]))

    def _track_height(self, x, track):
        return np.interp(x, self._x, self._left if track == "left" else self._right)

    def describe(self):
        n_lo, n_hi = self.band
        return (f"ISO 8608 class {self.road_class} random road, {self.length:g} m, seed {self.seed}, "
                f"left/right correlation {self.correlation:g}, band {n_lo:.3g}-{n_hi:.3g} cycles/m, "
                f"rms {np.std(self._left[:-1]) * 1e3:.1f} mm")


_CSV_HEADERS = (("x_m", "h_left_m", "h_right_m"), ("x_m", "h_m"))


@dataclass(frozen=True)
class CsvProfile(Road):
    """Measured profile from a CSV file with header ``x_m,h_left_m,h_right_m`` or ``x_m,h_m`` (m).

    Lines starting with '#' and blank lines are ignored; x must be strictly
    increasing. Heights are linearly interpolated and held at the end values
    outside the file's x range.
    """

    path: str | os.PathLike
    _x: np.ndarray = field(init=False, repr=False, compare=False)
    _left: np.ndarray = field(init=False, repr=False, compare=False)
    _right: np.ndarray = field(init=False, repr=False, compare=False)

    def __post_init__(self):
        path = Path(self.path)
        object.__setattr__(self, "path", path)
        header, rows = None, []
        if not path.exists():
            raise RoadError(f"{path}: road profile not found (expected a CSV file with columns x_m,h_left_m,h_right_m)")
        try:
            text = inputs.read_text(path, "CSV road profile", MAX_CSV_BYTES, encoding="utf-8-sig")
        except UserError as err:
            raise RoadError(str(err)) from None
        try:
            for line_no, fields in inputs.csv_rows(text):
                if len(fields) > 3 or any(len(f) > 64 for f in fields):
                    raise RoadError(f"{path}:{line_no}: found {inputs.shorten(','.join(fields))}; expected at most "
                                    "3 numbers (x_m,h_left_m,h_right_m) per line")
                if header is None:
                    header = tuple(f.lower() for f in fields)
                    if header not in _CSV_HEADERS:
                        raise RoadError(f"{path}:{line_no}: expected header 'x_m,h_left_m,h_right_m' or "
                                        f"'x_m,h_m', found {','.join(fields)!r}")
                    continue
                rows.append(self._parse_row(path, line_no, header, fields, rows))
        except inputs.CsvLineError as err:
            raise RoadError(f"{path}:{err.line_num}: not a CSV line ({err.reason}); expected x_m,h_left_m,h_right_m "
                            "numbers") from None
        if len(rows) < 2:
            raise RoadError(f"{path}: expected a header and at least 2 data rows, found {len(rows)} data rows")
        data = np.array(rows)
        object.__setattr__(self, "_x", data[:, 0])
        object.__setattr__(self, "_left", data[:, 1])
        object.__setattr__(self, "_right", data[:, -1])

    @staticmethod
    def _parse_row(path, line_no, header, fields, previous) -> list[float]:
        values = inputs.number_row(fields, header, f"{path}:{line_no}", RoadError)
        if previous and values[0] <= previous[-1][0]:
            raise RoadError(f"{path}:{line_no}: x_m must be strictly increasing, found {values[0]!r} "
                            f"after {previous[-1][0]!r}")
        return values

    def _track_height(self, x, track):
        return np.interp(x, self._x, self._left if track == "left" else self._right)

    def describe(self):
        tracks = "two tracks" if not np.array_equal(self._left, self._right) else "same height on both tracks"
        return (f"CSV road profile {self.path} ({self._x.size} points, x {self._x[0]:g}..{self._x[-1]:g} m, "
                f"{tracks})")


def write_profile_csv(path, x, h_left, h_right=None) -> Path:
    """Write a profile (m) readable by CsvProfile, atomically; one height column if h_right is None."""
    path = Path(path)
    columns = [np.asarray(c, dtype=float) for c in (x, h_left, h_right) if c is not None]
    if any(c.ndim != 1 or c.shape != columns[0].shape for c in columns):
        raise ValueError(f"x and heights must be 1-D arrays of equal length, found shapes "
                         f"{[c.shape for c in columns]}")
    if not all(np.isfinite(c).all() for c in columns) or np.any(np.diff(columns[0]) <= 0):
        raise ValueError("x must be strictly increasing and all values finite")
    header = _CSV_HEADERS[0] if h_right is not None else _CSV_HEADERS[1]
    with atomic_path(path) as tmp:
        np.savetxt(tmp, np.column_stack(columns), fmt="%.17g", delimiter=",", header=",".join(header), comments="")
    return path
