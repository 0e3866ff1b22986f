"""Figures of the ride half of the design (studies.design_ride): Fig. 8 SDF curves, Fig. 9 RMSI bars, Tables 17/18 marks."""
from __future__ import annotations

import numpy as np

from ridesim.ride.run import POSITIONS
from ridesim.studies.design_ride import CombinedMarks


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


DESIGN_STYLES = {"design": ("tab:grey", "-"), "target": ("black", "--"), "axiom 1": ("tab:blue", "-"),
                 "axiom 2": ("tab:red", ":")}


def plot_sdf_curves(path, axles: dict, points: int = 41, title: str = "") -> None:
    """Fig. 8: each SDF against wheel travel for the design, the target, axiom 1 and axiom 2.

    ``axles``: {'design': Axle, 'axiom 1': Axle, 'axiom 2': Axle} of one axle position.
    """
    from ridesim import files
    from ridesim.design.performance import study_travel
    from ridesim.kinematics.sdf import SDF_UNITS

    plt = _plt()
    design = axles["design"]
    travel = study_travel(design, points)
    frs = design.frs
    fig, axs = plt.subplots(1, len(frs), figsize=(3.3 * len(frs), 3.6), squeeze=False)
    curves = {k: ax.corner().curves(travel, extras=False) for k, ax in axles.items()}
    for ax, fr in zip(axs[0], frs):
        for k, c in curves.items():
            col, ls = DESIGN_STYLES.get(k, (None, "-"))
            ax.plot(c[fr], travel, color=col, ls=ls, lw=1.6, label=k)
        col, ls = DESIGN_STYLES["target"]
        ax.plot(design.targets.at(fr, travel), travel, color=col, ls=ls, lw=1.2, label="target")
        ax.set_title(fr.replace("_", " "), fontsize=10)
        ax.set_xlabel(SDF_UNITS.get(fr, ""))
        ax.grid(alpha=0.3)
    axs[0][0].set_ylabel("wheel travel (mm, + bump)")
    axs[0][0].legend(fontsize=8)
    fig.suptitle(title or f"SDFs of the {design.position} axle against wheel travel (cf. paper Fig. 8)")
    fig.tight_layout()
    files.save_figure(fig, path, dpi=110)


def plot_rmsi_bars(path, values: dict[str, dict[str, float]], noise: dict[str, float] | None = None,
                   title: str = "", ylabel: str = "mean RMSI (m/s^2), Eq. 10") -> None:
    """Fig. 9: mean RMSI per position, a bar per design; the change from the first design in %."""
    from ridesim import files

    plt = _plt()
    names = list(values)
    fig, ax = plt.subplots(figsize=(9, 4.2))
    width = 0.8 / len(names)
    colours = ["tab:grey", "tab:blue", "tab:red", "tab:green"]
    base = values[names[0]]
    for k, name in enumerate(names):
        xs = np.arange(len(POSITIONS)) + (k - (len(names) - 1) / 2) * width
        ys = [values[name][p] for p in POSITIONS]
        err = [noise[p] for p in POSITIONS] if noise and k > 0 else None
        ax.bar(xs, ys, width, label=name, color=colours[k % len(colours)], yerr=err, capsize=2)
        if k > 0:
            for xx, p, y in zip(xs, POSITIONS, ys):
                ax.text(xx, y, f"{100 * (y / base[p] - 1):+.2f}%", ha="center", va="bottom", fontsize=7, rotation=90)
    lo = min(min(v.values()) for v in values.values())
    hi = max(max(v.values()) for v in values.values())
    ax.set_ylim(max(0.0, lo - 0.25 * (hi - lo) - 0.02 * hi), hi + 0.35 * (hi - lo) + 0.02 * hi)
    ax.set_xticks(range(len(POSITIONS)), POSITIONS)
    ax.set_ylabel(ylabel)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3, axis="y")
    ax.set_title(title or "mean RMSI per position (cf. paper Fig. 9); % change from the design"
                 + ("; error bars: equilibrium noise floor" if noise else ""), fontsize=9)
    fig.tight_layout()
    files.save_figure(fig, path, dpi=110)


def plot_combined(path, cm: CombinedMarks, title: str = "") -> None:
    """Tables 17/18 as a picture: DP rows, paired FR columns, A / B / C cells."""
    from ridesim import files

    plt = _plt()
    colours = {"A": "#f4a582", "B": "#92c5de", "C": "#b2abd2", "": "#ffffff"}
    n_dp, n_col = cm.marks.shape
    fig, ax = plt.subplots(figsize=(2.2 + 1.4 * (n_col + 1), 1.2 + 0.3 * n_dp))
    for j in range(n_dp):
        for k in range(n_col + 1):
            m = cm.marks[j, k] if k < n_col else cm.overall[j]
            ax.add_patch(plt.Rectangle((k - 0.5, j - 0.5), 1, 1, fc=colours[m], ec="grey", lw=0.5))
            ax.text(k, j, m, ha="center", va="center", fontsize=9, fontweight="bold" if k == n_col else "normal")
        if cm.overall[j] == "A":
            ax.add_patch(plt.Rectangle((-0.5, j - 0.5), n_col + 1, 1, fill=False, ec="black", lw=1.8))
    heads = [f"{(s or '-').split(' ', 1)[-1]}\n({(r or '-').split(' ', 1)[-1]})" for s, r in cm.columns] + ["overall"]
    ax.set_xlim(-0.5, n_col + 0.5)
    ax.set_ylim(n_dp - 0.5, -0.5)
    ax.set_xticks(range(n_col + 1), heads, fontsize=8)
    ax.set_yticks(range(n_dp), cm.dps, fontsize=8)
    ax.xaxis.tick_top()
    ax.set_title(title or f"{cm.axle} axle: A ride, B SDF, C both (thresholds ride {cm.ride_threshold:g}, "
                 f"SDF {cm.sdf_threshold:g} of the row max); box: decoupled (A)", fontsize=9)
    fig.tight_layout()
    files.save_figure(fig, path, dpi=110)
