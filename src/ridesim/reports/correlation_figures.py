"""Tables, figures and the HTML page of ``ridesim correlate`` (a measured run, or test modes)."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from ridesim import files
from ridesim.correlate.runs import Comparison, psd
from ridesim.reports.study_page import Page, _f

RUN_METRICS = (("rmsi", "RMSI mean"), ("a_w", "a_w"), ("vdv", "VDV"))


def _pct(x) -> str:
    return "-" if x is None else f"{x:+.2f} %"


def run_table(c: Comparison) -> str:
    lines = [f"time offset {c.time_offset_s:+.4f} s (test later than the model when +); window "
             f"{c.window[0]:.3f}..{c.window[1]:.3f} s; errors = (model - test) / test",
             f"{'position':12} {'RMSI test':>10} {'model':>8} {'error':>9} {'a_w test':>9} {'model':>8} "
             f"{'error':>9} {'VDV error':>10}"]
    for k, r in c.positions.items():
        m = r.metrics
        lines.append(f"{k:12} {m['rmsi_test']:10.4f} {m['rmsi_model']:8.4f} {_pct(m['rmsi_error_pct']):>9} "
                     f"{m['a_w_test']:9.4f} {m['a_w_model']:8.4f} {_pct(m['a_w_error_pct']):>9} "
                     f"{_pct(m['vdv_error_pct']):>10}")
    return "\n".join(lines)


def modes_table(doc: dict) -> str:
    lines = [f"{'test':>4} {'model':>5} {'test Hz':>8} {'model Hz':>9} {'error Hz':>9} {'error':>8} {'MAC':>6}"]
    for p in doc["pairs"]:
        mac = "-" if p["mac"] is None else f"{p['mac']:.3f}"
        lines.append(f"{p['test_mode']:4d} {p['model_mode']:5d} {p['test_hz']:8.2f} {p['model_hz']:9.2f} "
                     f"{p['error_hz']:+9.2f} {p['error_pct']:+7.2f}% {mac:>6}")
    if doc["unpaired_test_modes"]:
        lines.append(f"unpaired test modes: {', '.join(map(str, doc['unpaired_test_modes']))}")
    return "\n".join(lines)


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def plot_run(path, c: Comparison, title: str) -> None:
    """Per position: test and model time histories (window shaded) and their PSDs."""
    plt = _plt()
    keys = list(c.positions)
    fig, axes = plt.subplots(len(keys), 2, figsize=(12, 2.4 * len(keys) + 0.8), squeeze=False,
                             gridspec_kw={"width_ratios": [2, 1]})
    for (ax_t, ax_f), k in zip(axes, keys):
        r = c.positions[k]
        ax_t.plot(c.t, r.test, lw=0.7, color="0.3", label=f"test ({r.channel})")
        ax_t.plot(c.t, r.model, lw=0.7, color="tab:red", label="model")
        ax_t.axvspan(*c.window, color="tab:blue", alpha=0.05)
        ax_t.set_ylabel(f"{k}\nm/s^2")
        ax_t.grid(alpha=0.3)
        inside = (c.t >= c.window[0]) & (c.t <= c.window[1])
        top = 0.0
        for x, color in ((r.test, "0.3"), (r.model, "tab:red")):
            f, p = psd(c.t[inside], x[inside])
            ax_f.semilogy(f[1:], p[1:], lw=0.9, color=color)
            top = max(top, float(p.max()))
        ax_f.set_xlim(0, min(100.0, f[-1]))
        if top > 0:
            ax_f.set_ylim(top * 1e-6, top * 3)  # six decades below the peak
        ax_f.set_ylabel("PSD (m/s^2)^2/Hz")
        ax_f.grid(alpha=0.3)
        ax_t.legend(fontsize=7, loc="upper right")
    axes[-1][0].set_xlabel(f"time in the model's frame (s); test shifted by {c.time_offset_s:+.4f} s; shaded: window")
    axes[-1][1].set_xlabel("frequency (Hz), over the window")
    fig.suptitle(title, fontsize=10)
    height = fig.get_figheight()  # fixed margins in inches (tight_layout costs a second per figure)
    fig.subplots_adjust(left=0.08, right=0.98, wspace=0.28, hspace=0.3, top=1 - 0.5 / height, bottom=0.6 / height)
    files.save_figure(fig, path, dpi=100)


def plot_mac(path, macs: np.ndarray, test_ids, title: str) -> None:
    """The MAC matrix, test modes (rows) against model modes (columns), values written in."""
    plt = _plt()
    fig, ax = plt.subplots(figsize=(1.0 + 0.7 * macs.shape[1], 1.0 + 0.6 * macs.shape[0]))
    im = ax.imshow(macs, vmin=0, vmax=1, cmap="viridis")
    for i in range(macs.shape[0]):
        for j in range(macs.shape[1]):
            ax.text(j, i, f"{macs[i, j]:.2f}", ha="center", va="center", fontsize=7,
                    color="k" if macs[i, j] > 0.5 else "w")
    ax.set_xticks(range(macs.shape[1]), [str(j + 1) for j in range(macs.shape[1])])
    ax.set_yticks(range(macs.shape[0]), [str(t) for t in test_ids])
    ax.set_xlabel("model mode")
    ax.set_ylabel("test mode")
    fig.colorbar(im, ax=ax, label="MAC")
    ax.set_title(title, fontsize=8)
    fig.tight_layout()
    files.save_figure(fig, path, dpi=110)


def _write(folder: Path, page: Page, doc: dict) -> None:
    files.write_text(folder / "correlation.json", json.dumps(doc, indent=1, allow_nan=False))
    files.write_text(folder / "index.html", page.render())


def write_run_page(folder: Path, c: Comparison, doc: dict, title: str) -> None:
    """index.html (tables and the overlay figure), overlay.png and correlation.json in ``folder``."""
    page = Page(f"ridesim correlate: {title}")
    page.h(1, page.title)
    page.p(f"Time offset found by cross-correlation: {c.time_offset_s:+.4f} s (positive: the test is later). "
           f"Metrics window {c.window[0]:.3f}..{c.window[1]:.3f} s; sample rates (Hz): "
           + ", ".join(f"{k} {v:.6g}" for k, v in c.rates_hz.items()) + ". Errors are (model - test) / test.", "note")
    rows = []
    for k, r in c.positions.items():
        m = r.metrics
        row = [k, r.channel, m["weighting"]]
        for key, _ in RUN_METRICS:
            row += [_f(m[f"{key}_test"]), _f(m[f"{key}_model"]), _pct(m[f"{key}_error_pct"])]
        rows.append(row)
    head = ["position", "test channel", "weighting"]
    for _, label in RUN_METRICS:
        head += [f"{label} test", "model", "error"]
    page.table(head, rows, "RMSI (m/s^2, unweighted, dT = 0.04 s), ISO 2631-1 a_w (m/s^2) and VDV (m/s^1.75)", left=3)
    bands = doc["third_octave_hz"]
    for k, r in c.positions.items():
        m = r.metrics
        page.table(["1/3 octave Hz"] + [f"{f:.3g}" for f in bands],
                   [["test"] + [_f(x) if x is not None else "-" for x in m["third_octave_rms_test"]],
                    ["model"] + [_f(x) if x is not None else "-" for x in m["third_octave_rms_model"]]],
                   f"{k}: r.m.s. per 1/3-octave band (m/s^2) over the window")
    plot_run(folder / "overlay.png", c, title)
    page.figure("overlay.png", "test and model: time histories (shifted by the offset) and PSDs")
    _write(folder, page, doc)


def write_modes_page(folder: Path, doc: dict, macs, test_ids, title: str) -> None:
    """index.html (pairs, matched points, the MAC matrix), mac.png and correlation.json in ``folder``."""
    page = Page(f"ridesim correlate: {title}")
    page.h(1, page.title)
    rows = [[p["test_mode"], p["model_mode"], f"{p['test_hz']:.2f}", f"{p['model_hz']:.2f}", f"{p['error_hz']:+.2f}",
             f"{p['error_pct']:+.2f} %", "-" if p["mac"] is None else f"{p['mac']:.3f}"] for p in doc["pairs"]]
    page.table(["test mode", "model mode", "test Hz", "model Hz", "error Hz", "error", "MAC"], rows,
               "pairs (by MAC when the test gives shapes, else by order); error = (model - test) / test", left=2)
    if doc["unpaired_test_modes"]:
        page.p(f"Unpaired test modes: {', '.join(map(str, doc['unpaired_test_modes']))}.", "warn")
    if doc["points"]:
        page.table(["test node", "model point", "distance mm"],
                   [[m["test_node"], m["model_point"], f"{m['distance_mm']:.1f}"] for m in doc["points"]],
                   f"test nodes matched to the nearest model point (tolerance {doc['tolerance_mm']:g} mm)", left=2)
    if macs is not None:
        plot_mac(folder / "mac.png", macs, test_ids, title)
        page.figure("mac.png", "MAC matrix: test modes (rows) against the model's (columns)")
    _write(folder, page, doc)
