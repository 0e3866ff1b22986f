"""The figures of docs/seats.md: the paper test's mean RMSI at the five body points, and SEAT (the
seat surface's a_w over the floor's, ISO 10326-1) on the paper test and on ISO 8608 class C at
72 km/h, for a vehicle (default: the built-in car); and each seat's closed-form peak.

    PYTHONPATH=src python tools/seat_figures.py [--vehicle FILE] [--plot docs/seats.png]

With seats it also puts the car on the four-post rig (1 mm heave sweep 0.5-25 Hz, 40 s) and gives
each seat's transmissibility there (seat surface / floor beneath) against its closed form.
"""
from __future__ import annotations

import argparse

import numpy as np

from ridesim.ride import run as ride
from ridesim.vehicle import reader as vehicle


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--vehicle", default=None)
    ap.add_argument("--plot", default=None)
    args = ap.parse_args()
    v = vehicle.load(args.vehicle)
    f = np.linspace(0.5, 20.0, 3901)
    for pos, s in v.seats.items():
        t = np.abs(s.transmissibility(f))
        print(f"{pos} seat (closed form, rigid floor): peak {t.max():.2f} at {f[np.argmax(t)]:.2f} Hz, "
              f"{np.interp(10.0, f, t):.2f} at 10 Hz")
    if v.seats:
        from ridesim.rigs import four_post

        sig, band, _ = four_post.make_signal(v, "sweep", 1.0, (0.5, 25.0), "heave", 40.0, None)
        rig = four_post.run(v, sig, band, "heave")
        for pos, t in rig.seat.items():
            closed = np.abs(v.seats[pos].transmissibility(rig.f))
            sel = (rig.f >= 1.0) & (rig.f <= 20.0)
            print(f"{pos} seat in the car on the rig: peak {t.max():.2f} at {rig.f[np.argmax(t)]:.2f} Hz; "
                  f"max abs(T / closed form - 1) over 1-20 Hz {100 * np.max(np.abs(t[sel] / closed[sel] - 1)):.2f} %, "
                  f"min coherence {rig.seat_coherence[pos][sel].min():.4f}")
        if args.plot:
            import matplotlib

            matplotlib.use("Agg")
            import matplotlib.pyplot as plt

            fig, ax = plt.subplots(figsize=(8, 4.5))
            for k, (pos, t) in enumerate(rig.seat.items()):
                ax.plot(rig.f, t, color=f"C{k}", label=f"{pos}: in the car on the four-post rig")
            ax.plot(f, np.abs(next(iter(v.seats.values())).transmissibility(f)), "k--", lw=0.9,
                    label="closed form, rigid floor")
            ax.set_xscale("log")
            ax.set_xlabel("frequency (Hz)")
            ax.set_ylabel("seat surface / floor, z (-)")
            ax.grid(alpha=0.3, which="both")
            ax.legend(fontsize=8)
            ax.set_title("seat transmissibility, built-in car (ASSUMPTION seats)")
            fig.tight_layout()
            fig.savefig(args.plot, dpi=100)
    for name, spec in (("paper test (10 x 10 mm bar, 40 km/h, 3 s)", ride.RunSpec()),
                       ("ISO 8608 class C, 72 km/h, 10 s", ride.RunSpec(road="iso8608:class=C", speed_kph=72.0,
                                                                         duration_s=10.0))):
        r = ride.simulate(v, spec)
        print(f"\n{name}")
        print("| position | " + " | ".join(ride.POSITIONS) + " |")
        print("|---|" + "---|" * len(ride.POSITIONS))
        print("| mean RMSI z (m/s^2) | " + " | ".join(f"{x:.5f}" for x in r.rmsi_means().values()) + " |")
        for pos, m in r.seats().items():
            print(f"- {pos}: a_w seat {m['a_w_seat']:.4f}, floor {m['a_w_floor']:.4f} m/s^2, "
                  f"SEAT {m['seat_pct']:.1f} %, seat RMSI {m['rmsi_mean_seat']:.4f}, VDV {m['vdv_seat']:.4f}")


if __name__ == "__main__":
    main()
