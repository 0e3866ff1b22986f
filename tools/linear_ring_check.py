"""`ridesim linear --road iso8608:class=B --speed 60` on the built-in car (rigid rings) against a 60 s
nonlinear time-domain run of the same road model: a_w (Wk z, Wd x) per position.

The frequency-domain answer is the PSD integral (linear_response.iso8608_response); the time-domain
run is a realisation of the road model (seed 1, 1000 m = 60 s at 60 km/h) on ride.execute. Also
printed, to tell the linearisation from the record: the linear model's own time-domain run of the
same realisation against the nonlinear one, per fifth of the record (driver z r.m.s.), and how far
the nonlinear car has drifted from its road frames (the rigid rings' anchors move at exactly the
speed along X; the chassis servo holds the speed along the body's own x axis).

Usage: python tools/linear_ring_check.py [--seed 1] [--duration 60] [--json-out linear_ring_check.json]
"""
from __future__ import annotations

import argparse
import json

import numpy as np

from ridesim.linear import model as linear, response as linear_response
from ridesim.ride import metrics, run as ride
from ridesim import roads
from ridesim.vehicle import reader as vehicle

SPEED_KPH = 60.0
DRIFT_WARN_M = 0.02  # beyond this lead on its road frames the nonlinear ring run is not the road's (docs/linear.md)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--duration", type=float, default=60.0, help="s of road after the 0.25 s settle")
    ap.add_argument("--json-out", default="linear_ring_check.json")
    args = ap.parse_args()
    v = vehicle.load()
    length = args.duration * SPEED_KPH / 3.6
    road = f"iso8608:class=B,seed={args.seed},length_m={length:g}"
    prep = ride.prepare(v, ride.RunSpec(road=road, speed_kph=SPEED_KPH, duration_s=args.duration + 0.25))
    lm = linear.linearise(prep)
    fd = linear_response.iso8608_response(lm, v, roads.road_from_spec("iso8608:class=B"))
    sd = ride.execute(prep)
    td = ride.postprocess(prep, sd, v)
    lin = ride.postprocess(prep, linear.response(lm, lm.road_deviation()), v)
    out = {"road": road, "positions": {}, "validity": fd.validity.as_json("rms")}
    print(f"ISO 8608 class B at {SPEED_KPH:g} km/h, {prep.model.opt.timestep * 1e3:g} ms step; time domain: "
          f"{args.duration:g} s of seed {args.seed}")
    print(f"{'position':10s} {'a_w z: PSD':>11} {'60 s run':>9} {'diff':>7}   {'a_w x: PSD':>10} {'60 s run':>9} "
          f"{'diff':>7}")
    for p in ride.POSITIONS:
        z = metrics.summary(td.t, td.acc[p][:, 2], "Wk", window=td.window)["a_w"]
        x = metrics.summary(td.t, td.acc[p][:, 0], "Wd", window=td.window)["a_w"]
        out["positions"][p] = {"a_w_psd": fd.a_w[p], "a_w_time": z, "a_w_x_psd": fd.a_w_x[p], "a_w_x_time": x}
        print(f"{p:10s} {fd.a_w[p]:11.4f} {z:9.4f} {100 * (fd.a_w[p] / z - 1):+6.1f}%   {fd.a_w_x[p]:10.4f} "
              f"{x:9.4f} {100 * (fd.a_w_x[p] / x - 1):+6.1f}%")
    val = fd.validity
    print(f"bilinear term (PSD, r.m.s.): |dF_n beta| up to {100 * max(val.bilinear.values()):.0f} % of |F_n0 beta|, "
          f"tilt force off by {100 * val.largest_tilt_force_error:.1f} %: holds {val.holds}")
    n, dt = len(td.t), prep.spec.timestep_s
    drift = np.cumsum(ride._sensor(prep.model, sd, "vel_driver")[:, 0]) * dt + prep.spec.speed_mps * td.t
    print("per fifth of the record: driver z r.m.s., linear run / nonlinear run - 1, and the car's lead on "
          "its road frames (m)")
    out["segments"] = []
    for k in range(5):
        s = slice(k * n // 5, (k + 1) * n // 5)
        ratio = lin.acc["driver"][s, 2].std() / td.acc["driver"][s, 2].std() - 1
        out["segments"].append({"linear_vs_nonlinear": float(ratio), "drift_m": float(drift[s][-1])})
        print(f"  {td.t[s][0]:5.1f}-{td.t[s][-1]:5.1f} s  {100 * ratio:+6.1f} %   {drift[s][-1]:+.4f} m")
    lead = float(np.max(np.abs(drift)))
    out["max_drift_m"] = lead
    if lead > DRIFT_WARN_M:
        print(f"warning: the nonlinear car ran {lead:.3f} m off its road frames: its a_w is not the road's "
              "(docs/linear.md)")
    with open(args.json_out, "w") as fh:
        json.dump(out, fh, indent=1)
    print(f"wrote {args.json_out}")


if __name__ == "__main__":
    main()
