"""``ridesim design-matrix``: design matrix (Eq. 6) A_ij = dFR_i/dDP_j, classified."""
from __future__ import annotations

import sys

import numpy as np

from ridesim.cli.common import _emit_json, MAX_WORKERS, _real, RUN_LIMITS, TYRE_CHOICES, _vehicle, _whole
from ridesim.errors import UserError
from ridesim.outputs import OutputPlan


def cmd_design_matrix(args) -> int:
    import ridesim
    from ridesim import files
    from ridesim.design import sdf_study as design
    from ridesim.reports import design_tables as design_report

    _only_for_kind(args)
    if args.kind == "ride":
        return _cmd_ride_matrix(args)
    v = _vehicle(args)
    ax = v.axle(args.axle)
    step = design.DEFAULT_STEP_MM if args.step is None else args.step
    if not (np.isfinite(step) and step > 0):
        raise UserError(f"--step: found {args.step}, expected a positive step in mm (e.g. 0.05)")
    if args.step is not None and args.method != "fd":
        raise UserError("--step applies to --method fd only (the ift method is exact)")
    dps = design.axle_dps(ax, args.dp_set)
    with OutputPlan() as plan:
        csv, png = plan.file(args.output, "-o"), plan.figure(args.plot, "--plot")
        sens = plan.file(args.sensitivities, "--sensitivities")
        dm = ridesim.compute_design_matrix(v, "sdf", args.axle, method=args.method or "ift", step_mm=step,
                                           dp_set=args.dp_set)
        cl, dom = design.classify(dm), design.dominant_dps(dm)
        if csv:
            files.write_text(csv, dm.to_csv())
        if png:
            design_report.plot_matrix(png, dm, cl, dom)
        if sens:
            files.write_text(sens, design.sdf_sensitivities(ax, dps).to_csv())
        checks = design.step_convergence(ax, dps=dps) if args.step_check else None
    if args.json:
        if checks:
            print(design_report.step_table(checks), file=sys.stderr)
        _emit_json(dm.as_json())
        return 0
    print(design_report.matrix_report(dm, cl, dom, design.matrix_type(dm), checks))
    return 0


_RIDE_ONLY = ("dps", "road", "speed", "duration", "executor", "workers", "store", "direction", "tyre")
_SDF_ONLY = ("step_check", "sensitivities")
_METHODS = {"sdf": ("ift", "fd"), "ride": ("nonlinear", "linear")}


def _only_for_kind(args) -> None:
    """An option that does not apply to the chosen --kind is a mistake, not something to ignore."""
    wrong = _SDF_ONLY if args.kind == "ride" else _RIDE_ONLY
    for name in wrong:
        if getattr(args, name) not in (None, False):
            raise UserError(f"--{name.replace('_', '-')} does not apply to --kind {args.kind}")
    if args.method is not None and args.method not in _METHODS[args.kind]:
        raise UserError(f"--method {args.method} does not apply to --kind {args.kind}; "
                        f"expected one of {', '.join(_METHODS[args.kind])}")
    if args.method == "linear":
        for name in ("store",):
            if getattr(args, name) is not None:
                raise UserError(f"--{name} does not apply to --method linear (the linear runs take seconds)")
        if args.executor not in (None, "serial", "processes"):
            raise UserError(f"--executor {args.executor}: --method linear runs serially or on processes")


def _cmd_ride_matrix(args) -> int:
    """`design-matrix --kind ride`: Eq. 11 from perturbed ride runs (design_ride)."""
    from ridesim import files
    from ridesim.reports import design_tables as design_report
    from ridesim import roads
    from ridesim.studies import design_ride, sweep
    from ridesim.design.axiomatic import classify, dominant_dps, matrix_type
    from ridesim.ride.run import RunSpec

    v = _vehicle(args)
    step = design_ride.DEFAULT_STEP_MM if args.step is None else args.step
    if not (np.isfinite(step) and step > 0):
        raise UserError(f"--step: found {args.step}, expected a positive step in mm (e.g. 1)")
    road = args.road or "bar"
    road = roads.load_road_file(road) if road.endswith(".toml") else road
    roads.road_from_spec(road)  # a bad road is one error now, not a failed row per run
    spec = RunSpec(road=road, speed_kph=args.speed or 40.0, duration_s=args.duration or 3.0, tyre=args.tyre)
    files.check_writable(args.store and f"{args.store}/x")
    dps = design_ride.select_dps(v.axle(args.axle), design_ride.parse_dp_numbers(args.dps), args.dp_set)
    with OutputPlan() as plan:
        csv, png = plan.file(args.output, "-o"), plan.figure(args.plot, "--plot")
        if args.method == "linear":
            from ridesim.linear import model as linear

            if (args.direction or "z") != "z":
                raise UserError("--direction x|both: the linear ride matrix gives the z direction only")
            workers = 1 if args.executor == "serial" else args.workers
            dm = linear.ride_matrices(v, (args.axle,), step, spec, {args.axle: dps}, workers)[args.axle]
            linear.warn_matrix(dm)
        else:
            store = sweep.Store(args.store) if args.store else None
            dm = design_ride.ride_matrix(v, args.axle, step, spec, dps, args.executor or "processes", args.workers,
                                         store, progress=not args.json, direction=args.direction or "z")
        cl, dom = classify(dm), dominant_dps(dm)
        if csv:
            files.write_text(csv, dm.to_csv())
        if png:
            design_report.plot_matrix(png, dm, cl, dom, title=f"ride design matrix (Eq. 11), {args.axle} axle, "
                                      "row-normalised (cf. Tables 15/16); X strong, o normal, 0 weak, box: dominant")
    if args.json:
        extra = {"method": "linear", "validity": linear.matrix_validity(dm)} if args.method == "linear" else {}
        _emit_json({**dm.as_json(), **extra})
        return 0
    print(design_report.matrix_report(dm, cl, dom, matrix_type(dm)))
    if args.method == "linear":
        print(f"linear model: largest tyre-load drop {100 * dm.meta['max_tyre_load_drop']:.0f} % of static")
        return 0
    off = dm.meta.get("equilibrium_offset", {})
    print("equilibrium noise floor (max |(f(+h) + f(-h))/2 - f(0)|: the curvature over +-h, m/s^2): "
          + ", ".join(f"{p} {x:.1e}" for p, x in off.items()))
    return 0


def add_parser(sub, add) -> None:
    """The options of `ridesim design-matrix`."""
    dmx = add("design-matrix", cmd_design_matrix, "design matrix (Eq. 6) A_ij = dFR_i/dDP_j, classified")
    dmx.add_argument("--kind", choices=("sdf", "ride"), default="sdf",
                     help="sdf: performance indices of the SDFs (Eq. 6); ride: mean RMSI per position from "
                     "perturbed ride runs (Eq. 11, central differences)")
    dmx.add_argument("--axle", choices=("front", "rear"), default="front")
    dmx.add_argument("--method", choices=("ift", "fd", "nonlinear", "linear"), default=None,
                     help="--kind sdf: ift, the exact implicit-function derivative (default), or fd, central "
                     "differences; --kind ride: nonlinear, perturbed ride runs (default), or linear, the perturbed "
                     "cars linearised (ridesim linear) and their runs lsim'd")
    dmx.add_argument("--step", type=_real(1e-6, 100.0, " mm"), default=None, metavar="MM",
                     help="finite-difference step, mm (default 0.05)")
    dmx.add_argument("--dp-set", choices=("paper", "all"), default=None, help="default: the vehicle file's")
    dmx.add_argument("--step-check", action="store_true", help="also print the FD step-convergence table")
    dmx.add_argument("-o", "--output", metavar="FILE.csv", help="write the matrix as CSV")
    dmx.add_argument("--plot", metavar="FILE.png", help="heat map with strong/normal/weak marks (Tables 8/9)")
    dmx.add_argument("--sensitivities", metavar="FILE.csv",
                     help="write the raw curve sensitivities dC/dDP per stroke point (exact, IFT) as CSV")
    dmx.add_argument("--json", action="store_true", help='print {"frs", "dps", "matrix"} on stdout')
    dmr = dmx.add_argument_group("ride matrix (--kind ride; --step defaults to 1 mm)")
    dmr.add_argument("--dps", default=None, metavar="LIST", help="only these DPs, e.g. 9,12,21 or 1-6 (default all)")
    dmr.add_argument("--road", default=None, help="road spec or .toml file of the runs (default: the paper's bar)")
    dmr.add_argument("--speed", type=_real(*RUN_LIMITS["speed_kph"], " km/h"), default=None, metavar="KPH", help="default 40")
    dmr.add_argument("--duration", type=_real(*RUN_LIMITS["duration_s"], " s"), default=None, metavar="S", help="default 3")
    dmr.add_argument("--executor", choices=("serial", "threads", "processes", "dask"), default=None,
                     help="default processes")
    dmr.add_argument("--workers", type=_whole(1, MAX_WORKERS), default=None, metavar="N", help="default: CPU cores")
    dmr.add_argument("--store", default=None, metavar="DIR", help="result store (finished runs are reused)")
    dmr.add_argument("--tyre", choices=TYRE_CHOICES, default=None, help="tyre model of the runs (default: the "
                     "vehicle file's; --method linear refuses a model whose linear matrix is off, measured: the "
                     "rigid ring's)")
    dmr.add_argument("--direction", choices=("z", "x", "both"), default=None,
                     help="RMSI direction of the FRs: z (the paper's Eq. 11, default), x, or both (10 rows)")
