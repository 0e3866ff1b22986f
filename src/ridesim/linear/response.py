"""Frequency responses of the linear ride model (linear.py): road -> acceleration at each position.

Outputs: each position's acceleration in chassis axes (x rearward, z up; m/s^2), as a run
gives it: the velocity sensor's difference over a step, (1 - 1/z) / dt, rotated by the
chassis attitude at the operating point; and each tyre's load (N).

Road -> inputs. The tyre's inputs (the controls ride.run_controls makes of a road) are
identified, not assumed: a harmonic road of ``PROBE_M`` amplitude on one track is fed through
road_input and run_controls at each frequency of a coarse grid, and each input's complex gain
fitted (least squares over whole periods). The gain includes the wheelbase delay, which is
taken out (the delay of the corner the input belongs to, road_input.corner_offset_m / v)
before the smooth remainder (the tyre's enveloping filter, its damper term) is interpolated
onto the fine grid and the delay put back. Small amplitude: the describing function of the
enveloping model for a smooth road (0.1 mm follows curvatures up to the cam's).

Transmissibility: both tracks in phase, the rear axle the wheelbase delay behind the front:
|a(f)| per m of road height, and |a| / (2 pi f)^2 (displacement ratio, dimensionless).

ISO 8608 response: each track's height PSD Gd(n) = Gd(n0) (n / n0)^-w over the road model's
own band, in time at speed v, G(f) = Gd(f / v) / v; the tracks' cross-PSD rho G (the road
model's right track is rho a + sqrt(1 - rho^2) b: coherence rho^2). S_yy = Y S_hh Y^H with Y
the response to each track. a_w = sqrt(int W(f)^2 S_aa(f) df), W the ISO 2631-1 weighting of
metrics.py (Wk for z, Wd for x). Validity: the tyre-load drop at 3 standard deviations, and for
rigid rings the bilinear term dF_n beta the linear F_x = -F_n0 beta leaves out: for a Gaussian
road rms(dF_n beta)^2 = sigma_F^2 sigma_b^2 + 2 cov(dF_n, beta)^2 (Isserlis), so the r.m.s. ratio
r = rms(dF_n beta) / (F_n0 sigma_b) comes from the PSDs; its part in step with F_n0 beta, mean(dF_n
beta^2), is zero (odd moments), and the tilt force's r.m.s. changes by sqrt(1 + r^2) - 1.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ridesim.bodies.base import elastic_velocity_sensors
from ridesim.ride import metrics
from ridesim import roads
from ridesim.linear.model import CORNER_NAMES, Harmonic, LinearModel, Validity, _CORNER_RE
from ridesim.ride.road_input import corner_offset_m, road_input
from ridesim.ride.run import POSITIONS
from ridesim.vehicle.reader import Vehicle

PROBE_M = 1e-4  # amplitude of the identification road (m)
PROBE_PERIODS = 2
PROBE_POINTS = 24
SIGMAS = 3.0  # random-road validity: the tyre-load drop at this many standard deviations
AXES = {"x": 0, "z": 2}
WEIGHTING = {"x": "Wd", "z": "Wk"}


def _delays(lm: LinearModel, vehicle: Vehicle) -> np.ndarray:
    """Delay (s) of each input's corner behind the front axle (0 for an input of no corner)."""
    out = []
    for name in lm.input_names:
        m = _CORNER_RE.search(name)
        out.append(corner_offset_m(vehicle, m.group(1)) / lm.prep.spec.speed_mps if m else 0.0)
    return np.array(out)


def _probe(lm: LinearModel, vehicle: Vehicle, f: float, track: str) -> np.ndarray:
    """Complex gain of each input for a harmonic road of frequency f (Hz) on one track."""
    v, dt = lm.prep.spec.speed_mps, lm.dt
    n = max(int(np.ceil(PROBE_PERIODS / (f * dt))), 16)
    t = np.arange(n) * dt
    ri = road_input(lm.prep.spec.vehicle(vehicle), Harmonic(PROBE_M, v / f, (track,)), v, t)
    u = lm.road_deviation(ri)  # first order in the road
    w = 2 * np.pi * f * t
    basis = np.column_stack([np.cos(w), np.sin(w), np.ones_like(w)])
    coef = np.linalg.lstsq(basis, u, rcond=None)[0]
    return (coef[0] - 1j * coef[1]) / PROBE_M


def road_gains(lm: LinearModel, vehicle: Vehicle, f: np.ndarray) -> dict[str, np.ndarray]:
    """Per track: the inputs' complex gains (nf x ninputs) per m of road height at f (Hz)."""
    f = np.asarray(f, dtype=float)
    coarse = np.geomspace(f.min(), f.max(), PROBE_POINTS) if f.size > PROBE_POINTS else f
    tau = _delays(lm, vehicle)
    out = {}
    for track in roads.TRACKS:
        g = np.array([_probe(lm, vehicle, fc, track) for fc in coarse])
        g *= np.exp(2j * np.pi * coarse[:, None] * tau)  # the delay out: a smooth remainder
        lf, lc = np.log(f), np.log(coarse)
        fine = np.column_stack([np.interp(lf, lc, g[:, i].real) + 1j * np.interp(lf, lc, g[:, i].imag)
                                for i in range(g.shape[1])])
        out[track] = fine * np.exp(-2j * np.pi * f[:, None] * tau)
    return out


def output_rows(lm: LinearModel) -> tuple[list[str], np.ndarray, np.ndarray, np.ndarray]:
    """Names, C rows and D rows of the outputs: acceleration <pos>_<x|z> (velocity rows
    rotated to chassis axes; the step difference is applied in frequency_response) and
    tyre_load_<c>."""
    rot = lm.chassis_rotation()
    names, c, d, kind = [], [], [], []
    for p in POSITIONS:
        rows = lm.sensor_rows(f"vel_{p}")
        cv, dv = rot.T @ lm.C[rows], rot.T @ lm.D[rows]
        el = [lm.sensor_rows(n).start for n in elastic_velocity_sensors(lm.model, p)]  # as ride.run.world_velocity
        if el:
            cv, dv = cv + lm.C[el], dv + lm.D[el]
        for ax, i in AXES.items():
            names.append(f"{p}_{ax}")
            c.append(cv[i])
            d.append(dv[i])
            kind.append(1.0)
    for cn in CORNER_NAMES:
        r = lm.sensor_rows(f"tyre_load_{cn}")
        names.append(f"tyre_load_{cn}")
        c.append(lm.C[r][0])
        d.append(lm.D[r][0])
        kind.append(0.0)
    return names, np.array(c), np.array(d), np.array(kind)


def frequency_response(lm: LinearModel, f: np.ndarray, chunk: int = 64) -> tuple[list[str], np.ndarray]:
    """Output names and H (nf x nout x ninputs) of the discrete system at f (Hz)."""
    names, c, d, acc = output_rows(lm)
    a, b, dt = lm.A, lm.B, lm.dt
    eye = np.eye(a.shape[0])
    out = np.empty((len(f), len(names), b.shape[1]), dtype=complex)
    for k in range(0, len(f), chunk):
        z = np.exp(2j * np.pi * np.asarray(f[k:k + chunk]) * dt)
        x = np.linalg.solve(z[:, None, None] * eye - a, np.broadcast_to(b, (len(z),) + b.shape))
        h = c @ x + d
        diff = np.where(acc[None, :], (1 - 1 / z)[:, None] / dt, 1.0)
        out[k:k + chunk] = h * diff[:, :, None]
    return names, out


@dataclass
class Transmissibility:
    """In-phase road input with the wheelbase delay: complex acceleration per m of road height."""

    f: np.ndarray
    names: list[str]
    h: np.ndarray  # (nf x nout)

    def acceleration(self, name: str) -> np.ndarray:
        return np.abs(self.h[:, self.names.index(name)])


def transmissibility(lm: LinearModel, vehicle: Vehicle, f: np.ndarray) -> Transmissibility:
    names, h = frequency_response(lm, f)
    g = road_gains(lm, vehicle, f)
    y = np.einsum("fon,fn->fo", h, g["left"] + g["right"])
    keep = [i for i, n in enumerate(names) if not n.startswith("tyre_load")]
    return Transmissibility(np.asarray(f), [names[i] for i in keep], y[:, keep])


@dataclass
class RandomResponse:
    """Response to a random road: one-sided PSDs and the frequency-domain comfort numbers."""

    f: np.ndarray
    names: list[str]
    psd: np.ndarray  # (nf x nout): (m/s^2)^2/Hz for accelerations, N^2/Hz for tyre loads
    road_psd: np.ndarray  # (nf,) m^2/Hz per track
    a_w: dict[str, float]  # z, Wk
    a_w_x: dict[str, float]  # x, Wd
    rms: dict[str, float]  # unweighted, every output
    validity: Validity


def iso8608_response(lm: LinearModel, vehicle: Vehicle, road: roads.Iso8608, points: int = 1500) -> RandomResponse:
    """PSDs, a_w and the 3-sigma tyre-load drop for the road model ``road`` (module notes)."""
    v = lm.prep.spec.speed_mps
    n_lo, n_hi = road.band
    f = v * np.geomspace(n_lo, n_hi, points)
    gd = roads.ISO8608_CLASS_GD[road.road_class] * (f / v / road.n0) ** (-road.w) / v
    names, h = frequency_response(lm, f)
    g = road_gains(lm, vehicle, f)
    y_l = np.einsum("fon,fn->fo", h, g["left"])
    y_r = np.einsum("fon,fn->fo", h, g["right"])
    rho = float(road.correlation)
    psd = gd[:, None] * (np.abs(y_l) ** 2 + np.abs(y_r) ** 2 + 2 * rho * np.real(y_l * np.conj(y_r)))
    from numpy import trapezoid  # scipy.integrate.trapezoid's arithmetic, without scipy's import (~0.9 s)

    rms = {n: float(np.sqrt(trapezoid(psd[:, i], f))) for i, n in enumerate(names)}
    a_w = {}
    for ax, wname in WEIGHTING.items():
        w2 = metrics.weighting_gain(wname, f) ** 2
        a_w[ax] = {p: float(np.sqrt(trapezoid(w2 * psd[:, names.index(f"{p}_{ax}")], f))) for p in POSITIONS}
    drop = {c: SIGMAS * rms[f"tyre_load_{c}"] / lm.static_load_n[c] for c in CORNER_NAMES}
    ratio = {}
    for j, c in lm.tilt_corners():  # the rigid rings' bilinear term dF_n beta (module notes)
        k = names.index(f"tyre_load_{c}")
        var_b = trapezoid(_cross_psd(gd, rho, (g["left"][:, j], g["right"][:, j]),
                                     (g["left"][:, j], g["right"][:, j])).real, f)
        cov = trapezoid(_cross_psd(gd, rho, (y_l[:, k], y_r[:, k]), (g["left"][:, j], g["right"][:, j])).real, f)
        ratio[c] = float(np.sqrt(rms[f"tyre_load_{c}"] ** 2 + 2 * cov**2 / var_b) / lm.static_load_n[c])
    error = {c: float(np.sqrt(1 + r**2) - 1) for c, r in ratio.items()}
    validity = Validity(drop, bilinear=ratio, tilt_force_error=error)
    return RandomResponse(f, names, psd, gd, a_w["z"], a_w["x"], rms, validity)


def _cross_psd(gd: np.ndarray, rho: float, a: tuple[np.ndarray, np.ndarray], b: tuple[np.ndarray, np.ndarray]
               ) -> np.ndarray:
    """One-sided cross-PSD of two outputs with responses a = (a_left, a_right), b to the two tracks
    (each of PSD gd, coherence rho^2)."""
    return gd * (a[0] * np.conj(b[0]) + a[1] * np.conj(b[1]) + rho * (a[0] * np.conj(b[1]) + a[1] * np.conj(b[0])))
