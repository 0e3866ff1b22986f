"""Post signals of the four-post rig: each post's height (m) against time (s).

A generated signal is one drive s(t) put on the four posts with the phase's signs w_c
(``PHASES``: heave all up; pitch front up, rear down; roll left up, right down; warp fl and rr
up, fr and rl down): post_c(t) = w_c s(t). The signals (amplitude A, band LO..HI Hz):

- ``sweep``: a logarithmic sine sweep from LO to HI, A sin(2 pi LO L (exp(t / L) - 1)),
  L = P / ln(HI' / LO) (equal time per octave), repeated back to back with period P
  (``PERIODS`` sweeps in the run); HI' >= HI is the nearest end frequency at which one sweep
  holds a whole number of cycles, so the repeats join without a jump in height;
- ``sine:f=HZ``: A sin(2 pi f' t), f' the nearest frequency to f with a whole number of
  cycles in P (at most 1 / (2 P) from f);
- ``random``: band-limited white displacement, a flat spectrum from LO to HI with random
  phases (``seed``), scaled so its largest excursion is A, faded in and out over
  ``TAPER_FRACTION`` of the run at each end (a Tukey window).

Sweep and sine are periodic (``period_s``): they fade in over the first period (which the
analysis leaves out, with the car's start-up transient) and are analysed period by period. A
measured drive file, ``csv:path=FILE``, gives the four posts against time (``CSV_COLUMNS``, mm),
interpolated linearly onto the run's steps, its time counted from its first row.

The reference the transmissibility is taken per (``reference``) is the phase's modal
combination of the four posts, sum_c w_c post_c / 4: the drive s itself for a generated
signal, the heave (pitch, ...) part of a measured one.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ridesim import inputs
from ridesim.errors import UserError

CORNERS = ("fl", "fr", "rl", "rr")
PHASES = {"heave": (1.0, 1.0, 1.0, 1.0), "pitch": (1.0, 1.0, -1.0, -1.0), "roll": (1.0, -1.0, 1.0, -1.0),
          "warp": (1.0, -1.0, -1.0, 1.0)}
KINDS = ("sweep", "random", "sine", "csv")
TAPER_FRACTION = 0.05  # of the run, at each end (random)
PERIODS = 4  # periods of a sweep or sine in the run: the first lets the car settle, the others are analysed
CSV_COLUMNS = ("time_s", "fl_mm", "fr_mm", "rl_mm", "rr_mm")
MAX_CSV_BYTES = 200 * 2**20
MAX_AMPLITUDE_MM = 100.0


class SignalError(UserError):
    """A post signal that cannot be made or read; the message names the option or file."""


@dataclass(frozen=True)
class PostSignal:
    """The four posts' heights (m) at the step times t (s), the reference drive (m) and a label."""

    t: np.ndarray
    height: dict[str, np.ndarray]
    reference: np.ndarray
    label: str
    period_s: float | None = None  # a periodic drive's period (sweep, sine), else None

    def rate(self, corner: str) -> np.ndarray:
        """Post velocity (m/s): central differences on the step grid (second order)."""
        return np.gradient(self.height[corner], self.t)


def parse(spec: str) -> tuple[str, dict]:
    """``--signal`` text -> (kind, {key: text}); SignalError names what was expected."""
    from ridesim.roads import specs

    try:
        kind, values = specs._parse_spec_string(spec)
    except ValueError as err:
        raise SignalError(f"--signal {inputs.shorten(spec)}: {err}") from None
    kind = kind.strip().lower()
    keys = {"sweep": (), "random": ("seed",), "sine": ("f",), "csv": ("path",)}
    if kind not in keys:
        raise SignalError(f"--signal: found {inputs.shorten(kind)}, expected one of sweep, random, sine:f=HZ, "
                          "csv:path=FILE")
    for key in values:
        if key not in keys[kind]:
            raise SignalError(f"--signal {kind}: unknown key {inputs.shorten(key)}; "
                              f"expected {', '.join(keys[kind]) or 'no keys'}")
    for key in ("f", "path"):
        if key in keys[kind] and key not in values:
            raise SignalError(f"--signal {kind}: missing {key}=...; e.g. {'sine:f=2' if key == 'f' else 'csv:path=drive.csv'}")
    return kind, values


def number(text: str, what: str, lo: float, hi: float) -> float:
    """A finite number in lo..hi, or SignalError naming ``what``."""
    try:
        v = float(text) if len(text) <= 40 else math.nan
    except ValueError:
        v = math.nan
    if not (math.isfinite(v) and lo <= v <= hi):
        raise SignalError(f"{what}: found {inputs.shorten(text)}, expected a number in {lo:g}..{hi:g}")
    return v


def taper(t: np.ndarray) -> np.ndarray:
    """Tukey window over the run: a raised-cosine fade of TAPER_FRACTION of the run at each end."""
    from scipy.signal.windows import tukey

    return tukey(t.size, 2 * TAPER_FRACTION)


def fade_in(t: np.ndarray, length_s: float) -> np.ndarray:
    """A raised-cosine rise from 0 to 1 over the first ``length_s`` (s), then 1."""
    u = np.clip((t - t[0]) / length_s, 0.0, 1.0)
    return 0.5 - 0.5 * np.cos(np.pi * u)


def period_steps(n: int) -> int:
    """Steps in one period of a sweep or sine in a run of n steps."""
    return n // PERIODS


def sine_hz(f: float, period_s: float) -> float:
    """The frequency nearest f with a whole number (>= 1) of cycles in period_s."""
    return max(1, round(f * period_s)) / period_s


def sweep_end_hz(f_lo: float, f_hi: float, period_s: float) -> float:
    """The end frequency >= f_hi at which a log sweep from f_lo over period_s holds whole cycles."""
    from scipy.optimize import brentq

    def cycles(f1):
        return (f1 - f_lo) * period_s / math.log(f1 / f_lo)

    target = math.ceil(cycles(f_hi) - 1e-9)
    return f_hi if abs(cycles(f_hi) - target) < 1e-9 else brentq(lambda f1: cycles(f1) - target, f_hi, 2 * f_hi)


def drive(kind: str, t: np.ndarray, amplitude_m: float, f_lo: float, f_hi: float, seed: int = 1) -> np.ndarray:
    """The generated drive s(t) (m) of ``sweep``, ``random`` or ``sine`` (module notes; a sine at
    f_lo), on the step times t (s) from 0."""
    dt = t[1] - t[0]
    period = period_steps(t.size) * dt
    if kind == "sine":
        s = np.sin(2 * np.pi * sine_hz(f_lo, period) * t) * fade_in(t, period)
    elif kind == "sweep":
        f_end = sweep_end_hz(f_lo, f_hi, period)
        length = period / math.log(f_end / f_lo)
        s = np.sin(2 * np.pi * f_lo * length * np.expm1(np.mod(t, period) / length)) * fade_in(t, period)
    elif kind == "random":
        n = t.size
        f = np.fft.rfftfreq(n, dt)
        rng = np.random.default_rng(seed)
        band = (f >= f_lo) & (f <= f_hi)
        if not band.any():
            raise SignalError(f"--f-range {f_lo:g},{f_hi:g}: holds none of the random drive's frequencies (spaced "
                              f"{f[1]:.3g} Hz over this --duration); expected a wider band or a longer drive")
        spec = np.where(band, np.exp(2j * np.pi * rng.random(f.size)), 0.0)
        s = np.fft.irfft(spec, n) * taper(t)
    else:
        raise SignalError(f"--signal: {kind!r} is not a generated signal")
    return amplitude_m * s / np.max(np.abs(s))


def phased(t: np.ndarray, s: np.ndarray, phase: str, label: str, period_s: float | None = None) -> PostSignal:
    """Posts w_c s(t) of a drive s for ``phase``."""
    w = PHASES[phase]
    return PostSignal(t, {c: wc * s for c, wc in zip(CORNERS, w)}, np.asarray(s), label, period_s)


def reference(height: dict[str, np.ndarray], phase: str) -> np.ndarray:
    """The phase's modal combination sum_c w_c post_c / 4 (m)."""
    return sum(wc * height[c] for c, wc in zip(CORNERS, PHASES[phase])) / 4.0


def read_csv(path: str) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """A drive file: times (s, from 0) and the four posts (m). Header CSV_COLUMNS in any order."""
    text = inputs.read_text(path, "post drive file (CSV)", MAX_CSV_BYTES, encoding="utf-8-sig")
    rows, header = [], None
    try:
        for line_no, fields in inputs.csv_rows(text):
            if header is None:
                header = [f.lower() for f in fields]
                if sorted(header) != sorted(CSV_COLUMNS):
                    raise SignalError(f"{path}:{line_no}: found columns {inputs.shorten(','.join(fields))}; "
                                      f"expected {','.join(CSV_COLUMNS)} (time in s, post displacements in mm)")
                continue
            rows.append(inputs.number_row(fields, header, f"{path}:{line_no}", SignalError))
    except inputs.CsvLineError as err:
        raise SignalError(f"{path}:{err.line_num}: not a CSV line ({err.reason}); expected "
                          f"{','.join(CSV_COLUMNS)}") from None
    if header is None or len(rows) < 2:
        raise SignalError(f"{path}: expected the header {','.join(CSV_COLUMNS)} and at least 2 rows, "
                          f"found {len(rows)} rows")
    data = np.array(rows)
    col = {name: data[:, i] for i, name in enumerate(header)}
    t = col["time_s"]
    if np.any(np.diff(t) <= 0):
        i = int(np.argmax(np.diff(t) <= 0))
        raise SignalError(f"{path}: time_s must increase strictly; row {i + 2} ({t[i + 1]:g} s) does not")
    big = max(float(np.max(np.abs(col[f"{c}_mm"]))) for c in CORNERS)
    if big > MAX_AMPLITUDE_MM:
        raise SignalError(f"{path}: a post displacement of {big:g} mm; expected at most {MAX_AMPLITUDE_MM:g} mm")
    return t - t[0], {c: col[f"{c}_mm"] * 1e-3 for c in CORNERS}


def write_csv(path, signal: PostSignal) -> None:
    """The posts of ``signal`` as a drive file read_csv reads (mm; ``path`` is written as given)."""
    cols = [signal.t] + [signal.height[c] * 1e3 for c in CORNERS]
    with open(path, "w", newline="") as fh:
        fh.write(",".join(CSV_COLUMNS) + "\n")
        np.savetxt(fh, np.column_stack(cols), delimiter=",", fmt="%.9g")


def replayed(t: np.ndarray, tf: np.ndarray, posts: dict[str, np.ndarray], path: str, phase: str) -> PostSignal:
    """A drive file's posts (read_csv: times tf, heights) on the step times t (s); SignalError if it
    is shorter than the run or has no part of ``phase`` to take the transmissibility per."""
    if tf[-1] < t[-1] - 1e-9:
        raise SignalError(f"{path}: the drive file lasts {tf[-1]:g} s; the run needs {t[-1]:g} s "
                          "(give a shorter --duration)")
    height = {c: np.interp(t, tf, posts[c]) for c in CORNERS}
    ref = reference(height, phase)
    if np.max(np.abs(ref)) < 1e-6 * max(np.max(np.abs(h)) for h in height.values()) + 1e-12:
        raise SignalError(f"{path}: the drive file has no {phase} part (sum of the posts with the {phase} "
                          "signs is zero); expected --phase to name a motion the file makes")
    return PostSignal(t, height, ref, f"csv:path={path}")
