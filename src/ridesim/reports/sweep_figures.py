"""Figures of a sweep (studies.study): each output against each parameter, and the tornado of sensitivities."""
from __future__ import annotations

import numpy as np

from ridesim.studies.parameter_study import Outcome, sensitivities


def plot_response(path, outcome: Outcome) -> None:
    """One panel per (output, parameter): the output against the parameter at every finished point."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from ridesim.files import save_figure

    st = outcome.study
    ok = [r for r in outcome.rows if r["status"] == "ok"]
    bad = [r for r in outcome.rows if r["status"] != "ok"]
    np_, no = len(st.parameters), len(st.outputs)
    fig, axes = plt.subplots(no, np_, figsize=(3.2 * np_ + 0.8, 2.4 * no + 0.8), squeeze=False)
    for i, o in enumerate(st.outputs):
        for j, p in enumerate(st.parameters):
            ax = axes[i][j]
            xs = np.array([r[p.name] for r in ok], float)
            ys = np.array([r[o] for r in ok], float)
            ux = np.unique(xs)
            if 1 < len(ux) <= 12 and len(ux) < len(xs):  # repeated values (a grid): the main effect
                ax.plot(ux, [ys[xs == u].mean() for u in ux], "-", color="C1", lw=1.5,
                        label="mean over the other parameters")
                if i == 0 and j == 0:
                    ax.legend(fontsize=7)
            elif len(st.parameters) == 1 and len(xs) > 1:
                order = np.argsort(xs)
                ax.plot(xs[order], ys[order], "-", color="C0", lw=1)
            ax.plot(xs, ys, "o", ms=3.5, color="C0", alpha=0.7)
            for r in bad:  # failed points on the axis, marked
                ax.axvline(r[p.name], color="C3", lw=0.8, ls=":")
            if i == no - 1:
                ax.set_xlabel(f"{p.name} [{p.unit}]" if p.unit else p.name, fontsize=8)
            if j == 0:
                ax.set_ylabel(o, fontsize=8)
            ax.tick_params(labelsize=7)
            ax.grid(alpha=0.3)
    fig.suptitle(f"{st.name}: {len(ok)} of {len(outcome.rows)} points ({st.design})"
                 + (f", {len(bad)} failed (red dotted)" if bad else ""), fontsize=10)
    fig.tight_layout()
    save_figure(fig, path, dpi=110)


def plot_tornado(path, outcome: Outcome) -> None:
    """Per output, the parameters' linear effects over their studied ranges, largest on top."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from ridesim.files import save_figure

    st = outcome.study
    sens = sensitivities(outcome)
    no = len(st.outputs)
    fig, axes = plt.subplots(no, 1, figsize=(7.5, 0.45 * len(st.parameters) * no + 1.2 * no + 0.5), squeeze=False)
    for i, o in enumerate(st.outputs):
        ax = axes[i][0]
        items = sorted(((n, v) for n, v in sens[o].items() if v is not None), key=lambda kv: abs(kv[1]))
        if items:
            names, vals = zip(*items)
            ax.barh(range(len(vals)), vals, color=["C3" if v > 0 else "C0" for v in vals])
            ax.set_yticks(range(len(vals)), names, fontsize=8)
        ax.axvline(0.0, color="k", lw=0.8)
        ax.set_title(f"{o}: change over each parameter's range (linear fit)", fontsize=9)
        ax.set_xlabel(f"change of {o} from the lowest to the highest value studied (red: up, blue: down)",
                      fontsize=7)
        ax.tick_params(axis="x", labelsize=7)
        ax.grid(axis="x", alpha=0.3)
    fig.tight_layout()
    save_figure(fig, path, dpi=110)
