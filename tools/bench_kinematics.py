"""Benchmark: a 41-point kinematic sweep (-80..+80 mm) per axle, ridesim against a baseline.

ridesim: ``Corner.curves(travel, extras=False)`` (poses + the five SDFs) and
``Linkage.solve(travel)`` alone (batched Newton-Raphson from a tangent predictor).

Baseline: every stroke solved on its own with ``scipy.optimize.least_squares`` (method "lm",
tolerances 1e-12), started from the previous stroke's solution, outward from the design on
each side (continuation). Unknowns: wheel-centre position and a rotation vector theta
relative to the previous pose (R = exp(theta) R_prev); residuals: ridesim's own constraint
rows (``Linkage.residuals``, 5 joint rows + the stroke row). Two variants: the Jacobian
given analytically (ridesim's Jacobian in the variation, times the SO(3) left Jacobian of
theta: exact) and scipy's default finite differences. The SDFs of the baseline's poses come
from ``Corner.factors``, so both sides produce the same curves; the script checks they agree.

Methods alternate inside every round (their order rotates from round to round); medians
over all rounds are reported. Run: ``python tools/bench_kinematics.py [--rounds N]
[--json-out FILE]``. Exit status 1 if the target (<= 2 ms per sweep and >= 20x the
analytic-Jacobian baseline for every axle and both ridesim timings) is missed.
"""
from __future__ import annotations

import argparse
import gc
import json
import os
import platform
import sys
import time
from pathlib import Path

import numpy as np
import scipy
from scipy.optimize import least_squares

from ridesim.vehicle import reader as vehicle
from ridesim.kinematics.linkage import Linkage, Poses, rotation_from_vector, skew
from ridesim.kinematics.sdf import Corner

POINTS = 41
TRAVEL = (-80.0, 80.0)
TARGET_MS = 2.0
TARGET_RATIO = 20.0


def left_jacobian(theta: np.ndarray) -> np.ndarray:
    """SO(3) left Jacobian: d exp(theta) = [J_l(theta) dtheta]x exp(theta)."""
    a = float(np.linalg.norm(theta))
    k = skew(theta)
    if a < 1e-8:
        return np.eye(3) + 0.5 * k
    return np.eye(3) + (1.0 - np.cos(a)) / a**2 * k + (a - np.sin(a)) / a**3 * (k @ k)


def baseline_poses(lk: Linkage, travel: np.ndarray, analytic: bool) -> Poses:
    """Each stroke by least squares from the previous stroke's solution (outward from 0)."""
    n = len(travel)
    P, R = np.empty((n, 3)), np.empty((n, 3, 3))
    order = np.argsort(np.abs(travel), kind="stable")
    start = {True: (lk.p0.copy(), np.eye(3)), False: (lk.p0.copy(), np.eye(3))}
    for i in order:
        s = travel[i]
        p_prev, R_prev = start[s >= 0]
        tr = np.array([s])

        def pose(x, p_prev=p_prev, R_prev=R_prev, tr=tr):
            return Poses(tr, (p_prev + x[:3])[None], (rotation_from_vector(x[3:]) @ R_prev)[None])

        def fun(x):
            return lk.residuals(pose(x), with_jacobian=False)[0][0]

        def jac(x):
            _, j = lk.residuals(pose(x))
            out = j[0].copy()
            out[:, 3:] = j[0][:, 3:] @ left_jacobian(x[3:])
            return out

        sol = least_squares(fun, np.zeros(6), jac=jac if analytic else "2-point", method="lm",
                            xtol=1e-12, ftol=1e-12, gtol=1e-12)
        x = sol.x
        P[i] = p_prev + x[:3]
        R[i] = rotation_from_vector(x[3:]) @ R_prev
        start[s >= 0] = (P[i], R[i])
    return Poses(travel.copy(), P, R)


def baseline_curves(corner: Corner, travel: np.ndarray, analytic: bool) -> dict[str, np.ndarray]:
    return corner.factors(baseline_poses(corner.linkage, travel, analytic), extras=False)


def _stats(samples_s: list[float]) -> dict[str, float]:
    ms = np.asarray(samples_s) * 1e3
    return {"median_ms": float(np.median(ms)), "p10_ms": float(np.percentile(ms, 10)),
            "p90_ms": float(np.percentile(ms, 90)), "n": int(ms.size)}


def _max_diff(a: dict, b: dict) -> float:
    return max(float(np.nanmax(np.abs(a[k] - b[k]))) if np.isfinite(a[k]).any() else 0.0
               for k in a if k != "travel")


def bench_axle(corner: Corner, rounds: int, inner: int) -> dict:
    travel = np.linspace(*TRAVEL, POINTS)
    lk = corner.linkage
    methods = {
        "ridesim_curves": lambda: corner.curves(travel, extras=False),
        "ridesim_solve": lambda: lk.solve(travel),
        "baseline_lsq_jac": lambda: baseline_curves(corner, travel, analytic=True),
        "baseline_lsq_fd": lambda: baseline_curves(corner, travel, analytic=False),
    }
    repeats = {"ridesim_curves": inner, "ridesim_solve": inner, "baseline_lsq_jac": 1, "baseline_lsq_fd": 1}
    # same answers (and warm-up)
    ref = methods["ridesim_curves"]()
    agree = {name: _max_diff(ref, methods[name]()) for name in ("baseline_lsq_jac", "baseline_lsq_fd")}
    poses = lk.solve(travel)
    res, _ = lk.residuals(poses, with_jacobian=False)
    samples: dict[str, list[float]] = {name: [] for name in methods}
    names = list(methods)
    for r in range(rounds):
        gc.collect()
        for name in names[r % len(names):] + names[: r % len(names)]:
            f = methods[name]
            for _ in range(repeats[name]):
                t0 = time.perf_counter()
                f()
                samples[name].append(time.perf_counter() - t0)
    out = {name: _stats(s) for name, s in samples.items()}
    out["ratio_curves_vs_lsq_jac"] = out["baseline_lsq_jac"]["median_ms"] / out["ridesim_curves"]["median_ms"]
    out["ratio_solve_vs_lsq_jac"] = out["baseline_lsq_jac"]["median_ms"] / out["ridesim_solve"]["median_ms"]
    out["ratio_curves_vs_lsq_fd"] = out["baseline_lsq_fd"]["median_ms"] / out["ridesim_curves"]["median_ms"]
    out["max_sdf_difference_to_baseline"] = agree  # deg or mm
    out["max_residual_mm"] = float(np.max(np.abs(res)))
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--rounds", type=int, default=40, help="alternating rounds (default 40)")
    ap.add_argument("--inner", type=int, default=10, help="ridesim repeats per round (default 10)")
    ap.add_argument("--vehicle", metavar="FILE", help="vehicle file (default: built-in paper sedan)")
    ap.add_argument("--json-out", default="bench_kinematics.json", metavar="FILE",
                    help="where to write the results (default: bench_kinematics.json)")
    args = ap.parse_args(argv)
    v = vehicle.load(args.vehicle)
    result = {
        "benchmark": f"{POINTS}-point kinematic sweep {TRAVEL[0]:+g}..{TRAVEL[1]:+g} mm per axle",
        "vehicle": v.name,
        "rounds": args.rounds, "inner": args.inner,
        "target": {"max_ms_per_sweep": TARGET_MS, "min_ratio": TARGET_RATIO,
                   "baseline": "baseline_lsq_jac"},
        "machine": {"python": sys.version.split()[0], "numpy": np.__version__, "scipy": scipy.__version__,
                    "platform": platform.platform(), "processor": platform.processor() or platform.machine(),
                    "cpus": os.cpu_count()},
        "axles": {},
    }
    for pos in ("front", "rear"):
        result["axles"][pos] = bench_axle(v.axle(pos).corner(), args.rounds, args.inner)

    head = f"{'axle':6} {'method':18} {'median ms':>10} {'p10 ms':>9} {'p90 ms':>9} {'n':>5}"
    print(head)
    print("-" * len(head))
    ok = True
    for pos, r in result["axles"].items():
        for name in ("ridesim_curves", "ridesim_solve", "baseline_lsq_jac", "baseline_lsq_fd"):
            s = r[name]
            print(f"{pos:6} {name:18} {s['median_ms']:10.3f} {s['p10_ms']:9.3f} {s['p90_ms']:9.3f} {s['n']:5d}")
        print(f"{pos:6} ratio lsq(jac)/curves {r['ratio_curves_vs_lsq_jac']:7.1f}x, lsq(jac)/solve "
              f"{r['ratio_solve_vs_lsq_jac']:7.1f}x, lsq(fd)/curves {r['ratio_curves_vs_lsq_fd']:7.1f}x; "
              f"max SDF difference to the baseline {max(r['max_sdf_difference_to_baseline'].values()):.1e}, "
              f"max residual {r['max_residual_mm']:.1e} mm")
        ok &= max(r["ridesim_curves"]["median_ms"], r["ridesim_solve"]["median_ms"]) <= TARGET_MS
        ok &= min(r["ratio_curves_vs_lsq_jac"], r["ratio_solve_vs_lsq_jac"]) >= TARGET_RATIO
    result["meets_target"] = bool(ok)
    print(f"target (<= {TARGET_MS:g} ms per sweep, >= {TARGET_RATIO:g}x the baseline): "
          f"{'met' if ok else 'MISSED'}")
    path = Path(args.json_out)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp")
    tmp.write_text(json.dumps(result, indent=2) + "\n")
    os.replace(tmp, path)
    print(f"wrote {path}", file=sys.stderr)
    return 0 if ok else 1


if __name__ == "__main__":
    raise SystemExit(main())
