"""``ridesim rig four-post``: the car at rest on four moving posts; transmissibility and post forces."""
from __future__ import annotations

import argparse
import sys

from ridesim.cli.common import RUN_LIMITS, _emit_json, _real, _vehicle
from ridesim.outputs import OutputPlan


def _f_range(text: str) -> tuple[float, float]:
    """argparse type: LO,HI in Hz, two finite positive numbers (the rig checks them against the run)."""
    parts = text.split(",")
    try:
        lo, hi = (float(p) for p in parts) if len(parts) == 2 and len(text) <= 80 else (float("nan"),) * 2
    except ValueError:
        lo = hi = float("nan")
    if not (0.0 < lo <= hi < float("inf")):
        raise argparse.ArgumentTypeError(f"found {text[:60]!r}, expected LO,HI in Hz with 0 < LO <= HI, e.g. 0.5,25")
    return lo, hi


def cmd_four_post(args) -> int:
    from ridesim.rigs import four_post

    v = _vehicle(args)
    signal, band, duration = four_post.make_signal(v, args.signal, args.amplitude_mm, args.f_range, args.phase,
                                                   args.duration, args.timestep)
    with OutputPlan() as plan:
        csv, png = plan.file(args.csv, "--csv", suffixes=(".csv",)), plan.figure(args.plot, "--plot")
        print(f"four-post rig, {v.name}: {signal.label}, {args.phase}, {duration:g} s", file=sys.stderr)
        r = four_post.run(v, signal, band, args.phase, args.timestep)
        if r.lift_off:
            print(f"ridesim: warning: {four_post.lift_message(r.lift_off)}", file=sys.stderr)
        if csv:
            four_post.write_csv(csv, r)
        if png:
            four_post.plot(png, r, f"{v.name} on the four-post rig: {signal.label}, {args.phase}")
    out = {"signal": signal.label, "phase": args.phase, "duration_s": duration,
           "timestep_s": r.run.spec["timestep_s"], **r.as_json()}
    if args.json:
        _emit_json(out)
        return 0
    print(f"{'Hz':>7} " + " ".join(f"{p + '_z':>12}" for p in ("driver", "floor", "vip")) + "   (linear model)")
    step = max(1, len(r.f) // 25)
    for i in range(0, len(r.f), step):
        cells = " ".join(f"{r.transmissibility[n][i]:6.3f}/{r.linear[n][i]:5.3f}" for n in ("driver_z", "floor_z", "vip_z"))
        print(f"{r.f[i]:7.2f} {cells}")
    return 0


def add_parser(sub, add) -> None:
    """The options of `ridesim rig`."""
    rig = sub.add_parser("rig", help="test rigs for the whole car: four-post shaker")
    rsub = rig.add_subparsers(dest="rig", required=True, metavar="RIG")
    fp = rsub.add_parser("four-post", help="the car at rest, each tyre on a moving post: transmissibility at every "
                         "position (H1 and coherence from the time response) beside the linear model, post forces",
                         description="the car at rest, each tyre on a moving post (docs/four-post.md)")
    fp.add_argument("--vehicle", metavar="FILE", help="vehicle file (TOML); default: built-in paper sedan")
    fp.add_argument("--signal", default="sweep", help="sweep (log sine sweep, repeated), random[:seed=N] "
                    "(band-limited white), sine:f=HZ, or csv:path=FILE (columns time_s,fl_mm,fr_mm,rl_mm,rr_mm)")
    fp.add_argument("--amplitude-mm", type=_real(1e-6, 100.0, " mm"), default=None, metavar="MM",
                    help="post amplitude (peak), default 1 (not for csv)")
    fp.add_argument("--f-range", type=_f_range, default=None, metavar="LO,HI",
                    help="band of the sweep or random drive and of the analysis, Hz (default 0.5,25)")
    fp.add_argument("--phase", choices=("heave", "pitch", "roll", "warp"), default="heave")
    fp.add_argument("--duration", type=_real(*RUN_LIMITS["duration_s"], " s"), default=None, metavar="S",
                    help="default 20 (csv: the file's length)")
    fp.add_argument("--timestep", type=_real(*RUN_LIMITS["timestep_s"], " s"), default=None, metavar="S",
                    help="time step (default: the model's)")
    fp.add_argument("--csv", default=None, metavar="FILE.csv", help="the spectra, one row per frequency")
    fp.add_argument("--plot", default=None, metavar="FILE.png")
    fp.add_argument("--json", action="store_true")
    fp.set_defaults(func=cmd_four_post)
