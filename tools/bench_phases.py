"""Where a user's run spends its wall time: `ridesim simulate --duration 20 --json` (the default bar
road, the built-in car unless --vehicle) in a fresh process, split into phases, for one or more
source trees side by side (alternated, medians of --repeats).

Phases (s): interpreter start (launch to the first line of the child), import (the CLI and what
`simulate` imports), vehicle (read and check the file), build (builder.build, every call),
compile (MjSpec.compile, every call), statics (statics.solve: the Newton solve), bushing fit
(bushing_step.fit), prepare other (the rest of ride.prepare: road input, controls, state),
stepping (ride.execute), postprocess (ride.postprocess), metrics/outputs (the rest of the command:
ISO 2631 metrics, the JSON, the saved .npz), exit (the interpreter's teardown), and the
launch-to-exit total; each as wall and CPU time (a shared machine's load moves CPU time least).
Each is timed by wrapping that function in the child; a function a tree does not have counts 0.

Usage: python tools/bench_phases.py [--tree NAME=SRC_DIR ...] [--repeats 3] [--duration 20]
       [--vehicle FILE] [--bytecode] [--json-out phases.json]
(default tree: this checkout's src). Compare a commit: git archive <commit> src | tar -x -C /tmp/old,
then --tree before=/tmp/old/src --tree after=src.
"""
from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
WRAPPED = {  # phase: (module, attribute path) of the function whose calls it sums
    "build": ("ridesim.model.builder", "build"),
    "compile": ("mujoco", "MjSpec.compile"),
    "statics": ("ridesim.model.statics", "solve"),
    "bushing fit": ("ridesim.model.bushing_step", "fit"),
    "vehicle": ("ridesim.cli.simulate", "_vehicle"),
    "prepare": ("ridesim.ride.run", "prepare"),
    "stepping": ("ridesim.ride.run", "execute"),
    "postprocess": ("ridesim.ride.run", "postprocess"),
}
PHASES = ("interpreter start", "import", "vehicle", "build", "compile", "statics", "bushing fit", "prepare other",
          "stepping", "postprocess", "metrics/outputs", "exit", "total")

CHILD = r"""
import time
t_script, T0, C0 = time.time(), time.perf_counter(), time.process_time()
import importlib, json, sys
import ridesim.cli, ridesim.cli.simulate, ridesim.api, ridesim.reports.ride_figures
t_imported, c_imported = time.perf_counter(), time.process_time()
wrapped, spent, cpu = json.loads(sys.argv[1]), {}, {}
def wrap(phase, owner, name):
    inner = getattr(owner, name)
    def timed(*a, **k):
        t0, c0 = time.perf_counter(), time.process_time()
        try:
            return inner(*a, **k)
        finally:
            spent[phase] = spent.get(phase, 0.0) + time.perf_counter() - t0
            cpu[phase] = cpu.get(phase, 0.0) + time.process_time() - c0
    setattr(owner, name, timed)
for phase, (mod, attr) in wrapped.items():
    owner = importlib.import_module(mod)
    *path, name = attr.split(".")
    for p in path:
        owner = getattr(owner, p)
    if hasattr(owner, name):
        wrap(phase, owner, name)
t0, c0 = time.perf_counter(), time.process_time()
out_json = sys.argv[2]
sys.argv = ["ridesim"] + sys.argv[3:]
import ridesim.__main__
rc = ridesim.__main__.run()  # as the ridesim script runs it
spent["command"], cpu["command"] = time.perf_counter() - t0, time.process_time() - c0
spent["import"], cpu["import"] = t_imported - T0, c_imported - C0
with open(out_json, "w") as fh:
    json.dump({"t_script": t_script, "t_end": time.time(), "spent": spent, "cpu": cpu, "rc": rc}, fh)
"""


def one_run(src: str, argv: list[str], pycache: str | None = None) -> dict[str, dict[str, float]]:
    """One fresh-process run of ``ridesim simulate`` from ``src``: its phases (s), wall and CPU
    (the CPU figures are what a loaded machine moves least; "total" CPU: the whole process's).
    ``pycache``: a folder for the compiled modules (PYTHONPYCACHEPREFIX: nothing written into the
    source tree); None: ridesim's modules compiled from source, as an editable install runs them."""
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "phases.json"
        env = dict(os.environ, PYTHONPATH=str(src))
        if pycache is not None:  # as an installed package runs: modules from their cached .pyc
            env.pop("PYTHONDONTWRITEBYTECODE", None)
            env["PYTHONPYCACHEPREFIX"] = pycache
        else:
            env["PYTHONDONTWRITEBYTECODE"] = "1"
        cmd = [sys.executable, "-c", CHILD, json.dumps(WRAPPED), str(out), "simulate", *argv,
               "-o", str(Path(tmp) / "run.npz")]
        t_launch, p0, u0 = time.time(), time.perf_counter(), os.times()
        r = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=900)
        wall, u1 = time.perf_counter() - p0, os.times()
        r_cpu = (u1.children_user + u1.children_system) - (u0.children_user + u0.children_system)
        if r.returncode != 0:
            raise RuntimeError(f"{src}: the run failed: {r.stderr.strip()[-2000:]}")
        res = json.loads(out.read_text())
    return {"wall": _phases(res["spent"], res["t_script"] - t_launch, wall - (res["t_end"] - t_launch), wall),
            "cpu": _phases(res["cpu"], float("nan"), float("nan"), r_cpu)}


def _phases(s: dict[str, float], start: float, exit_s: float, total: float) -> dict[str, float]:
    """PHASES from the wrapped functions' sums ``s`` (s)."""
    get = lambda k: s.get(k, 0.0)  # noqa: E731
    prep_parts = sum(get(k) for k in ("build", "compile", "statics", "bushing fit"))
    return {"interpreter start": start, "import": get("import"), "vehicle": get("vehicle"), "build": get("build"),
            "compile": get("compile"), "statics": get("statics"), "bushing fit": get("bushing fit"),
            "prepare other": get("prepare") - prep_parts, "stepping": get("stepping"),
            "postprocess": get("postprocess"),
            "metrics/outputs": get("command") - get("vehicle") - get("prepare") - get("stepping") - get("postprocess"),
            "exit": exit_s, "total": total}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--tree", action="append", metavar="NAME=SRC", help="a source tree (repeatable)")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--duration", type=float, default=20.0)
    ap.add_argument("--vehicle", help="a vehicle file (default: the built-in car)")
    ap.add_argument("--json-out", default="phases.json")
    ap.add_argument("--bytecode", action="store_true",
                    help="let Python cache compiled modules, as an installed package has them (in a temporary "
                    "folder per tree, PYTHONPYCACHEPREFIX, not the tree; a first run per tree writes them, not "
                    "timed); default: compiled from source each run (PYTHONDONTWRITEBYTECODE=1)")
    args = ap.parse_args()
    trees = dict(t.split("=", 1) for t in (args.tree or [f"this={ROOT / 'src'}"]))
    argv = ["--duration", f"{args.duration:g}", "--json"] + (["--vehicle", args.vehicle] if args.vehicle else [])
    runs: dict[str, list[dict]] = {name: [] for name in trees}
    with tempfile.TemporaryDirectory() as caches:
        pycache = {name: str(Path(caches) / name) if args.bytecode else None for name in trees}
        if args.bytecode:
            for name, src in trees.items():
                one_run(src, argv, pycache[name])
        for i in range(args.repeats):
            for name, src in trees.items():  # alternated, so that the machine's load falls on each alike
                print(f"{name} {i + 1}/{args.repeats} ...", file=sys.stderr, flush=True)
                runs[name].append(one_run(src, argv, pycache[name]))
    med = {name: {kind: {p: statistics.median(r[kind][p] for r in rs) for p in PHASES} for kind in ("wall", "cpu")}
           for name, rs in runs.items()}
    names = list(trees)
    print(f"ridesim simulate {' '.join(argv)}: medians of {args.repeats} fresh processes (s), wall | CPU; "
          f"modules {'from cached bytecode' if args.bytecode else 'compiled from source'}; "
          f"load {os.getloadavg()[0]:.1f}")
    print(f"{'phase':18}" + "".join(f"{n + ' wall':>14}{n + ' cpu':>14}" for n in names))
    for p in PHASES:
        print(f"{p:18}" + "".join(f"{med[n]['wall'][p]:14.3f}{med[n]['cpu'][p]:14.3f}" for n in names))
    print(f"{'RTF':18}" + "".join(f"{args.duration / med[n]['wall']['total']:14.1f}"
                                  f"{args.duration / med[n]['cpu']['total']:14.1f}" for n in names))
    res = {"argv": argv, "trees": trees, "bytecode": args.bytecode, "runs": runs, "median": med,
           "load_end": os.getloadavg()[0]}
    Path(args.json_out).write_text(json.dumps(res, indent=1) + "\n")
    print(f"wrote {args.json_out}", file=sys.stderr)


if __name__ == "__main__":
    main()
