"""``ridesim report``: the whole axiomatic study (SDF and ride) as an HTML report in the paper's order."""
from __future__ import annotations

from ridesim.cli.common import _emit_json, MAX_WORKERS, _real, RUN_LIMITS, _vehicle, _whole
from ridesim.outputs import OutputPlan


def cmd_report(args) -> int:
    from dataclasses import replace

    from ridesim import files
    from ridesim.reports import study_page as report
    from ridesim.studies import sweep
    from ridesim.ride.run import RunSpec

    v = _vehicle(args)
    kw = dict(ride_threshold=args.ride_threshold, sdf_threshold=args.sdf_threshold, limit_mm=args.limit_mm,
              sdf_tol=args.sdf_tol, objective=args.objective)
    if args.axiom2_iter is not None:
        kw["max_iter"] = args.axiom2_iter
    if args.duration is not None:
        kw["spec"] = RunSpec(duration_s=args.duration)
    files.check_writable(args.store and f"{args.store}/x")
    with OutputPlan() as plan:
        folder = plan.folder(args.output, "-o")
        store = sweep.Store(args.store) if args.store else None
        res = report.write_report(folder, v, args.quick, args.executor, args.workers, store,
                                  progress=not args.json, shown=plan.target(folder), **kw)
        res = replace(res, path=plan.target(folder) / res.path.relative_to(folder))
    if args.json:
        s = res.summary
        _emit_json({"html": str(res.path), "wall_s": res.wall_s, "quick": s["quick"], "verdict": s["verdict"],
                    "rmsi_mean": s["rmsi_mean"], "decoupled": {a: c["decoupled"] for a, c in s["combined"].items()},
                    "figures": s["figures"]})
        return 0
    print(f"wrote {res.path} in {res.wall_s:.1f} s")
    print(f"axiom 2 at the VIP: {res.summary['verdict']}")
    return 0


def add_parser(sub, add) -> None:
    """The options of `ridesim report`."""
    rp = add("report", cmd_report, "the whole axiomatic study (SDF and ride) as an HTML report in the paper's order")
    rp.add_argument("-o", "--output", required=True, metavar="DIR", help="output folder (index.html, figures, data)")
    rp.add_argument("--quick", action="store_true",
                    help="reduced configuration (1 s runs, a few DPs, one axiom-2 iteration; about a minute)")
    rp.add_argument("--executor", choices=("serial", "threads", "processes", "dask"), default="processes")
    rp.add_argument("--workers", type=_whole(1, MAX_WORKERS), default=None, metavar="N", help="default: CPU cores")
    rp.add_argument("--store", default=None, metavar="DIR", help="result store (finished runs are reused)")
    rp.add_argument("--duration", type=_real(*RUN_LIMITS["duration_s"], " s"), default=None, metavar="S", help="ride run length (default 3 s)")
    rp.add_argument("--limit-mm", type=_real(0.01, 500.0, " mm"), default=20.0, help="hardpoint move limit per coordinate, mm")
    rp.add_argument("--sdf-tol", type=_real(0.0, 10.0), default=0.05,
                    help="axiom 2 may raise each axle's sum of SDF indices by at most this fraction (default 0.05)")
    rp.add_argument("--ride-threshold", type=_real(0.0, 1.0), default=0.1,
                    help="ride-sensitive (A): |A_ij| >= this fraction of the row maximum (default 0.1)")
    rp.add_argument("--sdf-threshold", type=_real(0.0, 1.0), default=0.1,
                    help="SDF-sensitive (B): |A_ij| >= this fraction of the row maximum (default 0.1)")
    rp.add_argument("--objective", default="mean", choices=("mean", "driver", "floor", "steering", "vip",
                                                            "passenger"),
                    help="axiom 2 lowers the mean over the positions (default) or one position's mean RMSI")
    rp.add_argument("--axiom2-iter", type=_whole(1, 100), default=None, metavar="N", help="axiom-2 iterations (default 2)")
    rp.add_argument("--json", action="store_true", help="print a JSON summary on stdout")
