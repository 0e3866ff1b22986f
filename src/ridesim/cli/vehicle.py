"""``ridesim vehicle``: export or check a vehicle file."""
from __future__ import annotations

import json
import sys

from ridesim.outputs import OutputPlan


def cmd_vehicle(args) -> int:
    import ridesim
    from ridesim import files
    from ridesim.vehicle import reader as vehicle

    if args.action == "export":
        v = ridesim.load_vehicle(args.vehicle)
        written = vehicle.export_files(v, args.file)  # the file, and the .tir files it names beside it
        with OutputPlan() as plan:
            for dst, text in written:
                files.write_text(plan.file(dst, "FILE" if dst == written[-1][0] else "FILE (its tyre file)"), text)
        extra = "".join(f", {dst.name}" for dst, _ in written[:-1])
        print(f"wrote {args.file}{extra} ({v.name})", file=sys.stderr)
        return 0
    from ridesim.ride import vehicle_check

    defaulted: list = []
    v = vehicle.load(args.file, defaulted)  # every key checked against its declaration (vehicle/fields.py)
    rep = vehicle_check.check(v)
    print(f"{args.file}: OK: vehicle {v.name!r}, front {v.axle('front').template.title}, "
          f"rear {v.axle('rear').template.title}; checked {', '.join(rep.steps)} in {rep.wall_s:.1f} s")
    if defaulted:
        print("  defaults (keys not given; docs/vehicle-file.md): "
              + ", ".join(f"{key} = {json.dumps(value)}" for key, value in defaulted))
    for pos, ax in v.axles.items():
        if ax.tyre.property_file:
            from ridesim.tyres import tir

            f = tir.read(ax.tyre.property_file)
            unused = f.unused
            print(f"  {pos} tyre: {ax.tyre.model}, {ax.tyre.property_file} ({f.format})"
                  + (f" ({len(unused)} keys not used by ridesim: {', '.join(unused[:6])}"
                     f"{', ...' if len(unused) > 6 else ''})" if unused else ""))
        est = ax.tyre.estimates()
        if est:
            print("    estimated (not in the file; docs/tyre-files.md): "
                  + ", ".join(f"{k} = {x:.4g}" for k, x in est.items()))
        if ax.tyre.not_modelled:
            print("    not modelled: " + ", ".join(f"{k} = {x:.4g}" for k, x in ax.tyre.not_modelled.items()))
    return 0


def add_parser(sub, add) -> None:
    """The options of `ridesim vehicle`."""
    vh = sub.add_parser("vehicle", help="export or check a vehicle file")
    vsub = vh.add_subparsers(dest="action", required=True)
    ve = vsub.add_parser("export", help="write the vehicle (default: built-in) as TOML")
    ve.add_argument("file")
    ve.add_argument("--vehicle", metavar="FILE")
    vc = vsub.add_parser("check", help="validate a vehicle file")
    vc.add_argument("file")
    vh.set_defaults(func=cmd_vehicle)
