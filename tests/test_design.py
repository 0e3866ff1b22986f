"""Tests of the axiomatic SDF design: derivatives, design matrices, classification, ordering,
sequential design (Eq. 9) and the `design-matrix` / `design` commands.

Reference values are either independent computations (finite differences through a full
re-solve, `ridesim index` on edited vehicle files) or worked by hand in the comments.
"""
from __future__ import annotations

import csv
import io
import itertools
import json
import tomllib

import numpy as np
import pytest
import tomli_w

from cli_runner import run_in_process
from images import assert_drawn_png
from ridesim.design import sdf_study as design
from ridesim.vehicle import reader as vehicle
from ridesim.design.axiomatic import normalised
from ridesim.design.matrix import hardpoint_tangents
from ridesim.reports.design_tables import outcome
from ridesim.errors import UserError
from ridesim.kinematics.linkage import Linkage, Poses, rotation_from_vector
from ridesim.design.performance import performance_index, study_travel
from ridesim.kinematics.sdf import SDF_NAMES, Corner


@pytest.fixture(scope="module")
def car():
    return vehicle.load()


def _cli(*args, check=True):
    p = run_in_process(*args)
    if check and p.returncode != 0:
        raise AssertionError(f"ridesim {' '.join(map(str, args))} failed ({p.returncode}): {p.stderr}")
    return p


def _coords(axle, dp_set="all"):
    return [(name, c) for _, name, c in axle.template.dp_list(dp_set)]


def _linkage_with(lk: Linkage, name: str, c: int, dx: float) -> Linkage:
    hp = {k: np.array(v, float) for k, v in lk.hardpoints.items()}
    hp[name][c] += dx
    return Linkage(lk.template, hp)


# --- analytic partials --------------------------------------------------------------------
@pytest.mark.parametrize("pos", ["front", "rear"])
def test_residual_hardpoint_jacobian_matches_central_differences(car, pos):
    """Phi_h (analytic, with link lengths / bush axes / strut basis moving) vs differences of
    Linkage.residuals on perturbed hardpoints, at solved poses and at arbitrary ones."""
    ax = car.axle(pos)
    lk = ax.corner().linkage
    travel = np.linspace(-80, 80, 9)
    solved = lk.solve(travel)
    rng = np.random.default_rng(3)
    off = Poses(travel, solved.p + rng.normal(size=solved.p.shape),
                rotation_from_vector(0.01 * rng.normal(size=(len(travel), 3))) @ solved.R)
    coords = _coords(ax)
    tg = hardpoint_tangents(coords, ax.template.names)
    h = 1e-3
    for poses in (solved, off):
        jac = lk.hardpoint_jacobian(poses, tg)
        assert jac.shape == (len(travel), 6, len(coords))
        for m, (name, c) in enumerate(coords):
            rp = _linkage_with(lk, name, c, h).residuals(poses, with_jacobian=False)[0]
            rm = _linkage_with(lk, name, c, -h).residuals(poses, with_jacobian=False)[0]
            np.testing.assert_allclose(jac[:, :, m], (rp - rm) / (2 * h), atol=2e-9, err_msg=f"{name}.{c}")
    # the derivative is not trivially zero: every DP moves some residual row
    assert np.all(np.abs(lk.hardpoint_jacobian(solved, tg)).max(axis=(0, 1)) > 1e-3)


@pytest.mark.parametrize("pos", ["front", "rear"])
def test_sdf_partials_match_central_differences(car, pos):
    """Corner.factor_tangents (dC/dq dq + dC/dh|q) vs differences of Corner.factors along the
    same pose and hardpoint direction (explicit function, no solve)."""
    ax = car.axle(pos)
    cor = ax.corner()
    lk = cor.linkage
    travel = study_travel(ax, 11)
    poses = lk.solve(travel)
    coords = _coords(ax)
    tg = hardpoint_tangents(coords, ax.template.names)
    rng = np.random.default_rng(5)
    dq = rng.normal(size=(len(travel), len(coords), 6))
    dq[..., 3:] *= 3e-3
    got = cor.factor_tangents(poses, dq, tg)
    h = 1e-4
    for m, (name, c) in enumerate(coords):
        vals = []
        for s in (h, -h):
            c2 = Corner(_linkage_with(lk, name, c, s), cor.axle, cor.spin_axis0, cor.radius)
            p2 = Poses(travel, poses.p + s * dq[:, m, :3], rotation_from_vector(s * dq[:, m, 3:]) @ poses.R)
            vals.append(c2.factors(p2, extras=False))
        for fr in SDF_NAMES:
            fd = (vals[0][fr] - vals[1][fr]) / (2 * h)
            if ax.template.steering_axis is None and fr in ("kingpin_offset", "caster"):
                assert np.all(np.isnan(got[fr]))
                continue
            np.testing.assert_allclose(got[fr][:, m], fd, atol=2e-8, rtol=1e-7, err_msg=f"{fr} {name}.{c}")


@pytest.mark.parametrize("pos", ["front", "rear"])
def test_ift_curve_sensitivities_match_resolved_differences(car, pos):
    """dC/dDP from one factorisation per stroke point vs re-solving the perturbed linkage."""
    ax = car.axle(pos)
    travel = study_travel(ax, 17)
    s = design.sdf_sensitivities(ax, design.axle_dps(ax, "all"), points=17)
    h = 1e-3
    for j, dp in enumerate(s.dps):
        curves = []
        for sgn in (1, -1):
            moved = list(ax.hardpoints[dp.hardpoint])
            moved[dp.coord] += sgn * h
            curves.append(ax.with_hardpoints({dp.hardpoint: tuple(moved)}).corner().curves(travel, extras=False))
        for fr in ax.frs:
            fd = (curves[0][fr] - curves[1][fr]) / (2 * h)
            np.testing.assert_allclose(s.dcurves[fr][:, j], fd, atol=5e-9, err_msg=f"{fr} {dp.label}")


# --- design matrices -------------------------------------------------------------------------
@pytest.mark.parametrize("pos,dp_set,shape", [("front", "paper", (5, 21)), ("rear", "paper", (3, 27)),
                                              ("rear", "all", (3, 30))])
def test_fd_and_ift_design_matrices_agree(car, pos, dp_set, shape):
    ax = car.axle(pos)
    dps = design.axle_dps(ax, dp_set)
    ift = design.ift_design_matrix(ax, dps)
    fd = design.fd_design_matrix(ax, design.DEFAULT_STEP_MM, dps)
    assert ift.shape == fd.shape == shape
    rel = design.relative_difference(fd.matrix, ift.matrix, floor=1e-3)
    assert np.isfinite(rel).sum() >= shape[0] * 5  # many elements are compared
    assert np.nanmax(rel) < 1e-4
    # the FR values are Eq. 5 at the design
    idx = performance_index(ax)
    np.testing.assert_allclose(ift.fr_values, [idx[fr] for fr in ax.frs], rtol=1e-12)


def test_fd_step_convergence_is_second_order(car):
    """Central differences: error ~ h^2, so 0.1 -> 0.03 mm cuts it by about (10/3)^2 = 11."""
    checks = design.step_convergence(car.axle("front"), steps_mm=(0.1, 0.03))
    ratio = checks[0].max_rel_vs_ift / checks[1].max_rel_vs_ift
    assert 6 < ratio < 20
    assert checks[1].max_rel_vs_ift < 2e-5


def test_grouped_matrix_is_the_derivative_along_the_group_direction(car):
    """A' = A D: the new DP1' (tie rod outer z up, inner z down) by finite differences."""
    ax = car.axle("front")
    dm = design.ift_design_matrix(ax)
    gr = design.resolve_groups(design.paper_groups(ax.template), dm)
    assert gr.groups[0].weights == (1.0, -1.0)  # opposite signs: their toe effects add
    a1 = gr.apply(dm).matrix[:, 0]
    h = 0.02
    vals = []
    for s in (h, -h):
        o, i = list(ax.hardpoints["tie_rod_outer"]), list(ax.hardpoints["tie_rod_inner"])
        o[2] += s
        i[2] -= s
        ix = performance_index(ax.with_hardpoints({"tie_rod_outer": tuple(o), "tie_rod_inner": tuple(i)}))
        vals.append(np.array([ix[fr] for fr in ax.frs]))
    np.testing.assert_allclose(a1, (vals[0] - vals[1]) / (2 * h), rtol=1e-4, atol=1e-6 * np.abs(a1).max())


# --- classification, type, ordering on known matrices ---------------------------------------
def test_classification_thresholds_and_signs():
    cl = design.classify(np.array([[-2.0, 1.0, 0.98, 0.2, 0.1998, 0.0]]))
    assert list(cl.strength[0]) == ["strong", "strong", "normal", "normal", "weak", "weak"]
    assert [cl.mark(0, j) for j in range(6)] == ["-X", "+X", "+o", "+o", "+0", " 0"]
    with pytest.raises(UserError):
        design.classify(np.eye(2), strong=0.1, normal=0.5)


def test_matrix_type_by_shape_and_pattern():
    assert design.matrix_type(np.ones((2, 5))).shape == "redundant"
    assert design.matrix_type(np.ones((3, 2))).shape == "under-determined"
    perm = np.eye(3)[[2, 0, 1]]
    assert design.matrix_type(perm * [3, -1, 2]).coupling == "uncoupled"
    assert design.matrix_type(np.array([[1.0, 0.8], [0.6, 1.0]])).coupling == "coupled"


# Deliberately coupled synthetic design in its (hidden) design order: rows FR_(k), columns DP_(k).
# Row-normalised: row 0 [1, 0, 0, +0.05 weak]; row 1 [-0.3 normal, 1]; row 2 [0.0167 weak,
# 0.5 strong, -1]; row 3 [0.5 strong, -0.06 weak, 0.2 normal, 1].
L_ORDERED = np.array([
    [4.0, 0.0, 0.0, 0.2],
    [-0.6, 2.0, 0.0, 0.0],
    [0.1, 3.0, -6.0, 0.0],
    [2.5, -0.3, 1.0, 5.0],
])
FR_ORDER = (3, 1, 4, 2)  # FR numbers in design order
DP_ORDER = (2, 4, 1, 3)  # their DPs


def _scrambled(lo: np.ndarray) -> np.ndarray:
    a = np.zeros_like(lo)
    for k, fr in enumerate(FR_ORDER):
        for m, dp in enumerate(DP_ORDER):
            a[fr - 1, dp - 1] = lo[k, m]
    return a


def test_synthetic_classification_ordering_and_sequence():
    a = _scrambled(L_ORDERED)
    b = np.array([1.0, 0.5, 2.0, 1.5])  # > 0: the FR matrix 2 diag(r) A keeps A's signs
    prob = design.LinearProblem(a, b)
    dm = design.problem_matrix(prob)
    np.testing.assert_allclose(dm.matrix, 2 * b[:, None] * a)
    cl = design.classify(dm)
    expected = {  # (FR, DP): mark, from the row-normalised values in the comment above
        (3, 2): "+X", (3, 3): "+0", (1, 2): "-o", (1, 4): "+X", (4, 2): "+0", (4, 4): "+X", (4, 1): "-X",
        (2, 2): "+X", (2, 4): "-0", (2, 1): "+o", (2, 3): "+X", (3, 1): " 0",
    }
    for (fr, dp), mark in expected.items():
        assert cl.mark(fr - 1, dp - 1) == mark, (fr, dp)
    mt = design.matrix_type(dm)
    assert (mt.shape, mt.coupling, mt.rank) == ("square", "decoupled", 4)
    o = design.best_ordering(dm)
    assert o.rows == tuple(f - 1 for f in FR_ORDER) and o.cols == tuple(d - 1 for d in DP_ORDER)
    # measure: the one weak upper element, 0.05, over the norm of the row-normalised matrix
    assert o.measure == pytest.approx(design.upper_measure(L_ORDERED), rel=1e-12)
    assert o.measure == pytest.approx(0.05 / np.linalg.norm(normalised(L_ORDERED)), rel=1e-12)
    steps = design.design_order(dm, o).steps
    assert [s[0] for s in steps] == [f"FR{f}" for f in FR_ORDER]
    assert [s[1] for s in steps] == [f"DP{d}" for d in DP_ORDER]
    # Eq. 9 with all of A: exact in one step
    res = design.sequential_design(prob, np.eye(4), strategy="simultaneous", limit_mm=20)
    assert res.iterations == 1 and res.stop == "tolerance" and res.final.merit < 1e-24
    np.testing.assert_allclose(res.final.x, -np.linalg.solve(a, b), atol=1e-12)
    # the sequence ignores the weak upper element: converges, but not in one step
    pairs = list(zip(o.rows, o.cols))
    seq = design.sequential_design(prob, np.eye(4), order=pairs, strategy="sequence", limit_mm=20)
    assert seq.iterations > 1 and seq.final.merit < 1e-10 * seq.start.merit


def test_synthetic_exactly_triangular_sequence_converges_in_one_step():
    lo = L_ORDERED.copy()
    lo[0, 3] = 0.0
    a = _scrambled(lo)
    prob = design.LinearProblem(a, np.array([1.0, 0.5, 2.0, 1.5]))
    o = design.best_ordering(design.problem_matrix(prob))
    assert o.measure == 0.0
    res = design.sequential_design(prob, np.eye(4), order=list(zip(o.rows, o.cols)), strategy="sequence")
    assert res.iterations == 1 and res.stop == "tolerance" and res.final.merit < 1e-24


def test_fully_coupled_2x2_ordering_measure():
    """[[1, .8], [.6, 1]]: the best order swaps both (upper .6), measure .6 / sqrt(3)."""
    o = design.best_ordering(np.array([[1.0, 0.8], [0.6, 1.0]]))
    assert (o.rows, o.cols) == ((1, 0), (1, 0))
    assert o.measure == pytest.approx(0.6 / np.sqrt(3.0), rel=1e-12)


def test_move_limits_bind_on_a_synthetic_problem():
    """x* = -b/a = 30 mm lies past a 20 mm limit: the design stops at the limit and says so."""
    prob = design.LinearProblem(np.array([[1.0, 0.0], [0.0, 2.0]]), np.array([-30.0, 2.0]))
    res = design.sequential_design(prob, np.eye(2), strategy="simultaneous", limit_mm=20)
    assert res.stop == "limits" and res.binding == ("DP1",)
    np.testing.assert_allclose(res.final.x, [20.0, -1.0], atol=1e-9)
    assert res.final.merit == pytest.approx(100.0)


def test_group_specs_and_errors(car):
    g = design.parse_groups("DP3-DP6; DP20; 0.5*DP12+DP15@FR3")
    assert [x.members for x in g] == [(3, 6), (20,), (12, 15)]
    assert g[0].weights == (1.0, -1.0) and g[1].weights is None and g[2].weights == (0.5, 1.0) and g[2].fr == 3
    dm = design.ift_design_matrix(car.axle("front"))
    for bad in ("DP3+DP3", "DP3; DP3", "DP99", "DP3@FR9", "tie rod"):
        with pytest.raises(UserError):
            design.resolve_groups(design.parse_groups(bad), dm)


# --- the built-in car -------------------------------------------------------------------------
@pytest.fixture(scope="module")
def front_all(car):
    return design.sdf_study(car.axle("front"), groups="all", limit_mm=20.0)


def test_builtin_front_sequential_design_meets_the_goal(front_all):
    r = front_all.result
    assert r.reduction >= 0.90
    assert np.all(np.abs(r.final.x) <= 20.0 + 1e-9)
    merits = [s.merit for s in r.steps]
    assert all(b <= a for a, b in zip(merits, merits[1:]))  # step control: the sum never rises
    assert r.stop in ("limits", "tolerance")
    # 21 DPs for 5 FRs, each free to 20 mm: the 90 % goal needs some at their limits, and the report
    # names binding limits that really sit at +-20 mm
    assert r.stop == "limits" and r.binding
    x = dict(zip(r.base_dps, r.final.x))
    assert all(abs(abs(x[d]) - 20.0) < 1e-9 for d in r.binding)
    assert set(r.final.at_limit) == {d for d in r.base_dps if abs(abs(x[d]) - 20.0) < 1e-9} >= set(r.binding)
    # the new axle's indices are the trace's last values
    idx = performance_index(front_all.new_axle)
    np.testing.assert_allclose([idx[f] for f in front_all.new_axle.frs], r.final.fr, rtol=1e-10)


def test_builtin_front_paper_groups_report_honestly(car):
    """With the paper's 5 new DPs the sum falls but not by 90 %, and no move limit is what stops it."""
    st = design.sdf_study(car.axle("front"), groups="paper")
    r = st.result
    assert 0.5 < r.reduction < 0.9
    assert r.stop == "tolerance" and r.binding == () and r.final.at_limit == ()
    text = outcome(r)
    assert "not reached" in text and "no move limit binds" in text
    assert st.grouped_type.coupling in ("coupled", "decoupled") and st.ordering.exhaustive
    # by brute force over every row and column order: no order makes the 5 x 5 non-weak pattern
    # triangular with a full diagonal, so it is coupled, and the best ordering leaves a strict upper part
    nz = design.classify(st.grouped).nonweak()
    assert nz.shape == (5, 5)
    triangular = any(all(nz[r[i], c[i]] for i in range(5)) and not any(nz[r[i], c[j]] for i in range(5)
                                                                       for j in range(i + 1, 5))
                     for r in itertools.permutations(range(5)) for c in itertools.permutations(range(5)))
    assert not triangular and st.grouped_type.coupling == "coupled" and st.ordering.measure > 0.01
    assert st.order is not None and len(st.order.steps) == 5 and len(st.paper_order) == 5


# --- command line --------------------------------------------------------------------------------
def test_cli_design_matrix_matches_index_differences_of_edited_vehicle_files(tmp_path):
    base = tmp_path / "base.toml"
    _cli("vehicle", "export", base)
    doc = tomllib.loads(base.read_text())
    out = json.loads(_cli("design-matrix", "--kind", "sdf", "--axle", "front", "--json").stdout)
    assert list(out) == ["frs", "dps", "matrix"]
    assert np.array(out["matrix"]).shape == (5, 21) and out["dps"][6] == "DP7 lower_ball_joint.x"
    h = 0.05
    for fr_i, dp_label, point, c, fr in ((0, "DP3 tie_rod_outer.z", "tie_rod_outer", 2, "toe"),
                                         (4, "DP19 strut_top.x", "strut_top", 0, "caster")):
        vals = []
        for s in (h, -h):
            d = json.loads(json.dumps(doc))
            d["axles"]["front"]["hardpoints"][point][c] += s
            f = tmp_path / f"{point}{c}{s:+}.toml"
            f.write_text(tomli_w.dumps(d))
            vals.append(json.loads(_cli("index", "--axle", "front", "--json", "--vehicle", f).stdout)["index"][fr])
        j = out["dps"].index(dp_label)
        assert out["matrix"][fr_i][j] == pytest.approx((vals[0] - vals[1]) / (2 * h), rel=1e-4)


def test_cli_design_matrix_outputs_and_errors(tmp_path):
    csv_path, png = tmp_path / "a.csv", tmp_path / "a.png"
    p = _cli("design-matrix", "--axle", "rear", "--method", "fd", "--step", "0.05", "-o", csv_path, "--plot", png)
    assert "matrix type (Table 4): redundant" in p.stdout
    rows = list(csv.reader(io.StringIO(csv_path.read_text())))
    assert len(rows) == 4 and len(rows[0]) == 28 and rows[1][0] == "FR1 toe"
    assert_drawn_png(png)
    bad = _cli("design-matrix", "--kind", "ride", "--dps", "99", check=False)  # no such DP (ride matrices exist now)
    assert bad.returncode == 2 and bad.stdout == ""
    bad = _cli("design-matrix", "--method", "fd", "--step", "-1", check=False)
    assert bad.returncode == 2 and bad.stderr.startswith("ridesim: error:") and bad.stderr.count("\n") == 1


def test_cli_design_writes_a_vehicle_that_passes_check(tmp_path):
    new, png = tmp_path / "new_vehicle.toml", tmp_path / "trace.png"
    out = json.loads(_cli("design", "--axle", "front", "--groups", "all", "--limit-mm", "20", "-o", new,
                          "--plot", png, "--json").stdout)
    seq = out["sequential"]
    assert seq["reduction"] >= 0.9 and out["new_vehicle"] == str(new)
    assert_drawn_png(png)
    chk = _cli("vehicle", "check", new)
    assert "OK" in chk.stdout
    idx = json.loads(_cli("index", "--axle", "front", "--json", "--vehicle", new).stdout)["index"]
    assert sum(idx.values()) == pytest.approx(seq["sum_final"], rel=1e-9)
    moves = [abs(x) for v in out["hardpoint_moves_mm"].values() for x in v]
    assert max(moves) <= 20.0 + 1e-9
    # the rear of the written vehicle is untouched
    v0, v1 = vehicle.load(), vehicle.load(new)
    assert v1.axle("rear").hardpoints == v0.axle("rear").hardpoints
    bad = _cli("design", "--groups", "all", "--strategy", "sequence", check=False)
    assert bad.returncode == 2 and "sequence needs one new DP per FR" in bad.stderr


def test_cli_design_text_shows_order_beside_the_paper(tmp_path):
    p = _cli("design", "--axle", "rear")
    assert "paper (Table 12)" in p.stdout and "FR2 camber" in p.stdout
    assert "||strict upper||_F / ||A||_F" in p.stdout and "stop:" in p.stdout


def test_a_ride_matrix_goes_through_the_same_classification_and_report(tmp_path):
    """The axiomatic and report code is kind-agnostic: a (made-up) ride matrix of Eq. 11."""
    from ridesim.reports import design_tables as design_report

    frs = ("FR1 driver", "FR2 floor", "FR3 steering", "FR4 vip", "FR5 passenger")
    dps = tuple(f"DP{j + 1} p{j}.z" for j in range(6))
    a = np.array([[1, .2, 0, 0, .01, 0], [0, 1, .3, 0, 0, 0], [0, 0, 1, 0, 0, .6], [.7, 0, 0, 1, 0, 0],
                  [0, 0, 0, .02, 1, 0]], float)
    dm = design.DesignMatrix("ride", "front", frs, dps, a, "fd", units="(m/s^2)/mm")
    assert design.matrix_type(dm).shape == "redundant"
    text = design_report.matrix_report(dm, design.classify(dm), design.dominant_dps(dm), design.matrix_type(dm))
    assert "RIDE design matrix" in text and "FR4 vip" in text
    design_report.plot_matrix(tmp_path / "ride.png", dm, design.classify(dm), design.dominant_dps(dm))
    assert_drawn_png(tmp_path / "ride.png")
    sq = design.resolve_groups(design.parse_groups("DP1; DP2; DP3; DP4; DP5"), dm).apply(dm)
    o = design.best_ordering(sq)
    # FR3 has one entry, FR2 needs DP3, FR1 needs DP2; FR1 -> DP5 -> FR5 -> DP4 -> FR4 -> DP1 is a
    # cycle, broken at its smallest element, FR1's 0.01 on DP5: that is all that lies above.
    assert [sq.frs[i] for i in o.rows] == ["FR3 steering", "FR2 floor", "FR1 driver", "FR4 vip", "FR5 passenger"]
    assert o.measure == pytest.approx(0.01 / np.linalg.norm(normalised(sq.matrix)), rel=1e-12)


def test_raw_sensitivities_csv(tmp_path, car):
    s = design.sdf_sensitivities(car.axle("rear"), points=5)
    rows = list(csv.DictReader(io.StringIO(s.to_csv())))
    assert len(rows) == 3 * 5 * 27
    r = next(r for r in rows if r["fr"] == "toe" and r["dp"] == "DP3 tie_rod_outer.z" and r["travel_mm"] == "80")
    assert float(r["sensitivity_per_mm"]) == pytest.approx(s.dcurves["toe"][-1, 2], rel=1e-11)
