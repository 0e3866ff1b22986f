"""``ridesim generate``: write the vehicle's MJCF (settled at static equilibrium) and assets."""
from __future__ import annotations

from ridesim.cli.common import _emit_json, _vehicle
from ridesim.outputs import OutputPlan


def cmd_generate(args) -> int:
    from ridesim.model import compiled as vehicle_model

    v = _vehicle(args)
    with OutputPlan() as plan:
        folder = plan.folder(args.output, "-o")
        vm = vehicle_model.build_vehicle_model(v)
        path = plan.target(folder) / vehicle_model.write(vm, folder).name
    info = vm.summary()
    if args.json:
        _emit_json({"xml": str(path), **info})
        return 0
    print(f"wrote {path}")
    print(f"  bodies {info['bodies']}, DOF {info['dof']}, equality constraints {info['equalities']} "
          f"({info['equality_rows']} rows), total mass {info['total_mass_kg']:.1f} kg, "
          f"CG height {info['cg_height_mm']:.0f} mm, timestep {info['timestep_s'] * 1e3:g} ms")
    print(f"  {'corner':6} {'tyre load N':>12} {'spring preload N':>17} {'static stroke mm':>17} "
          f"{'wheel centre height mm':>23}")
    for c in info["corner_loads_n"]:
        print(f"  {c:6} {info['corner_loads_n'][c]:12.0f} {info['spring_preloads_n'][c]:17.0f} "
              f"{round(info['static_strokes_mm'][c], 2) + 0.0:17.2f} {info['wheel_centre_height_mm'][c]:23.1f}")  # no -0.00
    return 0


def add_parser(sub, add) -> None:
    """The options of `ridesim generate`."""
    g = add("generate", cmd_generate, "write the vehicle's MJCF (settled at static equilibrium) and assets")
    g.add_argument("-o", "--output", default="mjcf", metavar="DIR", help="output folder (default: mjcf)")
    g.add_argument("--json", action="store_true")
