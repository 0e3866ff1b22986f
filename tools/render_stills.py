"""Regenerate docs/render_side.png and docs/render_three_quarter.png: the built-in car at the
front cleat impact (t = 0.455 s of the paper's run: 10 x 10 mm bar at 40 km/h), 1280x720,
full overlay, from the side and the three-quarter cameras.
Usage: python tools/render_stills.py [DOCS_FOLDER]
"""
from __future__ import annotations

import argparse
from pathlib import Path

from ridesim.reports import render
from ridesim.ride.run import RunSpec
from ridesim.vehicle import reader as vehicle

AT_S = 0.455  # front wheels on the cleat (leading edge 5 m ahead of them, 11.1 m/s)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("docs", nargs="?", type=Path, default=Path(__file__).resolve().parents[1] / "docs",
                    help="the folder the two PNGs go to (default: docs/)")
    docs = ap.parse_args().docs
    v = vehicle.load()
    for camera in render.CAMERAS:
        out = docs / f"render_{camera}.png"
        res = render.render_run(v, RunSpec(duration_s=0.6), out, render.RenderSpec(camera=camera, at_s=AT_S),
                                progress=False)
        print(f"wrote {out} ({res.width}x{res.height}, t = {res.sim_time_s:g} s, {res.backend}: {res.gl_renderer})")


if __name__ == "__main__":
    main()
