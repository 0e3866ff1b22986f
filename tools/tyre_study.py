"""The rigid-ring tyre's figures for the README: the cleat on the rig at 20/40/60 km/h, and the
paper's test with rigid_ring against envelope (mean RMSI in z and x at the five positions), the
ring at its own 0.8 ms step and at 0.5 and 0.25 ms.

Usage: python tools/tyre_study.py [--json-out tyre_study.json] [--plot-dir docs]
"""
from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

from ridesim.ride import run as ride, tyre_rig
from ridesim.vehicle import reader as vehicle


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--json-out", default="tyre_study.json")
    ap.add_argument("--plot-dir", default=None, help="also write the rig figure (40 km/h) here")
    args = ap.parse_args()
    v = vehicle.load()
    out: dict = {"rig": {}, "car": {}}
    print("front tyre on the rig, 10 x 10 mm bar (changes from the static load):")
    print(f"{'km/h':>5} {'dFz max N':>10} {'dFz min N':>10} {'dFx max N':>10} {'dFx min N':>10} {'Fx/Fz':>6} "
          f"{'Fz rings Hz':>11} {'Fx rings Hz':>11}")
    for kph in (20.0, 40.0, 60.0):
        r = tyre_rig.run(v, "front", "bar", kph)
        s = tyre_rig.event_summary(r)
        out["rig"][f"{kph:g}"] = s
        print(f"{kph:5.0f} {s['dfz_max_n']:10.0f} {s['dfz_min_n']:10.0f} {s['dfx_max_n']:10.0f} {s['dfx_min_n']:10.0f} "
              f"{s['fx_fz_ratio']:6.2f} {s['fz_ringing_hz']:11.1f} {s['fx_ringing_hz']:11.1f}")
        if args.plot_dir and kph == 40.0:
            tyre_rig.plot_run(Path(args.plot_dir) / "tyre_rig.png", r,
                              "front tyre on the rig: 10 x 10 mm bar at 40 km/h (rigid ring, built-in .tir)")
    print("\nthe paper's test (10 x 10 mm bar, 40 km/h, 3 s), mean RMSI (m/s^2):")
    cases = (("envelope", ride.RunSpec(tyre="envelope")), ("rigid_ring", ride.RunSpec(tyre="rigid_ring")),
             ("rigid_ring dt 0.5 ms", ride.RunSpec(tyre="rigid_ring", timestep_s=0.0005)),
             ("rigid_ring dt 0.25 ms", ride.RunSpec(tyre="rigid_ring", timestep_s=0.00025)))  # its own step: 0.8 ms
    for name, spec in cases:
        t0 = time.perf_counter()
        res = ride.simulate(v, spec)
        out["car"][name] = {"z": res.rmsi_means(), "x": res.rmsi_means(axis=0), "wall_s": time.perf_counter() - t0,
                            "fx_fl_range_n": [float(res.fx_n["fl"].min()), float(res.fx_n["fl"].max())],
                            "max_link_violation_mm": res.max_link_violation_m * 1e3}
    print(f"{'position':10} " + " ".join(f"{n + ' ' + d:>26}" for n in out["car"] for d in ("z", "x")))
    for p in ride.POSITIONS:
        print(f"{p:10} " + " ".join(f"{out['car'][n][d][p]:26.4f}" for n in out["car"] for d in ("z", "x")))
    for n, c in out["car"].items():
        print(f"{n}: front-left F_x {c['fx_fl_range_n'][0]:+.0f}..{c['fx_fl_range_n'][1]:+.0f} N, "
              f"closure {c['max_link_violation_mm']:.4f} mm, {c['wall_s']:.1f} s")
    with open(args.json_out, "w") as fh:
        json.dump(out, fh, indent=1)
    print(f"wrote {args.json_out}")


if __name__ == "__main__":
    main()
