"""``ridesim mount NAME``: one powertrain mount's dynamic stiffness and loss angle, closed form and rig."""
from __future__ import annotations

from ridesim.cli.common import _emit_json, _vehicle
from ridesim.errors import UserError
from ridesim.outputs import OutputPlan

AXES = ("x", "y", "z")


def cmd_mount(args) -> int:
    from ridesim import powertrain

    v = _vehicle(args)
    pt = v.powertrain
    names = [m.name for m in pt.mounts] if pt is not None else []
    if args.name not in names:
        raise UserError(f"mount: found {args.name!r}, expected a mount of {v.origin}'s [powertrain]: "
                        + (", ".join(names) if names else "it has none"))
    mount = pt.mount(args.name)
    axis = AXES.index(args.axis)
    with OutputPlan() as plan:
        png = plan.figure(args.plot, "--plot")
        s = powertrain.sweep(mount, axis)
        if png:
            from ridesim.reports import mount_figures

            mount_figures.plot(png, s, f"{v.name}: mount {mount.name} ({mount.model}), {args.axis} axis")
    if args.json:
        _emit_json({"mount": mount.name, "model": mount.model, "axis": args.axis, **s})
        return 0
    print(f"Mount {mount.name} ({mount.model}), {args.axis} axis: closed form against the MuJoCo rig")
    print(f"{'Hz':>6} {'|K*| N/mm':>10} {'rig':>10} {'loss deg':>9} {'rig':>8}")
    for row in zip(*(s[k] for k in ("frequency_hz", "dynamic_stiffness_n_per_mm", "rig_dynamic_stiffness_n_per_mm",
                                    "loss_angle_deg", "rig_loss_angle_deg"))):
        print(f"{row[0]:6.1f} {row[1]:10.2f} {row[2]:10.2f} {row[3]:9.2f} {row[4]:8.2f}")
    return 0


def add_parser(sub, add) -> None:
    """The options of `ridesim mount`."""
    mo = add("mount", cmd_mount, "a powertrain mount's dynamic stiffness and loss angle, 0.5-50 Hz: closed form "
             "and a MuJoCo rig (sine excitation)")
    mo.add_argument("name", metavar="NAME", help="the mount's name in [[powertrain.mounts]]")
    mo.add_argument("--axis", choices=AXES, default="z", help="the mount axis (default z, a hydromount's)")
    mo.add_argument("--json", action="store_true", help="frequency_hz, dynamic_stiffness_n_per_mm, loss_angle_deg, "
                    "rig_dynamic_stiffness_n_per_mm, rig_loss_angle_deg")
    mo.add_argument("--plot", metavar="FILE.png", help="the Bode-style figure")
