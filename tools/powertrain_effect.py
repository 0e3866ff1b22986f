"""What the powertrain on its mounts changes: the built-in car against itself before [O] (no
[powertrain], the engine a 140 kg lump of the body), on the paper test and on ISO 8608 class C
at 72 km/h: mean RMSI (z) and a_w (Wk, z) at the five positions, and the share of the driver
seat surface's acceleration energy (z, 0.5-80 Hz) that lies at 8-16 Hz. Prints a table and
writes the numbers as JSON.

    PYTHONPATH=src python tools/powertrain_effect.py [--json powertrain_effect.json] [--duration 20]
"""
from __future__ import annotations

import argparse
import json
import tomllib
from importlib import resources

import numpy as np
import tomli_w
from scipy.signal import welch

from ridesim.ride import run as ride
from ridesim.vehicle import reader as vehicle

BAND_HZ, TOTAL_HZ = (8.0, 16.0), (0.5, 80.0)


def before_and_after() -> dict[str, vehicle.Vehicle]:
    """The built-in car, and the same file as it was before [O]: no [powertrain], a 140 kg engine lump."""
    text = resources.files("ridesim").joinpath("data", "paper_sedan.toml").read_text()
    doc = tomllib.loads(text)
    doc.pop("powertrain")
    next(l for l in doc["body"]["flex"]["lumps"] if l["name"] == "engine")["mass_kg"] = 140.0
    return {"before": vehicle.parse(tomli_w.dumps(doc), "<before [O]>"), "after": vehicle.load()}


def band_share(t: np.ndarray, a: np.ndarray, window) -> float:
    """Share of the acceleration's energy in TOTAL_HZ that lies in BAND_HZ (Welch PSD, 2 s segments)."""
    keep = (t >= window[0]) & (t <= window[1])
    fs = 1.0 / float(np.median(np.diff(t)))
    f, p = welch(a[keep], fs=fs, nperseg=min(int(2 * fs), int(keep.sum())))
    total = (f >= TOTAL_HZ[0]) & (f <= TOTAL_HZ[1])
    band = (f >= BAND_HZ[0]) & (f <= BAND_HZ[1])
    return float(p[band].sum() / p[total].sum())


def measure(v: vehicle.Vehicle, spec: ride.RunSpec) -> dict:
    r = ride.simulate(v, spec)
    comfort = r.comfort()
    seat = r.acc.get("seat_driver", r.acc["driver"])[:, 2]
    return {"rmsi_mean": r.rmsi_means(), "a_w": {p: comfort[p]["a_w"] for p in ride.POSITIONS},
            "driver_seat_share_8_16_hz": band_share(r.t, seat, r.window)}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--json", default="powertrain_effect.json")
    ap.add_argument("--duration", type=float, default=20.0, help="ISO 8608 run length (s)")
    args = ap.parse_args()
    runs = {"paper test (10 x 10 mm bar, 40 km/h, 3 s)": ride.RunSpec(),
            f"ISO 8608 class C, 72 km/h, {args.duration:g} s": ride.RunSpec(road="iso8608:class=C,seed=1",
                                                                           speed_kph=72.0,
                                                                           duration_s=args.duration)}
    cars = before_and_after()
    out = {name: {k: measure(v, spec) for k, v in cars.items()} for name, spec in runs.items()}
    for name, res in out.items():
        print(f"\n{name}")
        print("| | " + " | ".join(ride.POSITIONS) + " | driver seat 8-16 Hz share |")
        print("|---|" + "---|" * (len(ride.POSITIONS) + 1))
        for k, m in res.items():
            for metric in ("rmsi_mean", "a_w"):
                cells = " | ".join(f"{m[metric][p]:.4f}" for p in ride.POSITIONS)
                share = f"{100 * m['driver_seat_share_8_16_hz']:.1f} %" if metric == "a_w" else ""
                print(f"| {k}: {metric} (m/s^2) | {cells} | {share} |")
    with open(args.json, "w") as fh:
        json.dump(out, fh, indent=1)
    print(f"\nwrote {args.json}")


if __name__ == "__main__":
    main()
