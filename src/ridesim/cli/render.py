"""``ridesim render``: headless video of a ride run (EGL or OSMesa; no GPU or screen needed)."""
from __future__ import annotations

import sys

from ridesim.cli.common import _add_run_options, _emit_json, _real, _run_spec, _vehicle, _whole
from ridesim.outputs import OutputPlan
from ridesim.reports.overlay import OVERLAYS


def cmd_render(args) -> int:
    from dataclasses import replace
    from pathlib import Path

    from ridesim.model import visuals
    from ridesim.reports import render
    from ridesim.vehicle import reader as vehicle

    v = _vehicle(args)
    other = vehicle.load(args.compare) if args.compare else None
    spec = _run_spec(args)
    rs = render.RenderSpec(width=args.width, height=args.height, fps=args.fps, slowmo=args.slowmo,
                           camera=args.camera, at_s=args.at, exaggerate=args.exaggerate, overlay=args.overlay,
                           workers=args.workers)
    kind = render.check_options(args.output, spec, rs)
    for car in (v, other):
        if car is not None:
            visuals.check(car)  # a body mesh that cannot be drawn: refused before any run
    if other is not None and 2 * rs.width > render.MAX_SIZE:
        raise render.RenderError(f"--compare doubles the width: 2 x {rs.width} px is more than {render.MAX_SIZE}")
    with OutputPlan() as plan:
        if kind == "frames":
            render.check_frames_folder(Path(args.output))
            out = plan.folder(args.output, "-o", replace=True)
        else:
            out = plan.file(args.output, "-o")
        print(f"rendering {v.name}: {spec.road} at {spec.speed_kph:g} km/h for {spec.duration_s:g} s, camera "
              f"{rs.camera}, {rs.width}x{rs.height} at {rs.fps:g} fps, slow motion x{rs.slowmo:g}", file=sys.stderr)
        res = render.render_run(v, spec, out, rs, progress=not args.json,
                                log=lambda msg: print(msg, file=sys.stderr), label=Path(args.output).name,
                                compare=other, labels=_labels(v, other, args))
        res = replace(res, path=plan.target(out))
    if args.json:
        _emit_json(res.as_json())
        return 0
    print(f"wrote {res.path} ({res.kind}, {res.frames} frames {res.width}x{res.height}, {res.sim_time_s:g} s simulated; "
          f"OpenGL {res.backend}: {res.gl_renderer}; {res.render_fps:.1f} frames/s, {res.workers} renderer(s))")
    return 0


def _labels(v, other, args):
    """The cars' names on screen: their own, or the files' where both cars have the same name."""
    if other is None:
        return None
    if v.name != other.name:
        return v.name, other.name
    from pathlib import Path

    return (Path(args.vehicle).stem if args.vehicle else v.name), Path(args.compare).stem


def add_parser(sub, add) -> None:
    """The options of `ridesim render`."""
    rn = add("render", cmd_render, "headless video of a ride run (EGL or OSMesa; no GPU or screen needed)")
    _add_run_options(rn)
    rn.add_argument("-o", "--output", default="ridesim_run.mp4", metavar="FILE.mp4|FILE.gif|FILE.png|DIR",
                    help="by suffix: .mp4 video, .gif, .png (one still, see --at) or a folder of PNG frames")
    rn.add_argument("--camera", choices=("side", "three_quarter"), default="side")
    rn.add_argument("--width", type=_whole(16, 7680), default=1280, metavar="PX")
    rn.add_argument("--height", type=_whole(16, 7680), default=720, metavar="PX")
    rn.add_argument("--fps", type=_real(1.0, 240.0), default=30.0, help="video frame rate (default 30)")
    rn.add_argument("--slowmo", type=_real(0.01, 1000.0), default=1.0, metavar="FACTOR",
                    help="slow motion: 4 plays four times slower than real time (default 1)")
    rn.add_argument("--at", type=_real(0.0, 120.0, " s"), default=None, metavar="S", help=".png still: time shown (default: the end)")
    rn.add_argument("--exaggerate", type=_real(1e-3, 1e5), default=1.0, metavar="N",
                    help="draw the body's elastic deflection N times larger (the picture only; stated on screen)")
    rn.add_argument("--overlay", choices=OVERLAYS, default="full",
                    help="numbers on the frames: none, basic (time, speed, road) or full (+ strip chart of the "
                         "driver seat's acceleration z and x with RMSI; default)")
    rn.add_argument("--compare", default=None, metavar="FILE",
                    help="a second vehicle file, drawn beside the first on the same clock (twice the width)")
    rn.add_argument("--workers", type=_whole(1, 64), default=None, metavar="N",
                    help="renderer processes (default: 1 on up to 2 cores or for short clips, else one per two cores "
                         "up to 4)")
    rn.add_argument("--json", action="store_true", help="print a JSON summary on stdout")
