"""Why the linear model refuses the rigid ring: the ring linearised anyway, against the nonlinear run.

The built-in car on its rigid rings is linearised at the start of the paper's run as ridesim's
linear model does it (``mujoco.mjd_transitionFD`` for the controls), plus one finite-difference
input column per corner for the effective slope: the tilt beta of the ring's road frame (its
mocap quaternion). The discrete system is driven by the run's own inputs (the normal-height
controls and beta = 2 atan2(q_y, q_w) of each frame) and post-processed as a run. Printed: the
mean RMSI of each position, linear against nonlinear, in z and x, for bars of several heights
(the paper's is 10 mm), and the same with the slope input held at zero in both (the normal-force
channel alone). Writes JSON.

Usage: python tools/ring_linearity.py [--heights 0.1,1,3,10] [--json-out ring_linearity.json]
"""
from __future__ import annotations

import argparse
import dataclasses
import json

import mujoco
import numpy as np

from ridesim.model import builder
from ridesim.ride import ride
from ridesim.vehicle import vehicle

EPS = 1e-6


def _state(m, d) -> np.ndarray:
    s = np.zeros(mujoco.mj_stateSize(m, mujoco.mjtState.mjSTATE_FULLPHYSICS))
    mujoco.mj_getState(m, d, s, mujoco.mjtState.mjSTATE_FULLPHYSICS)
    return s


def _step(m, state, ctrl, mocap_pos, mocap_quat):
    """(next qpos, next qvel, this step's sensors) from ``state`` with these inputs."""
    d = mujoco.MjData(m)
    mujoco.mj_setState(m, d, state, mujoco.mjtState.mjSTATE_FULLPHYSICS)
    d.ctrl[:], d.mocap_pos[:], d.mocap_quat[:] = ctrl, mocap_pos, mocap_quat
    mujoco.mj_forward(m, d)
    y = d.sensordata.copy()
    mujoco.mj_step(m, d)
    return d.qpos.copy(), d.qvel.copy(), y


def linearise(prep):
    """A, B, C, D, u0, y0, r and the inputs (actuator ids, then one tilt per corner's frame)."""
    m = prep.model
    nu, nm = m.nu, m.nmocap
    first = prep.control[0, 0]
    d = mujoco.MjData(m)
    mujoco.mj_setState(m, d, prep.initial_state, mujoco.mjtState.mjSTATE_FULLPHYSICS)
    speed = m.actuator("speed").id
    u0 = np.zeros(nu)
    u0[speed] = first[speed]
    d.ctrl[:] = u0  # the flat road: every normal-height control 0
    d.mocap_pos[:] = first[nu:nu + 3 * nm].reshape(-1, 3)
    d.mocap_quat[:] = [1.0, 0.0, 0.0, 0.0]
    mujoco.mj_forward(m, d)
    nx = 2 * m.nv
    a, b = np.zeros((nx, nx)), np.zeros((nx, nu))
    c, dd = np.zeros((m.nsensordata, nx)), np.zeros((m.nsensordata, nu))
    mujoco.mjd_transitionFD(m, d, EPS, True, a, b, c, dd)
    ctrl_in = [i for i in range(nu) if i != speed and np.any(b[:, i] != 0.0)]
    state = _state(m, d)
    frames = [int(m.body(f"road_anchor_{cn}").mocapid[0]) for cn, _, _ in builder.CORNERS]
    cols_b, cols_d = [], []
    for k in frames:
        out = []
        for beta in (EPS, -EPS):
            quat = d.mocap_quat.copy()
            quat[k] = [np.cos(beta / 2), 0.0, np.sin(beta / 2), 0.0]
            out.append(_step(m, state, u0, d.mocap_pos, quat))
        (qp, vp, yp), (qm, vm, ym) = out
        dq = np.zeros(m.nv)
        mujoco.mj_differentiatePos(m, dq, 1.0, qm, qp)
        cols_b.append(np.concatenate([dq, vp - vm]) / (2 * EPS))
        cols_d.append((yp - ym) / (2 * EPS))
    q1, v1, _ = _step(m, state, u0, d.mocap_pos, d.mocap_quat)  # the affine term: one step beyond steady motion
    dq = np.zeros(m.nv)
    mujoco.mj_differentiatePos(m, dq, 1.0, d.qpos, q1)
    r = np.concatenate([dq - d.qvel * m.opt.timestep, v1 - d.qvel])
    return (a, np.hstack([b[:, ctrl_in], np.array(cols_b).T]), c, np.hstack([dd[:, ctrl_in], np.array(cols_d).T]),
            u0, d.sensordata.copy(), r, ctrl_in, frames)


def linear_run(prep, lin, slope: bool = True) -> np.ndarray:
    a, b, c, dd, u0, y0, r, ctrl_in, frames = lin
    m, control = prep.model, prep.control[0]
    q0 = m.nu + 3 * m.nmocap
    tilt = [2.0 * np.arctan2(control[:, q0 + 4 * k + 2], control[:, q0 + 4 * k]) for k in frames]
    du = np.hstack([control[:, ctrl_in] - u0[ctrl_in], np.array(tilt).T * (1.0 if slope else 0.0)])
    drive = du @ b.T + r
    x = np.zeros((len(du), a.shape[0]))
    for k in range(len(du) - 1):
        x[k + 1] = a @ x[k] + drive[k]
    return y0 + x @ c.T + du @ dd.T


def level_frames(prep):
    """The same run with every road frame kept level (no slope input)."""
    control = prep.control.copy()
    q0 = prep.model.nu + 3 * prep.model.nmocap
    for k in range(prep.model.nmocap):
        control[0, :, q0 + 4 * k:q0 + 4 * k + 4] = [1.0, 0.0, 0.0, 0.0]
    return dataclasses.replace(prep, control=control)


def compare(v, prep, lin, slope: bool) -> dict:
    p = prep if slope else level_frames(prep)
    lin_res = ride.postprocess(p, linear_run(p, lin, slope), v)
    nl_res = ride.postprocess(p, ride.execute(p), v)
    out = {}
    for axis, name in ((2, "z"), (0, "x")):
        a, b = lin_res.rmsi_means(axis), nl_res.rmsi_means(axis)
        out[name] = {pos: {"linear": a[pos], "nonlinear": b[pos], "diff": a[pos] / b[pos] - 1.0} for pos in a}
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--heights", default="0.1,1,3,10", help="bar heights, mm (10 mm long)")
    ap.add_argument("--json-out", default="ring_linearity.json")
    args = ap.parse_args()
    v = vehicle.load()
    if any(ax.tyre.model != "rigid_ring" for ax in v.axles.values()):
        raise SystemExit("the built-in car's tyres are not rigid rings")
    results = {}
    print(f"{'bar mm':>6} {'slope input':>12} {'mean RMSI z: linear vs nonlinear':>34} {'x':>14}")
    for h in (float(s) for s in args.heights.split(",")):
        prep = ride.prepare(v, ride.RunSpec(road=f"bar:height_mm={h:g}"))
        lin = linearise(prep)
        for slope in (True, False):
            res = compare(v, prep, lin, slope)
            results[f"{h:g} mm, slope {'on' if slope else 'off'}"] = res
            z = [d["diff"] for d in res["z"].values()]
            x = [d["diff"] for d in res["x"].values()]
            print(f"{h:6g} {'on' if slope else 'off':>12} {100 * min(z):+15.2f} .. {100 * max(z):+6.2f} %"
                  f"        {100 * min(x):+6.2f} .. {100 * max(x):+6.2f} %")
    with open(args.json_out, "w") as fh:
        json.dump(results, fh, indent=1)
    print(f"wrote {args.json_out}")


if __name__ == "__main__":
    main()
