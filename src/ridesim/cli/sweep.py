"""``ridesim sweep``: parameter sweep / DP study of ride runs and kinematic indices, on serial, ."""
from __future__ import annotations

import json
import sys

from ridesim.cli.common import MAX_WORKERS, _real, RUN_LIMITS, TYRE_CHOICES, _whole
from ridesim.errors import UserError
from ridesim.outputs import OutputPlan


def cmd_sweep(args) -> int:
    from ridesim.reports import sweep_figures as study_report
    from ridesim.studies import parameter_study as study, sweep

    executor, workers = args.executor, args.workers
    if args.scheduler or args.dask_local is not None:
        if args.scheduler and args.dask_local is not None:
            raise UserError("give --scheduler (an existing Dask cluster) or --dask-local N, not both")
        if executor not in (None, "dask"):
            raise UserError(f"--executor {executor}: --scheduler and --dask-local run on Dask (--executor dask)")
        executor, workers = "dask", args.dask_local if args.dask_local is not None else workers
    run = {"road": args.road, "speed_kph": args.speed, "duration_s": args.duration, "tyre": args.tyre,
           "timestep_s": args.timestep, "settle_s": args.settle}
    st = study.from_options(args.study, args.vehicle, args.param, args.outputs, args.design, args.samples,
                            args.seed, run)
    results = study.results_path(args.results, args.study)
    executor = executor or "processes"
    try:
        with OutputPlan() as plan:
            csv = plan.file(results, "-o")
            parquet = results.with_suffix(".parquet") if study.PARQUET else None
            parquet_tmp = plan.file(parquet, "-o (its .parquet)")
            png, tornado = plan.figure(args.plot, "--plot"), plan.figure(args.tornado, "--tornado")
            store = sweep.Store(args.store or study.default_store(results))
            print(f"{st.describe()}; executor {executor}; store {store.folder}", file=sys.stderr)
            out = study.run(st, executor, workers, store, args.scheduler, progress=not args.json)
            study.write_results(csv, out, parquet_tmp)
            figures = {}
            if png:
                study_report.plot_response(png, out)
                figures["plot"] = args.plot
            if tornado:
                study_report.plot_tornado(tornado, out)
                figures["tornado"] = args.tornado
            if args.json:
                text = json.dumps(study.as_json(out, results, parquet, store.folder, executor, workers, figures),
                                  allow_nan=False)
            else:
                text = study.table(out) + "\n" + study.summary(out, results, parquet, store.folder, executor, figures)
    except sweep.SweepInterrupted as e:
        from ridesim import interrupts

        print(f"ridesim: {e}; run the same command again to resume (finished runs are not repeated)",
              file=sys.stderr)
        return interrupts.exit_code()
    print(text)
    return 0


def add_parser(sub, add) -> None:
    """The options of `ridesim sweep`."""
    sw = add("sweep", cmd_sweep, "parameter sweep / DP study of ride runs and kinematic indices, on serial, "
             "threads, processes or Dask; resumable")
    sw.add_argument("study", nargs="?", metavar="STUDY.toml", help="study file (or give --param flags)")
    sw.add_argument("--param", action="append", metavar="NAME=LOW:HIGH[:N]|V1,V2,...",
                    help="a parameter (repeatable): vehicle key path (axles.rear.spring.rate_n_per_mm), DP move "
                    "in mm (dp.front.lower_ball_joint.z), run.speed_kph or road.height_mm; LOW:HIGH:N for a grid")
    sw.add_argument("--output", "--outputs", dest="outputs", action="append", metavar="NAME",
                    help="output(s), repeatable or comma-separated: rmsi_mean.vip, a_w.driver, vdv.*, "
                    "max_link_violation_mm, index.front.toe (default rmsi_mean.*)")
    sw.add_argument("--design", choices=("grid", "list", "lhs", "sobol"), default=None, help="default: grid")
    sw.add_argument("--samples", type=_whole(1, 100_000), default=None, metavar="N", help="points of an lhs/sobol design")
    sw.add_argument("--seed", type=_whole(0, 2**53), default=None, help="seed of an lhs/sobol design (default 0)")
    sw.add_argument("--road", default=None, help="road spec of the runs (default: the study's, else bar)")
    sw.add_argument("--speed", type=_real(*RUN_LIMITS["speed_kph"], " km/h"), default=None, metavar="KPH")
    sw.add_argument("--duration", type=_real(*RUN_LIMITS["duration_s"], " s"), default=None, metavar="S")
    sw.add_argument("--settle", type=_real(*RUN_LIMITS["settle_s"], " s"), default=None, metavar="S", help="start of the metrics window")
    sw.add_argument("--tyre", choices=TYRE_CHOICES, default=None, help="default: the vehicle file's")
    sw.add_argument("--timestep", type=_real(*RUN_LIMITS["timestep_s"], " s"), default=None, metavar="S")
    sw.add_argument("--executor", choices=("serial", "threads", "processes", "dask"), default=None,
                    help="default: processes")
    sw.add_argument("--workers", type=_whole(1, MAX_WORKERS), default=None, metavar="N", help="default: CPU cores")
    sw.add_argument("--scheduler", default=None, metavar="tcp://HOST:PORT", help="run on an existing Dask cluster")
    sw.add_argument("--dask-local", type=_whole(1, MAX_WORKERS), default=None, metavar="N",
                    help="run on a local Dask cluster of N workers (loopback only)")
    sw.add_argument("--store", default=None, metavar="DIR",
                    help="result store; finished runs are skipped on a rerun (default: RESULTS.store beside -o)")
    sw.add_argument("-o", "--results", default=None, metavar="FILE.csv",
                    help="one row per run (default: STUDY_results.csv, or sweep_results.csv); .parquet too "
                    "when pyarrow is installed")
    sw.add_argument("--plot", metavar="FILE.png", help="each output against each parameter")
    sw.add_argument("--tornado", metavar="FILE.png", help="sensitivities: each parameter's effect on each output")
    sw.add_argument("--json", action="store_true")
