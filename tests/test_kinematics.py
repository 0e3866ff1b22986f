"""Kinematics of the built-in corners against independent truths.

* the design position: joint equations written here from the paper's Table 5/6 numbers, and
  the front SDFs computed by hand from the same numbers;
* an independent solver written from scratch in this file (carrier = wheel-centre position +
  Euler angles, joint equations from the geometry, scipy least squares at tight tolerance,
  continuation from the previous stroke) and SDFs from docs/conventions.md (frames, SDFs), written again;
* the analytic Jacobians of every composite joint against central finite differences;
* linkages whose exact motion is known (rotation about a fixed hinge axis);
* the assembly error at a stroke the linkage cannot reach;
* the performance index (Eq. 5) on hand-made cases.
"""
from __future__ import annotations

import math
import re
from dataclasses import replace

import numpy as np
import pytest
from scipy.optimize import least_squares
from scipy.spatial.transform import Rotation

from ridesim.kinematics import linkage as kinematics
from ridesim.kinematics.linkage import AssemblyError, Linkage, Poses, rotation_from_vector
from ridesim.design.performance import UndefinedIndexError, index_from_curves, performance_index, study_travel
from ridesim.kinematics.sdf import Corner
from ridesim.templates import Hardpoint, Joint, Template
from ridesim.vehicle.reader import Targets

# The paper's Tables 5 and 6 (as cleaned in paper_data.md), typed in again here.
FRONT = {
    "tie_rod_outer": (1855.0, 703.0, 265.0),
    "tie_rod_inner": (1915.0, 330.0, 264.0),
    "lower_ball_joint": (1716.0, 738.0, 135.0),
    "lower_arm_front": (1765.0, 375.0, 143.0),
    "lower_arm_rear": (2079.0, 358.0, 152.0),
    "strut_lower": (1728.0, 622.0, 325.0),
    "strut_top": (1756.0, 582.0, 787.0),
    "wheel_centre": (1724.0, 772.0, 256.0),
    "tyre_contact": (1724.0, 772.0, -67.4),
}
REAR = {
    "tie_rod_outer": (4505.0, 724.0, 143.0),
    "tie_rod_inner": (4505.0, 323.0, 162.0),
    "lower_lateral_outer": (4346.0, 679.0, 190.0),
    "lower_lateral_inner": (4316.0, 379.0, 198.0),
    "lower_trailing_outer": (4387.0, 710.0, 114.0),
    "lower_trailing_inner": (4155.0, 195.0, 186.0),
    "upper_lateral_outer": (4434.0, 765.0, 644.0),
    "upper_lateral_inner": (4624.0, 542.0, 635.0),
    "upper_trailing_outer": (4431.0, 765.0, 611.0),
    "upper_trailing_inner": (4350.0, 561.0, 620.0),
    "wheel_centre": (4421.0, 768.0, 210.0),
    "tyre_contact": (4424.0, 768.0, -85.4),
}
PAPER = {"front": FRONT, "rear": REAR}
REAR_LINKS = ("tie_rod", "lower_lateral", "lower_trailing", "upper_lateral", "upper_trailing")


def _v(t) -> np.ndarray:
    return np.array(t, dtype=float)


@pytest.fixture(scope="module")
def corners(builtin) -> dict[str, Corner]:
    return {pos: builtin.axle(pos).corner() for pos in ("front", "rear")}


def test_builtin_hardpoints_are_the_papers(builtin):
    for pos, table in PAPER.items():
        hp = builtin.axle(pos).hardpoints
        for name, x in table.items():
            assert hp[name] == pytest.approx(x, abs=0.0), (pos, name)
        assert builtin.axle(pos).static_toe_deg == 0.0 and builtin.axle(pos).static_camber_deg == 0.0


# ---------------------------------------------------------------------------------------
# An independent model of both corners, written from the geometry
# ---------------------------------------------------------------------------------------
def _world(h: dict, P: np.ndarray, R: np.ndarray, name: str) -> np.ndarray:
    """Carrier point in the world for wheel-centre position P and rotation R from design."""
    return P + R @ (_v(h[name]) - _v(h["wheel_centre"]))


def _joint_equations(pos: str, P: np.ndarray, R: np.ndarray) -> np.ndarray:
    """Every joint equation (mm) of the paper's linkages, straight from the geometry."""
    h = PAPER[pos]
    eq = []

    def ss(outer, inner):  # link of fixed length between a carrier ball and a body ball
        length = np.linalg.norm(_v(h[outer]) - _v(h[inner]))
        eq.append(np.linalg.norm(_world(h, P, R, outer) - _v(h[inner])) - length)

    if pos == "front":
        ss("tie_rod_outer", "tie_rod_inner")
        # lower arm: the ball stays on the plane perpendicular to the bush axis through its
        # design position, at its design distance from the axis
        a, b = _v(h["lower_arm_front"]), _v(h["lower_arm_rear"])
        axis = (b - a) / np.linalg.norm(b - a)
        c0 = _v(h["lower_ball_joint"]) - a
        radius0 = np.linalg.norm(c0 - (c0 @ axis) * axis)
        c = _world(h, P, R, "lower_ball_joint") - a
        eq.append(c @ axis - c0 @ axis)
        eq.append(np.linalg.norm(c - (c @ axis) * axis) - radius0)
        # strut: the top mount lies on the strut line of the carrier (3 rows, rank 2)
        u0 = _v(h["strut_top"]) - _v(h["strut_lower"])
        u = R @ (u0 / np.linalg.norm(u0))
        eq.extend(np.cross(u, _v(h["strut_top"]) - _world(h, P, R, "strut_lower")))
    else:
        for link in REAR_LINKS:
            ss(f"{link}_outer", f"{link}_inner")
    return np.array(eq)


def _rotation(euler: np.ndarray) -> np.ndarray:
    return Rotation.from_euler("xyz", euler).as_matrix()


def _independent_poses(pos: str, travel: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Wheel-centre positions (N, 3) and rotations (N, 3, 3) by least squares + continuation.

    Unknowns: X, Y of the wheel centre and three Euler angles; Z is fixed by the stroke.
    Each stroke starts from the solution of the previous one, outward from the design.
    """
    h = PAPER[pos]
    w0 = _v(h["wheel_centre"])
    P = np.zeros((len(travel), 3))
    R = np.zeros((len(travel), 3, 3))
    order = np.argsort(np.abs(travel))
    x_prev = {1: np.array([w0[0], w0[1], 0.0, 0.0, 0.0]), -1: np.array([w0[0], w0[1], 0.0, 0.0, 0.0])}
    for i in order:
        s = travel[i]
        side = 1 if s >= 0 else -1
        z = w0[2] + s

        def f(x):
            return _joint_equations(pos, np.array([x[0], x[1], z]), _rotation(x[2:]))

        sol = least_squares(f, x_prev[side], method="lm", xtol=1e-15, ftol=1e-15, gtol=1e-15,
                            x_scale=np.array([100.0, 100.0, 1.0, 1.0, 1.0]))
        assert np.max(np.abs(sol.fun)) < 1e-9, (pos, s, sol.fun)
        x_prev[side] = sol.x
        P[i] = (sol.x[0], sol.x[1], z)
        R[i] = _rotation(sol.x[2:])
    return P, R


def _independent_sdfs(pos: str, P: np.ndarray, R: np.ndarray) -> dict[str, np.ndarray]:
    """docs/conventions.md (frames, SDFs), written again for the right corner with spin axis +Y at design."""
    h = PAPER[pos]
    w0 = _v(h["wheel_centre"])
    radius = w0[2] - h["tyre_contact"][2]
    out = {k: [] for k in ("toe", "camber", "wheelbase_change", "kingpin_offset", "caster")}
    for Pi, Ri in zip(P, R):
        a = Ri @ np.array([0.0, 1.0, 0.0])
        out["toe"].append(math.degrees(math.atan2(-a[0], a[1])))
        out["camber"].append(math.degrees(math.asin(-a[2])))
        dx = Pi[0] - w0[0]
        out["wheelbase_change"].append(-dx if pos == "front" else dx)
        if pos == "front":
            # contact centre: lowest point of the wheel circle (plane normal a, centre Pi)
            t = np.cross(a, np.cross([0.0, 0.0, -1.0], a))  # downward direction in the wheel plane
            contact = Pi + radius * t / np.linalg.norm(t)
            lower = _world(h, Pi, Ri, "lower_ball_joint")
            upper = _v(h["strut_top"])
            k = upper - lower
            out["caster"].append(math.degrees(math.atan2(k[0], k[2])))
            ground = lower + k * (contact[2] - lower[2]) / k[2]
            out["kingpin_offset"].append(contact[1] - ground[1])
    return {k: np.array(v) for k, v in out.items() if v}


@pytest.fixture(scope="module")
def independent() -> dict[str, dict]:
    travel = np.linspace(-80.0, 80.0, 33)
    out = {}
    for pos in ("front", "rear"):
        P, R = _independent_poses(pos, travel)
        out[pos] = {"travel": travel, "P": P, "R": R, "sdf": _independent_sdfs(pos, P, R)}
    return out


# ---------------------------------------------------------------------------------------
# 1. The design position
# ---------------------------------------------------------------------------------------
@pytest.mark.parametrize("pos", ["front", "rear"])
def test_design_position_closes_every_joint(corners, pos):
    lk = corners[pos].linkage
    res, _ = lk.residuals(lk.design_poses(np.zeros(1)))
    assert res.shape == (1, 6)
    assert np.max(np.abs(res)) < 1e-9
    # ridesim's solve at zero stroke is the design pose, and the joint equations written
    # here from the paper's numbers close there too
    poses = lk.solve(np.zeros(1))
    assert np.allclose(poses.p[0], FRONT["wheel_centre"] if pos == "front" else REAR["wheel_centre"],
                       atol=1e-9, rtol=0)
    assert np.allclose(poses.R[0], np.eye(3), atol=1e-12, rtol=0)
    assert np.max(np.abs(_joint_equations(pos, poses.p[0], poses.R[0]))) < 1e-9


def test_front_design_sdfs_equal_the_hand_values(corners):
    # hand values from Table 5: steering axis = lower ball joint -> strut top mount
    lbj, top, wc, tc = (_v(FRONT[k]) for k in ("lower_ball_joint", "strut_top", "wheel_centre", "tyre_contact"))
    k = top - lbj
    caster = math.degrees(math.atan(k[0] / k[2]))
    kpi = math.degrees(math.atan(-k[1] / k[2]))
    y_ground = lbj[1] + k[1] * (tc[2] - lbj[2]) / k[2]  # axis at the contact height
    offset = wc[1] - y_ground  # contact centre straight below the wheel centre at design
    assert round(caster, 2) == 3.51
    assert round(kpi, 2) == 13.46
    assert offset == pytest.approx(-14.4, abs=0.05)

    c = corners["front"].curves(np.zeros(1))
    assert c["caster"][0] == pytest.approx(caster, abs=1e-9)
    assert c["kingpin_inclination"][0] == pytest.approx(kpi, abs=1e-9)
    assert c["kingpin_offset"][0] == pytest.approx(offset, abs=1e-9)
    assert abs(c["toe"][0]) < 1e-9
    assert abs(c["camber"][0]) < 1e-9
    assert abs(c["wheelbase_change"][0]) < 1e-9
    # mechanical trail at design: contact centre X minus where the axis meets the ground
    x_ground = lbj[0] + k[0] * (tc[2] - lbj[2]) / k[2]
    assert c["mechanical_trail"][0] == pytest.approx(wc[0] - x_ground, abs=1e-9)


def test_rear_design_sdfs(corners):
    c = corners["rear"].curves(np.zeros(1))
    assert abs(c["toe"][0]) < 1e-9 and abs(c["camber"][0]) < 1e-9 and abs(c["wheelbase_change"][0]) < 1e-9
    assert np.isnan(c["kingpin_offset"][0]) and np.isnan(c["caster"][0])


# ---------------------------------------------------------------------------------------
# 2. The independent solution over -80..+80 mm
# ---------------------------------------------------------------------------------------
@pytest.mark.parametrize("pos", ["front", "rear"])
def test_sweep_agrees_with_independent_solution(corners, independent, pos):
    ind = independent[pos]
    travel = ind["travel"]
    poses = corners[pos].solve(travel)
    got = corners[pos].curves(travel, extras=False)
    names = ("toe", "camber", "wheelbase_change") + (("kingpin_offset", "caster") if pos == "front" else ())
    for name in names:
        tol = 0.001 if name in ("toe", "camber", "caster") else 0.01  # deg / mm, the issue's bound
        err = np.max(np.abs(got[name] - ind["sdf"][name]))
        assert err < tol, (pos, name, err)
        assert err < 1e-6, (pos, name, err)  # both are tight solves: they agree far better
    assert np.max(np.abs(poses.p - ind["P"])) < 1e-6
    assert np.max(np.abs(poses.R - ind["R"])) < 1e-9
    # ridesim's poses close the joint equations written in this file
    worst = max(np.max(np.abs(_joint_equations(pos, p, R))) for p, R in zip(poses.p, poses.R))
    assert worst < 1e-9
    assert np.allclose(poses.p[:, 2] - poses.p[len(travel) // 2, 2], travel, atol=1e-9, rtol=0)


def test_issue_toe_figures(independent):
    i80 = -1
    assert independent["front"]["travel"][i80] == 80.0
    assert independent["front"]["sdf"]["toe"][i80] == pytest.approx(-0.54, abs=0.01)
    assert independent["rear"]["sdf"]["toe"][i80] == pytest.approx(1.96, abs=0.01)


def test_sweep_independent_of_grid(corners):
    """A stroke's pose does not depend on the other strokes asked for in the same call."""
    for c in corners.values():
        fine = c.solve(np.linspace(-80.0, 80.0, 161))
        one = c.solve(np.array([37.0, -80.0, 80.0]))
        ref = {s: (p, R) for s, p, R in zip(fine.travel, fine.p, fine.R)}
        for s, p, R in zip(one.travel[1:], one.p[1:], one.R[1:]):
            assert np.allclose(p, ref[s][0], atol=1e-9) and np.allclose(R, ref[s][1], atol=1e-12)


# ---------------------------------------------------------------------------------------
# 3. Jacobians of every composite joint against central finite differences
# ---------------------------------------------------------------------------------------
def _random_poses(lk: Linkage, n: int, seed: int) -> Poses:
    rng = np.random.default_rng(seed)
    p = lk.p0 + rng.uniform(-25.0, 25.0, (n, 3))
    R = rotation_from_vector(rng.normal(0.0, 0.12, (n, 3)))
    return Poses(rng.uniform(-80.0, 80.0, n), p, R)


def _fd_jacobian(lk: Linkage, poses: Poses, h: float = 1e-4) -> np.ndarray:
    """Central differences of residuals in the variation: p += dp, R <- exp(dtheta) R."""
    n = len(poses.travel)
    jac = np.zeros((n, 6, 6))
    for k in range(6):
        d = np.zeros(6)
        d[k] = h
        plus = Poses(poses.travel, poses.p + d[:3], rotation_from_vector(np.tile(d[3:], (n, 1))) @ poses.R)
        minus = Poses(poses.travel, poses.p - d[:3], rotation_from_vector(np.tile(-d[3:], (n, 1))) @ poses.R)
        rp, _ = lk.residuals(plus, with_jacobian=False)
        rm, _ = lk.residuals(minus, with_jacobian=False)
        jac[:, :, k] = (rp - rm) / (2.0 * h)
    return jac


def _rows_by_kind(lk: Linkage) -> dict[str, list[int]]:
    out: dict[str, list[int]] = {"SS": [], "SR": [], "SC": [], "stroke": [5]}
    for joint, rows in lk.joint_rows():
        out[joint.kind].extend(range(rows.start, rows.stop))
    return out


@pytest.mark.parametrize("pos", ["front", "rear"])
def test_joint_jacobians_against_finite_differences(corners, pos):
    lk = corners[pos].linkage
    poses = _random_poses(lk, 8, seed=7 if pos == "front" else 11)
    res, jac = lk.residuals(poses)
    assert np.max(np.abs(res[:, :5])) > 0.1  # really away from an assembled pose
    fd = _fd_jacobian(lk, poses)
    kinds = _rows_by_kind(lk)
    expected_kinds = {"front": {"SS", "SR", "SC", "stroke"}, "rear": {"SS", "stroke"}}[pos]
    assert {k for k, rows in kinds.items() if rows} == expected_kinds
    for kind, rows in kinds.items():
        for row in rows:
            for i in range(len(poses.travel)):
                rel = np.linalg.norm(jac[i, row] - fd[i, row]) / np.linalg.norm(fd[i, row])
                assert rel < 1e-6, (pos, kind, row, i, rel)
    # the analytic stroke row is exact
    assert np.array_equal(jac[:, 5], np.tile([0.0, 0.0, 1.0, 0.0, 0.0, 0.0], (len(poses.travel), 1)))


def test_tangent_is_the_derivative_of_the_solution(corners):
    """tangent(s) (dp, dtheta per mm) against central differences of solved poses."""
    for c in corners.values():
        lk = c.linkage
        s, h = np.array([-47.0, 0.0, 33.0, 71.0]), 1e-3
        t = lk.tangent(lk.solve(s))
        plus, minus = lk.solve(s + h), lk.solve(s - h)
        dp = (plus.p - minus.p) / (2 * h)
        rel = np.einsum("nij,nkj->nik", plus.R, minus.R)  # R+ R-^T = exp(2 h omega)
        omega = Rotation.from_matrix(rel).as_rotvec() / (2 * h)
        assert np.allclose(t[:, :3], dp, atol=1e-6)
        assert np.allclose(t[:, 3:], omega, atol=1e-8)


# ---------------------------------------------------------------------------------------
# 4. Linkages whose exact motion is known: the carrier swings about a fixed hinge axis
# ---------------------------------------------------------------------------------------
# Any joint whose body-side element lies on a line L (SS: the body ball on L; SR: the bush
# axis along L; SC: the top mount on L) is satisfied by every rotation of the carrier about
# L. With 5 independent equations the carrier's only motion is that rotation, so the wheel
# centre runs on an exact circle about L: a swing axle (L along X) and a trailing arm (L
# along Y, where the spin axis lies along L: zero toe and camber change at every stroke).
WHEEL = np.array([1000.0, 750.0, 300.0])
CARRIER_POINTS = np.array([
    [1080.0, 720.0, 180.0],
    [930.0, 700.0, 200.0],
    [1100.0, 690.0, 430.0],
    [960.0, 710.0, 470.0],
    [1020.0, 650.0, 330.0],
])


def _hinge_hardpoints(kinds: str, q: np.ndarray, k: np.ndarray) -> dict[str, np.ndarray]:
    on_axis = [q + t * k for t in (-400.0, -150.0, 90.0, 260.0, 520.0)]
    hp = {"wheel_centre": WHEEL.copy(), "spring_lower": CARRIER_POINTS[4].copy(), "spring_upper": q.copy()}
    if kinds == "SS5":
        for i in range(5):
            hp[f"c{i}"], hp[f"b{i}"] = CARRIER_POINTS[i].copy(), on_axis[i]
    else:
        hp.update(ball=CARRIER_POINTS[4].copy(), bush_a=on_axis[0], bush_b=on_axis[3],
                  strut_lower=CARRIER_POINTS[3].copy(), top=on_axis[4],
                  link_c=CARRIER_POINTS[0].copy(), link_b=on_axis[1])
    return hp


def _make_hinge_templates() -> dict[str, Template]:
    common = (Hardpoint("wheel_centre", "wheel centre", "carrier", False),
              Hardpoint("spring_lower", "spring, carrier", "carrier", False),
              Hardpoint("spring_upper", "spring, body", "body", False))
    ss5 = Template(
        name="hinge_ss5", title="five SS links about a hinge",
        hardpoints=tuple(hp for i in range(5) for hp in (Hardpoint(f"c{i}", f"link {i} carrier", "carrier"),
                                                          Hardpoint(f"b{i}", f"link {i} body", "body")))
        + common,
        joints=tuple(Joint(f"link{i}", f"link {i}", "SS", (f"c{i}", f"b{i}")) for i in range(5)),
        spring_points=("spring_lower", "spring_upper"), steering_axis=None, paper_dp_points=10)
    mixed = Template(
        name="hinge_mixed", title="SR + SC + SS about a hinge",
        hardpoints=(Hardpoint("ball", "arm ball", "carrier"), Hardpoint("bush_a", "bush a", "body"),
                    Hardpoint("bush_b", "bush b", "body"), Hardpoint("strut_lower", "strut", "carrier"),
                    Hardpoint("top", "top mount", "body"), Hardpoint("link_c", "link carrier", "carrier"),
                    Hardpoint("link_b", "link body", "body")) + common,
        joints=(Joint("arm", "arm", "SR", ("ball", "bush_a", "bush_b")),
                Joint("strut", "strut", "SC", ("strut_lower", "top")),
                Joint("link", "link", "SS", ("link_c", "link_b"))),
        spring_points=("spring_lower", "spring_upper"), steering_axis=("ball", "top"), paper_dp_points=7)
    return {"SS5": ss5, "mixed": mixed}


_HINGE_TEMPLATES = _make_hinge_templates()


def _exact_hinge(q: np.ndarray, k: np.ndarray, travel: np.ndarray):
    """Exact wheel-centre positions, rotations and angles for a rotation about the line (q, k)."""
    r = WHEEL - q
    r_perp = r - (r @ k) * k
    rho = np.linalg.norm(r_perp)
    e1 = r_perp / rho
    e2 = np.cross(k, e1)
    # wheel centre = q + (r.k) k + rho (cos phi e1 + sin phi e2); its Z rises by s when
    # A cos phi + B sin phi = A + s, i.e. M cos(phi - beta) = A + s, on the branch phi(0) = 0
    a_, b_ = rho * e1[2], rho * e2[2]
    m, beta = math.hypot(a_, b_), math.atan2(b_, a_)
    phi = beta - math.copysign(1.0, beta) * np.arccos((a_ + travel) / m)
    R = Rotation.from_rotvec(phi[:, None] * k).as_matrix()
    P = q + np.einsum("nij,j->ni", R, r)
    return P, R, phi


@pytest.mark.parametrize("kinds", ["SS5", "mixed"])
@pytest.mark.parametrize("axis", ["trailing_arm", "swing_axle"])
def test_hinge_linkage_moves_on_the_exact_arc(kinds, axis):
    if axis == "trailing_arm":  # hinge along Y, ahead of and level with the wheel centre
        q, k = np.array([600.0, 0.0, 300.0]), np.array([0.0, 1.0, 0.0])
    else:  # swing axle: hinge along X at the vehicle centreline, a little above the wheel centre
        q, k = np.array([0.0, 0.0, 350.0]), np.array([1.0, 0.0, 0.0])
    tpl = _HINGE_TEMPLATES[kinds]
    hp = _hinge_hardpoints(kinds, q, k)
    lk = Linkage(tpl, hp)
    _, jac = lk.residuals(lk.design_poses(np.zeros(1)))
    assert np.linalg.cond(jac[0]) < 1e4  # the five equations fix the carrier for a given stroke
    travel = np.linspace(-80.0, 80.0, 17)
    poses = lk.solve(travel)
    P, R, phi = _exact_hinge(q, k, travel)
    assert np.max(np.abs(poses.p - P)) < 1e-9  # mm
    assert np.max(np.abs(poses.R - R)) < 1e-11  # rad-sized: 6e-10 deg
    corner = Corner(lk, "rear", np.array([0.0, 1.0, 0.0]), 300.0)
    c = corner.curves(travel, extras=False)
    if axis == "trailing_arm":  # spin axis along the hinge: never turns
        assert np.max(np.abs(c["toe"])) < 1e-9 and np.max(np.abs(c["camber"])) < 1e-9
        assert np.max(np.abs(c["wheelbase_change"] - (P[:, 0] - WHEEL[0]))) < 1e-9
        assert np.ptp(poses.p[:, 1]) < 1e-9  # no lateral motion
    else:  # rotation phi about +X: spin axis (0, cos, sin) -> camber = -phi, toe 0
        assert np.max(np.abs(c["toe"])) < 1e-9
        assert np.max(np.abs(c["camber"] + np.degrees(phi))) < 1e-9
        assert np.ptp(poses.p[:, 0]) < 1e-9  # no fore-aft motion
        # exact circle about the hinge
        assert np.allclose(np.hypot(poses.p[:, 1] - q[1], poses.p[:, 2] - q[2]),
                           math.hypot(WHEEL[1] - q[1], WHEEL[2] - q[2]), atol=1e-9, rtol=0)


def test_parallel_translation_linkage_is_rejected_as_singular():
    """Five equal parallel links allow translation on a sphere: not one free stroke."""
    hp = _hinge_hardpoints("SS5", np.zeros(3), np.array([1.0, 0.0, 0.0]))
    for i in range(5):
        hp[f"b{i}"] = hp[f"c{i}"] - np.array([0.0, 300.0, 0.0])
    lk = Linkage(_HINGE_TEMPLATES["SS5"], hp)
    _, jac = lk.residuals(lk.design_poses(np.zeros(1)))
    assert np.linalg.matrix_rank(jac[0], tol=1e-8) < 6


# ---------------------------------------------------------------------------------------
# 5. A stroke the linkage cannot reach
# ---------------------------------------------------------------------------------------
ASSEMBLY_MESSAGE = re.compile(
    r"^no assembly at (?P<stroke>[+-]\d+\.\d) mm\b.*?\b(?P<joint>tie rod|lower arm|strut|[a-z ]+link(?: \(\w+\))?) "
    r"(?P<kind>SS|SR|SC) constraint residual (?P<res>\d[\d.e+-]*) mm")


@pytest.mark.parametrize("pos,stroke", [("front", 400.0), ("front", -400.0), ("rear", 400.0), ("rear", -300.0)])
def test_unreachable_stroke_raises_assembly_error(corners, pos, stroke):
    lk = corners[pos].linkage
    with pytest.raises(AssemblyError) as exc:
        lk.solve(np.array([0.0, 40.0, stroke]))
    msg = str(exc.value)
    m = ASSEMBLY_MESSAGE.match(msg)
    assert m, msg
    assert float(m["stroke"]) == stroke
    assert m["joint"] in {j.label for j in lk.template.joints}
    assert m["kind"] == next(j.kind for j in lk.template.joints if j.label == m["joint"])
    # a real misfit, not a diverged number or a zero: the linkage stops well short of 400 mm
    assert 0.01 < float(m["res"]) < 1000.0, msg
    assert isinstance(exc.value, kinematics.UserError)


def test_reachable_strokes_still_solve_near_the_limit(corners):
    """The failure is the linkage's, not the solver's: strokes up to its limit assemble."""
    lk = corners["front"].linkage
    poses = lk.solve(np.array([150.0, 250.0, 280.0]))
    res, _ = lk.residuals(poses)
    assert np.max(np.abs(res)) < 1e-9


# ---------------------------------------------------------------------------------------
# 8. The performance index (Eq. 5)
# ---------------------------------------------------------------------------------------
def _with_targets(axle, travel, values: dict):
    return replace(axle, targets=Targets(tuple(travel), {fr: tuple(values[fr]) for fr in axle.frs}))


def test_index_is_one_when_the_curve_is_twice_the_target(builtin):
    axle = builtin.axle("front")
    travel = study_travel(axle)
    target = {fr: axle.targets.at(fr, travel) for fr in axle.frs}
    idx = index_from_curves(axle, travel, {fr: 2.0 * target[fr] for fr in axle.frs})
    assert idx == {fr: 1.0 for fr in axle.frs}
    assert index_from_curves(axle, travel, target) == {fr: 0.0 for fr in axle.frs}


def test_index_uses_the_trapezoid_rule_on_the_stroke_grid(builtin):
    axle = builtin.axle("rear")
    # linear targets Cbar = s / 100 on a 3-point grid -80, 0, 80; curve C = Cbar + 0.1:
    # trapezoid: int Cbar^2 = 80 (0.64 + 0) / 2 * 2 = 51.2, int (C - Cbar)^2 = 0.01 * 160 = 1.6
    # -> I = 1.6 / 51.2 = 0.03125 exactly (the exact integral would give 0.046875)
    ax = _with_targets(axle, (-80.0, 80.0), {fr: (-0.8, 0.8) for fr in axle.frs})
    travel = np.array([-80.0, 0.0, 80.0])
    idx = index_from_curves(ax, travel, {fr: travel / 100.0 + 0.1 for fr in ax.frs})
    for fr in ax.frs:
        assert idx[fr] == pytest.approx(0.03125, rel=1e-14)


def test_index_at_the_design_is_eq5_of_the_solved_curves(builtin, corners):
    for pos in ("front", "rear"):
        axle = builtin.axle(pos)
        travel = study_travel(axle)
        assert travel[0] == axle.targets.travel_mm[0] and travel[-1] == axle.targets.travel_mm[-1]
        got = performance_index(axle)
        curves = corners[pos].curves(travel, extras=False)
        for fr in axle.frs:
            tg = np.interp(travel, axle.targets.travel_mm, axle.targets.curves[fr])
            dz = np.diff(travel)
            num = np.sum(dz * ((curves[fr] - tg)[1:] ** 2 + (curves[fr] - tg)[:-1] ** 2) / 2)
            den = np.sum(dz * (tg[1:] ** 2 + tg[:-1] ** 2) / 2)
            assert got[fr] == pytest.approx(num / den, rel=1e-12)
            assert 0.0 < got[fr] < 10.0


def test_zero_target_is_a_clear_error_not_nan(builtin):
    axle = builtin.axle("front")
    values = {fr: axle.targets.curves[fr] for fr in axle.frs}
    values["camber"] = (0.0,) * len(axle.targets.travel_mm)
    ax = _with_targets(axle, axle.targets.travel_mm, values)
    with pytest.raises(UndefinedIndexError, match=r"axles\.front\.targets: the camber target curve is "
                                                  r"identically zero"):
        performance_index(ax)
