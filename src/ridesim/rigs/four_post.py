"""The four-post rig: the full nonlinear car at rest, each tyre on a moving post.

Set-up. The car is the ride run's own (ride.prepare: built, settled at its exact static state,
stepped by ``mujoco.rollout``) at speed 0, with the road under each tyre replaced by its post:
a height against time, not against distance (``RigSpec.road_input``). The tyre model is the
vehicle file's; each takes its post as it takes a road (ride.run_controls: height plus its
(k/c) rate term; the rigid ring's road anchor stays put, level, below its wheel, and its
normal force takes the post's height along the vertical). What holds the car longitudinally
at rest: the speed servo with its set point 0 m/s, a 20 kN s/m damper on the chassis CG along
the body's x axis (builder.SPEED_GAIN_N_PER_MPS), and, on rigid rings, each contact patch,
whose slip damper K_x / V is taken at 0.1 m/s at rest (ring_mjcf.slip_damping: stiff, so the patch
is in effect pinned to its post through the contact stiffness K_x / sigma_c). The envelope
and point tyres have no longitudinal force: their car is held by the servo alone.

Estimate. For each output y (acceleration of every position in chassis x and z, each post's
vertical force) against the reference drive x (signals.reference: the drive itself, or the
phase's modal part of a measured drive): H1 = P_xy / P_xx from averaged cross- and
auto-spectra (scipy.signal.csd / welch) and the coherence |P_xy|^2 / (P_xx P_yy). A sweep or
sine is periodic: its first period is left out (the car settling) and the others are the
segments (rectangular window, no overlap), so each bin is a harmonic of the period and nothing
leaks. A random or measured drive: Hann segments of ``welch_segment_s``, half overlapping. (A
single sweep cut into Welch segments was tried: near the 1.4 Hz heave mode it misses the
linear model by 15-57 %, on the linear model's own time response too, so that is the
estimator, not the car.) The transmissibility is the displacement ratio |H1| / (2 pi f)^2
(acceleration over the post's, both as accelerometers read them); the acceleration per post
displacement is |H1| itself.

Linear model beside it: linear.linearise of the same prepared run at rest (the road frames' tilts held level),
its discrete frequency response (linear_response.frequency_response) driven by each post's
controls per m of post height, as ride.run_controls makes them (height, and rate times
j 2 pi f), with the phase's signs.

Seats (ridesim.seats): each seat surface's vertical acceleration against that of the floor
point beneath it (H1 the same way): the seat's own transmissibility.

Lift-off: the tyres push but cannot pull; a post that outruns its tyre leaves it in the air.
That is reported (``lift_off``: time in the air and its first instant per corner, a warning)
and the run goes on with the tyre in the air; the linear model then no longer holds.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, fields

import numpy as np

from ridesim.model import builder
from ridesim.ride import run as ride
from ridesim.ride.road_input import RoadInput
from ridesim.rigs import signals
from ridesim.rigs.signals import CORNERS, SignalError
from ridesim.vehicle.reader import Vehicle

STEPS_PER_PERIOD = 20  # the highest frequency a step dt resolves: 1 / (20 dt)
SEGMENT_PERIODS = 4.0  # a Welch segment holds this many periods of the lowest frequency, at most half the run
AXES = {"x": 0, "z": 2}
DEFAULT_DURATION_S = 20.0
DEFAULT_F_RANGE = (0.5, 25.0)


@dataclass(frozen=True)
class RigSpec(ride.RunSpec):
    """A ride run at rest (speed 0) whose road input is ``signal``'s posts."""

    road: str = "four-post"
    speed_kph: float = 0.0
    signal: signals.PostSignal | None = field(default=None, compare=False, repr=False)
    bounds = {**ride.RUN_BOUNDS, "speed_kph": (0.0, 0.0)}

    def as_dict(self) -> dict:
        """The settings a run records (RunResult.spec): the signal by its label, its histories are the run's."""
        out = {f.name: getattr(self, f.name) for f in fields(self) if f.name != "signal"}
        return {**out, "signal": None if self.signal is None else self.signal.label}

    def road_input(self, vehicle: Vehicle, t: np.ndarray) -> RoadInput:
        """Each corner's post height (m), its rate (m/s) and zero slope at the step times t (s)."""
        from ridesim.linear.model import Flat

        s = self.signal
        height = {c: np.interp(t, s.t, s.height[c]) for c in CORNERS}
        rate = {c: np.interp(t, s.t, s.rate(c)) for c in CORNERS}
        return RoadInput(Flat(), t, height, rate, {c: np.zeros_like(t) for c in CORNERS})


def step_times(vehicle: Vehicle, duration_s: float, timestep_s: float | None) -> np.ndarray:
    """The run's control times (s), as ride.prepare makes them."""
    dt = builder.timestep(vehicle) if timestep_s is None else timestep_s
    return np.arange(int(round(duration_s / dt))) * dt


def highest_hz(dt: float) -> float:
    return 1.0 / (STEPS_PER_PERIOD * dt)


def check_band(f_lo: float, f_hi: float, lowest: float, dt: float, why: str, option: str = "--f-range") -> None:
    """Refuse a band the step or the run cannot resolve (SignalError naming ``option``); ``lowest``:
    the lowest frequency the run resolves, ``why`` says why."""
    if not 0.0 < f_lo <= f_hi:
        raise SignalError(f"{option}: found {f_lo:g},{f_hi:g}; expected 0 < LO <= HI (Hz)")
    if f_hi > highest_hz(dt):
        raise SignalError(f"{option}: {f_hi:g} Hz is above {highest_hz(dt):.4g} Hz, the highest the "
                          f"{dt * 1e3:g} ms step resolves ({STEPS_PER_PERIOD} steps a period); expected HI <= that")
    if f_lo < lowest - 1e-9:
        raise SignalError(f"{option}: {f_lo:g} Hz is below {lowest:.4g} Hz, the lowest this run resolves ({why}); "
                          "expected a longer --duration or a higher frequency")


def welch_segment_s(duration_s: float, f_lo: float) -> float:
    """Welch segment (s) of a random or measured drive: SEGMENT_PERIODS periods of f_lo, at most half the run."""
    return min(SEGMENT_PERIODS / f_lo, duration_s / 2.0)


def make_signal(vehicle: Vehicle, spec: str, amplitude_mm: float | None, f_range: tuple[float, float] | None,
                phase: str, duration_s: float | None, timestep_s: float | None
                ) -> tuple[signals.PostSignal, tuple[float, float], float]:
    """The post signal of ``--signal`` and its options, checked: (signal, analysed band (Hz), duration (s))."""
    kind, values = signals.parse(spec)
    dt = builder.timestep(vehicle) if timestep_s is None else timestep_s
    if kind == "csv":
        if amplitude_mm is not None:
            raise SignalError("--amplitude-mm applies to sweep, random and sine; a drive file gives its own "
                              "displacements")
        tf, posts = signals.read_csv(values["path"])
        if duration_s is None:
            lo, hi = ride.RUN_BOUNDS["duration_s"]
            if not lo <= tf[-1] <= hi:
                raise SignalError(f"{values['path']}: the drive file lasts {tf[-1]:g} s; expected {lo:g}..{hi:g} s "
                                  "(or give --duration)")
            duration_s = float(tf[-1])
        band = DEFAULT_F_RANGE if f_range is None else f_range
        check_band(*band, 2 * SEGMENT_PERIODS / duration_s, dt, f"{SEGMENT_PERIODS:g} periods in half the run")
        t = step_times(vehicle, duration_s, timestep_s)
        return signals.replayed(t, tf, posts, values["path"], phase), band, duration_s
    amplitude = 1.0 if amplitude_mm is None else amplitude_mm
    if not (math.isfinite(amplitude) and 0.0 < amplitude <= signals.MAX_AMPLITUDE_MM):
        raise SignalError(f"--amplitude-mm: found {amplitude:g}, expected a number in 0..{signals.MAX_AMPLITUDE_MM:g}")
    duration_s = DEFAULT_DURATION_S if duration_s is None else duration_s
    t = step_times(vehicle, duration_s, timestep_s)
    period = signals.period_steps(t.size) * dt
    if kind == "sine":
        if f_range is not None:
            raise SignalError("--f-range applies to sweep, random and csv; a sine is analysed at its f")
        f = signals.number(values["f"], "--signal sine:f", 1e-3, 1e4)
        check_band(f, f, 1.0 / period, dt, f"one cycle in each of its {signals.PERIODS} periods", "--signal sine:f")
        f = signals.sine_hz(f, period)
        band = (f, f)
    elif kind == "sweep":
        band = DEFAULT_F_RANGE if f_range is None else f_range
        check_band(*band, 2.0 / period, dt, f"two cycles of LO in each of its {signals.PERIODS} sweeps")
    else:
        band = DEFAULT_F_RANGE if f_range is None else f_range
        check_band(*band, 2 * SEGMENT_PERIODS / duration_s, dt, f"{SEGMENT_PERIODS:g} periods in half the run")
    seed = int(signals.number(values.get("seed", "1"), "--signal random:seed", 0, 2**31)) if kind == "random" else 1
    s = signals.drive(kind, t, amplitude * 1e-3, band[0], band[1], seed)
    label = f"{spec} {amplitude:g} mm " + (f"at {band[0]:.4g} Hz" if kind == "sine" else f"{band[0]:g}-{band[1]:g} Hz")
    return signals.phased(t, s, phase, label, None if kind == "random" else period), band, duration_s


@dataclass
class RigResult:
    """Transmissibility and post forces of one rig run, against the linear model at rest."""

    f: np.ndarray  # Hz
    transmissibility: dict[str, np.ndarray]  # <position>_<x|z>: displacement ratio
    acceleration: dict[str, np.ndarray]  # m/s^2 per m of reference drive
    coherence: dict[str, np.ndarray]
    linear: dict[str, np.ndarray]  # displacement ratio of the linear model
    linear_acceleration: dict[str, np.ndarray]
    post_force: dict[str, np.ndarray]  # N per m, per corner
    post_force_coherence: dict[str, np.ndarray]
    linear_post_force: dict[str, np.ndarray]
    post_force_range: dict[str, tuple[float, float, float]]  # static, min, max (N)
    lift_off: dict[str, tuple[float, float]]  # corner: (time in the air s, first instant s)
    segment_s: float
    run: ride.RunResult
    seat: dict[str, np.ndarray] = field(default_factory=dict)  # seat surface / floor beneath, z (-)
    seat_coherence: dict[str, np.ndarray] = field(default_factory=dict)

    def as_json(self) -> dict:
        def lists(d, scale=1.0):  # a bin without drive (0 / 0) is null
            return {k: [float(x) * scale if np.isfinite(x) else None for x in v] for k, v in d.items()}

        return {"frequency_hz": [float(x) for x in self.f], "resolution_hz": 1.0 / self.segment_s,
                "transmissibility": lists(self.transmissibility),
                "acceleration_per_mm": lists(self.acceleration, 1e-3),
                "coherence": lists(self.coherence), "linear": lists(self.linear),
                "linear_acceleration_per_mm": lists(self.linear_acceleration, 1e-3),
                "post_force_n": {c: {"static": s, "min": lo, "max": hi,
                                     **lists({"per_mm": self.post_force[c], "linear_per_mm": self.linear_post_force[c]},
                                             1e-3),
                                     **lists({"coherence": self.post_force_coherence[c]})}
                                 for c, (s, lo, hi) in self.post_force_range.items()},
                "lift_off": {c: {"time_in_air_s": a, "first_s": t0} for c, (a, t0) in self.lift_off.items()},
                **({"seat_transmissibility": lists(self.seat), "seat_coherence": lists(self.seat_coherence)}
                   if self.seat else {}),
                "units": {"transmissibility": "-", "acceleration_per_mm": "m/s^2 per mm",
                          "post_force_n": "N; per_mm: N per mm of drive"}}


def h1(x: np.ndarray, y: np.ndarray, fs: float, nperseg: int, periodic: bool
       ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Frequencies, H1 = P_xy / P_xx and coherence of y against x (scipy.signal.csd / welch /
    coherence). ``periodic``: x repeats every nperseg samples; the first period is left out and the
    rest taken period by period (rectangular window, no overlap: no leakage). Otherwise Hann
    segments half overlapping."""
    from scipy import signal as ss

    opts = {"nperseg": nperseg}
    if periodic:
        x, y = x[nperseg:], y[nperseg:]
        opts.update(window="boxcar", noverlap=0)
    f, pxx = ss.welch(x, fs, **opts)
    _, pxy = ss.csd(x, y, fs, **opts)
    _, coh = ss.coherence(x, y, fs, **opts)
    with np.errstate(divide="ignore", invalid="ignore"):
        return f, pxy / pxx, coh


def post_gains(lm, f: np.ndarray, phase: str) -> np.ndarray:
    """The linear model's inputs (nf x ninputs) per m of reference drive: each post's controls
    per m of its height and per m/s of its rate (ride.run_controls at rest), with the phase's signs."""
    inputs = list(lm.inputs)
    zero = {c: np.zeros(1) for c in CORNERS}

    def controls(height, rate):
        ri = RoadInput(None, np.zeros(1), height, rate, zero)
        return ride.run_controls(lm.model, ri, 0.0)[0, inputs] - lm.u0[inputs]

    g = np.zeros((f.size, len(lm.input_names)), dtype=complex)  # a post does not tilt: the rings' tilt inputs stay 0
    for c, w in zip(CORNERS, signals.PHASES[phase]):
        per_m = controls({**zero, c: np.ones(1)}, zero)
        per_mps = controls(zero, {**zero, c: np.ones(1)})
        g[:, :len(inputs)] += w * (per_m[None] + 2j * np.pi * f[:, None] * per_mps[None])
    return g


def linear_responses(prep: ride.PreparedRun, f: np.ndarray, phase: str) -> dict[str, np.ndarray]:
    """Complex response per m of reference drive of the linear model at rest: accelerations
    <position>_<x|z> (m/s^2) and tyre_load_<c> (N)."""
    from ridesim.linear import model as linear, response as linear_response

    lm = linear.linearise(prep)
    names, h = linear_response.frequency_response(lm, f)
    y = np.einsum("fon,fn->fo", h, post_gains(lm, f, phase))
    return {n: y[:, i] for i, n in enumerate(names)}


def run(vehicle: Vehicle, signal: signals.PostSignal, band: tuple[float, float], phase: str,
        timestep_s: float | None = None) -> RigResult:
    """Run the car on its posts and estimate what the module notes say."""
    duration = float(signal.t[-1] + (signal.t[1] - signal.t[0]))
    spec = RigSpec(duration_s=duration, timestep_s=timestep_s, signal=signal)
    prep = ride.prepare(vehicle, spec)
    result = ride.postprocess(prep, ride.execute(prep), vehicle)
    dt = prep.spec.timestep_s
    t_ctrl = np.arange(prep.nstep) * dt
    x = np.interp(t_ctrl, signal.t, signal.reference)
    periodic = signal.period_s is not None
    seg = signal.period_s if periodic else welch_segment_s(duration, band[0])
    nper = int(round(seg / dt))
    f_all = np.fft.rfftfreq(nper, dt)  # welch's bins
    keep = np.flatnonzero((f_all >= band[0] - 0.25 / seg) & (f_all <= band[1] + 0.25 / seg))
    f = f_all[keep]
    tr, acc, coh = {}, {}, {}
    for p in ride.POSITIONS:
        for ax, i in AXES.items():
            _, h, c = h1(x, result.acc[p][:, i], 1.0 / dt, nper, periodic)
            name = f"{p}_{ax}"
            acc[name], coh[name] = np.abs(h[keep]), c[keep]
            tr[name] = acc[name] / (2 * np.pi * f) ** 2
    lin = linear_responses(prep, f, phase)
    forces, fcoh, frange, lift = {}, {}, {}, {}
    for c in CORNERS:
        load = result.tyre_load_n[c]
        _, h, k = h1(x, load, 1.0 / dt, nper, periodic)
        forces[c], fcoh[c] = np.abs(h[keep]), k[keep]
        frange[c] = (float(load[0]), float(load.min()), float(load.max()))
        air = load <= 0.0
        if air.any():
            lift[c] = (float(air.sum() * dt), float(result.t[int(np.argmax(air))]))
    seat, seat_coh = {}, {}
    for key in result.acc:  # seat surfaces (ridesim.seats): against the floor point beneath each
        if key.startswith("seat_"):
            pos = key.removeprefix("seat_")
            _, h, k = h1(result.acc[pos][:, 2], result.acc[key][:, 2], 1.0 / dt, nper, periodic)
            seat[pos], seat_coh[pos] = np.abs(h[keep]), k[keep]
    lin_tr = {n: np.abs(lin[n]) / (2 * np.pi * f) ** 2 for n in tr}
    return RigResult(f, tr, acc, coh, lin_tr, {n: np.abs(lin[n]) for n in tr}, forces, fcoh,
                     {c: np.abs(lin[f"tyre_load_{c}"]) for c in CORNERS}, frange, lift, seg, result, seat, seat_coh)


def lift_message(lift: dict[str, tuple[float, float]]) -> str:
    """One line naming the tyres that left their posts."""
    parts = [f"{c} {a * 1e3:.0f} ms from t = {t0:.3f} s" for c, (a, t0) in lift.items()]
    return ("a tyre left its post (in the air: " + ", ".join(parts) + "); the run went on with it in the air, "
            "the transmissibility is not that of the linear car there (a smaller --amplitude-mm keeps it on)")


def write_csv(path, r: RigResult) -> None:
    """One row per frequency: the transmissibility, coherence and linear model per output, post forces."""
    import csv
    import io

    from ridesim import files

    cols = {"frequency_hz": r.f}
    for n in r.transmissibility:
        cols[f"T_{n}"], cols[f"coh_{n}"], cols[f"linear_T_{n}"] = r.transmissibility[n], r.coherence[n], r.linear[n]
    for c in CORNERS:
        cols[f"post_force_{c}_n_per_mm"] = r.post_force[c] * 1e-3
        cols[f"linear_post_force_{c}_n_per_mm"] = r.linear_post_force[c] * 1e-3
    buf = io.StringIO()
    w = csv.writer(buf)
    w.writerow(cols)
    w.writerows(np.column_stack(list(cols.values())).tolist())
    files.write_text(path, buf.getvalue())


def plot(path, r: RigResult, title: str) -> None:
    """Vertical transmissibility at each position against the linear model, coherence, post forces."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from ridesim import files

    fig, axes = plt.subplots(3, 1, figsize=(9, 10), sharex=True)
    for k, p in enumerate(ride.POSITIONS):
        n, col = f"{p}_z", f"C{k}"
        axes[0].loglog(r.f, r.transmissibility[n], color=col, label=f"{p} z")
        axes[0].loglog(r.f, r.linear[n], color=col, ls="--", lw=0.9)
        axes[1].semilogx(r.f, r.coherence[n], color=col)
    axes[0].set_ylabel("displacement ratio (-)\n(dashed: linear model)")
    axes[0].legend(fontsize=8)
    axes[1].set_ylabel("coherence")
    axes[1].set_ylim(0, 1.05)
    for c in CORNERS:
        axes[2].loglog(r.f, r.post_force[c] * 1e-3, label=c)
    axes[2].set_ylabel("post force (N per mm)")
    axes[2].set_xlabel("frequency (Hz)")
    axes[2].legend(fontsize=8)
    for ax in axes:
        ax.grid(alpha=0.3, which="both")
    fig.suptitle(title)
    fig.tight_layout()
    files.save_figure(fig, path, dpi=110)
