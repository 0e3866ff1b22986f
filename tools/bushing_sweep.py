"""Bushing-stiffness sweep: the cleat run's transmissibility above 20 Hz against bushing stiffness.

Every bushing of the example vehicle (docs/examples/sedan_force_elements.toml) is scaled
by one factor (stiffness and damping together, so the loss factor stays), plus the same
car with rigid joints; each runs the default 10 mm bar cleat at 40 km/h. Prints a table,
writes JSON and the README figure (body acceleration spectrum, band transmissibility).
Usage: python tools/bushing_sweep.py [--scales 0.125,0.25,0.5,0.75,1] [--plot docs/bushing_sweep.png]
(Stiffer bushings run too: a bushing mode too fast for the step gets armature, src/ridesim/model/bushing_step.py.)
"""
from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

from ridesim.model import compliance
from ridesim.ride import run as ride
from ridesim.vehicle import reader as vehicle

EXAMPLE = Path(__file__).resolve().parents[1] / "docs" / "examples" / "sedan_force_elements.toml"


def spectrum(res, name: str) -> tuple[np.ndarray, np.ndarray]:
    t, a = res.t, res.acc[name][:, 2]
    keep = (t >= res.window[0]) & (t <= res.window[1])
    a = a[keep] - a[keep].mean()
    w = np.hanning(len(a))
    return np.fft.rfftfreq(len(a), t[1] - t[0]), np.abs(np.fft.rfft(a * w)) * 2 / w.sum()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--vehicle", default=str(EXAMPLE))
    ap.add_argument("--scales", default="0.125,0.25,0.5,0.75,1")
    ap.add_argument("--plot", default="docs/bushing_sweep.png")
    ap.add_argument("--json-out", default="bushing_sweep.json")
    args = ap.parse_args()
    base = vehicle.load(args.vehicle)
    cases = [(f"x{float(s):g}", float(s)) for s in args.scales.split(",")] + [("rigid", None)]
    rows, spectra = [], {}
    for label, factor in cases:
        res = ride.simulate(compliance.scaled_bushings(base, factor))
        rows.append({"bushings": label, "scale": factor,
                     "transmissibility_20_60hz": compliance.transmissibility(res),
                     "body_rms_20_60hz": float(np.sqrt(np.mean([compliance.band_rms(res.t, res.acc[p][:, 2],
                                                                                      window=res.window) ** 2
                                                                 for p in res.acc]))),
                     "rmsi_driver": res.rmsi_means()["driver"],
                     "max_link_violation_mm": res.max_link_violation_m * 1e3})
        spectra[label] = spectrum(res, "floor")
        r = rows[-1]
        print(f"{label:>7}  T(20-60 Hz) {r['transmissibility_20_60hz']:.4f}  body band r.m.s. "
              f"{r['body_rms_20_60hz']:.4f} m/s^2  RMSI driver {r['rmsi_driver']:.4f}  "
              f"link violation {r['max_link_violation_mm']:.4f} mm", flush=True)
    Path(args.json_out).write_text(json.dumps(rows, indent=1))
    print(f"wrote {args.json_out}")
    if args.plot:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4))
        for label, (f, amp) in spectra.items():
            ax1.semilogy(f, amp, label=f"bushings {label}", lw=1.6 if label == "rigid" else 1.0,
                         color="k" if label == "rigid" else None)
        ax1.axvspan(*compliance.BAND_HZ, color="0.9")
        ax1.set(xlim=(0, 100), ylim=(1e-6, 0.3), xlabel="frequency (Hz)", ylabel="floor vertical acceleration (m/s^2)",
                title="10 mm cleat at 40 km/h: floor spectrum")
        ax1.legend(fontsize=8)
        sw = [r for r in rows if r["scale"] is not None]
        rigid = next(r for r in rows if r["scale"] is None)
        for key, label in (("transmissibility_20_60hz", "body / wheel band r.m.s."),
                           ("body_rms_20_60hz", "body band r.m.s. (same cleat input)")):
            ax2.semilogx([r["scale"] for r in sw], [r[key] / rigid[key] for r in sw], "o-", label=label)
        ax2.axhline(1.0, color="k", ls="--", label="rigid joints")
        ax2.set_xticks([r["scale"] for r in sw], [f"{r['scale']:g}" for r in sw])
        ax2.minorticks_off()
        ax2.set(xlabel="bushing stiffness / example vehicle's", ylabel="20-60 Hz, relative to rigid joints",
                title="transmissibility above 20 Hz")
        ax2.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(args.plot, dpi=110)
        print(f"wrote {args.plot}")


if __name__ == "__main__":
    main()
