"""The figures of docs/four-post.md: the built-in car on the four-post rig, 1 and 10 mm heave sweeps
against the linear model at rest, the quasi-static limit, a random drive replayed from CSV.

    PYTHONPATH=src python tools/four_post_figures.py [--plot docs/four_post.png]
"""
from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np

from ridesim.rigs import four_post, signals
from ridesim.vehicle import reader as vehicle

POSITIONS = ("driver", "floor", "steering", "vip", "passenger")


def band_error(r, lo=1.0, hi=20.0):
    sel = (r.f >= lo) & (r.f <= hi)
    return {p: (float(np.max(np.abs(r.transmissibility[f"{p}_z"][sel] / r.linear[f"{p}_z"][sel] - 1))),
                float(np.min(r.coherence[f"{p}_z"][sel]))) for p in POSITIONS}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--plot", default=None)
    ap.add_argument("--duration", type=float, default=40.0)
    args = ap.parse_args()
    v = vehicle.load()
    runs = {}
    for amp in (1.0, 10.0):
        t0 = time.perf_counter()
        sig, band, _ = four_post.make_signal(v, "sweep", amp, (0.5, 25.0), "heave", args.duration, None)
        runs[amp] = four_post.run(v, sig, band, "heave")
        r = runs[amp]
        print(f"\n### {amp:g} mm heave sweep 0.5-25 Hz, {args.duration:g} s ({time.perf_counter() - t0:.0f} s wall)")
        print("| position | max abs(T / T_linear - 1), 1-20 Hz | min coherence, 1-20 Hz | T at heave peak (time / linear) |")
        print("|---|---|---|---|")
        for p, (e, c) in band_error(r).items():
            n = f"{p}_z"
            i = int(np.argmax(r.linear[n]))
            print(f"| {p} | {100 * e:.2f} % | {c:.4f} | {r.transmissibility[n][i]:.3f} / {r.linear[n][i]:.3f} "
                  f"at {r.f[i]:.2f} Hz |")
        if r.lift_off:
            print("lift-off:", four_post.lift_message(r.lift_off))
        for c, (s, lo, hi) in r.post_force_range.items():
            print(f"post {c}: static {s:.0f} N, {lo:.0f}..{hi:.0f} N")
    print("\n### quasi-static heave (sine, 1 mm)")
    print("| f (Hz) | driver T | linear | floor T | vip T |")
    print("|---|---|---|---|---|")
    for f in (0.2, 0.3, 0.5, 0.7):
        sig, band, _ = four_post.make_signal(v, f"sine:f={f}", 1.0, None, "heave", max(16.0, 4.0 / f * 1.01), None)
        r = four_post.run(v, sig, band, "heave")
        print(f"| {r.f[0]:.3f} | {r.transmissibility['driver_z'][0]:.3f} | {r.linear['driver_z'][0]:.3f} | "
              f"{r.transmissibility['floor_z'][0]:.3f} | {r.transmissibility['vip_z'][0]:.3f} |")
    sig, _, _ = four_post.make_signal(v, "random:seed=3", 1.0, (0.5, 25.0), "heave", args.duration, None)
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "drive.csv"
        signals.write_csv(path, sig)
        replay, band, _ = four_post.make_signal(v, f"csv:path={path}", None, (0.5, 25.0), "heave", None, None)
        rr = four_post.run(v, replay, band, "heave")
    sw = runs[1.0]
    sel = (sw.f >= 1.0) & (sw.f <= 20.0)
    print("\n### random 1 mm (peak) replayed from CSV against the 1 mm sweep, 1-20 Hz where coherence > 0.9")
    for p in POSITIONS:
        n = f"{p}_z"
        coh = np.interp(sw.f[sel], rr.f, rr.coherence[n])
        tr = np.interp(sw.f[sel], rr.f, rr.transmissibility[n])
        good = coh > 0.9
        print(f"- {p}: {good.sum()}/{sel.sum()} bins, max difference "
              f"{100 * np.max(np.abs(tr[good] / sw.transmissibility[n][sel][good] - 1)):.2f} %")
    if args.plot:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, axes = plt.subplots(2, 1, figsize=(9, 8), sharex=True)
        for k, p in enumerate(("driver", "floor", "vip")):
            n = f"{p}_z"
            axes[0].loglog(sw.f, sw.transmissibility[n], color=f"C{k}", label=f"{p}: 1 mm sweep")
            axes[0].loglog(runs[10.0].f, runs[10.0].transmissibility[n], color=f"C{k}", ls=":", label=f"{p}: 10 mm")
            axes[0].loglog(sw.f, sw.linear[n], color="k", lw=0.7, ls="--")
            axes[1].semilogx(rr.f, rr.coherence[n], color=f"C{k}", label=f"{p}: random (CSV)")
            axes[1].semilogx(sw.f, sw.coherence[n], color=f"C{k}", ls="--", lw=0.8)
        axes[0].set_ylabel("heave transmissibility z (-)\nblack dashed: linear model at rest")
        axes[0].legend(fontsize=7, ncol=2)
        axes[1].set_ylabel("coherence (dashed: sweep)")
        axes[1].set_xlabel("frequency (Hz)")
        axes[1].legend(fontsize=7)
        for ax in axes:
            ax.grid(alpha=0.3, which="both")
        fig.suptitle("built-in car on the four-post rig, heave")
        fig.tight_layout()
        fig.savefig(args.plot, dpi=100)


if __name__ == "__main__":
    main()
