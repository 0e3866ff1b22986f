"""``ridesim simulate``: ride run (default: the paper's 10 x 10 mm bar at 40 km/h) and comfort metrics."""
from __future__ import annotations

import json
import sys

from ridesim.cli.common import _add_run_options, _run_spec, _vehicle
from ridesim.outputs import OutputPlan


def cmd_simulate(args) -> int:
    import ridesim
    from ridesim.reports import ride_figures as ride_report

    v = _vehicle(args)
    spec = _run_spec(args)
    tyres = spec.tyre or "/".join(sorted({ax.tyre.model for ax in v.axles.values()}))
    with OutputPlan() as plan:
        npz = plan.file(args.output, "-o", suffixes=(".npz",))
        csv = plan.file(args.csv, "--csv")
        png, env = plan.figure(args.plot, "--plot"), plan.figure(args.envelope_plot, "--envelope-plot")
        print(f"simulating {v.name}: {spec.road} at {spec.speed_kph:g} km/h for {spec.duration_s:g} s "
              f"({tyres} tyre, dt {spec.resolved(spec.vehicle(v)).timestep_s * 1e3:g} ms)", file=sys.stderr)
        validity = None
        if args.method == "linear":
            from ridesim.linear import model as linear

            result, validity = linear.simulate(v, spec)
            linear.warn(validity)
        else:
            result = ridesim.simulate(v, spec=spec)
        result.save(npz)
        if env:
            ride_report.plot_envelope(env, v, spec)
        if csv:
            ride_report.write_csv(csv, result)
        if png:
            ride_report.plot(png, result, f"{v.name}: {spec.road} at {spec.speed_kph:g} km/h")
        if args.json:  # everything that could fail happens before the files are renamed into place
            text = json.dumps({"road": spec.road, "speed_kph": spec.speed_kph, **result.metrics(),
                               "tyre": {a: spec.vehicle(v).axle(a).tyre.model for a in ("front", "rear")},
                               "time_history": str(args.output),
                               "max_link_violation_mm": result.max_link_violation_m * 1e3, "method": args.method,
                               **({"validity": validity.as_json()} if validity else {})}, allow_nan=False)
        else:
            text = (ride_report.table(result) + "\n"
                    + f"saved run: {args.output} (window {result.window[0]:g}..{result.window[1]:g} s)")
    print(text)
    return 0


def add_parser(sub, add) -> None:
    """The options of `ridesim simulate`."""
    sm = add("simulate", cmd_simulate, "ride run (default: the paper's 10 x 10 mm bar at 40 km/h) and comfort metrics")
    _add_run_options(sm)
    sm.add_argument("-o", "--output", default="ridesim_run.npz", metavar="FILE.npz", help="saved run")
    sm.add_argument("--csv", metavar="FILE.csv", help="summary table as CSV")
    sm.add_argument("--plot", metavar="FILE.png", help="time histories and RMSI(t)")
    sm.add_argument("--envelope-plot", metavar="FILE.png",
                    help="the raw road against the effective profile the front tyre feels")
    sm.add_argument("--method", choices=("nonlinear", "linear"), default="nonlinear",
                    help="nonlinear: MuJoCo time-stepping (default); linear: discrete lsim of the car "
                    "linearised at its settled state at speed (ridesim linear; a rigid ring with its road "
                    "slope as an input, and a check of the bilinear term it leaves out: docs/linear.md)")
    sm.add_argument("--json", action="store_true")
