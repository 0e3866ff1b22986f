"""``ridesim correlate``: a measured run against a ride run (``--measured``), or test modes
against the body's free-free modes (``--modes``)."""
from __future__ import annotations

import sys
from pathlib import Path

from ridesim.cli.common import _add_run_options, _emit_json, _real, _run_spec, _vehicle
from ridesim.errors import UserError
from ridesim.outputs import OutputPlan

MODE_TABLE_SUFFIXES = (".csv", ".txt")
UFF_SUFFIXES = (".unv", ".uff")


def cmd_correlate(args) -> int:
    if args.modes:
        given = [o for o, v in (("--run", args.run), ("--map", args.map), ("--remove-mean", args.remove_mean)) if v]
        if given:
            raise UserError(f"{', '.join(given)}: options of --measured; expected them without --modes")
        if args.plot and Path(args.modes).suffix.lower() in MODE_TABLE_SUFFIXES:
            raise UserError(f"--plot {args.plot}: a table of frequencies has no shapes, so there is no MAC matrix to "
                            "plot; expected --modes with a UFF file")
    with OutputPlan() as plan:
        png = plan.figure(args.plot, "--plot")
        folder = plan.folder(args.output, "-o") if args.output else None
        doc = _measured(args, png, folder) if args.measured else _modes(args, png, folder)
    if args.json:
        _emit_json(doc)
    return 0


def _measured(args, png, folder) -> dict:
    import ridesim
    from ridesim.correlate import channels, formats, runs
    from ridesim.reports import correlation_figures as correlation_report

    mapping = channels.read_mapping(args.map) if args.map else None
    selected = channels.select(formats.read_measured(args.measured), args.measured, mapping, args.map or "")
    if args.run:
        from ridesim import inputs

        run = ridesim.load_run(inputs.check_input_file(args.run, "saved run"))
        source = f"saved run {args.run}"
    else:
        v, spec = _vehicle(args), _run_spec(args)
        print(f"correlate: running {v.name}: {spec.road} at {spec.speed_kph:g} km/h for {spec.duration_s:g} s",
              file=sys.stderr)
        run = ridesim.simulate(v, spec=spec)
        source = f"{v.name}: {spec.road} at {spec.speed_kph:g} km/h"
    comparison = runs.compare(run, selected, args.measured, args.remove_mean)
    doc = comparison.as_json()
    title = f"{Path(args.measured).name} against {source}"
    if png:
        correlation_report.plot_run(png, comparison, title)
    if folder:
        correlation_report.write_run_page(folder, comparison, doc, title)
    if not args.json:
        print(correlation_report.run_table(comparison))
    return doc


def _modes(args, png, folder) -> dict:
    from ridesim.correlate import modes
    from ridesim.model import modal
    from ridesim.reports import correlation_figures as correlation_report

    path = args.modes
    suffix = Path(path).suffix.lower()
    if suffix not in UFF_SUFFIXES + MODE_TABLE_SUFFIXES:
        raise UserError(f"--modes {path}: unknown format; expected a UFF file ({', '.join(UFF_SUFFIXES)}: datasets 15 "
                        f"and 55) or a table of test frequencies ({', '.join(MODE_TABLE_SUFFIXES)})")
    model = modal.point_shapes(_vehicle(args))
    if suffix in UFF_SUFFIXES:
        from ridesim.correlate import uff

        test = uff.read_modes(path)
        matches = modes.match_points(test.nodes_mm, test.node_ids, model.points_mm, args.tolerance, path)
        names = list(model.points_mm)
        model_shapes = model.shapes[:, [names.index(m.point) for m in matches]]
        macs = modes.mac_matrix(test.shapes, model_shapes)
        test_ids, test_hz = test.mode_ids, test.hz
    else:
        matches, macs = [], None
        test_hz = modes.read_table(path)
        test_ids = list(range(1, len(test_hz) + 1))
    pairs = modes.pair(test_hz, model.hz, macs)
    doc = {"pairs": [{"test_mode": test_ids[p["test"]], "model_mode": p["model"] + 1,
                      **{k: p[k] for k in ("test_hz", "model_hz", "error_hz", "error_pct", "mac")}} for p in pairs],
           "mac_matrix": None if macs is None else macs.tolist(),
           "unpaired_test_modes": sorted(set(test_ids) - {test_ids[p["test"]] for p in pairs}),
           "points": [{"test_node": m.node, "model_point": m.point, "distance_mm": m.distance_mm} for m in matches],
           "tolerance_mm": args.tolerance}
    title = f"{Path(path).name} against the model's free-free body modes"
    if png:
        correlation_report.plot_mac(png, macs, test_ids, title)
    if folder:
        correlation_report.write_modes_page(folder, doc, macs, test_ids, title)
    if not args.json:
        print(correlation_report.modes_table(doc))
    return doc


def add_parser(sub, add) -> None:
    """The options of `ridesim correlate`."""
    co = add("correlate", cmd_correlate, "test data against the model: a measured run (MDF4, UFF 58, CSV) or test "
             "modes (UFF 15 + 55, or a table of frequencies)")
    what = co.add_mutually_exclusive_group(required=True)
    what.add_argument("--measured", metavar="FILE", help="measured accelerations: .mf4/.mdf/.dat (ASAM MDF), "
                      ".unv/.uff (UFF 58 or 58b) or .csv (time in s, then one column per channel)")
    what.add_argument("--modes", metavar="FILE", help="test modes: .unv/.uff (UFF 15 nodes + 55 shapes, mm, "
                      "vehicle frame) or .csv/.txt (test frequencies in Hz, paired by order)")
    co.add_argument("--run", metavar="RUN.npz", help="the saved run to compare with (default: run the model with "
                    "--road, --speed, --duration, ...)")
    co.add_argument("--map", metavar="FILE.csv", help="channel mapping: CSV channel,position,axis,sign[,unit] "
                    "(default: channels named acc_<position>_<x|y|z>)")
    co.add_argument("--remove-mean", action="store_true", help="subtract each test channel's mean over its record "
                    "(accelerometers that read gravity; the model's accelerations have it removed)")
    co.add_argument("--tolerance", type=_real(0.0, 1e4, " mm"), default=50.0, metavar="MM",
                    help="largest distance of a test node from its model point (default 50 mm)")
    co.add_argument("--plot", metavar="FILE.png", help="overlay figure (time and PSD), or the MAC matrix")
    co.add_argument("-o", "--output", metavar="DIR", help="report folder: index.html, figures, correlation.json")
    co.add_argument("--json", action="store_true")
    _add_run_options(co)
