"""The rigid ring's time-step study: the paper's test (10 x 10 mm bar, 40 km/h, 3 s) on the built-in
car at a ladder of steps, each compared with the run at a 4x finer step.

For every step h it prints the mean RMSI in z and x at the five positions, the peak longitudinal
force of the front-left tyre (the most step-sensitive figure), the wall time and the real-time
factor, and the worst relative change of each against the run at h/4 (where that run is in the
ladder). The default step is the coarsest step whose z, x and peak F_x are all within 1 % of its
4x finer step: the rigid ring's ``timestep_s`` (tyres/rigid_ring.py) is chosen from this table, and
tests/test_step_accuracy.py keeps it within that 1 %.

Usage: python tools/step_study.py [--json-out step_study.json] [--steps-ms 0.1,0.2,...]
"""
from __future__ import annotations

import argparse
import json
import time

import mujoco
import numpy as np

from ridesim.errors import UserError
from ridesim.ride import run as ride
from ridesim.vehicle import reader as vehicle

DEFAULT_STEPS_MS = (0.1, 0.2, 0.25, 0.3, 0.4, 0.5, 0.8, 1.0, 1.2, 1.6, 2.0)
TOLERANCE = 0.01  # the accuracy a default step must keep against a 4x finer step


def figures(res: ride.RunResult) -> dict:
    """The study's figures of one run: RMSI means in z and x, peak front-left F_x (N)."""
    return {"z": res.rmsi_means(), "x": res.rmsi_means(axis=0), "peak_fx_n": float(np.max(res.fx_n["fl"]))}


def worst_change(a: dict, ref: dict) -> dict[str, float]:
    """Largest relative change of ``a`` from ``ref`` over the positions, per figure (z, x, peak_fx)."""
    return {"z": max(abs(a["z"][p] / ref["z"][p] - 1.0) for p in ride.POSITIONS),
            "x": max(abs(a["x"][p] / ref["x"][p] - 1.0) for p in ride.POSITIONS),
            "peak_fx": abs(a["peak_fx_n"] / ref["peak_fx_n"] - 1.0)}


def markdown_table(runs: dict) -> str:
    """The study as a markdown table (docs/timestep.md)."""
    rows = ["| step ms | driver z | floor z | driver x | floor x | peak F_x N | RTF | vs 4x finer: z / x / peak F_x |",
            "|---:|---:|---:|---:|---:|---:|---:|---|"]
    for key, r in runs.items():
        c = r.get("vs_4x_finer")
        cmp = (f"{100 * c['z']:.2f} % / {100 * c['x']:.2f} % / {100 * c['peak_fx']:.2f} %" if c else "")
        rows.append(f"| {float(key):.2f} | {r['z']['driver']:.4f} | {r['z']['floor']:.4f} | {r['x']['driver']:.4f} | "
                    f"{r['x']['floor']:.4f} | {r['peak_fx_n']:.1f} | {r['rtf']:.1f} | {cmp} |")
    return "\n".join(rows)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--json-out", default="step_study.json")
    ap.add_argument("--steps-ms", default=",".join(f"{s:g}" for s in DEFAULT_STEPS_MS))
    args = ap.parse_args()
    steps = sorted(float(s) for s in args.steps_ms.split(","))
    v = vehicle.load()
    out = {"mujoco": mujoco.__version__, "numpy": np.__version__, "runs": {}}
    for h in steps:
        spec = ride.RunSpec(timestep_s=h * 1e-3)
        t0 = time.perf_counter()
        try:
            res = ride.simulate(v, spec)
        except UserError as e:  # a step too coarse to run (diverges): say so, keep the ladder going
            print(f"{h:g} ms: {e}")
            continue
        wall = time.perf_counter() - t0
        out["runs"][f"{h:g}"] = dict(figures(res), wall_s=wall, rtf=spec.duration_s / wall)
    print(f"MuJoCo {out['mujoco']}, numpy {out['numpy']}: paper test (bar 10 mm, 40 km/h, 3 s), rigid ring")
    print(f"{'step ms':>7} {'driver z':>9} {'floor z':>8} {'driver x':>9} {'floor x':>8} {'peak Fx N':>9} "
          f"{'RTF':>5}  {'vs 4x finer step: z / x / peak Fx (%)':>38}")
    for key, r in out["runs"].items():
        finer = out["runs"].get(f"{float(key) / 4:g}")
        if finer:
            r["vs_4x_finer"] = worst_change(r, finer)
            c = r["vs_4x_finer"]
            ok = "ok" if max(c.values()) <= TOLERANCE else "over 1 %"
            cmp = f"{100 * c['z']:6.2f} / {100 * c['x']:6.2f} / {100 * c['peak_fx']:6.2f}  {ok}"
        else:
            cmp = "(no 4x finer run)"
        print(f"{float(key):7.2f} {r['z']['driver']:9.4f} {r['z']['floor']:8.4f} {r['x']['driver']:9.4f} "
              f"{r['x']['floor']:8.4f} {r['peak_fx_n']:9.1f} {r['rtf']:5.1f}  {cmp:>38}")
    print("\nas docs/timestep.md shows it:\n" + markdown_table(out["runs"]))
    with open(args.json_out, "w") as fh:
        json.dump(out, fh, indent=1)
    print(f"wrote {args.json_out}")


if __name__ == "__main__":
    main()
