"""Force elements (issue 12): spring and damper tables, bump and rebound stops, bushings.

Truths used: the tables themselves (np.interp, independent of the ramp decomposition the
builder uses), the linear car (a table equal to its spring and damper), K^-1 F on a rig,
the kinematics (stroke <-> spring length), and the CLI's error contract.
"""
from __future__ import annotations

import math
import re
from pathlib import Path

import mujoco
import numpy as np
import pytest

from ridesim.model import compliance
from ridesim.ride import run as ride
from ridesim.vehicle import force_elements as fe, reader as vehicle
from ridesim.model import builder, elements, statics

EXAMPLE = Path(__file__).resolve().parents[1] / "docs" / "examples" / "sedan_force_elements.toml"


@pytest.fixture(scope="module")
def example():
    return vehicle.load(EXAMPLE)


def _interp(table: fe.Table, x):
    """Independent evaluation of a table: np.interp inside, the end segments outside."""
    xs, ys = np.array(table.x), np.array(table.y)
    x = np.asarray(x, float)
    lo = ys[0] + (ys[1] - ys[0]) / (xs[1] - xs[0]) * (x - xs[0])
    hi = ys[-1] + (ys[-1] - ys[-2]) / (xs[-1] - xs[-2]) * (x - xs[-1])
    return np.where(x < xs[0], lo, np.where(x > xs[-1], hi, np.interp(x, xs, ys)))


def test_decomposition_is_exact_for_any_reference():
    rng = np.random.default_rng(3)
    xs = np.sort(rng.uniform(-1, 1, 9))
    t = fe.Table(tuple(xs), tuple(rng.uniform(-5, 5, 9)))
    x = np.linspace(-2, 2, 401)
    for x_ref in (-1.5, xs[2], 0.5 * (xs[4] + xs[5]), 1.7):
        y_ref, s_ref, ramps = fe.decompose(t, x_ref)
        assert np.allclose(y_ref + s_ref * (x - x_ref) + fe.ramp_sum(ramps, x), _interp(t, x), atol=1e-12)


# --- the linear car as a table ------------------------------------------------------------
def _as_tables(text: str, lin: vehicle.Vehicle, preloads: dict[str, float]) -> str:
    """The linear car's springs and dampers written as force tables (many points each), with
    knees that this run never reaches (100 mm of spring compression, 1.5 m/s): their ramps
    are in the model and must add nothing."""
    for axle in ("front", "rear"):
        ax = lin.axle(axle)
        installed = float(np.linalg.norm(np.subtract(*(ax.hardpoints[p] for p in ax.template.spring_points))))
        k, c, p = ax.spring.rate_n_per_mm, ax.spring.damping_ns_per_m, preloads[axle]
        lengths = installed + np.linspace(-150.0, 150.0, 13)
        spring = [[float(x), float(p + k * (installed - x) + 2 * k * max(0.0, installed - 100.0 - x))]
                  for x in lengths]
        damper = [[float(v), float(c * v + 0.5 * c * np.sign(v) * max(0.0, abs(v) - 1.5))]
                  for v in np.linspace(-2.0, 2.0, 9)]
        block = re.search(rf"\[axles\.{axle}\.spring\][^\[]*", text).group(0)
        text = text.replace(block, f"[axles.{axle}.spring]\nforce_table_n = {spring}\n\n"
                                   f"[axles.{axle}.damper]\nforce_table_n = {damper}\n\n")
    return text


def test_linear_tables_reproduce_the_linear_car(builtin, exported_text, default_run):
    eq = ride.equilibrium(builtin)
    pre = {a: 0.5 * (eq.preloads.spring_n[l] + eq.preloads.spring_n[r])
           for a, l, r in (("front", "fl", "fr"), ("rear", "rl", "rr"))}
    tab = vehicle.parse(_as_tables(exported_text, builtin, pre), "tables.toml")
    assert tab.axle("front").spring.table is not None and tab.axle("rear").damper is not None
    spec, _ = builder.build(tab, statics.first_estimate(tab))
    knees = [spec.actuators[i].name for i in range(len(spec.actuators)) if "_knee_" in spec.actuators[i].name]
    assert len(knees) == 4 * 3  # per corner: the spring's knee, the damper's two
    ours = ride.simulate(tab).rmsi_means()
    ref = default_run[2].rmsi_means()
    for p in ref:
        assert ours[p] == pytest.approx(ref[p], rel=1e-3), p


# --- rig tests: the force the compiled model applies across each element ------------------
def _line_force(model, data, corner: str, suspension: str) -> float:
    """Force along the spring/damper line (N, compression +) that the compiled model applies:
    the joint's or tendon's passive force plus the element actuators."""
    acts = [i for i in range(model.nu) if re.match(rf"(spring_knee|damper_knee|bump_stop|rebound_stop)_{corner}_",
                                                   model.actuator(i).name)]
    f_act = float(sum(data.actuator_force[i] for i in acts))
    if suspension == "mcpherson":
        dof = model.jnt_dofadr[model.joint(f"strut_{corner}").id]
        return -float(data.qfrc_passive[dof]) + f_act
    t = model.tendon(f"spring_{corner}").id
    car = [model.jnt_dofadr[model.joint(n).id] + k for n, k in
           [(f"carrier_{a}_{corner}", 0) for a in "xyz"] + [(f"carrier_rot_{corner}", k) for k in range(3)]]
    dense = np.zeros((model.ntendon, model.nv))
    mujoco.mju_sparse2dense(dense, data.ten_J, model.ten_J_rownnz, model.ten_J_rowadr, model.ten_J_colind)
    jac = dense[t, car]
    return float(jac @ data.qfrc_passive[car] / (jac @ jac)) + f_act


def _set_line(model, data, corner, suspension, length_m, rate_m_per_s, design_len_m):
    data.qpos[:] = model.qpos0
    data.qvel[:] = 0.0
    if suspension == "mcpherson":  # the carrier slides along the strut: L = L_design - q
        dof = model.jnt_dofadr[model.joint(f"strut_{corner}").id]
        data.qpos[model.jnt_qposadr[model.joint(f"strut_{corner}").id]] = design_len_m - length_m
        data.qvel[dof] = -rate_m_per_s
    else:  # move the carrier along the spring line
        lo = model.site(f"spring_lower_{corner}").id
        up = model.site(f"spring_upper_{corner}").id
        mujoco.mj_forward(model, data)
        u = data.site_xpos[up] - data.site_xpos[lo]
        u /= np.linalg.norm(u)
        for k, a in enumerate("xyz"):
            j = model.joint(f"carrier_{a}_{corner}").id
            data.qpos[model.jnt_qposadr[j]] = -(length_m - design_len_m) * u[k]
            data.qvel[model.jnt_dofadr[j]] = -rate_m_per_s * u[k]
    mujoco.mj_forward(model, data)


@pytest.mark.parametrize("axle,corner", [("front", "fr"), ("rear", "rl")])
def test_rig_spring_stops_and_damper_follow_their_tables(example, axle, corner):
    from dataclasses import replace

    # bushings out: an elastic tie rod or link would add its own force on the same DOFs
    v = example.with_axle(replace(example.axle("front"), bushings={})).with_axle(
        replace(example.axle("rear"), bushings={}))
    ax = v.axle(axle)
    spec, _ = builder.build(v, statics.first_estimate(v))
    model = spec.compile()
    data = mujoco.MjData(model)
    susp = ax.template.name
    design = float(np.linalg.norm(np.subtract(*(ax.hardpoints[p] for p in ax.template.spring_points))))
    contact = fe.stop_lengths_mm(ax)
    # 20 lengths from past the rebound stop's deepest point to past the bump stop's
    lo = contact["rebound_stop"] + ax.rebound_stop.table.x[-1]
    hi = contact["bump_stop"] - ax.bump_stop.table.x[-1]
    lengths = np.concatenate([np.linspace(hi - 5.0, contact["bump_stop"] - 0.5, 8),
                              np.linspace(contact["bump_stop"] + 5.0, contact["rebound_stop"] - 5.0, 4),
                              np.linspace(contact["rebound_stop"] + 0.5, lo + 5.0, 8)])
    want = (_interp(ax.spring.table, lengths)
            + np.where(lengths < contact["bump_stop"], _interp(ax.bump_stop.table, contact["bump_stop"] - lengths), 0)
            - np.where(lengths > contact["rebound_stop"],
                       _interp(ax.rebound_stop.table, lengths - contact["rebound_stop"]), 0))
    got = []
    for L in lengths:
        _set_line(model, data, corner, susp, L * 1e-3, 0.0, design * 1e-3)
        got.append(_line_force(model, data, corner, susp))
    got = np.array(got)
    assert np.all(np.abs(got - want) <= 0.01 * np.abs(want) + 1e-6), np.c_[lengths, want, got]
    # damper: 20 velocities, bump and rebound, at the design length
    vel = np.linspace(-1.8, 1.8, 20)
    _set_line(model, data, corner, susp, design * 1e-3, 0.0, design * 1e-3)
    f0 = _line_force(model, data, corner, susp)
    got = []
    for v in vel:
        _set_line(model, data, corner, susp, design * 1e-3, v, design * 1e-3)
        got.append(f0 - _line_force(model, data, corner, susp))  # the damper's own force, rebound +
    want = _interp(ax.damper, vel)
    assert np.all(np.abs(np.array(got) - want) <= 0.01 * np.abs(want) + 1e-6), np.c_[vel, want, got]


# --- bushings -----------------------------------------------------------------------------
def _settle_rig(model, data, seconds=2.0):
    for _ in range(int(seconds / model.opt.timestep)):
        mujoco.mj_step(model, data)


def test_bushing_rig_static_deflection_is_k_inverse_f():
    """A 5 kg arm on the lower-arm bushing (3 slides, the free bush-axis hinge, the conical
    hinge) under a known force and moment: deflection = K^-1 F, rotation = M / k_rot."""
    b = fe.Bushing((1500.0, 4000.0, 2000.0), (800.0, 2000.0, 1500.0), 3000.0, 10.0)
    h = np.array([1.0, 0.2, 0.0])
    h /= np.linalg.norm(h)
    arm = np.array([-0.2, 1.0, 0.1])
    arm -= h * (arm @ h)
    s = mujoco.MjSpec()
    s.option.gravity = [0, 0, 0]
    s.option.timestep = 0.0005
    body = s.worldbody.add_body(name="arm", pos=[0, 0, 0])
    elements.bushing_slides(body, "arm", "x", b)
    body.add_joint(name="hinge", type=mujoco.mjtJoint.mjJNT_HINGE, axis=h, damping=[5.0, 0, 0])
    elements.bushing_cone(body, "arm", "x", b, h, arm)
    body.explicitinertial = True
    body.mass, body.inertia = 5.0, [0.05, 0.05, 0.05]
    model = s.compile()
    data = mujoco.MjData(model)
    force = np.array([600.0, -900.0, 1200.0])
    cone = np.cross(h, arm) / np.linalg.norm(np.cross(h, arm))
    moment = 80.0 * cone
    data.xfrc_applied[model.body("arm").id] = np.concatenate([force, moment])
    _settle_rig(model, data)
    q = {model.joint(i).name: data.qpos[model.jnt_qposadr[i]] for i in range(model.njnt)}
    k = np.array(b.translational_n_per_mm) * 1e3
    assert np.allclose([q[f"arm_bush_{a}_x"] for a in "xyz"], force / k, rtol=1e-2)
    assert q["arm_bush_cone_x"] == pytest.approx(80.0 / (b.rotational_nm_per_deg * 180 / math.pi), rel=1e-2)


def test_elastic_link_deflects_u_kinv_u_f_along_the_link():
    b = fe.Bushing((1000.0, 3000.0, 6000.0), (500.0, 500.0, 500.0))
    u = np.array([0.3, 0.9, -0.3])
    u /= np.linalg.norm(u)
    s = mujoco.MjSpec()
    s.option.gravity = [0, 0, 0]
    s.option.timestep = 0.0005
    s.worldbody.add_site(name="inner", pos=[0, 0, 0])
    body = s.worldbody.add_body(name="end", pos=0.3 * u)
    for k, ax in enumerate(np.eye(3)):
        body.add_joint(name=f"s{k}", type=mujoco.mjtJoint.mjJNT_SLIDE, axis=ax, damping=[50.0, 0, 0])
    body.explicitinertial = True
    body.mass, body.inertia = 2.0, [0.01] * 3
    body.add_site(name="outer")
    t = s.add_tendon(name="link")
    t.wrap_site("inner")
    t.wrap_site("outer")
    elements.elastic_link(t, b, np.zeros(3), 0.3 * u)
    model = s.compile()
    data = mujoco.MjData(model)
    data.xfrc_applied[model.body("end").id, :3] = 2000.0 * u  # pull along the link
    _settle_rig(model, data)
    stretch = data.ten_length[0] - 0.3
    assert stretch == pytest.approx(2000.0 * float(np.sum(u * u / (np.array(b.translational_n_per_mm) * 1e3))),
                                    rel=1e-2)


def test_compliance_steer_comes_from_the_bushings(rigid_builtin, example):
    rigid = compliance.compliance_steer(rigid_builtin, "fr")
    soft = compliance.compliance_steer(example, "fr")
    assert abs(rigid["toe_per_kn_brake_deg"]) < 0.01 and rigid["x_per_kn_mm"] < 0.5
    assert abs(soft["toe_per_kn_brake_deg"]) > 10 * abs(rigid["toe_per_kn_brake_deg"])
    # the fore-aft give of the contact: at least the lower arm bushing's own x compliance
    # (1 / 1500 N/mm = 0.67 mm/kN) and the strut top mount's share
    assert soft["x_per_kn_mm"] > 1000.0 / example.axle("front").bushings["lower_arm"].translational_n_per_mm[0]


def test_softer_bushings_transmit_less_above_20_hz(example):
    t = {f: compliance.transmissibility(ride.simulate(compliance.scaled_bushings(example, f),
                                                      ride.RunSpec(duration_s=1.5)))
         for f in (0.25, 1.0, None)}
    assert t[0.25] < t[1.0] < t[None]


def test_a_very_stiff_bushing_runs_and_says_what_it_added(example, own_caches):
    """A lower-arm bushing of 200 kN/mm (~100x the example's: once refused for the step) runs
    at the model's own step, its modes brought to the step's accurate frequency by armature on
    its DOFs, and the run says so (once: a note the CLI prints after the command)."""
    from ridesim import notes

    from dataclasses import replace

    ax = example.axle("front")
    stiff = replace(ax, bushings={"lower_arm": replace(ax.bushings["lower_arm"], translational_n_per_mm=(2e5,) * 3)})
    res = ride.simulate(example.with_axle(stiff), ride.RunSpec(duration_s=1.0))
    assert all(np.isfinite(v) and v > 0 for v in res.rmsi_means().values())
    said = notes.take()
    assert len(said) == 1 and "lower_arm_bush_x_fl" in said[0], said


# --- the pothole --------------------------------------------------------------------------
def test_pothole_reaches_the_bump_stop_bounded(example):
    res = ride.simulate(example, ride.RunSpec(road="pothole:depth_mm=60,length_mm=1000", duration_s=2.0))
    assert res.max_link_violation_m < 0.05e-3
    for c, axle_name, _ in builder.CORNERS:
        ax = example.axle(axle_name)
        s = res.stroke_mm[c]
        assert np.all(np.isfinite(s))
        assert s.max() > ax.bump_stop.clearance_mm, c  # the bump stop was reached
        # bound: the stroke at which the stop is fully deflected (its table's last point)
        travel = np.linspace(0.0, 80.0, 161)
        length = ax.corner().curves(travel)["spring_length"]
        full = fe.stop_lengths_mm(ax)["bump_stop"] - ax.bump_stop.table.x[-1]
        bound = float(np.interp(-full, -length, travel))
        assert s.max() < bound, (c, s.max(), bound)


# --- kinematics: static wheel rate including stops ----------------------------------------
def test_wheel_rate_includes_the_stops(cli, example):
    r = cli("kinematics", "--axle", "front", "--travel", "0:60:8", "--json", "--vehicle", EXAMPLE)
    assert r.returncode == 0, r.stderr
    import json

    rows = json.loads(r.stdout)["curves"]
    ax = example.axle("front")
    contact = fe.stop_lengths_mm(ax)["bump_stop"]
    for row in rows:
        L, mr = row["spring_length_mm"], row["motion_ratio"]
        spring = -float(np.diff(_interp(ax.spring.table, [L - 0.01, L + 0.01]))[0] / 0.02)
        pen = contact - L
        stop = float(np.diff(_interp(ax.bump_stop.table, [pen - 0.01, pen + 0.01]))[0] / 0.02) if pen > 0.01 else 0.0
        assert row["wheel_rate_n_per_mm"] == pytest.approx((spring + stop) * mr**2, rel=1e-6), row["travel_mm"]
    assert rows[-1]["wheel_rate_n_per_mm"] > 5 * rows[0]["wheel_rate_n_per_mm"]  # at 60 mm the stop works


# --- bad input ----------------------------------------------------------------------------
BAD = [
    ("non-monotonic spring", "[330.0, 8740.0], [380.0, 6490.0], [420.0, 5050.0]",
     "[330.0, 8740.0], [380.0, 6490.0], [420.0, 7050.0]", r"axles\.front\.spring\.force_table_n: .*decreasing"),
    ("damper not through zero", "[0.0, 0.0],\n                 [0.1, 450.0]",
     "[0.0, 50.0],\n                 [0.1, 450.0]", r"axles\.front\.damper\.force_table_n: .*zero force at zero"),
    ("negative bushing stiffness", "translational_n_per_mm = [1500.0, 4000.0, 2000.0]",
     "translational_n_per_mm = [1500.0, -4000.0, 2000.0]",
     r"axles\.front\.bushings\.lower_arm\.translational_n_per_mm: .*stiffness > 0"),
    ("clearance beyond travel", "clearance_mm = 30.0", "clearance_mm = 95.0",
     r"axles\.front\.bump_stop\.clearance_mm: found 95\.0, .*travel"),
]


@pytest.mark.parametrize("name,old,new,pattern", BAD, ids=[b[0] for b in BAD])
def test_bad_curves_are_one_line_errors(cli, tmp_path, name, old, new, pattern):
    text = EXAMPLE.read_text()
    assert old in text
    path = tmp_path / "bad.toml"
    path.write_text(text.replace(old, new, 1))
    r = cli("vehicle", "check", path)
    assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1, r.stderr
    assert str(path) in r.stderr and re.search(pattern, r.stderr), r.stderr


def test_example_round_trips_through_export(example, tmp_path):
    again = vehicle.parse(example.to_toml(), "again")
    assert again.axles == example.axles
