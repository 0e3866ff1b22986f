"""What the subcommands share: the vehicle they load, option types with their bounds, the run options, JSON output."""
from __future__ import annotations

import argparse
import json
import math
import sys

import numpy as np

from ridesim.errors import UserError
from ridesim.inputs import shorten
from ridesim.tyres import TYRES
from ridesim.vehicle import bounds

TYRE_CHOICES = TYRES.names()
TYRE_MODELS_HELP = ", ".join(f"{k.name} ({k.summary})" for k in TYRES.values())


def _vehicle(args):
    from ridesim import bodies
    from ridesim.model import builder
    from ridesim.vehicle import reader as vehicle

    v = vehicle.load(args.vehicle)
    bodies.of(v).prepare(v, builder)  # a body (an FE file) that cannot be read or mapped is refused before any work
    return v


MAX_TRAVEL_POINTS = 10000


def _travel(spec: str) -> np.ndarray:
    try:
        lo, hi, n = spec.split(":")
        lo, hi, n = float(lo), float(hi), int(n)
    except ValueError:
        raise UserError(f"--travel: found {spec!r}, expected MIN:MAX:N in mm, e.g. -80:80:41") from None
    if not (np.isfinite(lo) and np.isfinite(hi)) or hi <= lo or not 2 <= n <= MAX_TRAVEL_POINTS:
        raise UserError(f"--travel: found {spec!r}, expected MIN < MAX and 2 <= N <= {MAX_TRAVEL_POINTS}")
    return np.linspace(lo, hi, n)


def _emit_json(obj) -> None:
    sys.stdout.write(json.dumps(obj, allow_nan=False) + "\n")


def _real(lo: float, hi: float, unit: str = ""):
    """argparse type: a finite number in lo..hi (the option's physical bound)."""
    def convert(text: str) -> float:
        try:
            v = float(text) if len(text) <= 40 else float("nan")
        except ValueError:
            v = float("nan")
        if not (math.isfinite(v) and lo <= v <= hi):
            raise argparse.ArgumentTypeError(f"found {shorten(text)}, expected a number in {lo:g}..{hi:g}{unit}")
        return v
    return convert


def _whole(lo: int, hi: int):
    """argparse type: a whole number in lo..hi."""
    def convert(text: str) -> int:
        t = text.strip()
        if len(t) > 20 or not t.lstrip("+-").isdigit() or not lo <= int(t) <= hi:
            raise argparse.ArgumentTypeError(f"found {shorten(text)}, expected a whole number in {lo}..{hi}")
        return int(t)
    return convert


MAX_WORKERS = 1024
RUN_LIMITS = bounds.RUN


def _run_spec(args):
    import ridesim

    return ridesim.run_spec(args.road, args.speed, args.duration, tyre=args.tyre, timestep_s=args.timestep,
                            window_s=args.window, window_road_m=args.window_road)


def _pair(unit: str):
    """argparse type: 'A,B', two finite numbers with A < B (a window in ``unit``)."""
    def convert(text: str) -> tuple[float, float]:
        parts = text.split(",") if len(text) <= 80 else []
        try:
            a, b = (float(x) for x in parts) if len(parts) == 2 else (math.nan, math.nan)
        except ValueError:
            a, b = math.nan, math.nan
        if not (math.isfinite(a) and math.isfinite(b) and a < b):
            raise argparse.ArgumentTypeError(f"found {shorten(text)}, expected START,END in {unit}, START < END")
        return a, b
    return convert


def _add_run_options(sp, duration: float = 3.0) -> None:
    """Road, speed, duration, tyre and timestep options of a ride run (read by _run_spec)."""
    sp.add_argument("--road", default="bar", help="road spec, e.g. bar, bar:height_mm=10,length_mm=10, "
                    "haversine:height_mm=20,length_mm=300, iso8608:class=C,seed=1, csv:path=road.csv, "
                    "crg:path=road.crg[,offset_m=M][,start_m=U] (OpenCRG; U: u of the front axle at t = 0), "
                    "or a TOML file with a [road] table")
    sp.add_argument("--speed", type=_real(*RUN_LIMITS["speed_kph"], " km/h"), default=40.0, metavar="KPH")
    sp.add_argument("--duration", type=_real(*RUN_LIMITS["duration_s"], " s"), default=duration, metavar="S")
    sp.add_argument("--tyre", choices=TYRE_CHOICES, default=None,
                    help="tyre model of both axles (default: the vehicle file's; the built-in car's is rigid_ring): "
                    + TYRE_MODELS_HELP)
    sp.add_argument("--timestep", type=_real(*RUN_LIMITS["timestep_s"], " s"), default=None, metavar="S",
                    help="time step (default: the model's, its tyres': 0.5 ms; 0.8 ms with a rigid-ring tyre)")
    win = sp.add_mutually_exclusive_group()
    win.add_argument("--window", type=_pair("s"), default=None, metavar="START,END",
                     help="metrics window in s (default: after the 0.25 s settle to the end)")
    win.add_argument("--window-road", type=_pair("m of road"), default=None, metavar="U0,U1",
                     help="metrics window around a stretch of road: from the front axle reaching U0 until the "
                     "rear axle leaves U1 (m of road u; a CRG road's own u)")
