"""``ridesim modal``: free-free modes of the generated body against Table 14 (or the FE file's)."""
from __future__ import annotations

from ridesim.cli.common import _emit_json, _vehicle
from ridesim.outputs import OutputPlan


def cmd_modal(args) -> int:
    from ridesim import bodies
    from ridesim.model import modal

    v = _vehicle(args)
    if args.powertrain:
        return _powertrain(v, args.json)
    with OutputPlan() as plan:
        uff = plan.file(args.uff, "--uff", suffixes=(".unv", ".uff"))
        modes = modal.modes(v)
        rows = [m.row() for m in modes]
        shapes = modal.point_shapes(v) if (args.json or uff) else None
        if uff:
            from ridesim.correlate import uff as uff_format

            uff_format.write_modes(uff, shapes.points_mm, shapes.hz, shapes.shapes, [r["name"] for r in rows])
    if args.json:
        points, per_mode = shapes.as_json()
        _emit_json({"modes": [{**r, "shape": s} for r, s in zip(rows, per_mode)], "points": points})
        return 0
    print(bodies.of(v).modes_text(modes))
    return 0


def _powertrain(v, as_json: bool) -> int:
    """The powertrain's six modes on its mounts, body held (ridesim.powertrain.modes)."""
    from ridesim import powertrain
    from ridesim.errors import UserError
    from ridesim.model import builder

    if v.powertrain is None:
        raise UserError(f"modal --powertrain: {v.origin} has no [powertrain]")
    rows = powertrain.modes(builder.build(v, textures=False)[0].compile())
    if as_json:
        _emit_json({"powertrain_modes": rows})
        return 0
    print("Powertrain modes on its mounts, body held (static rates)")
    for r in rows:
        print(f"{r['hz']:8.2f} Hz  {r['name']}")
    return 0


def add_parser(sub, add) -> None:
    """The options of `ridesim modal`."""
    mo = add("modal", cmd_modal, "free-free modes of the generated body against Table 14 (or the FE file's)")
    mo.add_argument("--json", action="store_true", help="the modes, the body points (mm) and each mode's shape at "
                    "them (mass-normalised)")
    mo.add_argument("--powertrain", action="store_true", help="instead: the powertrain's six rigid-body modes on "
                    "its mounts with the body held (--json: powertrain_modes [{hz, name}])")
    mo.add_argument("--uff", metavar="FILE.unv", help="write the modes as UFF: the body points as dataset 15 (mm, "
                    "nodes in the order of --json's points), each mode as dataset 55")
