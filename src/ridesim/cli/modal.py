"""``ridesim modal``: free-free modes of the generated body against Table 14 (or the FE file's)."""
from __future__ import annotations

from ridesim.cli.common import _emit_json, _vehicle
from ridesim.outputs import OutputPlan


def cmd_modal(args) -> int:
    from ridesim.model import modal
    from ridesim.model import fe_modal

    v = _vehicle(args)
    if args.powertrain:
        return _powertrain(v, args.json)
    with OutputPlan() as plan:
        uff = plan.file(args.uff, "--uff", suffixes=(".unv", ".uff"))
        if fe_modal.is_fe(v):
            modes = modal.fe_modes(v)
            rows = [{"mode": m.mode, "name": f"FE mode {m.mode}", "fe_hz": m.fe_hz, "model_hz": m.model_hz,
                     "mac": m.mac, "damping_ratio": m.damping_ratio} for m in modes]
        else:
            modes = modal.body_modes(v)
            rows = [{"mode": m.mode, "name": m.shape, "test_hz": m.test_hz, "paper_model_hz": m.paper_model_hz,
                     "model_hz": m.model_hz, "mac": m.mac, "antisymmetry": m.antisymmetry,
                     "rear_energy_share": m.rear_share} for m in modes]
        shapes = modal.point_shapes(v) if (args.json or uff) else None
        if uff:
            from ridesim.correlate import uff as uff_format

            uff_format.write_modes(uff, shapes.points_mm, shapes.hz, shapes.shapes, [r["name"] for r in rows])
    if args.json:
        points, per_mode = shapes.as_json()
        _emit_json({"modes": [{**r, "shape": s} for r, s in zip(rows, per_mode)], "points": points})
        return 0
    if fe_modal.is_fe(v):
        return _fe_modal(modes)
    print("Free-free body modes of the generated model (cf. paper Table 14)")
    print(f"{'mode':>4}  {'shape':14} {'antisym':>7} {'rear':>5} {'MAC':>6} {'test Hz':>8} {'paper Hz':>9} "
          f"{'ridesim Hz':>11} {'vs test':>8} {'vs paper':>9}")
    for m in modes:
        print(f"{m.mode:4d}  {m.shape:14} {m.antisymmetry:7.3f} {m.rear_share:5.2f} {m.mac:6.3f} "
              f"{m.test_hz:8.2f} {m.paper_model_hz:9.2f} "
              f"{m.model_hz:11.2f} {100 * (m.model_hz / m.test_hz - 1):+7.2f}% "
              f"{100 * (m.model_hz / m.paper_model_hz - 1):+8.2f}%")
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


def _fe_modal(modes) -> int:
    print("Free-free body modes: the FE file's against the generated model's (MAC at the attachment and "
          "sensor nodes)")
    print(f"{'mode':>4} {'FE Hz':>9} {'model Hz':>9} {'diff':>8} {'MAC':>6} {'damping':>8}")
    for m in modes:
        print(f"{m.mode:4d} {m.fe_hz:9.3f} {m.model_hz:9.3f} {100 * (m.model_hz / m.fe_hz - 1):+7.3f}% "
              f"{m.mac:6.4f} {m.damping_ratio:8.3f}")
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
