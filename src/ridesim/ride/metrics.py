"""Ride-comfort metrics from acceleration time histories.

This module does no simulation. It turns uniformly sampled acceleration
records (time ``t`` in s, acceleration ``x`` in m/s^2) into comfort metrics:

* the running impulsive RMS (RMSI) and its mean;
* the ISO 2631-1 / BS 6841 frequency weightings as exact analogue transfer
  functions (ISO 8041-1 parameter table), their magnitudes, and their
  application to time signals;
* the ISO 2631-1 weighted r.m.s. ``a_w``, running r.m.s. / MTVV, vibration
  dose value, crest factor and the Annex C comfort label.

Integrals over time use the trapezoid rule throughout, i.e. they are the
exact integrals of the piecewise-linear interpolant of the integrand
(``x^2`` or ``x^4``) between samples.
"""

from __future__ import annotations

import functools
import math
from typing import NamedTuple

import numpy as np
from numpy.fft import irfft, rfft, rfftfreq  # pocketfft, as scipy.fft's: the same numbers, without importing scipy

__all__ = [
    "WEIGHTING_NAMES",
    "apply_weighting",
    "comfort_label",
    "crest_factor",
    "mtvv",
    "rmsi",
    "rmsi_mean",
    "running_rms",
    "summary",
    "vdv",
    "weighted_rms",
    "weighting",
    "weighting_gain",
]

_UNIFORM_RTOL = 1e-6  # allowed relative spread of the sample interval
_Q_BUTTERWORTH = 1.0 / math.sqrt(2.0)
_INF = math.inf


def _next_fast_len(n: int) -> int:
    """The smallest 5-smooth number (2^a 3^b 5^c) >= n: scipy.fft.next_fast_len(n, real=True)."""
    best, p5 = 1 << max(n - 1, 0).bit_length(), 1
    while p5 < best:
        p35 = p5
        while p35 < best:
            p2 = 1 << max(-(-n // p35) - 1, 0).bit_length()  # the least power of 2 with p2 p35 >= n
            best = min(best, p2 * p35)
            p35 *= 3
        p5 *= 5
    return best


# ---------------------------------------------------------------------------
# Input checks
# ---------------------------------------------------------------------------
def _check_signal(t, x) -> tuple[np.ndarray, np.ndarray, float]:
    """Return ``(t, x, h)`` as float arrays after checking uniform sampling."""
    t = np.asarray(t, dtype=float)
    x = np.asarray(x, dtype=float)
    if t.ndim != 1 or x.ndim != 1:
        raise ValueError(
            f"t and x must be 1-D arrays, got shapes {t.shape} and {x.shape}"
        )
    if t.size != x.size:
        raise ValueError(
            f"t and x must have the same length, got {t.size} and {x.size}"
        )
    if t.size < 2:
        raise ValueError(f"need at least 2 samples, got {t.size}")
    if not (np.all(np.isfinite(t)) and np.all(np.isfinite(x))):
        raise ValueError("t and x must contain only finite values")
    steps = np.diff(t)
    h = (t[-1] - t[0]) / (t.size - 1)
    if h <= 0.0 or np.max(np.abs(steps - h)) > _UNIFORM_RTOL * h:
        raise ValueError(
            "t must be strictly increasing and uniformly sampled (constant "
            f"step within a relative {_UNIFORM_RTOL:g}); sample intervals "
            f"range from {steps.min():.6g} s to {steps.max():.6g} s"
        )
    return t, x, h


def _window_mask(t: np.ndarray, h: float, window) -> np.ndarray:
    """Boolean mask of the samples with ``t0 <= t <= t1`` (whole record if None)."""
    if window is None:
        return np.ones(t.size, dtype=bool)
    try:
        t0, t1 = (float(v) for v in window)
    except (TypeError, ValueError):
        raise ValueError(
            f"window must be a pair (t0, t1) of times in s, got {window!r}"
        ) from None
    tol = _UNIFORM_RTOL * h
    if not (t[0] - tol <= t0 < t1 <= t[-1] + tol):
        raise ValueError(
            f"window must satisfy {t[0]:g} <= t0 < t1 <= {t[-1]:g} s (inside "
            f"the record), got ({t0:g}, {t1:g})"
        )
    mask = (t >= t0 - tol) & (t <= t1 + tol)
    if np.count_nonzero(mask) < 2:
        raise ValueError(
            f"window ({t0:g}, {t1:g}) s must contain at least 2 samples; the "
            f"sample interval is {h:g} s"
        )
    return mask


def _check_duration(value, what: str) -> float:
    value = float(value)
    if not (math.isfinite(value) and value > 0.0):
        raise ValueError(f"{what} must be a positive, finite time in s, got {value!r}")
    return value


# ---------------------------------------------------------------------------
# Integrals of x^2 (trapezoid-consistent) in units of samples
# ---------------------------------------------------------------------------
def _cumulative_square(x2: np.ndarray) -> np.ndarray:
    """Cumulative trapezoid sum of ``x2`` in units of samples (times h for s)."""
    return np.concatenate(([0.0], np.cumsum(0.5 * (x2[1:] + x2[:-1]))))


def _integral_at(cumulative: np.ndarray, x2: np.ndarray, pos: np.ndarray) -> np.ndarray:
    """Integral of the piecewise-linear interpolant of ``x2`` from sample 0 to
    the fractional sample positions ``pos``, in units of samples (times h for
    s). At integer positions it equals the cumulative trapezoid sum.
    """
    k = np.clip(np.floor(pos).astype(np.intp), 0, x2.size - 2)
    u = pos - k
    return cumulative[k] + u * (x2[k] + 0.5 * u * (x2[k + 1] - x2[k]))


def _trapezoid(v: np.ndarray, h: float) -> float:
    return float(h * (np.sum(v) - 0.5 * (v[0] + v[-1])))


# ---------------------------------------------------------------------------
# Running impulsive RMS
# ---------------------------------------------------------------------------
def rmsi(t, x, dT: float = 0.04) -> np.ndarray:
    """Running impulsive RMS, RMSI(t) = sqrt((1/dT) * int_{t-dT/2}^{t+dT/2} x^2 dt).

    ``t`` in s (uniform sampling), ``x`` in m/s^2, ``dT`` in s (at least two
    sample intervals). Returns RMSI in m/s^2 at every sample, same length as
    ``t``. The window is placed exactly (not rounded to samples) and the
    integral is that of the piecewise-linear interpolant of ``x^2``, evaluated
    from a cumulative sum in O(n). Within ``dT/2`` of either end of the record
    only the part of the window inside the record is used, and the integral is
    divided by the length actually covered (between ``dT/2`` and ``dT``) rather
    than by ``dT``, so a constant signal gives a constant RMSI up to the ends.
    """
    t, x, h = _check_signal(t, x)
    dT = _check_duration(dT, "dT")
    if dT < 2.0 * h * (1.0 - _UNIFORM_RTOL):
        raise ValueError(
            f"dT must span at least 2 sample intervals ({2.0 * h:g} s), got {dT:g} s"
        )
    half = 0.5 * dT / h
    index = np.arange(t.size, dtype=float)
    lo = np.maximum(index - half, 0.0)
    hi = np.minimum(index + half, t.size - 1.0)
    x2 = x * x
    cumulative = _cumulative_square(x2)
    mean_square = (_integral_at(cumulative, x2, hi) - _integral_at(cumulative, x2, lo)) / (hi - lo)
    return np.sqrt(np.maximum(mean_square, 0.0))


def rmsi_mean(t, x, window=None, dT: float = 0.04) -> float:
    """Mean of RMSI(t) (m/s^2) over the samples with ``t0 <= t <= t1``.

    ``window=(t0, t1)`` in s must lie inside the record; ``None`` averages over
    the whole record. RMSI near the window edges uses data outside the window
    where the record has it.
    """
    t, x, h = _check_signal(t, x)
    mask = _window_mask(t, h, window)
    return float(np.mean(rmsi(t, x, dT)[mask]))


# ---------------------------------------------------------------------------
# Frequency weightings (ISO 8041-1 Table 3 = ISO 2631-1 Table A.1, BS 6841)
# ---------------------------------------------------------------------------
class _WeightingParameters(NamedTuple):
    """Corner frequencies in Hz (``inf``: stage absent), quality factors, gain."""

    f1: float  # band-limiting high-pass, Q = 1/sqrt(2)
    f2: float  # band-limiting low-pass, Q = 1/sqrt(2)
    f3: float  # acceleration-velocity transition zero
    f4: float  # acceleration-velocity transition pole pair
    q4: float
    f5: float  # upward step zero pair
    q5: float
    f6: float  # upward step pole pair
    q6: float
    k: float = 1.0


_PARAMETERS: dict[str, _WeightingParameters] = {
    # BS 6841 vertical seat (also ISO 2631-4), K = 1.024.
    "Wb": _WeightingParameters(0.4, 100.0, 16.0, 16.0, 0.55, 2.5, 0.90, 4.0, 0.95, 1.024),
    # ISO 2631-1 seat back, x axis.
    "Wc": _WeightingParameters(0.4, 100.0, 8.0, 8.0, 0.63, _INF, 1.0, _INF, 1.0),
    # ISO 2631-1 horizontal, x and y axes.
    "Wd": _WeightingParameters(0.4, 100.0, 2.0, 2.0, 0.63, _INF, 1.0, _INF, 1.0),
    # ISO 2631-1 rotational vibration (input in rad/s^2).
    "We": _WeightingParameters(0.4, 100.0, 1.0, 1.0, 0.63, _INF, 1.0, _INF, 1.0),
    # ISO 2631-1 motion sickness, vertical.
    "Wf": _WeightingParameters(0.08, 0.63, _INF, 0.25, 0.86, 0.0625, 0.80, 0.10, 0.80),
    # ISO 2631-1 vertical, recumbent (under the head).
    "Wj": _WeightingParameters(0.4, 100.0, _INF, _INF, 1.0, 3.75, 0.91, 5.32, 0.91),
    # ISO 2631-1 vertical, z axis (principal weighting).
    "Wk": _WeightingParameters(0.4, 100.0, 12.5, 12.5, 0.63, 2.37, 0.91, 3.35, 0.91),
}

#: Names accepted by the weighting functions (case-insensitive).
WEIGHTING_NAMES: tuple[str, ...] = tuple(_PARAMETERS)


def _lookup(name: str) -> _WeightingParameters:
    for key, params in _PARAMETERS.items():
        if isinstance(name, str) and name.lower() == key.lower():
            return params
    raise ValueError(
        f"unknown frequency weighting {name!r}; expected one of "
        f"{', '.join(WEIGHTING_NAMES)} (case-insensitive)"
    )


def _sections(name: str) -> list[tuple[np.ndarray, np.ndarray]]:
    """Cascade of analogue sections (b, a) in s, highest power first.

    H = K Hh Hl Ht Hs with w = 2 pi f and
    Hh = s^2/(s^2 + w1 s/Q1 + w1^2), Hl = w2^2/(s^2 + w2 s/Q1 + w2^2),
    Ht = (1 + s/w3)/(1 + s/(Q4 w4) + s^2/w4^2),
    Hs = (1 + s/(Q5 w5) + s^2/w5^2)/(1 + s/(Q6 w6) + s^2/w6^2) (w5/w6)^2.
    Ht and Hs are written with monic denominators, K is carried by Hl, and a
    stage whose corner frequencies are infinite is omitted (unity).
    """
    p = _lookup(name)
    w1, w2, w3, w4, w5, w6 = (2.0 * math.pi * f for f in (p.f1, p.f2, p.f3, p.f4, p.f5, p.f6))
    q1 = _Q_BUTTERWORTH
    sections = [
        (np.array([1.0, 0.0, 0.0]), np.array([1.0, w1 / q1, w1 * w1])),
        (np.array([p.k * w2 * w2]), np.array([1.0, w2 / q1, w2 * w2])),
    ]
    if math.isfinite(w4):
        numerator = [w4 * w4] if math.isinf(w3) else [w4 * w4 / w3, w4 * w4]
        sections.append((np.array(numerator), np.array([1.0, w4 / p.q4, w4 * w4])))
    if math.isfinite(w5) and math.isfinite(w6):
        sections.append(
            (np.array([1.0, w5 / p.q5, w5 * w5]), np.array([1.0, w6 / p.q6, w6 * w6]))
        )
    return sections


def weighting(name: str) -> tuple[np.ndarray, np.ndarray]:
    """Analogue transfer function H(s) = b(s)/a(s) of weighting ``name``.

    Returns numerator and denominator coefficients in powers of s (s in
    rad/s), highest power first, as used by ``scipy.signal.freqs``/``lsim``.
    """
    b, a = np.array([1.0]), np.array([1.0])
    for b_i, a_i in _sections(name):
        b, a = np.polymul(b, b_i), np.polymul(a, a_i)
    return b, a


def _response(name: str, f_hz: np.ndarray) -> np.ndarray:
    """Complex H(j 2 pi f), evaluated section by section for accuracy."""
    s = 2j * math.pi * np.asarray(f_hz, dtype=float)
    h = np.ones_like(s)
    for b_i, a_i in _sections(name):
        h = h * np.polyval(b_i, s) / np.polyval(a_i, s)
    return h


def weighting_gain(name: str, f_hz):
    """Weighting factor |H(j 2 pi f)| (dimensionless) at frequencies ``f_hz`` in Hz.

    Vectorised over ``f_hz``; returns a float for scalar input.
    """
    gain = np.abs(_response(name, f_hz))
    return float(gain) if gain.ndim == 0 else gain


def apply_weighting(t, x, name: str) -> np.ndarray:
    """Filter the record ``x`` (m/s^2, or rad/s^2 for We) by weighting ``name``.

    Method: the record is zero-padded, transformed by FFT, multiplied by the
    exact analogue response H(j 2 pi f) at every bin and transformed back.
    The padding lasts 25 time constants of the slowest pole (about 14 s for
    the 0.4 Hz band-limited weightings, 70 s for Wf), so the circular
    convolution equals the linear one to ~1e-11 and the result is the
    zero-state response (filter at rest before t[0]) of the analogue filter to
    the band-limited interpretation of the samples. Magnitude and phase are
    therefore exact at every frequency below fs/2, with no bilinear warping or
    hold error. Measured accuracy: a steady sine comes out with r.m.s. equal
    to |H(f)| times the input r.m.s. to about 1e-8 once the start-up transient
    has decayed (a few seconds; about a minute for Wf), and transient records
    agree with ``scipy.signal.lsim`` of ``weighting(name)`` to 5e-5 of their
    peak at fs = 2 kHz (the residual is lsim's first-order-hold error). The
    only non-causal part is the pre-ringing of the band-limited impulse
    response, of relative size about |H(fs/2)|.
    A mean offset in ``x`` (for instance gravity) produces a decaying start-up
    transient, as it would in an instrument switched on at t[0].
    """
    t, x, h = _check_signal(t, x)
    b, a = weighting(name)
    slowest_decay = float(np.min(-np.roots(a).real))  # 1/s, all poles stable
    pad = int(math.ceil(25.0 / (slowest_decay * h)))
    n_fft = _next_fast_len(x.size + pad)
    spectrum = rfft(x, n_fft) * _bin_response(name, n_fft, h)
    return irfft(spectrum, n_fft)[: x.size]


@functools.lru_cache(maxsize=16)
def _bin_response(name: str, n_fft: int, h: float) -> np.ndarray:
    """_response at the rfft bins of n_fft samples h s apart (read-only): a run's positions
    share one (8 FFT filters, one response)."""
    out = _response(name, rfftfreq(n_fft, h))
    out.flags.writeable = False
    return out


# ---------------------------------------------------------------------------
# ISO 2631-1 metrics
# ---------------------------------------------------------------------------
def _weighted(t, x, name: str | None) -> tuple[np.ndarray, np.ndarray, float]:
    t, x, h = _check_signal(t, x)
    return t, (x if name is None else apply_weighting(t, x, name)), h


def weighted_rms(t, x, name: str | None) -> float:
    """Weighted r.m.s. acceleration a_w (m/s^2), ISO 2631-1 eq. 1, over the record.

    ``x`` in m/s^2 is first filtered by weighting ``name``; ``name=None`` takes
    ``x`` as already weighted.
    """
    t, y, h = _weighted(t, x, name)
    return math.sqrt(_trapezoid(y * y, h) / (t[-1] - t[0]))


def running_rms(t, x, name: str | None = None, tau: float = 1.0) -> np.ndarray:
    """Running r.m.s. (m/s^2), ISO 2631-1 eq. 2 with linear integration.

    a_w(t0) = sqrt((1/tau) int_{t0-tau}^{t0} a_w(t)^2 dt), ``tau`` in s, at
    every sample. Before the start of the record the signal is taken as zero
    (an instrument started at t[0]), so values within ``tau`` of the start are
    lower than the steady running r.m.s. ``name=None``: ``x`` is used as given.
    """
    t, y, h = _weighted(t, x, name)
    tau = _check_duration(tau, "tau")
    index = np.arange(t.size, dtype=float)
    y2 = y * y
    cumulative = _cumulative_square(y2)
    integral = cumulative - _integral_at(cumulative, y2, np.maximum(index - tau / h, 0.0))
    return np.sqrt(np.maximum(integral * h / tau, 0.0))


def mtvv(t, x, name: str | None = None, tau: float = 1.0) -> float:
    """Maximum transient vibration value (m/s^2), ISO 2631-1 eq. 3: max of running_rms."""
    return float(np.max(running_rms(t, x, name, tau)))


def vdv(t, x, name: str | None = None) -> float:
    """Fourth-power vibration dose value (m/s^1.75), ISO 2631-1 eq. 5.

    VDV = (int a_w(t)^4 dt)^(1/4) over the record; ``name=None``: ``x`` is
    used as given.
    """
    _, y, h = _weighted(t, x, name)
    return _trapezoid(y**4, h) ** 0.25


def crest_factor(t, x, name: str | None) -> float:
    """Crest factor (dimensionless): max |a_w(t)| / a_w, ISO 2631-1 6.2.1.

    Returns NaN for an all-zero signal. ``name=None``: ``x`` is used as given.
    """
    t, y, _ = _weighted(t, x, name)
    rms = weighted_rms(t, y, None)
    return float(np.max(np.abs(y)) / rms) if rms > 0.0 else math.nan


# ISO 2631-1 Annex C bands, each [lower, upper) in m/s^2.
_COMFORT_BANDS = (
    (0.0, 0.315, "not uncomfortable"),
    (0.315, 0.63, "a little uncomfortable"),
    (0.5, 1.0, "fairly uncomfortable"),
    (0.8, 1.6, "uncomfortable"),
    (1.25, 2.5, "very uncomfortable"),
    (2.0, _INF, "extremely uncomfortable"),
)


def comfort_label(a_w: float) -> str:
    """ISO 2631-1 Annex C comfort reaction for a weighted r.m.s. ``a_w`` in m/s^2.

    Each band is taken as [lower, upper): < 0.315 not uncomfortable,
    0.315-0.63 a little uncomfortable, 0.5-1 fairly uncomfortable,
    0.8-1.6 uncomfortable, 1.25-2.5 very uncomfortable, >= 2 extremely
    uncomfortable. The standard's bands overlap; a value in an overlap gets
    every band containing it, joined by " / ", e.g. 0.55 ->
    "a little uncomfortable / fairly uncomfortable".
    """
    a_w = float(a_w)
    if not (math.isfinite(a_w) and a_w >= 0.0):
        raise ValueError(f"a_w must be a finite, non-negative acceleration in m/s^2, got {a_w!r}")
    return " / ".join(label for lower, upper, label in _COMFORT_BANDS if lower <= a_w < upper)


def summary(t, x, name: str | None = "Wk", window=None) -> dict:
    """Comfort metrics of one acceleration record ``x`` (m/s^2) sampled at ``t`` (s).

    The whole record is weighted by ``name`` (``None``: unweighted), then the
    weighted signal restricted to ``window=(t0, t1)`` s (``None``: the whole
    record) gives ``a_w`` (m/s^2), ``vdv`` (m/s^1.75), ``mtvv`` (m/s^2,
    tau = 1 s, counted from t0), ``crest_factor`` and the Annex C ``label``.
    ``rmsi_mean`` (m/s^2, dT = 0.04 s) is the mean RMSI of the unweighted
    record over the window, as Eq. 10 is defined on the raw acceleration.
    """
    t, y, h = _weighted(t, x, name)
    mask = _window_mask(t, h, window)
    t_w, y_w = t[mask], y[mask]
    a_w = weighted_rms(t_w, y_w, None)
    return {
        "rmsi_mean": rmsi_mean(t, x, window),
        "a_w": a_w,
        "vdv": vdv(t_w, y_w),
        # running r.m.s. over the whole record (its last tau seconds include what came before
        # the window), maximum taken inside the window
        "mtvv": float(np.max(running_rms(t, y, None)[mask])),
        "crest_factor": crest_factor(t_w, y_w, None),
        "label": comfort_label(a_w),
    }
