"""Tables, CSV and figures of a ride run (what `ridesim simulate` prints and writes)."""
from __future__ import annotations

import csv
import io


import numpy as np

from ridesim import files
from ridesim.ride import metrics
from ridesim.tyres import cams
from ridesim import roads
from ridesim.ride.run import POSITIONS, RunResult, RunSpec
from ridesim.ride.road_input import effective_heights
from ridesim.vehicle.reader import Vehicle, si

LABELS = {"driver": "driver seat", "floor": "floor (driver's foot)", "steering": "steering wheel",
          "vip": "VIP (rear right seat)", "passenger": "passenger seat"}


def rows(result: RunResult) -> list[dict]:
    rmsi, rmsi_x = result.rmsi_means(), result.rmsi_means(axis=0)
    iso = result.comfort()
    out = []
    for p in POSITIONS:
        out.append({"position": p, "rmsi_mean_m_s2": rmsi[p], "rmsi_mean_x_m_s2": rmsi_x[p], "a_w_m_s2": iso[p]["a_w"],
                    "vdv_m_s175": iso[p]["vdv"], "mtvv_m_s2": iso[p]["mtvv"],
                    "crest_factor": iso[p]["crest_factor"], "comfort": iso[p]["label"]})
    return out


def table(result: RunResult) -> str:
    lines = [f"{'position':24} {'RMSI z':>8} {'RMSI x':>8} {'a_w (Wk)':>9} {'VDV':>8} {'MTVV':>8}  ISO 2631-1 comfort",
             f"{'':24} {'m/s^2':>8} {'m/s^2':>8} {'m/s^2':>9} {'m/s^1.75':>8} {'m/s^2':>8}  (z: Wk)"]
    for r in rows(result):
        lines.append(f"{LABELS[r['position']]:24} {r['rmsi_mean_m_s2']:8.4f} {r['rmsi_mean_x_m_s2']:8.4f} {r['a_w_m_s2']:9.4f} "
                     f"{r['vdv_m_s175']:8.4f} {r['mtvv_m_s2']:8.4f}  {r['comfort']}")
    return "\n".join(lines)


def write_csv(path, result: RunResult) -> None:
    buf = io.StringIO()
    data = rows(result)
    w = csv.DictWriter(buf, fieldnames=list(data[0]))
    w.writeheader()
    w.writerows(data)
    files.write_text(path, buf.getvalue())


def plot(path, result: RunResult, title: str) -> None:
    """Vertical acceleration and RMSI(t) at each position, window shaded; tyre loads."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = result.t
    fig, axes = plt.subplots(len(POSITIONS) + 2, 1, figsize=(10, 13.5), sharex=True)
    for ax, p in zip(axes, POSITIONS):
        z, x = result.acc[p][:, 2], result.acc[p][:, 0]
        ax.plot(t, z, lw=0.6, color="0.6", label="a_z")
        ax.plot(t, metrics.rmsi(t, z), lw=1.4, color="tab:red", label="RMSI(t) z, dT = 0.04 s")
        ax.plot(t, metrics.rmsi(t, x), lw=1.2, color="tab:blue", label="RMSI(t) x")
        ax.axvspan(*result.window, color="tab:blue", alpha=0.05)
        ax.set_ylabel(f"{p}\nm/s^2")
        ax.grid(alpha=0.3)
    axes[0].legend(loc="upper right", fontsize=8)
    for c, load in result.tyre_load_n.items():
        axes[-2].plot(t, load / 1e3, lw=0.8, label=c)
        axes[-1].plot(t, result.fx_n.get(c, 0 * t) / 1e3, lw=0.8, label=c)
    axes[-2].set_ylabel("tyre load\nkN")
    axes[-2].legend(fontsize=8, ncol=4)
    axes[-1].set_ylabel("tyre F_x\nkN (+ fwd)")
    axes[-1].set_xlabel("time (s); shaded: metrics window")
    fig.suptitle(title)
    fig.tight_layout()
    files.save_figure(fig, path, dpi=100)


def plot_envelope(path, vehicle: Vehicle, spec: RunSpec, span_m: float = 1.0) -> None:
    """Raw road against the front tyre's effective profile, around the first feature."""
    road = roads.road_from_spec(spec.road)
    centre = getattr(road, "position", 5.0) + 0.5 * getattr(road, "length", 0.0)
    d = np.arange(centre - span_m / 2, centre + span_m / 2, 0.0005)
    if spec.tyre is not None:
        vehicle = vehicle.with_tyre_model(spec.tyre)
    eff = effective_heights(vehicle, road, d)[("front", "left")][0]
    raw = road.height(d, "left", si(vehicle.axle("front").design_contact_mm[1]))
    cams.plot_envelope(d, raw, eff, path,
                       title="what the front tyre feels: raw road vs tandem-cam effective height")
