"""Benchmark: `ridesim render` at 1280x720 on the CPU (EGL/OSMesa on Mesa's llvmpipe), frames/s.

Renders the built-in car's bar run (full overlay, side camera, mp4) with one renderer process
and with a pool of one per core (2 to 4), and prints for each: wall time of the
set-up (model builds, statics, the run) and of the frame loop, frames/s of the loop and
after its first frame (the renderers running), and the CPU time per frame of every process
involved (this one, the renderers and ffmpeg: getrusage of self and children) and of the
drawing alone (state, GL, readback, overlay; measured in the renderers), so that the
figure on a loaded machine can be read beside what the work costs. The load average before
and after is printed: other people's work on the same cores lowers the wall-clock figures,
not the CPU ones. Writes JSON.
Usage: python tools/bench_render.py [--duration 3] [--width 1280 --height 720] [--json-out bench_render.json]
"""
from __future__ import annotations

import argparse
import json
import os
import resource
import tempfile
import time
from pathlib import Path

from ridesim.reports import render
from ridesim.ride.run import RunSpec
from ridesim.vehicle import reader as vehicle


def _cpu_s() -> float:
    """CPU seconds of this process and its waited-for children (renderer processes, ffmpeg)."""
    me, kids = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return me.ru_utime + me.ru_stime + kids.ru_utime + kids.ru_stime


def case(v, duration: float, width: int, height: int, workers: int | None, folder: Path) -> dict:
    spec = render.RenderSpec(width=width, height=height, workers=workers)
    c0, w0 = _cpu_s(), time.perf_counter()
    res = render.render_run(v, RunSpec(duration_s=duration), folder / f"bench_{workers}.mp4", spec, progress=False)
    cpu, wall = _cpu_s() - c0, time.perf_counter() - w0
    return {"workers": res.workers, "frames": res.frames, "width": res.width, "height": res.height,
            "backend": res.backend, "gl_renderer": res.gl_renderer, "setup_s": res.setup_s, "loop_s": res.loop_s,
            "first_frame_s": res.first_frame_s, "render_fps": res.render_fps, "steady_fps": res.steady_fps,
            "wall_s": wall, "cpu_ms_per_frame": 1e3 * cpu / res.frames, "draw_cpu_ms_per_frame": res.draw_cpu_ms}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=3.0, help="run length, s (30 frames per s; 3: the default video)")
    ap.add_argument("--width", type=int, default=1280)
    ap.add_argument("--height", type=int, default=720)
    ap.add_argument("--json-out", default="bench_render.json")
    args = ap.parse_args()
    v = vehicle.load()
    out = {"cores": os.cpu_count(), "load_before": os.getloadavg(), "cases": []}
    with tempfile.TemporaryDirectory() as tmp:
        for workers in (1, max(2, min(4, os.cpu_count() or 1))):
            out["cases"].append(case(v, args.duration, args.width, args.height, workers, Path(tmp)))
    out["load_after"] = os.getloadavg()
    print(f"{out['cores']} cores; load average before {out['load_before'][0]:.1f}, after {out['load_after'][0]:.1f} "
          "(other work on the same cores lowers the wall-clock figures, not the CPU ones)")
    for c in out["cases"]:
        print(f"{c['workers']} renderer(s), {c['frames']} frames {c['width']}x{c['height']} ({c['backend']}, "
              f"{c['gl_renderer']}): set-up {c['setup_s']:.1f} s, loop {c['loop_s']:.1f} s "
              f"(first frame after {c['first_frame_s']:.1f} s); {c['render_fps']:.1f} frames/s over the loop, "
              f"{c['steady_fps']:.1f} after the first frame; CPU per frame: drawing {c['draw_cpu_ms_per_frame']:.0f} ms "
              f"(renderers), {c['cpu_ms_per_frame']:.0f} ms all processes with set-up, run, start-up, encoding")
    Path(args.json_out).write_text(json.dumps(out, indent=1))
    print(f"wrote {args.json_out}")


if __name__ == "__main__":
    main()
