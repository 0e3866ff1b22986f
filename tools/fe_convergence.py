"""Mean RMSI of the paper's ride test against the number of kept FE body modes, and the time per run.

The body is the beam-frame FE car body of the tests (ridesim.examples.fe_frame: rails, cross
members, pillars, roof rails, strut towers, brackets to every body-side hardpoint and
sensor; 60 nodes, 1027 kg), written as an NPZ body file; the rest of the car is the
built-in sedan. For each mode count n (the n lowest elastic modes kept, rigid ones
dropped) the 10 x 10 mm bar at 40 km/h for 3 s is run; the table gives each position's
mean RMSI, the mean over the five, its change from the largest n, the highest kept
frequency and the run's wall and CPU time (medians of --rounds runs of the prepared
model, the build and static settling not included; "prepare" is the build + settle once). The
built-in lumped car is timed the same way, in the same process, for comparison.

Run: python tools/fe_convergence.py [--modes 4,8,12,16,20] [--rounds 3] [--out fe_convergence.json]
"""
from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

from ridesim.examples import fe_frame
from ridesim.files import atomic_path
from ridesim.ride import run as ride
from ridesim.vehicle import reader as vehicle

POSITIONS = ride.POSITIONS


def _timed(v: vehicle.Vehicle, rounds: int) -> dict:
    t0 = time.perf_counter()
    prep = ride.prepare(v, ride.RunSpec())
    t_prep = time.perf_counter() - t0
    walls, cpus, sd = [], [], None
    for _ in range(rounds):
        t0, c0 = time.perf_counter(), time.process_time()
        sd = ride.execute(prep)
        walls.append(time.perf_counter() - t0)
        cpus.append(time.process_time() - c0)
    r = ride.postprocess(prep, sd, v)
    rmsi = r.rmsi_means()
    return {"rmsi_mean": rmsi, "mean_rmsi": sum(rmsi.values()) / len(rmsi), "run_s": statistics.median(walls),
            "run_cpu_s": statistics.median(cpus),
            "prepare_s": t_prep, "dof": int(prep.model.nv), "max_link_violation_mm": r.max_link_violation_m * 1e3}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--modes", default="4,8,12,16,20", help="kept elastic mode counts (comma-separated)")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--out", default="fe_convergence.json")
    a = ap.parse_args()
    counts = [int(c) for c in a.modes.split(",")]
    frame = fe_frame.Frame()
    elastic = [i + 1 for i, f in enumerate(frame.freq_hz) if f > 1.0]
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        d = Path(tmp)
        frame.write_npz(d / "body.npz", 6 + max(counts))
        for n in counts:
            path = d / f"car_{n}.toml"
            path.write_text(fe_frame.fe_vehicle_text(frame, "body.npz", modes=elastic[:n]))
            res = _timed(vehicle.load(path), a.rounds)
            res.update({"modes": n, "top_hz": float(frame.freq_hz[elastic[n - 1] - 1])})
            rows.append(res)
            print(f"  {n} modes: mean RMSI {res['mean_rmsi']:.5f} m/s^2, run {res['run_s']:.2f} s", file=sys.stderr)
    lumped = _timed(vehicle.load(), a.rounds)  # on its rigid ring, as the FE cars
    ref = rows[-1]["mean_rmsi"]
    head = (f"{'modes':>5} {'top Hz':>7} " + " ".join(f"{p:>9}" for p in POSITIONS)
            + f" {'mean':>8} {'vs last':>8} {'DOF':>4} {'run s':>6} {'run CPU s':>9} {'prepare s':>9}")
    print("Mean RMSI (m/s^2), paper's bar test, beam-frame FE body, by kept modes")
    print(head)
    for r in rows:
        print(f"{r['modes']:5d} {r['top_hz']:7.1f} " + " ".join(f"{r['rmsi_mean'][p]:9.4f}" for p in POSITIONS)
              + f" {r['mean_rmsi']:8.4f} {100 * (r['mean_rmsi'] / ref - 1):+7.2f}% {r['dof']:4d} "
              f"{r['run_s']:6.2f} {r['run_cpu_s']:9.2f} {r['prepare_s']:9.2f}")
    print(f"built-in lumped car: mean RMSI {lumped['mean_rmsi']:.4f}, DOF {lumped['dof']}, run {lumped['run_s']:.2f} s "
          f"(CPU {lumped['run_cpu_s']:.2f} s), prepare {lumped['prepare_s']:.2f} s")
    out = {"rows": rows, "lumped": lumped, "rounds": a.rounds, "load_average": os.getloadavg()[0],
           "spec": ride.RunSpec().as_dict()}
    with atomic_path(a.out) as tmp:
        Path(tmp).write_text(json.dumps(out, indent=1))
    print(f"wrote {a.out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
