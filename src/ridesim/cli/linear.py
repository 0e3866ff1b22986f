"""``ridesim linear``: linear ride analysis: full-vehicle modes, transmissibility and the response ."""
from __future__ import annotations

import sys

import numpy as np

from ridesim.cli.common import TYRE_CHOICES, _emit_json, _vehicle
from ridesim.errors import UserError
from ridesim.outputs import OutputPlan


def cmd_linear(args) -> int:
    """`ridesim linear`: modes, transmissibility and the ISO 8608 response of the linearised car."""
    from ridesim.linear import model as linear, response as linear_response
    from ridesim.reports import linear_figures as linear_report
    from ridesim.ride import run as ride
    from ridesim import roads

    v = _vehicle(args)
    road = None
    if args.road is not None:
        road = roads.road_from_spec(roads.load_road_file(args.road) if args.road.endswith(".toml") else args.road)
        if not isinstance(road, roads.Iso8608):
            raise UserError(f"--road {args.road}: the frequency-domain response needs an iso8608 road (a PSD); "
                            "for a deterministic road use ridesim simulate --method linear")
    if args.psd_csv and road is None:
        raise UserError("--psd-csv needs --road iso8608:...")
    spec = ride.RunSpec(road="bar", speed_kph=args.speed, duration_s=0.5, settle_s=0.0, tyre=args.tyre)
    tyres = "/".join(sorted({ax.tyre.model for ax in spec.vehicle(v).axles.values()}))
    with OutputPlan() as plan:
        csv, psd = plan.file(args.csv, "--csv"), plan.file(args.psd_csv, "--psd-csv")
        png = plan.figure(args.plot, "--plot")
        print(f"linearising {v.name} at {spec.speed_kph:g} km/h ({tyres} tyre)", file=sys.stderr)
        lm = linear.prepare(v, spec)
        modes = linear.modes(lm)
        lo, hi, n = linear_report.TRANSMISSIBILITY_HZ
        tr = linear_response.transmissibility(lm, v, np.geomspace(lo, hi, n))
        rr = linear_response.iso8608_response(lm, v, road) if road is not None else None
        if csv:
            linear_report.transmissibility_csv(csv, tr)
        if psd:
            linear_report.psd_csv(psd, rr)
        if png:
            linear_report.plot(png, tr, modes, f"{v.name}: linear ride model at {spec.speed_kph:g} km/h"
                               + (f", road {args.road}" if road is not None else ""), rr)
    if rr is not None:
        linear.warn(rr.validity, f"{linear_response.SIGMAS:g}-sigma")
    if args.json:
        out = {"vehicle": v.name, "speed_kph": spec.speed_kph, "tyre": tyres, "inputs": list(lm.input_names),
               "modes": [m.as_json() for m in modes], "transmissibility_csv": args.csv}
        if rr is not None:
            out.update(road=args.road, a_w=rr.a_w, a_w_x=rr.a_w_x, units="m/s^2",
                       rms={k: rr.rms[k] for k in rr.names}, psd_csv=args.psd_csv,
                       validity=rr.validity.as_json(f"{linear_response.SIGMAS:g}-sigma"))
        _emit_json(out)
        return 0
    print(f"Full-vehicle modes at {spec.speed_kph:g} km/h (linearised from the MuJoCo model)")
    print(linear_report.modes_table(modes))
    if rr is not None:
        print(f"\nResponse to {road.describe()} (frequency domain)")
        print(linear_report.aw_table(rr))
        val = rr.validity
        print(f"largest tyre-load drop ({linear_response.SIGMAS:g} sigma): {100 * val.largest:.0f} % of static "
              f"({val.corner})")
        if val.bilinear:
            c = max(val.tilt_force_error, key=val.tilt_force_error.get)
            print(f"rigid ring's bilinear term (r.m.s.): |dF_n beta| {100 * max(val.bilinear.values()):.0f} % of "
                  f"|F_n0 beta|, the tilt force's r.m.s. off by {100 * val.tilt_force_error[c]:.1f} % ({c})")
        if not val.holds:
            print("the linear result does not hold: " + "; ".join(val.reasons("3-sigma")))
    return 0


def add_parser(sub, add) -> None:
    """The options of `ridesim linear`."""
    ln = add("linear", cmd_linear, "linear ride analysis: full-vehicle modes, transmissibility and the response "
             "to an ISO 8608 road, from the car linearised at speed")
    ln.add_argument("--speed", type=float, default=40.0, metavar="KPH")
    ln.add_argument("--road", default=None, metavar="iso8608:class=C,...",
                    help="an ISO 8608 road: acceleration PSDs and a_w (Wk z, Wd x) in the frequency domain")
    ln.add_argument("--tyre", choices=TYRE_CHOICES, default=None,
                    help="tyre model of both axles (default: the vehicle file's; the built-in car's is rigid_ring, "
                    "linearised with its road slope as an input per corner: F_x = -F_n0 beta)")
    ln.add_argument("--csv", metavar="FILE.csv", help="transmissibility per position (x, z) against frequency")
    ln.add_argument("--psd-csv", metavar="FILE.csv", help="with --road: the PSD of every output")
    ln.add_argument("--plot", metavar="FILE.png", help="transmissibility (and with --road the PSDs)")
    ln.add_argument("--json", action="store_true")
