"""Benchmark: the default bar run (ridesim's rollout path) against a bare mj_step loop, per tyre model.

Cases, run side by side and alternating over several repeats: the built-in car with each
tyre model at its own time step (rigid_ring, its default, at 0.8 ms; envelope at 0.5 ms), the
rigid ring at 0.5 ms (what its step buys), and a second vehicle file (by default
docs/examples/sedan_force_elements.toml: spring and damper curves, stops, bushings). For
each, ridesim's rollout and a bare mj_step loop step the same compiled model from the same
state. Prints medians, real-time factors, ridesim's overhead and the cost ratios, and
writes JSON.
Usage: python tools/bench_ride.py [--repeats 7] [--json-out bench_ride.json] [--compare FILE | --compare none]
"""
from __future__ import annotations

import argparse
import json
import statistics
import time

from pathlib import Path

import mujoco

from ridesim.ride import run as ride
from ridesim.vehicle import reader as vehicle

MODELS = ("rigid_ring", "envelope")
EXAMPLE = Path(__file__).resolve().parents[1] / "docs" / "examples" / "sedan_force_elements.toml"


def _bare(prep) -> float:
    """A plain mj_step loop with the same controls (and the rigid rings' anchors)."""
    m = prep.model
    d = mujoco.MjData(m)
    mujoco.mj_setState(m, d, prep.initial_state, mujoco.mjtState.mjSTATE_FULLPHYSICS)
    ctrl = prep.control[0]
    t0 = time.perf_counter()
    for i in range(prep.nstep):
        ride.set_inputs(m, d, ctrl[i])
        mujoco.mj_step(m, d)
    return time.perf_counter() - t0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--repeats", type=int, default=7)
    ap.add_argument("--json-out", default="bench_ride.json")
    ap.add_argument("--compare", default=str(EXAMPLE), help="a second vehicle file run side by side ('none': off)")
    args = ap.parse_args()
    v = vehicle.load()
    cases = {name: (v, ride.RunSpec(tyre=name)) for name in MODELS}
    cases["rigid_ring at 0.5 ms"] = (v, ride.RunSpec(tyre="rigid_ring", timestep_s=0.0005))  # its step's price
    if args.compare != "none":
        v2 = vehicle.load(args.compare)
        cases[Path(args.compare).stem] = (v2, ride.RunSpec())
    preps, prepare_s = {}, {}
    for name, (veh, spec) in cases.items():
        t0 = time.perf_counter()
        preps[name] = ride.prepare(veh, spec)
        prepare_s[name] = time.perf_counter() - t0
    times = {name: {"rollout": [], "post": [], "bare": []} for name in cases}
    for _ in range(args.repeats):
        for name, prep in preps.items():
            t0 = time.perf_counter()
            sd = ride.execute(prep)
            t1 = time.perf_counter()
            ride.postprocess(prep, sd, cases[name][0])
            t2 = time.perf_counter()
            times[name]["rollout"].append(t1 - t0)
            times[name]["post"].append(t2 - t1)
            times[name]["bare"].append(_bare(prep))
    res = {"repeats": args.repeats, "models": {}}
    for name, prep in preps.items():
        spec = prep.spec
        med = {k: statistics.median(x) for k, x in times[name].items()}
        r = {"nv": int(prep.model.nv), "integrator": mujoco.mjtIntegrator(prep.model.opt.integrator).name,
             "timestep_s": spec.timestep_s, "nstep": prep.nstep, "prepare_s": prepare_s[name],
             "rollout_median_s": med["rollout"], "postprocess_median_s": med["post"],
             "bare_mj_step_median_s": med["bare"], "rtf_rollout": spec.duration_s / med["rollout"],
             "rtf_run_incl_postprocess": spec.duration_s / (med["rollout"] + med["post"]),
             "rtf_bare": spec.duration_s / med["bare"], "overhead_vs_bare": med["rollout"] / med["bare"] - 1.0,
             "us_per_step": 1e6 * med["rollout"] / prep.nstep}
        res["models"][name] = r
        print(f"{name}: default bar run, {prep.nstep} steps of {spec.timestep_s * 1e3:g} ms, nv {r['nv']}, "
              f"{r['integrator']}")
        print(f"  prepare (build, settle, road input)  {r['prepare_s']:8.3f} s (once per vehicle/road)")
        print(f"  ridesim rollout        median {med['rollout']:.3f} s  RTF {r['rtf_rollout']:.1f} "
              f"({r['us_per_step']:.1f} us/step)")
        print(f"  + post-processing      median {med['post']:.3f} s  RTF {r['rtf_run_incl_postprocess']:.1f}")
        print(f"  bare mj_step loop      median {med['bare']:.3f} s  RTF {r['rtf_bare']:.1f}")
        print(f"  ridesim overhead vs bare mj_step: {100 * r['overhead_vs_bare']:+.1f} %")
    base = res["models"]["envelope"]["rollout_median_s"]
    res["rollout_time_over_envelope"] = {n: r["rollout_median_s"] / base for n, r in res["models"].items()}
    print("rollout time relative to the envelope tyre: "
          + ", ".join(f"{n} {x:.2f}" for n, x in res["rollout_time_over_envelope"].items()))
    with open(args.json_out, "w") as fh:
        json.dump(res, fh, indent=1)
    print(f"wrote {args.json_out}")


if __name__ == "__main__":
    main()
