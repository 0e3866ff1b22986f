"""Effective road input of a tyre rolling over short obstacles (x, heights in m).

Tandem elliptical cam enveloping model (Schmeitz 2004, PhD thesis TU Delft;
Pacejka, "Tyre and Vehicle Dynamics", ch. 10). A cam is the lower half of the
super-ellipse (u/a)^c + (z/b)^c = 1 (u along the road, z up, centre at the
origin). Measured from its lowest point, its contour at horizontal offset u is

    g(u) = b * (1 - (1 - |u/a|^c)^(1/c)),   |u| <= a,

rising from g(0) = 0 to g(+-a) = b. A cam centred at p rests on the road h(x)
at the lowest height w(p) for which it does not penetrate it,
w(p) + g(x' - p) >= h(x') for all |x' - p| <= a, that is

    w(p) = max over |u| <= a of [ h(p + u) - g(u) ].

This holds while the road within +-a stays below the cam's widest points,
h(x') - w(p) < b, which is always so for ride obstacles (centimetres against
b ~ 0.3 m). Two cams sit l_s apart, at x - l_s/2 (rear) and x + l_s/2 (front):
the effective height is w_eff = (w_front + w_rear)/2 and the effective road
slope is (w_front - w_rear)/l_s.

The sampled road is taken as piecewise linear between grid points and held at
its end values beyond the grid; the maximum is exact for that profile (grid
points within +-a, plus the one stationary point g'(u) = slope a cam can find
inside each segment), so rectangular obstacles whose edges lie on the grid are
enveloped exactly, at any cam position.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ridesim.errors import UserError
from ridesim.files import atomic_path


class TyreError(UserError):
    """Invalid tandem cam parameters."""


@dataclass(frozen=True)
class TandemCamParams:
    """Tandem elliptical cam parameters (m); None fields take defaults scaled by the free radius.

    Defaults, for a 205/60R15-class passenger tyre (free radius ``radius`` 0.3 m):

    * ``a = b = radius``, ``c_exp = 2``: each cam has the shape of the free tyre
      contour, a circle of the free radius r, and starts to lift over a step of
      height H at sqrt(2 r H - H^2) ahead of its centre (0.077 m for 10 mm). The
      front cam then meets a 10 mm step 0.125 m ahead of the wheel centre, close
      to where the free contour of the tyre, deflected by ~20 mm, meets it
      (sqrt(2 r (0.020 + H)) = 0.134 m). With l_s -> 0 the model becomes a rigid
      disc of radius r. MF-Swift's defaults ELLIPS_LENGTH = ELLIPS_HEIGHT = 1
      (semi-axes in units of the free radius) agree; its ELLIPS_ORDER = 1.8
      slightly flattens the cam.
    * ``l_s = 0.32 radius`` (0.096 m): 0.8 x the contact length (MF-Swift
      ELLIPS_SHIFT = 0.8), the contact half-length at nominal load being about
      0.2 radius (~0.06 m: the Magic Formula contact-length law
      a = r0 (q_ra2 rho/r0 + q_ra1 sqrt(rho/r0)) with q_ra1 = 0.5, q_ra2 = 1 and
      a deflection rho ~ 20 mm at ~4 kN gives 0.059 m).
    """

    radius: float = 0.3
    a: float | None = None
    b: float | None = None
    c_exp: float = 2.0
    l_s: float | None = None

    def __post_init__(self):
        defaults = {"a": self.radius, "b": self.radius, "l_s": 0.32 * self.radius}
        for name in ("radius", "a", "b", "c_exp", "l_s"):
            value = getattr(self, name)
            value = defaults[name] if value is None else value
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
                raise TyreError(f"TandemCamParams.{name} must be a finite number, found {value!r}")
            object.__setattr__(self, name, float(value))
        if min(self.radius, self.l_s) <= 0.0:
            raise TyreError(f"TandemCamParams radius and l_s must be > 0 m, found {self}")
        _check_cam(self.a, self.b, self.c_exp)

    def __call__(self, x, h) -> tuple[np.ndarray, np.ndarray]:
        """Effective height (m) and slope (-) of these cams on the road h (m) over the uniform grid x (m)."""
        return effective_profile(x, h, self)


@dataclass(frozen=True)
class PointFollower:
    """No enveloping: the raw road and its gradient (``point_follower``)."""

    def __call__(self, x, h) -> tuple[np.ndarray, np.ndarray]:
        return point_follower(x, h)


def _check_cam(a, b, c_exp) -> None:
    """Validate cam semi-axes a, b (m) and exponent c_exp."""
    if not all(isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) for v in (a, b, c_exp)):
        raise TyreError(f"cam a, b, c_exp must be finite numbers, found a={a!r}, b={b!r}, c_exp={c_exp!r}")
    if a <= 0.0 or b <= 0.0:
        raise TyreError(f"cam semi-axes a, b must be > 0 m, found a={a!r}, b={b!r}")
    if c_exp < 1.0:
        raise TyreError(f"cam exponent c_exp must be >= 1 (a convex cam), found {c_exp!r}")


def _grid(x, h) -> tuple[np.ndarray, np.ndarray, float]:
    """Validate a uniform grid x (m) with heights h (m); returns x, h, dx."""
    x = np.asarray(x, dtype=float)
    h = np.asarray(h, dtype=float)
    if x.ndim != 1 or x.shape != h.shape or x.size < 2:
        raise ValueError(f"x and h must be 1-D arrays of equal length >= 2, found shapes {x.shape}, {h.shape}")
    if not (np.isfinite(x).all() and np.isfinite(h).all()):
        raise ValueError("x and h must be finite")
    dx = (x[-1] - x[0]) / (x.size - 1)
    if dx <= 0.0 or np.max(np.abs(np.diff(x) - dx)) > 1e-6 * dx:
        raise ValueError(f"x must be uniformly increasing, found spacings {np.diff(x).min()}..{np.diff(x).max()} m")
    return x, h, dx


def _contour(u, a, b, c):
    """Cam contour height g(u) (m) above its lowest point at horizontal offset u (m), |u| <= a."""
    t = np.minimum(np.abs(u) / a, 1.0)
    return b * (1.0 - np.maximum(1.0 - t**c, 0.0) ** (1.0 / c))


def _tangent_offset(slope, a, b, c):
    """Offset u (m) where the cam contour has the given slope, g'(u) = slope; needs c > 1."""
    sigma = np.abs(slope) * a / b
    with np.errstate(divide="ignore", over="ignore"):
        t_c = 1.0 / (1.0 + sigma ** (-c / (c - 1.0)))  # t^c with t = |u|/a
    return np.sign(slope) * a * t_c ** (1.0 / c)


def _cam_heights(dx, h, a, b, c, offset):
    """Height (m) of the lowest point of cams centred offset (m) ahead of grid point i of the profile h.
    Only the stretch where the road has relief, with a cam's reach either side, is worked on (a
    cleat on 200 m of level road: 15 ms -> 0.1 ms); elsewhere the cam sits on the level road."""
    changes = np.flatnonzero(h[1:] != h[:-1])
    if changes.size == 0:
        return np.full(h.size, h[0])
    reach = math.ceil((abs(offset) + a) / dx) + 2
    lo, hi = max(0, int(changes[0]) - reach), min(h.size, int(changes[-1]) + 2 + reach)
    if lo == 0 and hi == h.size:
        return _cam_heights_on(dx, h, a, b, c, offset)
    w = np.empty(h.size)
    w[:lo], w[hi:] = h[0], h[-1]  # on level road, the road
    w[lo:hi] = _cam_heights_on(dx, h[lo:hi], a, b, c, offset)
    return w


def _cam_heights_on(dx, h, a, b, c, offset):
    """_cam_heights on the whole of h."""
    n = h.size
    x = dx * np.arange(n)
    # Directly below the cam (u = 0): always a candidate, and the end value beyond the grid.
    w = np.interp(x + offset, x, h)
    # Grid points j = i + k with |k dx - offset| <= a; those with g > ptp(h) cannot beat u = 0.
    k = np.arange(math.ceil((offset - a) / dx), math.floor((offset + a) / dx) + 1)
    g = _contour(k * dx - offset, a, b, c)
    reachable = g <= np.ptp(h)
    k, g = k[reachable], g[reachable]
    if k.size:
        pad_lo, pad_hi = max(0, -k.min()), max(0, k.max())
        padded = np.pad(h, (pad_lo, pad_hi), mode="edge")
        near = _near_relief(h, min(k.min(), math.floor(offset / dx)) - 1, max(k.max(), math.ceil(offset / dx)) + 1)
        if near.size < n // 8:  # a cam on a level stretch (every grid point it reaches at one height) is at it
            seen = pad_lo + near
            for k_j, g_j in zip(k, g):
                w[near] = np.maximum(w[near], padded[seen + k_j] - g_j)
        else:
            for k_j, g_j in zip(k, g):
                np.maximum(w, padded[pad_lo + k_j:pad_lo + k_j + n] - g_j, out=w)
    if c > 1.0:
        # Interior maximum on segment j (slope s): g'(u*) = s, reached by the one cam position
        # i whose segment window [(j - i) dx - offset, (j - i + 1) dx - offset] contains u*.
        slope = np.diff(h) / dx
        tilted = np.flatnonzero(slope)
        if tilted.size < n // 8:  # level segments: u* = 0 and g(u*) = 0, exactly
            u_star, touch = np.zeros(n - 1), np.zeros(n - 1)
            u_star[tilted] = _tangent_offset(slope[tilted], a, b, c)
            touch[tilted] = _contour(u_star[tilted], a, b, c)
        else:
            u_star = _tangent_offset(slope, a, b, c)
            touch = _contour(u_star, a, b, c)
        j = np.arange(n - 1)
        i = np.floor(j - (u_star + offset) / dx).astype(int) + 1
        u_lo = (j - i) * dx - offset
        valid = (i >= 0) & (i < n) & (u_star >= u_lo) & (u_star <= u_lo + dx)
        candidate = h[:-1] + slope * (u_star - u_lo) - touch
        np.maximum.at(w, i[valid], candidate[valid])
    return w


def _near_relief(h: np.ndarray, k_lo: int, k_hi: int) -> np.ndarray:
    """Grid points i whose reach i + k_lo .. i + k_hi (clamped to the grid) holds two different
    heights; elsewhere every candidate of a cam is at most the one height, which the point
    below it already has (so the cam's lowest point is at that height, exactly)."""
    n = h.size
    changes = np.concatenate([[0], np.cumsum(h[1:] != h[:-1])])  # height changes on segments 0 .. i - 1
    i = np.arange(n)
    lo, hi = np.clip(i + k_lo, 0, n - 1), np.clip(i + k_hi, 0, n - 1)
    return np.flatnonzero(changes[hi] > changes[lo])


def elliptical_cam_height(x, h, a: float, b: float, c_exp: float = 2.0, offset: float = 0.0) -> np.ndarray:
    """Height (m) of the lowest point of one cam (semi-axes a, b in m, exponent c_exp) centred at x + offset.

    ``x`` is a uniform grid (m) and ``h`` the road height on it (m).
    """
    _, h, dx = _grid(x, h)
    _check_cam(a, b, c_exp)
    return _cam_heights(dx, h, float(a), float(b), float(c_exp), float(offset))


def effective_profile(x, h, params: TandemCamParams = TandemCamParams()) -> tuple[np.ndarray, np.ndarray]:
    """Effective height w_eff (m) and effective slope (-) of the tandem cam model on the uniform grid x (m).

    Cost ~ 2 N K for N samples and K grid points within the reach of a cam
    (|u| <= a and g(u) <= peak-to-peak road height): a 10 mm cleat on a 1 mm
    grid costs K ~ 150.
    """
    _, h, dx = _grid(x, h)
    cam = (params.a, params.b, params.c_exp)
    front = _cam_heights(dx, h, *cam, offset=0.5 * params.l_s)
    rear = _cam_heights(dx, h, *cam, offset=-0.5 * params.l_s)
    return 0.5 * (front + rear), (front - rear) / params.l_s


def point_follower(x, h) -> tuple[np.ndarray, np.ndarray]:
    """Raw road height (m) and its gradient dh/dx (-) on the uniform grid x (m), for comparison."""
    x, h, _ = _grid(x, h)
    return h.copy(), np.gradient(h, x)


def plot_envelope(x, h, w_eff, path, title: str = "Tyre enveloping: road profile and effective height") -> Path:
    """Plot the raw road h (m) and the effective height w_eff (m) against x, in mm; written atomically to path."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    x, h, _ = _grid(x, h)
    w_eff = np.asarray(w_eff, dtype=float)
    if w_eff.shape != h.shape:
        raise ValueError(f"w_eff must have the shape of h {h.shape}, found {w_eff.shape}")
    path = Path(path)
    fig = Figure(figsize=(8.0, 4.0), layout="constrained")
    FigureCanvasAgg(fig)
    ax = fig.add_subplot()
    ax.plot(x * 1e3, h * 1e3, color="0.4", lw=1.2, label="road profile (point follower)")
    ax.plot(x * 1e3, w_eff * 1e3, color="C3", lw=1.8, label="effective height (tandem cam)")
    ax.set_xlabel("distance along road x [mm]")
    ax.set_ylabel("height [mm]")
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    ax.legend()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format=path.suffix.lstrip(".").lower() or "png", dpi=150)
    return path
