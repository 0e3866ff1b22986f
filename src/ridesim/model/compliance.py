"""Compliance measures of the force elements: compliance steer on a K&C-style rig and the
transmissibility of a ride run above 20 Hz.

- Compliance steer: the corner's quarter car (body on a vertical slide, the corner built by
  the full car's builder, bushings included) settled on a flat road; a longitudinal force
  at the contact centre, applied to the wheel carrier (braking: rearward, +X), settled
  again; toe change (deg, + in) per kN, from the wheel's spin axis (docs/conventions.md (frames, SDFs)).
- Transmissibility: over the metrics window of a run, the r.m.s. of the body's vertical
  acceleration at the five positions in a frequency band, over that of the four wheel
  centres in the same band (a ratio of band r.m.s. values, from Hann-windowed spectra).
"""
from __future__ import annotations

import dataclasses

import mujoco
import numpy as np

from ridesim.model import builder, quarter_car, statics
from ridesim.vehicle.reader import Vehicle, si

BAND_HZ = (20.0, 60.0)


def _toe_deg(model, data, corner: str) -> float:
    j = model.joint(f"wheel_spin_{corner}")
    a = data.xmat[model.jnt_bodyid[j.id]].reshape(3, 3) @ model.jnt_axis[j.id]
    if corner.endswith("l"):  # the spin axis points outboard; mirror the left onto the right
        a = a * np.array([1.0, -1.0, 1.0])
    return float(np.degrees(np.arctan2(-a[0], a[1])))


def compliance_steer(vehicle: Vehicle, corner: str = "fr", force_n: float = 1000.0) -> dict[str, float]:
    """Toe change (deg) per kN of longitudinal force at the contact centre of ``corner``:
    ``{"toe_per_kn_brake_deg": .., "toe_per_kn_drive_deg": .., "x_per_kn_mm": ..}``
    (brake = force rearward, drive = forward; x = the contact's fore-aft give)."""
    spec, info = quarter_car.build_quarter_car(vehicle, corner)
    model = spec.compile()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    statics.settle(model, data)
    toe0 = _toe_deg(model, data, corner)
    carrier = model.body(f"carrier_{corner}").id
    site = model.site(f"contact_{corner}").id
    x0 = float(data.site_xpos[site][0])
    out = {}
    for name, sign in (("brake", 1.0), ("drive", -1.0)):
        d = mujoco.MjData(model)
        d.qpos[:] = data.qpos
        mujoco.mj_forward(model, d)
        for _ in range(2):  # the contact point moves a little under load: apply at where it is
            d.xfrc_applied[:] = 0.0
            f = np.array([sign * force_n, 0.0, 0.0])
            torque = np.cross(d.site_xpos[site] - d.xipos[carrier], f)
            d.xfrc_applied[carrier] = np.concatenate([f, torque])
            statics.settle(model, d)
        out[f"toe_per_kn_{name}_deg"] = (_toe_deg(model, d, corner) - toe0) / (force_n / 1000.0)
        if name == "brake":
            out["x_per_kn_mm"] = float((d.site_xpos[site][0] - x0) / si(1.0) / (force_n / 1000.0))
    return out


def band_rms(t: np.ndarray, a: np.ndarray, band=BAND_HZ, window=None) -> float:
    """r.m.s. of signal ``a`` (1-D) in a frequency band, from its Hann-windowed spectrum."""
    if window is not None:
        keep = (t >= window[0]) & (t <= window[1])
        t, a = t[keep], a[keep]
    dt = float(t[1] - t[0])
    w = np.hanning(len(a))
    spec = np.fft.rfft((a - a.mean()) * w)
    f = np.fft.rfftfreq(len(a), dt)
    sel = (f >= band[0]) & (f <= band[1])
    return float(np.sqrt(np.sum(np.abs(spec[sel]) ** 2) * 2.0 / (np.sum(w**2) * len(a))))


def transmissibility(result, band=BAND_HZ) -> float:
    """Band r.m.s. of the body's vertical acceleration (five positions) over that of the
    wheel centres (four), in ``band`` (Hz), over the run's metrics window."""
    body = [band_rms(result.t, result.acc[p][:, 2], band, result.window) for p in builder.SENSOR_POSITIONS]
    wheels = [band_rms(result.t, a[:, 2], band, result.window) for a in result.wheel_acc.values()]
    return float(np.sqrt(np.mean(np.square(body))) / np.sqrt(np.mean(np.square(wheels))))


def scaled_bushings(v: Vehicle, factor: float | None) -> Vehicle:
    """``v`` with every bushing times ``factor``, stiffness and damping together so the loss factor
    stays (None: rigid joints, no bushings)."""
    for pos in ("front", "rear"):
        ax = v.axle(pos)
        bush = {} if factor is None else {
            k: dataclasses.replace(
                b, translational_n_per_mm=tuple(factor * x for x in b.translational_n_per_mm),
                translational_damping_ns_per_m=tuple(factor * x for x in b.translational_damping_ns_per_m),
                rotational_nm_per_deg=None if b.rotational_nm_per_deg is None else factor * b.rotational_nm_per_deg,
                rotational_damping_nms_per_deg=factor * b.rotational_damping_nms_per_deg)
            for k, b in ax.bushings.items()}
        v = v.with_axle(dataclasses.replace(ax, bushings=bush))
    return v


def corner_of(axle: str) -> str:
    return next(c for c, a, s in builder.CORNERS if a == axle and s > 0)
