"""``ridesim kinematics``: SDF curves (toe, camber, ...) against wheel travel."""
from __future__ import annotations

from ridesim.cli.common import _emit_json, _travel, _vehicle
from ridesim.outputs import OutputPlan


def cmd_kinematics(args) -> int:
    import ridesim
    from ridesim.reports import kinematics_figures as kinematics_report

    v = _vehicle(args)
    travel = _travel(args.travel)
    axles = ("front", "rear") if args.axle == "both" else (args.axle,)
    with OutputPlan() as plan:
        csv, png = plan.file(args.output, "-o"), plan.figure(args.plot, "--plot")
        results = {a: ridesim.kinematic_curves(v, a, travel).raw for a in axles}
        if csv:
            kinematics_report.write_csv(csv, results)
        if png:
            kinematics_report.plot(png, v, results)
    rolls = {a: ridesim.roll_stiffness(v, a) for a in axles}
    if args.json:  # "roll" only where there is a bar: the contract's layout for the others
        payload = [dict(kinematics_report.as_json(a, results[a]),
                        **({"roll": rolls[a]} if v.axle(a).anti_roll_bar else {})) for a in axles]
        _emit_json(payload[0] if len(payload) == 1 else {"axles": payload})
    else:
        for a in axles:
            print(kinematics_report.table(a, results[a]))
            print(kinematics_report.roll_line(rolls[a]))
    return 0


def add_parser(sub, add) -> None:
    """The options of `ridesim kinematics`."""
    k = add("kinematics", cmd_kinematics, "SDF curves (toe, camber, ...) against wheel travel")
    k.add_argument("--axle", choices=("front", "rear", "both"), default="both")
    k.add_argument("--travel", default="-80:80:41", metavar="MIN:MAX:N", help="wheel travel grid, mm")
    k.add_argument("-o", "--output", metavar="FILE.csv", help="write the curves as CSV")
    k.add_argument("--plot", metavar="FILE.png", help="write a figure, one panel per SDF")
    k.add_argument("--json", action="store_true", help="print JSON on stdout")
