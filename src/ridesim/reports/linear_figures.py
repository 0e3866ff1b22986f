"""Tables, CSV and figures of the linear ride analysis (what `ridesim linear` prints and writes)."""
from __future__ import annotations

import csv
import io

import numpy as np

from ridesim import files
from ridesim.linear.model import Mode
from ridesim.linear.response import RandomResponse, Transmissibility
from ridesim.ride.run import POSITIONS
from ridesim.reports.ride_figures import LABELS

TRANSMISSIBILITY_HZ = (0.3, 80.0, 400)  # the figure's and CSV's grid: from, to (Hz), points (log)


def modes_table(modes: list[Mode]) -> str:
    lines = [f"{'mode':>4}  {'Hz':>7} {'damping':>8}  {'name':34} where the kinetic energy is"]
    for k, m in enumerate(modes, 1):
        top = sorted(((v, n) for n, v in m.energy.items() if v > 0.05), reverse=True)[:3]
        where = ", ".join(f"{n} {100 * v:.0f} %" for v, n in top)
        lines.append(f"{k:4d}  {m.hz:7.3f} {m.damping_ratio:8.3f}  {m.name:34} {where}")
    return "\n".join(lines)


def transmissibility_csv(path, tr: Transmissibility) -> None:
    """One row per frequency: |a| per m of road and |a| / (2 pi f)^2 (dimensionless) per output."""
    buf = io.StringIO()
    w = csv.writer(buf)
    w.writerow(["f_hz"] + [f"acc_{n}_m_s2_per_m" for n in tr.names] + [f"disp_ratio_{n}" for n in tr.names])
    omega2 = (2 * np.pi * tr.f) ** 2
    for k, f in enumerate(tr.f):
        mag = np.abs(tr.h[k])
        w.writerow([f"{f:.6g}"] + [f"{x:.6g}" for x in mag] + [f"{x:.6g}" for x in mag / omega2[k]])
    files.write_text(path, buf.getvalue())


def psd_csv(path, rr: RandomResponse) -> None:
    """One row per frequency: the road PSD per track and each output's PSD."""
    buf = io.StringIO()
    w = csv.writer(buf)
    units = ["m2_s4_per_hz" if not n.startswith("tyre_load") else "n2_per_hz" for n in rr.names]
    w.writerow(["f_hz", "road_m2_per_hz"] + [f"psd_{n}_{u}" for n, u in zip(rr.names, units)])
    for k, f in enumerate(rr.f):
        w.writerow([f"{f:.6g}", f"{rr.road_psd[k]:.6g}"] + [f"{x:.6g}" for x in rr.psd[k]])
    files.write_text(path, buf.getvalue())


def aw_table(rr: RandomResponse) -> str:
    lines = [f"{'position':24} {'a_w z (Wk)':>11} {'a_w x (Wd)':>11} {'rms z':>9} {'rms x':>9}",
             f"{'':24} {'m/s^2':>11} {'m/s^2':>11} {'m/s^2':>9} {'m/s^2':>9}"]
    for p in POSITIONS:
        lines.append(f"{LABELS[p]:24} {rr.a_w[p]:11.4f} {rr.a_w_x[p]:11.4f} {rr.rms[p + '_z']:9.4f} "
                     f"{rr.rms[p + '_x']:9.4f}")
    return "\n".join(lines)


def plot(path, tr: Transmissibility, modes: list[Mode], title: str, rr: RandomResponse | None = None) -> None:
    """Transmissibility (z and x) per position, the modes marked; with a random road, the PSDs."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = 2 if rr is None else 3
    fig, axes = plt.subplots(rows, 1, figsize=(10, 3.6 * rows), constrained_layout=True)
    for ax, axis in zip(axes, ("z", "x")):
        for p in POSITIONS:
            ax.loglog(tr.f, tr.acceleration(f"{p}_{axis}"), lw=1.2, label=LABELS[p])
        for m in modes:
            ax.axvline(m.hz, color="0.85", lw=0.8, zorder=0)
        ax.set_ylabel(f"|a_{axis}| per m of road, (m/s^2)/m")
        ax.set_title(f"transmissibility road -> {axis} acceleration (in-phase tracks, rear delayed by the wheelbase)",
                     fontsize=9)
        ax.grid(True, which="both", alpha=0.3)
    axes[0].legend(fontsize=8, ncol=3)
    if rr is not None:
        ax = axes[2]
        for p in POSITIONS:
            ax.loglog(rr.f, rr.psd[:, rr.names.index(f"{p}_z")], lw=1.2, label=f"{LABELS[p]} z")
        ax.set_ylabel("PSD, (m/s^2)^2/Hz")
        ax.set_title("acceleration PSD on the random road (z)", fontsize=9)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8, ncol=3)
    axes[-1].set_xlabel("frequency, Hz (grey lines: the modes)")
    fig.suptitle(title, fontsize=10)
    files.save_figure(fig, path, dpi=110)
