"""``ridesim design``: axiomatic design: classification, new DPs, order, sequential design (Eq. 9)."""
from __future__ import annotations

from ridesim.cli.common import _emit_json, _real, _vehicle, _whole
from ridesim.errors import UserError
from ridesim.outputs import OutputPlan


def cmd_design(args) -> int:
    from ridesim import files
    from ridesim.design import sdf_study as design
    from ridesim.reports import design_tables as design_report
    from ridesim.vehicle import reader as vehicle

    v = _vehicle(args)
    if args.max_iter < 1:
        raise UserError(f"--max-iter: found {args.max_iter}, expected >= 1")
    with OutputPlan() as plan:
        toml, png = plan.file(args.output, "-o"), plan.figure(args.plot, "--plot")
        study = design.sdf_study(v.axle(args.axle), args.groups, args.strategy, args.limit_mm, args.max_iter,
                                 args.dp_set)
        if toml:
            text = design.vehicle_toml(v, study)
            vehicle.parse(text, args.output)  # the designed vehicle must be a valid vehicle file
            files.write_text(toml, text)
        if png:
            design_report.plot_trace(png, study.result)
    if args.json:
        _emit_json(design_report.study_json(study, args.output))
        return 0
    print(design_report.study_text(study, args.output))
    return 0


def add_parser(sub, add) -> None:
    """The options of `ridesim design`."""
    ds = add("design", cmd_design, "axiomatic design: classification, new DPs, order, sequential design (Eq. 9)")
    ds.add_argument("--axle", choices=("front", "rear"), default="front")
    ds.add_argument("--groups", default="default", metavar="paper|dominant|all|SPEC",
                    help="new DPs: paper (Tables 10/11), dominant (one DP per FR), all (every DP), or e.g. "
                         "'DP3-DP6; DP20; DP12+DP15@FR3' (default: paper where the paper gives new DPs "
                         "for the suspension, else dominant)")
    ds.add_argument("--strategy", choices=("simultaneous", "sequence"), default="simultaneous",
                    help="simultaneous: Eq. 9 over all new DPs; sequence: forward substitution in design order")
    ds.add_argument("--limit-mm", type=_real(0.01, 500.0, " mm"), default=20.0, help="hardpoint move limit per coordinate, mm")
    ds.add_argument("--max-iter", type=_whole(1, 10000), default=30)
    ds.add_argument("--dp-set", choices=("paper", "all"), default=None, help="default: the vehicle file's")
    ds.add_argument("-o", "--output", metavar="FILE.toml", help="write the designed vehicle file")
    ds.add_argument("--plot", metavar="FILE.png", help="trace of each FR against the iteration (Figs. 5/6)")
    ds.add_argument("--json", action="store_true")
