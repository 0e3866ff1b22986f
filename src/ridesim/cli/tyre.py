"""``ridesim tyre``: the rigid-ring tyre of one axle on a rig: rim-fixed belt modes against the .tir, ."""
from __future__ import annotations

from ridesim.cli.common import _emit_json, _vehicle
from ridesim.errors import UserError
from ridesim.outputs import OutputPlan


def cmd_tyre(args) -> int:
    """`ridesim tyre`: the rigid-ring tyre of one axle on the rig (modes, static stiffness, a road)."""
    v = _vehicle(args)
    for name in ("speed", "duration", "timestep", "output", "plot"):
        if getattr(args, name) is not None and args.road is None:
            raise UserError(f"--{name} applies to a rig run: give --road SPEC too")
    with OutputPlan() as plan:
        npz, png = plan.file(args.output, "-o", suffixes=(".npz",)), plan.figure(args.plot, "--plot")
        out = _tyre_rig(v, args, npz, png)
    if args.json:
        _emit_json(out)
        return 0
    _print_tyre_rig(args.axle, out)
    return 0


def _tyre_rig(v, args, npz, png) -> dict:
    """The work of `ridesim tyre`, writing the staged outputs ``npz`` / ``png`` (or None)."""
    from ridesim.ride import tyre_rig

    rig = tyre_rig.build(v, args.axle)
    t = v.axle(args.axle).tyre
    out = {"axle": args.axle, "property_file": t.property_file,
           "static_load_n": rig.fz_static, "rolling_radius_m": rig.rolling_radius,
           "estimated": tyre_rig.estimated(t), "not_modelled": dict(t.not_modelled)}
    if args.modes or args.road is None:
        out["modes"] = tyre_rig.modes_table(rig)
        out["vertical_stiffness_n_per_m"] = {"model": tyre_rig.vertical_stiffness(rig), "tir": rig.ring.c_z,
                                             "tir_at_static_load": rig.ring.stiffness(rig.fz_static)}
        out["longitudinal_stiffness_n_per_m"] = {"model": tyre_rig.longitudinal_stiffness(rig),
                                                 "tir": rig.ring.longitudinal_stiffness(rig.fz_static)}
    if args.road is not None:
        from ridesim import roads

        road = roads.load_road_file(args.road) if args.road.endswith(".toml") else args.road
        speed = 40.0 if args.speed is None else args.speed
        r = tyre_rig.run(v, args.axle, road, speed, args.duration,
                         tyre_rig.TIMESTEP_S if args.timestep is None else args.timestep)
        out["run"] = {"road": road, "speed_kph": speed, **tyre_rig.event_summary(r)}
        if npz:
            r.save(npz)
            out["time_history"] = str(args.output)
        if png:
            tyre_rig.plot_run(png, r, f"{v.name} {args.axle} tyre on the rig: {road} at {speed:g} km/h")
    return out


def _print_tyre_rig(axle: str, out: dict) -> None:
    print(f"{axle} tyre ({out['property_file'] or 'inline [tyre.tir]'}): static load {out['static_load_n']:.0f} N, "
          f"rolling radius {out['rolling_radius_m'] * 1e3:.1f} mm")
    if "modes" in out:
        print(f"{'belt mode (rim fixed)':30} {'model Hz':>9} {'.tir Hz':>8} {'damping':>8}")
        for m in out["modes"]:
            tir_hz = f"{m['tir_hz']:8.2f}" if m["tir_hz"] is not None else f"{'-':>8}"
            print(f"{m['name']:30} {m['model_hz']:9.2f} {tir_hz} {m['damping_ratio']:8.4f}")
        k = out["vertical_stiffness_n_per_m"]
        print(f"total vertical stiffness: {k['model']:.0f} N/m at the static load (.tir: {k['tir_at_static_load']:.0f} "
              f"N/m there, VERTICAL_STIFFNESS {k['tir']:.0f} N/m at FNOMIN)")
        kx = out["longitudinal_stiffness_n_per_m"]
        print(f"locked-rim longitudinal stiffness: {kx['model']:.0f} N/m (.tir: "
              + (f"{kx['tir']:.0f} N/m)" if kx["tir"] is not None else "no LONGITUDINAL_STIFFNESS)"))
    if out["estimated"]:
        print("estimated (not in the file): " + ", ".join(f"{k} = {x:.4g}" for k, x in out["estimated"].items()))
    if "run" in out:
        s = out["run"]
        print(f"over {s['road']} at {s['speed_kph']:g} km/h: dF_z {s['dfz_min_n']:+.0f}..{s['dfz_max_n']:+.0f} N, "
              f"dF_x {s['dfx_min_n']:+.0f}..{s['dfx_max_n']:+.0f} N, F_x/F_z (peak-to-peak) {s['fx_fz_ratio']:.2f}; "
              f"ringing F_z {s['fz_ringing_hz']:.1f} Hz, F_x {s['fx_ringing_hz']:.1f} Hz")


def add_parser(sub, add) -> None:
    """The options of `ridesim tyre`."""
    ty = add("tyre", cmd_tyre, "the rigid-ring tyre of one axle on a rig: rim-fixed belt modes against the .tir, "
             "static stiffness, and F_z, F_x, wheel spin over a road at a fixed axle height")
    ty.add_argument("--axle", choices=("front", "rear"), default="front")
    ty.add_argument("--modes", action="store_true", help="the belt modes (default when no --road is given)")
    ty.add_argument("--road", default=None, help="road spec (as simulate --road) to roll over")
    ty.add_argument("--speed", type=float, default=None, metavar="KPH", help="default 40")
    ty.add_argument("--duration", type=float, default=None, metavar="S",
                    help="default: until 1 m past the road's feature")
    ty.add_argument("--timestep", type=float, default=None, metavar="S", help="default 0.5 ms")
    ty.add_argument("-o", "--output", default=None, metavar="FILE.npz", help="save t, fx, fz, omega")
    ty.add_argument("--plot", default=None, metavar="FILE.png")
    ty.add_argument("--json", action="store_true")
