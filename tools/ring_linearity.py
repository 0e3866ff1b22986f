"""The rigid ring on the linear model against the nonlinear run, over bars of several heights.

The built-in car on its rigid rings, linearised as ``ridesim linear`` does (linear.linearise: the
controls by ``mjd_transitionFD``, each road frame's tilt by central differences of one step) and
driven by its road inputs to first order (LinearModel.road_deviation). Printed per bar height (the
paper's is 10 mm, 10 mm long): the mean RMSI of each position, linear against nonlinear, in z and x,
and the validity check's largest |dF_n beta| / |F_n0 beta| and tilt-force error. Writes JSON.

Usage: python tools/ring_linearity.py [--heights 0.1,1,3,5,10] [--json-out ring_linearity.json]
"""
from __future__ import annotations

import argparse
import json

from ridesim.linear import model as linear
from ridesim.ride import run as ride
from ridesim.vehicle import reader as vehicle


def compare(v, height_mm: float) -> dict:
    prep = ride.prepare(v, ride.RunSpec(road=f"bar:height_mm={height_mm:g}"))
    lin, validity = linear.simulate(v, prep.spec)
    nonlin = ride.postprocess(prep, ride.execute(prep), v)
    out = {"validity": validity.as_json()}
    for axis, name in ((2, "z"), (0, "x")):
        a, b = lin.rmsi_means(axis), nonlin.rmsi_means(axis)
        out[name] = {p: {"linear": a[p], "nonlinear": b[p], "diff": a[p] / b[p] - 1.0} for p in a}
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--heights", default="0.1,1,3,5,10", help="bar heights, mm (10 mm long)")
    ap.add_argument("--json-out", default="ring_linearity.json")
    args = ap.parse_args()
    v = vehicle.load()
    if any(ax.tyre.model != "rigid_ring" for ax in v.axles.values()):
        raise SystemExit("the built-in car's tyres are not rigid rings")
    results = {}
    print(f"{'bar mm':>6}  {'mean RMSI z: linear vs nonlinear':>32}  {'x':>17}  {'|dFn b|/|Fn0 b|':>15}  "
          f"{'tilt force':>10}  holds")
    for h in (float(s) for s in args.heights.split(",")):
        res = results[f"{h:g} mm"] = compare(v, h)
        z = [d["diff"] for d in res["z"].values()]
        x = [d["diff"] for d in res["x"].values()]
        val = res["validity"]
        print(f"{h:6g}  {100 * min(z):+14.2f} .. {100 * max(z):+6.2f} %  {100 * min(x):+6.2f} .. {100 * max(x):+6.2f} %"
              f"  {val['max_bilinear_ratio']:15.3f}  {100 * val['max_tilt_force_error']:9.1f}%  {val['holds']}")
    with open(args.json_out, "w") as fh:
        json.dump(results, fh, indent=1)
    print(f"wrote {args.json_out}")


if __name__ == "__main__":
    main()
