"""Tests of the ride half of the axiomatic study: the ride design matrix (Eq. 11), the combined
A/B/C marks (Tables 17, 18), axiom 2, and `ridesim report`.

Fast where the claim allows: synthetic matrices and problems for the marks and the search,
short ride runs (0.6 s) for the matrix, the --quick report configuration for the report.
"""
from __future__ import annotations

import json
import tomllib
from html.parser import HTMLParser

import numpy as np
import pytest

from images import assert_drawn_png

from ridesim.studies import design_ride as dr
from ridesim.ride import run as ride
from ridesim.vehicle import reader as vehicle
from ridesim.design.matrix import DesignMatrix, axle_dps, moved_hardpoints
from ridesim.errors import UserError

SHORT = ride.RunSpec(duration_s=0.6)


@pytest.fixture(scope="module")
def car():
    return vehicle.load()


def _dm(kind, frs, dps, a):
    return DesignMatrix(kind, "front", tuple(frs), tuple(dps), np.array(a, float))


# --- combined marks ------------------------------------------------------------------------
def test_combined_marks_on_a_synthetic_pair():
    """Worked by hand. Relative to the row maxima:
    SDF rows  [1, .05, 0, .2], [0, 0, 1, .02]   -> SDF-sensitive (>= .1): DP1, DP3, DP4
    ride rows [0, 1, .05, 0],  [0, .1, 0, 1]    -> ride-sensitive (>= .1): DP2, DP4
    overall: DP1 B, DP2 A, DP3 B, DP4 C; per paired column as below."""
    dps = ["DP1 a.x", "DP2 a.y", "DP3 a.z", "DP4 b.x"]
    sdf = _dm("sdf", ["FR1 toe", "FR2 camber"], dps, [[2.0, 0.1, 0.0, -0.4], [0.0, 0.0, -5.0, 0.1]])
    rid = _dm("ride", ["FR1 driver", "FR2 floor"], dps, [[0.0, -2.0, 0.1, 0.0], [0.0, 0.5, 0.0, 5.0]])
    cm = dr.combined_marks(sdf, rid)
    assert cm.overall == ("B", "A", "B", "C")
    assert [list(r) for r in cm.marks] == [["B", ""], ["A", "A"], ["", "B"], ["B", "A"]]
    assert cm.decoupled == ("DP2 a.y",)
    assert cm.count() == {"A": 1, "B": 2, "C": 1, "blank": 0}
    # a stricter ride threshold: DP2's floor element (exactly 0.1 of the row max) is no longer sensitive
    strict = dr.combined_marks(sdf, rid, ride_threshold=0.2)
    assert list(strict.marks[1]) == ["A", ""]
    assert strict.overall == ("B", "A", "B", "C")
    # a looser SDF threshold makes DP2 (0.05 of the toe row max) SDF-sensitive: no longer decoupled
    loose = dr.combined_marks(sdf, rid, sdf_threshold=0.05)
    assert loose.overall[1] == "C" and loose.decoupled == ()


def test_combined_marks_more_ride_frs_and_a_dp_subset():
    """3 SDF FRs x 3 DPs against 5 ride FRs x 2 of those DPs: the SDF row maxima are over all
    three DPs (DP3 carries the SDF maxima), the extra ride columns have ride marks only."""
    sdf = _dm("sdf", ["FR1 toe", "FR2 camber", "FR3 wheelbase_change"], ["DP1 p.x", "DP2 p.y", "DP3 p.z"],
              [[0.05, 0.5, 1.0], [0.01, 0.02, 1.0], [0.2, 0.01, 1.0]])
    rid = _dm("ride", [f"FR{k} p{k}" for k in range(1, 6)], ["DP1 p.x", "DP2 p.y"],
              [[1.0, 0.0], [1.0, 0.0], [1.0, 0.0], [0.0, 1.0], [1.0, 0.05]])
    cm = dr.combined_marks(sdf, rid)
    assert cm.dps == ("DP1 p.x", "DP2 p.y")
    assert [list(r) for r in cm.marks] == [["A", "A", "C", "", "A"], ["B", "", "", "A", ""]]
    assert cm.overall == ("C", "C")
    assert cm.columns[3] == (None, "FR4 p4")
    with pytest.raises(UserError):
        dr.combined_marks(sdf, _dm("ride", ["FR1 x"], ["DP9 q.z"], [[1.0]]))
    with pytest.raises(UserError):
        dr.combined_marks(sdf, rid, ride_threshold=0.0)


# --- ride design matrix ------------------------------------------------------------------------
def test_ride_matrix_column_equals_two_explicit_runs(car, cli, tmp_path):
    """`design-matrix --kind ride` (processes executor, the JSON contract) for DP9 of the front:
    its column equals (RMSI(DP9 + 1 mm) - RMSI(DP9 - 1 mm)) / 2 mm of two ride runs done here."""
    r = cli("design-matrix", "--kind", "ride", "--axle", "front", "--dps", "9", "--duration", "0.6", "--json",
            cwd=tmp_path, timeout=300)
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out["frs"] == [f"FR{k + 1} {p}" for k, p in enumerate(ride.POSITIONS)]
    assert out["dps"] == ["DP9 lower_ball_joint.z"]
    a = np.array(out["matrix"])
    assert a.shape == (5, 1)
    ax = car.axle("front")
    dp = [d for d in axle_dps(ax) if d.number == 9]
    means = []
    for h in (1.0, -1.0):
        moved = car.with_axle(ax.with_hardpoints(moved_hardpoints(ax, dp, (h,))))
        means.append(ride.simulate(moved, SHORT, reference=car).rmsi_means())
    explicit = np.array([(means[0][p] - means[1][p]) / 2.0 for p in ride.POSITIONS])
    assert np.all(np.abs(explicit) > 1e-6)  # a real sensitivity, not 0 == 0
    np.testing.assert_allclose(a[:, 0], explicit, rtol=1e-9, atol=0)


def test_mount_lumps_do_not_move_with_the_body_side_dps(car):
    """A body-side DP moves only its site on the mount lump, not the body's mass: the ride
    columns of body-side DPs are the linkage effect alone."""
    from ridesim.bodies import lumped

    mounts = lambda v: {l.name: l.pos_mm for l in lumped.layout(v) if l.name.endswith("_mount")}  # noqa: E731
    moved = car
    for a in ("front", "rear"):
        ax = moved.axle(a)
        body = {h.name: tuple(c + 20.0 for c in ax.hardpoints[h.name])
                for h in ax.template.hardpoints if h.attach == "body"}
        assert body
        moved = moved.with_axle(ax.with_hardpoints(body))
    assert mounts(moved) == mounts(car)


# --- axiom 2 -----------------------------------------------------------------------------------
class LinearRide(dr.Axiom2Problem):
    """mean RMSI = f0 + A x; SDF check: |x| <= sdf_box on every DP."""

    def __init__(self, a, lower, upper, sdf_box=np.inf):
        self.a = np.array(a, float)
        self.labels = tuple(f"DP{j + 1}" for j in range(self.a.shape[1]))
        self.lower, self.upper = np.array(lower, float), np.array(upper, float)
        self.sdf_box = sdf_box
        self.f0 = np.full(5, 0.1)
        self.runs = 0

    def ride(self, points):
        self.runs += len(points)
        return [self.f0 + self.a @ p for p in points]

    def sdf_ok(self, x):
        return bool(np.all(np.abs(x) <= self.sdf_box + 1e-12))


def test_axiom2_search_goes_to_the_limits_of_a_linear_problem():
    a = np.outer(np.ones(5), [1e-4, -2e-4, 0.0])
    p = LinearRide(a, [-20, -20, -20], [20, 20, 20])
    res = dr.axiom2_search(p, max_iter=3)
    np.testing.assert_allclose(res.x, [-20.0, 20.0, 0.0])
    assert res.stop == "limits"
    np.testing.assert_allclose(res.final_fr, 0.1 + a @ res.x)
    np.testing.assert_allclose(res.steps[0].gradient, [1e-4, -2e-4, 0.0], rtol=1e-9)
    assert np.all(res.final_fr < res.start_fr)


def test_axiom2_search_shortens_steps_to_the_sdf_tolerance():
    a = np.outer(np.ones(5), [1e-4, -1e-4])
    p = LinearRide(a, [-20, -20], [20, 20], sdf_box=3.0)
    res = dr.axiom2_search(p, max_iter=1)
    assert np.all(np.abs(res.x) <= 3.0 + 1e-12) and np.all(np.abs(res.x) > 1.0)
    assert any(t.sdf_shortened for t in res.steps[0].trials)


def test_axiom2_with_nothing_to_move():
    res = dr.axiom2_search(LinearRide(np.zeros((5, 0)), [], []))
    assert res.stop == "none" and res.x.size == 0 and res.final_fr is None


def test_axiom2_never_moves_a_dp_that_is_not_A(car):
    """Marks from synthetic matrices over the real front DPs (A only: DP10, DP18), a ride
    model that would gain most from the other DPs; the designed vehicle differs from the start
    only in the A coordinates, and they did move."""
    ax = car.axle("front")
    labels = [d.label for d in axle_dps(ax)]
    n = len(labels)
    sdf = np.ones((5, n))
    ride_m = np.full((5, n), 1e-3)  # every DP strongly ride-sensitive ...
    a_only = [9, 17]  # DP10, DP18 (0-based columns)
    sdf[:, a_only] = 1e-3  # ... but only these two decoupled from the SDFs
    cm = dr.combined_marks(_dm("sdf", [f"FR{k}" for k in range(1, 6)], labels, sdf),
                           _dm("ride", [f"FR{k} p" for k in range(1, 6)], labels, ride_m))
    assert cm.decoupled == ("DP10 lower_arm_front.x", "DP18 strut_lower.z")
    movable = dr.movable_dps(car, {"front": cm})
    grad = np.arange(1, 3 * len(ax.template.names) + 1, dtype=float) * 1e-5  # per hardpoint coordinate

    class Synthetic(dr.VehicleAxiom2Problem):
        def ride(self, points):
            out = []
            for p in points:
                hp = self.vehicle_at(p).axle("front").hardpoints
                coords = np.concatenate([hp[name] for name in ax.template.names])
                out.append(np.full(5, 0.1) + grad @ coords)
            return out

    prob = Synthetic(car, car, movable, SHORT, sdf_tol=100.0)
    res = dr.axiom2_search(prob, max_iter=2)
    after = prob.vehicle_at(res.x).axle("front").hardpoints
    moved = {(name, c) for name in ax.template.names for c in range(3)
             if after[name][c] != ax.hardpoints[name][c]}
    assert moved == {("lower_arm_front", 0), ("strut_lower", 2)}
    assert res.final_fr[0] < res.start_fr[0]
    assert car.axle("rear") == prob.vehicle_at(res.x).axle("rear")


# --- the report ------------------------------------------------------------------------------------
class _Html(HTMLParser):
    def __init__(self):
        super().__init__()
        self.imgs, self.tables, self.heads = [], [], []
        self._cell = None
        self._h = None

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "img":
            self.imgs.append(a.get("src"))
        elif tag == "table":
            self.tables.append({"rows": 0, "cells": []})
        elif tag == "tr" and self.tables:
            self.tables[-1]["rows"] += 1
        elif tag in ("td", "th"):
            self._cell = ""
        elif tag in ("h1", "h2", "h3"):
            self._h = ""

    def handle_endtag(self, tag):
        if tag in ("td", "th") and self._cell is not None:
            self.tables[-1]["cells"].append(self._cell.strip())
            self._cell = None
        elif tag in ("h1", "h2", "h3") and self._h is not None:
            self.heads.append(self._h)
            self._h = None

    def handle_data(self, data):
        if self._cell is not None:
            self._cell += data
        if self._h is not None:
            self._h += data


def test_report_quick_writes_complete_html(quick_report):
    out, js = quick_report
    page = out / "index.html"
    assert js["html"] == str(page) and js["quick"] is True
    parser = _Html()
    parser.feed(page.read_text())
    assert len(parser.imgs) >= 11
    for src in parser.imgs:
        f = out / src
        assert f.is_file(), src
        assert f.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", src
        assert_drawn_png(f)
    assert sorted(parser.imgs) == sorted(js["figures"])
    assert len(parser.tables) >= 20
    for t in parser.tables:
        assert t["rows"] >= 2, t  # a head and at least one row
        assert all(c != "" for c in t["cells"]), t
    heads = " | ".join(parser.heads)
    for name in ("Tables 5 and 6", "Table 8", "Table 9", "Table 10", "Table 11", "Table 12", "Fig. 5", "Fig. 6",
                 "Table 14", "Table 15", "Table 16", "Table 17", "Table 18", "Fig. 8", "Fig. 9"):
        assert name in heads, name
    # the paper's order: each heading after the previous one
    order = [heads.index(n) for n in ("Tables 5 and 6", "Table 8", "Table 10", "Table 12", "Fig. 5", "Table 14",
                                      "Table 15", "Table 17", "Fig. 8", "Fig. 9")]
    assert order == sorted(order)
    assert not list(out.glob(".*"))  # no temp files left by the atomic writes


def test_report_quick_axiom2_moves_only_decoupled_dps(quick_report):
    out, js = quick_report
    rep = json.loads((out / "report.json").read_text())
    decoupled = {f"{a} {d}" for a, c in rep["combined"].items() for d in c["decoupled"]}
    assert set(rep["axiom2"]["dps"]) == decoupled
    v1, v2 = (tomllib.loads((out / f"{k}.toml").read_text()) for k in ("axiom1", "axiom2"))
    changed = set()
    for a in ("front", "rear"):
        h1, h2 = v1["axles"][a]["hardpoints"], v2["axles"][a]["hardpoints"]
        for name in h1:
            for c in range(3):
                if h1[name][c] != h2[name][c]:
                    changed.add(f"{a} {name}.{'xyz'[c]}")
    allowed = {f"{d.split(' ')[0]} {d.split(' ')[2]}" for d in decoupled}
    assert changed <= allowed
    moves = rep["axiom2"]["moves_mm"]
    assert changed == {f"{d.split(' ')[0]} {d.split(' ')[2]}" for d, x in moves.items() if x != 0.0}
    for chk in rep["axiom2"]["sdf_check"]:
        assert chk["ok"] and chk["sum_axiom2"] <= chk["sum_allowed"]
    assert set(rep["rmsi_mean"]) == {"design", "axiom 1", "axiom 2"}
    assert vehicle.load(out / "axiom2.toml").name.endswith("axiom2")
