"""[U] An OpenCRG obstacle tens of metres down the road: ``crg:...,start_m=U`` starts the car near
it, and a metrics window around the event (``--window`` in s, ``--window-road`` in m of road)
makes the means the event's. The road: a 50.8 mm half-round at u = 50 m of a 100 m road,
written with pycrg."""
from __future__ import annotations

import json

import numpy as np
import pycrg
import pytest

import ridesim
from ridesim.ride import run as ride
from ridesim import roads

RADIUS, U_OBST, DU = 0.0508, 50.0, 0.002


@pytest.fixture(scope="module")
def half_round(tmp_path_factory):
    u = DU * np.arange(int(100.0 / DU) + 1)
    h = np.sqrt(np.clip(RADIUS**2 - (u - U_OBST) ** 2, 0.0, None))
    path = tmp_path_factory.mktemp("crg") / "half_round.crg"
    pycrg.write(path, np.column_stack([h, h, h]), du=DU, v=[-1.5, 0.0, 1.5], comment="50.8 mm half-round at 50 m")
    return path


def test_start_m_moves_the_road_under_the_front_axle(half_round):
    far, near = (roads.road_from_spec(f"crg:path={half_round}" + extra) for extra in ("", ",start_m=45"))
    x = np.linspace(-3.0, 10.0, 2601)
    assert np.allclose(near.height(x, "left", 0.77), far.height(x + 45.0, "left", 0.77), rtol=0, atol=1e-6)
    assert float(np.max(near.height(x, "left", 0.77))) == pytest.approx(RADIUS, abs=2e-4)  # single precision
    assert x[np.argmax(near.height(x, "left", 0.77))] == pytest.approx(5.0, abs=0.01)


def test_road_window_is_the_event_and_the_event_is_the_same_from_far_or_near(half_round, builtin):
    """6 s at 40 km/h from u = 0 crosses the obstacle at 4.5 s; the window from the front axle at
    u = 49 m to the rear axle past 51 m (wheelbase 2.7 m: 4.41 .. 4.83 s) gives the event's means;
    started 5 m before it (start_m = 45) the same window gives the same means (the car is at rest
    on the flat road before it either way), and the whole-run mean dilutes the event."""
    v = 40.0 / 3.6
    long = ridesim.simulate(builtin, f"crg:path={half_round}", 40.0, 6.0, window_road_m=(49.0, 51.0))
    assert long.window == pytest.approx((49.0 / v, (51.0 + 2.7) / v), abs=1e-3)  # 2.7 m: the paper's wheelbase
    short = ridesim.simulate(builtin, f"crg:path={half_round},start_m=45", 40.0, 1.2, window_road_m=(49.0, 51.0))
    assert short.window == pytest.approx((4.0 / v, (6.0 + 2.7) / v), abs=1e-3)
    for axis in ("z", "x"):
        a, b = long.rmsi_mean(axis), short.rmsi_mean(axis)
        assert all(abs(a[p] / b[p] - 1) < 0.01 for p in a), (axis, a, b)
    whole = ridesim.simulate(builtin, f"crg:path={half_round}", 40.0, 6.0)
    assert whole.window == pytest.approx((0.25, 6.0), abs=1e-3)
    assert all(whole.rmsi_mean()[p] < 0.5 * a for p, a in long.rmsi_mean().items())


def test_window_in_seconds_on_the_cli(half_round, cli, tmp_path):
    out = tmp_path / "run.npz"
    r = cli("simulate", "--road", f"crg:path={half_round},start_m=45", "--duration", "1.2", "--window", "0.3,0.9",
            "--json", "-o", out)
    assert r.returncode == 0, r.stderr
    js = json.loads(r.stdout)
    assert js["window_s"] == [0.3, 0.9]
    assert np.allclose(np.load(out)["window"], [0.3, 0.9])


@pytest.mark.parametrize("args, expect", [
    (("--road", "crg:path={p},start_m=120"), "start_m: found 120.0, expected the u of the front axle"),
    (("--road", "crg:path={p},start_m=abc"), "start_m"),
    (("--road", "crg:path={p}", "--window-road", "49,51"), "window_road_m: road 49..51 m is under the car at t = 4.41"),
    (("--window", "0.1,2"), "window_s: found 0.1..2 s, expected a window of at least 0.04 s within settle_s 0.25"),
    (("--window", "1,5"), "window_s: found 1..5 s"),
    (("--window", "1,x"), "argument --window: found '1,x', expected START,END"),
    (("--window-road", "nan,3"), "argument --window-road"),
])
def test_bad_window_or_start_is_one_line_exit_2_nothing_written(args, expect, half_round, cli, tmp_path):
    out = tmp_path / "run.npz"
    r = cli("simulate", *(a.format(p=half_round) for a in args), "-o", out)
    lines = [x for x in r.stderr.strip().splitlines() if not x.startswith("simulating ")]  # the progress line
    assert r.returncode == 2 and len(lines) == 1 and lines[0].startswith("ridesim: error:") and expect in lines[0], \
        r.stderr
    assert not out.exists()


def test_runspec_window_checks():
    with pytest.raises(ride.RunError, match="give one metrics window, not both"):
        ride.RunSpec(window_s=(0.5, 1.0), window_road_m=(1.0, 2.0))
    assert ride.RunSpec(window_road_m=[1, 2]).window_road_m == (1.0, 2.0)  # from a study's TOML list


def test_a_study_run_table_takes_the_window():
    from ridesim.studies import parameter_study as study

    assert study._base_run({"window_road_m": [49, 51]}, "[run]")["window_road_m"] == (49.0, 51.0)
    with pytest.raises(study.StudyError, match=r"\[run\]: window_s: found"):
        study._base_run({"window_s": [2, 1]}, "[run]")
