"""[H] Double wishbone (SLA) template and anti-roll bars, against independent truths.

- exact geometry: a parallelogram (equal, parallel arms and tie rod) keeps camber and toe
  constant; arms whose front-view instant centre is known give the construction's
  roll-centre height;
- an independent solver written here (Euler angles, scipy least_squares, circle/sphere
  equations, own SDF formulas) against the template's curves over +-80 mm, front and rear;
- analytic Jacobians (joints, hardpoints, arm-point velocity, the bar's lever) against
  central differences; IFT design matrix against finite differences;
- MuJoCo: quasi-static toe/camber with the body held against the kinematics; closure in
  the cleat run; whole-car roll stiffness from a quasi-static roll test against spring +
  bar from the kinematics; the roll mode's frequency with and without the bars;
- every command on the SLA example, and bad input.
"""
from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import mujoco
import numpy as np
import pytest
from scipy.optimize import brentq, least_squares
from scipy.spatial.transform import Rotation

from ridesim.vehicle import roll, reader as vehicle
from ridesim.kinematics.linkage import Linkage, Poses, rotation_from_vector
from ridesim.model import builder, statics
from ridesim.kinematics.sdf import Corner, spin_axis_from_alignment
from ridesim.templates import TEMPLATES

REPO = Path(__file__).resolve().parents[1]
EXAMPLE = REPO / "docs" / "examples" / "sla_sedan.toml"
TPL = TEMPLATES["double_wishbone"]
SIDE = {"fl": -1.0, "fr": 1.0, "rl": -1.0, "rr": 1.0}
AXLE = {"fl": "front", "fr": "front", "rl": "rear", "rr": "rear"}
TRAVEL = np.linspace(-80.0, 80.0, 41)


@pytest.fixture(scope="module")
def sla() -> vehicle.Vehicle:
    return vehicle.load(EXAMPLE)


def _corner(hp: dict, radius: float = 300.0) -> Corner:
    return Corner(Linkage(TPL, {k: np.array(v, float) for k, v in hp.items()}), "front",
                  spin_axis_from_alignment(0.0, 0.0), radius)


# --- 1. exact geometric cases ------------------------------------------------------------
def test_parallelogram_keeps_camber_and_toe_exactly():
    """Equal, parallel upper and lower arms and tie rod (bush axes along X): the knuckle
    translates on a circle without turning."""
    hp = {
        "lower_arm_front": (-150, 300, 100), "lower_arm_rear": (150, 300, 100), "lower_ball_joint": (0, 700, 100),
        "upper_arm_front": (-120, 300, 450), "upper_arm_rear": (130, 300, 450), "upper_ball_joint": (0, 700, 450),
        "tie_rod_inner": (120, 300, 250), "tie_rod_outer": (120, 700, 250),
        "wheel_centre": (0, 780, 275), "spring_lower": (0, 600, 100), "spring_upper": (0, 550, 600),
    }
    c = _corner(hp).curves(TRAVEL)
    assert np.abs(c["camber"]).max() < 1e-9
    assert np.abs(c["toe"]).max() < 1e-9
    # the knuckle really moves: on the 400 mm arms' circle the track shrinks at the ends
    assert c["track_change"].min() < -15.0
    # a spring point on the lower arm: length and motion ratio of a point on a 300 mm radius of a 400 mm arm
    phi = np.arcsin(TRAVEL / 400.0)
    lower = np.stack([np.zeros_like(phi), 300 + 300 * np.cos(phi), 100 + 300 * np.sin(phi)], axis=1)
    length = np.linalg.norm(np.array([0, 550, 600]) - lower, axis=1)
    assert np.abs(c["spring_length"] - length).max() < 1e-9


def test_roll_centre_height_equals_the_instant_centre_construction():
    """Bush axes along X (a front-view four-bar), arms converging inboard, the tie rod aimed
    at the instant centre (no steer at design): roll centre = where the line from the
    contact centre through the instant centre crosses the centreline."""
    lbj, ubj = np.array([0.0, 720.0, 130.0]), np.array([20.0, 660.0, 480.0])
    li, ui = np.array([360.0, 140.0]), np.array([420.0, 455.0])  # (y, z) of the bush axes

    def line(p, q):  # z = a + b y through two (y, z) points
        b = (q[1] - p[1]) / (q[0] - p[0])
        return p[1] - b * p[0], b

    a1, b1 = line(li, lbj[1:])
    a2, b2 = line(ui, ubj[1:])
    y_ic = (a2 - a1) / (b1 - b2)
    ic = np.array([y_ic, a1 + b1 * y_ic])
    wc, radius = np.array([0.0, 770.0, 300.0]), 315.0
    contact = np.array([wc[1], wc[2] - radius])
    rc_z = contact[1] + (ic[1] - contact[1]) * (0.0 - contact[0]) / (ic[0] - contact[0])
    tro = np.array([130.0, 700.0, 320.0])
    d = (ic - tro[1:]) / np.linalg.norm(ic - tro[1:])
    tri = tro + np.array([0.0, *(330.0 * d)])
    hp = {
        "lower_arm_front": (-150, li[0], li[1]), "lower_arm_rear": (200, li[0], li[1]), "lower_ball_joint": lbj,
        "upper_arm_front": (-100, ui[0], ui[1]), "upper_arm_rear": (150, ui[0], ui[1]), "upper_ball_joint": ubj,
        "tie_rod_inner": tri, "tie_rod_outer": tro, "wheel_centre": wc,
        "spring_lower": (0, 600, 140), "spring_upper": (0, 560, 600),
    }
    c = _corner(hp, radius).curves(np.zeros(1))
    expected = rc_z - contact[1]
    assert 20.0 < expected < 200.0 and y_ic < -1000.0  # a real SLA-like case, not a degenerate one
    assert abs(c["roll_centre_height"][0] - expected) < 1e-6, (c["roll_centre_height"][0], expected)


# --- 2. independent solver ---------------------------------------------------------------
def _independent(axle, travel):
    """Euler angles (xyz, intrinsic) + wheel-centre x, y at the given stroke; constraints as
    circle (plane + sphere about a bush point) and sphere (tie rod) equations."""
    hp = {k: np.array(v, float) for k, v in axle.hardpoints.items()}
    wc0 = hp["wheel_centre"]
    loc = {n: hp[n] - wc0 for n in ("lower_ball_joint", "upper_ball_joint", "tie_rod_outer")}

    def world(x, z, name):
        return np.array([x[0], x[1], z]) + Rotation.from_euler("xyz", x[2:]).apply(loc[name])

    def eqs(x, z):
        out = []
        for arm in ("lower", "upper"):
            ball = world(x, z, f"{arm}_ball_joint")
            a, b = hp[f"{arm}_arm_front"], hp[f"{arm}_arm_rear"]
            h = (b - a) / np.linalg.norm(b - a)
            b0 = hp[f"{arm}_ball_joint"]
            out.append((ball - a) @ h - (b0 - a) @ h)
            out.append(np.linalg.norm(ball - a) - np.linalg.norm(b0 - a))
        out.append(np.linalg.norm(world(x, z, "tie_rod_outer") - hp["tie_rod_inner"])
                   - np.linalg.norm(hp["tie_rod_outer"] - hp["tie_rod_inner"]))
        return np.array(out)

    radius = wc0[2] - hp["tyre_contact"][2]
    rows = {k: [] for k in ("toe", "camber", "wheelbase_change", "kingpin_offset", "caster")}
    x = np.array([wc0[0], wc0[1], 0.0, 0.0, 0.0])
    order = np.argsort(np.abs(travel))
    sol = {}
    for i in order:  # outward from the design, each from the nearest solved one
        z = wc0[2] + travel[i]
        done = [j for j in sol if travel[j] * travel[i] >= 0]
        x0 = sol[min(done, key=lambda j: abs(travel[j] - travel[i]))] if done else x
        r = least_squares(eqs, x0, args=(z,), xtol=1e-15, ftol=1e-15, gtol=1e-15, method="lm")
        assert np.abs(r.fun).max() < 1e-9
        sol[i] = r.x
    for i in range(len(travel)):
        x, z = sol[i], wc0[2] + travel[i]
        rot = Rotation.from_euler("xyz", x[2:])
        a = rot.apply([0.0, 1.0, 0.0])
        rows["toe"].append(np.degrees(np.arctan(-a[0] / a[1])))
        rows["camber"].append(np.degrees(np.arcsin(-a[2])))
        rows["wheelbase_change"].append(-(x[0] - wc0[0]) if axle.position == "front" else x[0] - wc0[0])
        # contact: lowest point of the wheel circle, by the circle's own parametrisation
        u = rot.apply([1.0, 0.0, 0.0])
        w = rot.apply([0.0, 0.0, 1.0])
        t = np.arctan2(-w[2], -u[2])
        centre = np.array([x[0], x[1], z])
        contact = centre + radius * (np.cos(t) * u + np.sin(t) * w)
        lo, up = world(x, z, "lower_ball_joint"), world(x, z, "upper_ball_joint")
        k = up - lo
        ground = lo + k * (contact[2] - lo[2]) / k[2]
        rows["kingpin_offset"].append(contact[1] - ground[1])
        rows["caster"].append(np.degrees(np.arctan(k[0] / k[2])))
    return {k: np.array(v) for k, v in rows.items()}


@pytest.mark.parametrize("pos", ["front", "rear"])
def test_curves_agree_with_an_independent_solver(sla, pos):
    axle = sla.axle(pos)
    mine = axle.corner().curves(TRAVEL)
    ref = _independent(axle, TRAVEL)
    for k, v in ref.items():
        err = np.abs(mine[k] - v).max()
        assert err < 1e-6, (pos, k, err)
    assert np.ptp(ref["camber"]) > 2.0 and np.ptp(ref["toe"]) > 0.02  # the curves do move


# --- 3. Jacobians against central differences -------------------------------------------
def _poses(lk: Linkage, travel=(-60.0, -10.0, 30.0, 70.0)) -> Poses:
    return lk.solve(np.array(travel))


def _rel(a, b) -> float:
    return float(np.abs(a - b).max() / np.abs(b).max())


@pytest.mark.parametrize("pos", ["front", "rear"])
def test_jacobians_against_central_differences(sla, pos):
    lk = sla.axle(pos).corner().linkage
    poses = _poses(lk)
    _, jac = lk.residuals(poses)
    h = 1e-5
    fd = np.zeros_like(jac)
    for k in range(6):
        dq = np.zeros(6)
        dq[k] = h
        out = []
        for sgn in (1.0, -1.0):
            rot = rotation_from_vector(np.tile(sgn * dq[3:], (4, 1)))
            pp = Poses(poses.travel, poses.p + sgn * dq[:3], np.matmul(rot, poses.R))
            out.append(lk.residuals(pp, with_jacobian=False)[0])
        fd[:, :, k] = (out[0] - out[1]) / (2 * h)
    assert _rel(jac, fd) < 1e-6
    # hardpoint (design) Jacobian: move each DP, keep the pose
    names = TPL.dp_points("paper")
    m = 3 * len(names)
    tangents = {n: np.eye(m)[:, 3 * i: 3 * i + 3] for i, n in enumerate(names)}
    ana = lk.hardpoint_jacobian(poses, tangents)
    fdh = np.zeros_like(ana)
    for j in range(m):
        out = []
        for sgn in (1.0, -1.0):
            hp = dict(lk.hardpoints)
            name = names[j // 3]
            hp[name] = hp[name] + sgn * h * np.eye(3)[j % 3]
            out.append(Linkage(TPL, hp).residuals(poses, with_jacobian=False)[0])
        fdh[:, :, j] = (out[0] - out[1]) / (2 * h)
    assert _rel(ana, fdh) < 1e-6


@pytest.mark.parametrize("pos", ["front", "rear"])
def test_motion_ratio_and_bar_lever_against_central_differences(sla, pos):
    axle = sla.axle(pos)
    corner = axle.corner()
    h = 1e-3
    c = corner.curves(np.array([-h, 0.0, h]))
    fd_mr = -(c["spring_length"][2] - c["spring_length"][0]) / (2 * h)
    assert abs(c["motion_ratio"][1] - fd_mr) / fd_mr < 1e-6
    # the bar's lever angle from its drop-link closure, solved here as a scalar root
    bar = axle.anti_roll_bar
    lk = corner.linkage
    e0, p = np.array(bar.link_upper_mm), np.array(bar.pivot_mm)
    length = np.linalg.norm(e0 - np.array(bar.link_lower_mm))

    def lever_angle(s):
        a = lk.carried(bar.attach, bar.link_lower_mm, lk.solve(np.array([s])))[0]
        return brentq(lambda phi: np.linalg.norm(p + Rotation.from_rotvec([0, phi, 0]).apply(e0 - p) - a) - length,
                      -0.3, 0.3, xtol=1e-15)

    fd = (lever_angle(h) - lever_angle(-h)) / (2 * h)
    assert abs(roll.lever_rate(axle) - fd) / abs(fd) < 1e-6
    assert lever_angle(0.0) == pytest.approx(0.0, abs=1e-12)


def test_ift_design_matrix_matches_finite_differences(sla, cli):
    from ridesim.design import sdf_study as design

    for pos in ("front", "rear"):
        axle = sla.axle(pos)
        dps = design.axle_dps(axle)
        ift = design.ift_design_matrix(axle, dps).matrix
        fd = design.fd_design_matrix(axle, dps=dps).matrix
        assert ift.shape == (len(axle.frs), 24)
        assert np.abs(ift - fd).max() / np.abs(ift).max() < 1e-4


# --- 4. MuJoCo ---------------------------------------------------------------------------
def _held_body(veh, preloads=None, gravity=True):
    """The car with the body held (no free joint, no flex joints); tyres lifted off. Without the
    powertrain: its mounts end on the flex joints removed here (and a held body carries it)."""
    veh = replace(veh, powertrain=None)
    spec, b = builder.build(veh, preloads if preloads is not None else statics.first_estimate(veh))
    spec.delete(spec.joint("chassis_free"))
    for t in [t for t in spec.tendons if t.name.startswith("body_mode_")]:
        spec.delete(t)
    for lump in b.body.lumps:
        spec.delete(spec.joint(f"flex_{lump.name}"))
    if not gravity:
        spec.option.gravity = [0.0, 0.0, 0.0]
    model = spec.compile()
    data = mujoco.MjData(model)
    for c in SIDE:
        data.ctrl[model.actuator(f"tyre_{c}").id] = -1.0  # road 1 m down: no tyre force
    mujoco.mj_forward(model, data)
    return model, data


def _strokes(model, data, veh):
    ch = model.body("chassis").id
    rot, origin = data.xmat[ch].reshape(3, 3), data.xpos[ch]
    out = {}
    for c in SIDE:
        wc = rot.T @ (data.site(f"wheel_centre_{c}").xpos - origin)
        out[c] = wc[2] * 1e3 - veh.axle(AXLE[c]).hardpoints["wheel_centre"][2]
    return out


def test_quasi_static_toe_camber_match_the_kinematics(sla):
    """Vertical forces at the wheel centres (no gravity, unloaded springs) ramp each wheel
    slowly from rebound to bump; toe and camber against the kinematics at the measured stroke."""
    model, data = _held_body(sla, builder.Preloads(), gravity=False)
    rate = {a: roll.roll_rates(sla.axle(a)).spring_n_per_mm for a in ("front", "rear")}
    wheels = {c: model.body(f"wheel_{c}").id for c in SIDE}
    spins = {c: model.joint(f"wheel_spin_{c}").id for c in SIDE}
    ch = model.body("chassis").id
    rot = data.xmat[ch].reshape(3, 3).copy()
    dt = model.opt.timestep
    t_down, t_ramp = 0.6, 2.4
    rec = {c: [] for c in SIDE}
    for i in range(int(round((t_down + t_ramp) / dt))):
        t = i * dt
        u = -0.5 * (1 - np.cos(np.pi * t / t_down)) if t < t_down else -1.0 + 2.0 * (t - t_down) / t_ramp
        for c in SIDE:
            data.xfrc_applied[wheels[c], 2] = u * 78.0 * rate[AXLE[c]]
        mujoco.mj_step(model, data)
        if t >= t_down and i % 10 == 0:
            s = _strokes(model, data, sla)
            for c in SIDE:
                a = rot.T @ data.xaxis[spins[c]]
                a[1] *= SIDE[c]
                rec[c].append((s[c], np.degrees(np.arctan2(-a[0], a[1])), np.degrees(np.arcsin(-a[2]))))
    for c in SIDE:
        r = np.array(rec[c])
        sel = np.abs(r[:, 0]) <= 70.0
        assert r[:, 0].min() < -70.0 and r[:, 0].max() > 70.0, c
        ref = sla.axle(AXLE[c]).corner().curves(r[sel, 0])
        toe_err = np.abs(r[sel, 1] - ref["toe"]).max()
        camber_err = np.abs(r[sel, 2] - ref["camber"]).max()
        assert toe_err < 0.01 and camber_err < 0.01, (c, toe_err, camber_err)
        assert np.ptp(ref["camber"]) > 2.0


def test_link_closure_in_the_cleat_run(sla):
    from ridesim.ride import run as ride

    prep = ride.prepare(sla, ride.RunSpec(duration_s=1.2))
    sd = ride.execute(prep)
    res = ride.postprocess(prep, sd, sla)
    # the SLA's links and ball joints, and the bars' drop links, are all in the check
    names = set(prep.link_refs)
    assert {f"length_tie_rod_{c}" for c in SIDE} | {f"length_arb_link_{c}" for c in SIDE} <= names
    assert sum(model_eq == mujoco.mjtEq.mjEQ_CONNECT for model_eq in prep.model.eq_type) == 4
    assert res.max_link_violation_m < 5e-5, res.max_link_violation_m * 1e3
    assert np.ptp(res.tyre_load_n["fr"]) > 1000.0  # the run did load the linkage


def _without_bars(v):
    for a in ("front", "rear"):
        v = v.with_axle(replace(v.axle(a), anti_roll_bar=None))
    return v


def _measured_roll_stiffness(veh, force_n: float = 150.0) -> float:
    """Whole-car roll stiffness (N m/deg) from a quasi-static roll test in MuJoCo: body held,
    no gravity, unloaded springs, +F up at the right wheel centres, -F at the left."""
    model, data = _held_body(veh, builder.Preloads(), gravity=False)
    for c, sign in SIDE.items():
        data.xfrc_applied[model.body(f"wheel_{c}").id, 2] = sign * force_n
    for _ in range(int(round(2.0 / model.opt.timestep))):
        mujoco.mj_step(model, data)
    assert np.abs(data.qvel).max() < 1e-6  # at rest
    s = _strokes(model, data, veh)
    total = 0.0
    for a, (left, right) in (("front", ("fl", "fr")), ("rear", ("rl", "rr"))):
        k = 2.0 * force_n / (s[right] - s[left])  # N/mm per wheel in roll
        track_m = 2e-3 * veh.axle(a).hardpoints["wheel_centre"][1]
        total += k * 1e3 * track_m**2 / 2.0 * np.pi / 180.0
    return total


def test_roll_stiffness_from_mujoco_equals_springs_plus_bars(sla):
    predicted = sum(roll.roll_rates(sla.axle(a)).total_nm_per_deg for a in ("front", "rear"))
    springs = sum(roll.roll_rates(sla.axle(a)).spring_nm_per_deg for a in ("front", "rear"))
    measured = _measured_roll_stiffness(sla)
    assert abs(measured / predicted - 1.0) < 0.02, (measured, predicted)
    assert predicted > 1.5 * springs  # the bars matter, so the test can fail
    bare = _without_bars(sla)
    measured_bare = _measured_roll_stiffness(bare)
    assert abs(measured_bare / springs - 1.0) < 0.02, (measured_bare, springs)


def _roll_mode_hz(veh) -> float:
    """Roll-mode frequency of the free car on its tyres (undamped linearisation at the
    settled state): the mode whose chassis motion is most roll."""
    eq = statics.flat_road(veh)
    spec, _ = builder.build(veh, eq.preloads)
    model = spec.compile()
    model.dof_damping[:] = 0.0
    model.tendon_damping[:] = 0.0
    data = mujoco.MjData(model)
    data.qpos[:] = eq.qpos
    mujoco.mj_forward(model, data)
    nv = model.nv
    a = np.zeros((2 * nv, 2 * nv))
    mujoco.mjd_transitionFD(model, data, 1e-6, 1, a, None, None, None)
    lam, vec = np.linalg.eig(a)
    s = np.log(lam.astype(complex)) / model.opt.timestep
    hz = np.abs(s.imag) / (2 * np.pi)
    roll_dof = model.jnt_dofadr[model.joint("chassis_free").id] + 3  # angular velocity about body X
    chassis = slice(model.jnt_dofadr[model.joint("chassis_free").id], model.jnt_dofadr[model.joint("chassis_free").id] + 6)
    best, best_share = None, 0.0
    for i in np.flatnonzero((hz > 0.3) & (hz < 5.0)):
        q = vec[nv:, i]  # velocity part
        share = abs(q[roll_dof]) / (np.linalg.norm(q[chassis]) + 1e-30)
        if share > best_share:
            best, best_share = hz[i], share
    assert best_share > 0.9
    return float(best)


def _effective_roll_stiffness(v) -> float:
    """N m/rad: springs + bar with the tyres in series, less the overturning of the static
    load, m_s g h, h = CG height above the roll axis (the roll centres from the kinematics,
    interpolated to the CG): the wheels slide sideways under the rolling body (the tyres
    carry no lateral force), so the static load moves by (h) theta against the CG."""
    k, rc = 0.0, {}
    for a in ("front", "rear"):
        ax = v.axle(a)
        r = roll.roll_rates(ax)
        kt = ax.tyre.stiffness_n_per_mm
        k += r.nm_per_deg(r.wheel_n_per_mm * kt / (r.wheel_n_per_mm + kt)) * 180.0 / np.pi
        ground = ax.hardpoints["tyre_contact"]
        rc[a] = (ground[0], ground[2] + ax.corner().curves(np.zeros(1))["roll_centre_height"][0])
    cg = v.body.cg_mm
    rc_z = np.interp(cg[0], [rc["front"][0], rc["rear"][0]], [rc["front"][1], rc["rear"][1]])
    return k - v.body.mass_kg * 9.81 * (cg[2] - rc_z) * 1e-3


def test_roll_mode_frequency_rises_with_the_bars_as_predicted(sla):
    bare = _without_bars(sla)
    f_bar, f_bare = _roll_mode_hz(sla), _roll_mode_hz(bare)
    predicted = np.sqrt(_effective_roll_stiffness(sla) / _effective_roll_stiffness(bare))
    assert predicted > 1.3
    assert abs((f_bar / f_bare) / predicted - 1.0) < 0.015, (f_bar, f_bare, predicted)  # measured 0.7 %
    # and each frequency itself, for the body's roll inertia about its CG (the unsprung
    # masses' share and the body's torsion make up the rest: measured 1.0-1.8 %)
    for v, f in ((sla, f_bar), (bare, f_bare)):
        f_pred = np.sqrt(_effective_roll_stiffness(v) / v.body.inertia_kgm2[0]) / (2 * np.pi)
        assert abs(f / f_pred - 1.0) < 0.03, (f, f_pred)


# --- 5. commands and bad input -----------------------------------------------------------
def test_every_command_runs_on_the_sla_example(cli, tmp_path):
    v = str(EXAMPLE)
    r = cli("kinematics", "--vehicle", v, "--axle", "both", "--travel", "-80:80:9", "--json")
    assert r.returncode == 0, r.stderr
    import json

    doc = json.loads(r.stdout)
    front = doc["axles"][0]
    assert front["roll"]["bar_nm_per_deg"] > 0 and front["curves"][0]["caster_deg"] is not None
    import ridesim

    assert front["roll"] == pytest.approx(ridesim.roll_stiffness(vehicle.load(EXAMPLE), "front"), rel=1e-12)
    for args in (("simulate", "--duration", "1", "--json", "-o", tmp_path / "run.npz"),
                 ("design-matrix", "--kind", "sdf", "--axle", "rear", "--json"),
                 ("design", "--axle", "front", "-o", tmp_path / "designed.toml"),
                 ("sweep", "--param", "axles.front.anti_roll_bar.rate_nm_per_deg=0,40", "--output",
                  "rmsi_mean.driver", "--executor", "serial", "--duration", "0.6", "-o", tmp_path / "sweep.csv")):
        r = cli(*args, "--vehicle", v, cwd=tmp_path)
        assert r.returncode == 0, (args, r.stderr)
    assert vehicle.load(tmp_path / "designed.toml").axle("front").template.name == "double_wishbone"
    assert "0 failed" in r.stdout + r.stderr and r.stdout.count(" ok ") == 2


def test_ride_design_matrix_and_report_run_on_the_sla_example(cli, tmp_path):
    """The report on its default executor (processes) with runs of 0.3 s (what is checked is that
    the whole study and its page run on a double-wishbone car, not the ride numbers; the quick
    report's own length is tested on the built-in car, tests/test_design_ride.py)."""
    v = str(EXAMPLE)
    r = cli("design-matrix", "--kind", "ride", "--axle", "front", "--dps", "9,21", "--duration", "0.6",
            "--json", "--vehicle", v, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    r = cli("report", "-o", tmp_path / "report", "--quick", "--duration", "0.3", "--vehicle", v, cwd=tmp_path,
            timeout=300)
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "report" / "index.html").stat().st_size > 1000


BAD = {
    "cannot assemble": (("upper_arm_front = [1620.0, 417.0, 465.0]", "upper_arm_front = [1620.0, 650.0, 470.0]"),
                        ("upper_arm_rear = [1840.0, 417.0, 465.0]", "upper_arm_rear = [1840.0, 650.0, 470.0]")),
    "coincident bush points": (("upper_arm_rear = [1840.0, 417.0, 465.0]", "upper_arm_rear = [1620.0, 417.0, 465.0]"),),
    "missing ball joint": (("upper_ball_joint = [1720.0, 667.0, 490.0]\n", ""),),
    "negative bar rate": (("rate_nm_per_deg = 25.0", "rate_nm_per_deg = -25.0"),),
    "bar on a body the template lacks": (('attach = "lower_arm"', 'attach = "strut"'),),
    "drop link along the lever": (("link_lower_mm = [1750.0, 630.0, 150.0]", "link_lower_mm = [1600.0, 630.0, 330.0]"),),
}
EXPECT = {
    "cannot assemble": "axles.front.hardpoints",
    "coincident bush points": "axles.front.hardpoints.upper_arm_rear",
    "missing ball joint": "axles.front.hardpoints.upper_ball_joint",
    "negative bar rate": "axles.front.anti_roll_bar.rate_nm_per_deg",
    "bar on a body the template lacks": "axles.front.anti_roll_bar.attach",
    "drop link along the lever": "axles.front.anti_roll_bar.link_lower_mm",
}


@pytest.mark.parametrize("kind", list(BAD))
def test_bad_sla_input_is_one_line_naming_file_and_key(kind, cli, tmp_path):
    text = EXAMPLE.read_text()
    for old, new in BAD[kind]:
        assert old in text
        text = text.replace(old, new, 1)
    path = tmp_path / "bad.toml"
    path.write_text(text)
    r = cli("generate", "--vehicle", path, "-o", tmp_path / "out", cwd=tmp_path)
    assert r.returncode == 2, r.stderr
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in r.stderr, r.stderr
    assert str(path) in lines[0] and EXPECT[kind] in lines[0], lines[0]
    assert not (tmp_path / "out").exists()


def test_bars_on_the_other_templates_too(rigid_builtin):
    """A bar on the built-in car (drop links to the McPherson lower arms and to the
    five-link carriers): roll stiffness from MuJoCo against springs + bars (rigid joints: the
    prediction has no bushings in it)."""
    text = rigid_builtin.to_toml() + """
[axles.front.anti_roll_bar]
rate_nm_per_deg = 20.0
attach = "lower_arm"
pivot_mm = [2010.0, 560.0, 300.0]
link_upper_mm = [1760.0, 615.0, 300.0]
link_lower_mm = [1760.0, 620.0, 140.0]

[axles.rear.anti_roll_bar]
rate_nm_per_deg = 10.0
attach = "carrier"
pivot_mm = [4600.0, 560.0, 330.0]
link_upper_mm = [4380.0, 690.0, 330.0]
link_lower_mm = [4380.0, 690.0, 170.0]
"""
    v = vehicle.parse(text, "<paper sedan with bars>")
    rates = {a: roll.roll_rates(v.axle(a)) for a in ("front", "rear")}
    assert all(r.bar_n_per_mm > 0.3 * r.spring_n_per_mm for r in rates.values())
    predicted = sum(r.total_nm_per_deg for r in rates.values())
    measured = _measured_roll_stiffness(v)
    assert abs(measured / predicted - 1.0) < 0.02, (measured, predicted)
    # the file round-trips with its bars
    assert vehicle.parse(v.to_toml(), "<export>") == v


def test_sla_example_round_trips_through_export(sla, cli, tmp_path):
    r = cli("vehicle", "export", tmp_path / "sla.toml", "--vehicle", str(EXAMPLE))
    assert r.returncode == 0, r.stderr
    assert vehicle.load(tmp_path / "sla.toml") == sla
    assert vehicle.parse(sla.to_toml(), "<export>") == sla


def test_sla_with_bars_on_an_fe_body(tmp_path):
    """The SLA corners and bars hang on an FE body's nodes as on the lumps: the cleat run
    closes every link within the issue's 0.05 mm."""
    import tomllib

    from ridesim.examples import fe_frame
    import tomli_w

    from ridesim.ride import run as ride

    frame = fe_frame.Frame()
    frame.write_npz(tmp_path / "body.npz", 22)
    doc = tomllib.loads(fe_frame.fe_vehicle_text(frame, "body.npz", max_hz=80.0))
    doc["axles"] = tomllib.loads(EXAMPLE.read_text())["axles"]
    doc["body"]["flex"]["node_tolerance_mm"] = 400.0  # the frame's nodes sit at the paper car's points
    (tmp_path / "v.toml").write_text(tomli_w.dumps(doc))
    v = vehicle.load(tmp_path / "v.toml")
    prep = ride.prepare(v, ride.RunSpec(duration_s=1.2))
    res = ride.postprocess(prep, ride.execute(prep), v)
    assert {f"length_arb_link_{c}" for c in SIDE} <= set(prep.link_refs)
    assert res.max_link_violation_m < 5e-5, res.max_link_violation_m * 1e3  # measured 0.007 mm


def test_sla_takes_the_force_elements(sla, tmp_path, cli):
    """Bushings at both arms' pivots and the toe link, a bump stop: the SLA car builds,
    stands and rides the cleat (closure of the rigid joints within 0.05 mm)."""
    from ridesim.ride import run as ride

    text = EXAMPLE.read_text() + """
[axles.front.bump_stop]
clearance_mm = 30.0
force_table_n = [[0.0, 0.0], [5.0, 200.0], [10.0, 600.0], [15.0, 1400.0], [20.0, 3000.0]]

[axles.front.bushings.lower_arm]
translational_n_per_mm = [1500.0, 4000.0, 2000.0]
translational_damping_ns_per_m = [500.0, 500.0, 500.0]
rotational_nm_per_deg = 20.0
rotational_damping_nms_per_deg = 0.5

[axles.front.bushings.upper_arm]
translational_n_per_mm = [1500.0, 3000.0, 1500.0]
translational_damping_ns_per_m = [500.0, 500.0, 500.0]

[axles.rear.bushings.tie_rod]
translational_n_per_mm = 3000.0
translational_damping_ns_per_m = 800.0
"""
    v = vehicle.parse(text, "<sla with force elements>")
    prep = ride.prepare(v, ride.RunSpec(duration_s=1.2))
    names = [prep.model.joint(i).name for i in range(prep.model.njnt)]
    assert "upper_arm_bush_x_fr" in names and "lower_arm_bush_cone_fl" in names
    res = ride.postprocess(prep, ride.execute(prep), v)
    assert res.max_link_violation_m < 5e-5, res.max_link_violation_m * 1e3
    assert np.ptp(res.tyre_load_n["fr"]) > 1000.0
