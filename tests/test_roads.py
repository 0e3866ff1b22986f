"""Road profiles, ISO 8608 realisations, CSV profiles and road specs (SI units)."""
import math

import numpy as np
import pytest

from ridesim.errors import UserError
from ridesim.roads import (
    BarCleat,
    CsvProfile,
    HaversineBump,
    Iso8608,
    Pothole,
    Step,
    road_from_spec,
    write_profile_csv,
)

# ISO 8608:2016 Table: geometric mean Gd(n0 = 0.1 cycles/m) per class, m^3.
ISO_GD = {"A": 16e-6, "C": 256e-6, "E": 4096e-6}


def psd_integral(gd0, n0, w, n_lo, n_hi):
    """Closed-form integral (m^2) of Gd0 (n/n0)^-w over [n_lo, n_hi] cycles/m."""
    if w == 1.0:
        return gd0 * n0 * math.log(n_hi / n_lo)
    return gd0 * n0**w * (n_hi ** (1 - w) - n_lo ** (1 - w)) / (1 - w)


def test_bar_cleat_is_exactly_10_mm_inside_and_0_outside():
    road = BarCleat()
    x, left, right = road.sample(4.0, 6.0, 1e-3)
    inside = (x >= 5.0 - 1e-9) & (x <= 5.01 + 1e-9)
    assert np.count_nonzero(inside) == 11
    assert np.all(left[inside] == 0.010) and np.all(left[~inside] == 0.0)
    assert np.array_equal(left, right)
    assert road.height([4.9999, 5.0, 5.005, 5.01, 5.0101], "right").tolist() == [0.0, 0.01, 0.01, 0.01, 0.0]
    assert "10 mm" in road.describe()


def test_haversine_peak_at_centre():
    road = HaversineBump(rise=0.02, length=0.3, position=2.0)
    assert road.height(2.15, "left") == pytest.approx(0.02, abs=1e-15)
    assert road.height([1.9, 2.0, 2.3, 2.4], "left") == pytest.approx([0.0, 0.0, 0.0, 0.0], abs=1e-15)
    x = np.linspace(2.0, 2.3, 301)
    h = road.height(x, "right")
    assert np.allclose(h, h[::-1], atol=1e-15) and h.max() == pytest.approx(0.02)


def test_step_and_pothole_heights():
    assert Step(rise=0.02, position=1.0).height([0.5, 1.0, 50.0], "left").tolist() == [0.0, 0.02, 0.02]
    assert Step(rise=-0.03).height([4.0, 6.0], "left").tolist() == [0.0, -0.03]
    hole = Pothole(depth=0.03, length=0.5, position=1.0)
    assert hole.height([0.9, 1.0, 1.25, 1.5, 1.6], "right").tolist() == [0.0, -0.03, -0.03, -0.03, 0.0]


def test_bad_track_and_sample_arguments():
    with pytest.raises(ValueError, match="track"):
        BarCleat().height(1.0, "middle")
    with pytest.raises(ValueError):
        BarCleat().sample(1.0, 0.0, 0.01)
    x, _, _ = BarCleat().sample(0.0, 1.0, 0.25)
    assert x.tolist() == [0.0, 0.25, 0.5, 0.75, 1.0]


@pytest.mark.parametrize("road_class, w, length, dx", [("C", 2.0, 100.0, 0.01), ("A", 2.5, 200.0, 0.02),
                                                       ("E", 1.0, 50.0, 0.25)])
def test_iso8608_variance_matches_psd_integral(road_class, w, length, dx):
    road = Iso8608(road_class=road_class, length=length, seed=4, dx=dx, w=w)
    # The generated band: 0.011..2.83 cycles/m, limited by the longest representable wave
    # (twice the road length) and by the grid's Nyquist frequency.
    n_lo = max(0.011, 0.5 / length)
    n_hi = min(2.83, 0.5 / dx - 0.5 / length)
    assert road.band == pytest.approx((n_lo, n_hi))
    h = road.height(dx * np.arange(int(round(length / dx))), "left")
    expected = psd_integral(ISO_GD[road_class], 0.1, w, n_lo, n_hi)
    assert np.var(h) == pytest.approx(expected, rel=0.05)
    assert abs(np.mean(h)) < 1e-3 * np.std(h)


@pytest.mark.parametrize("w", [2.0, 3.0])
def test_iso8608_psd_slope(w):
    length, dx = 400.0, 0.05
    road = Iso8608(road_class="D", length=length, seed=2, dx=dx, w=w)
    m = int(round(length / dx))
    h = road.height(dx * np.arange(m), "right")
    n = np.fft.rfftfreq(m, dx)
    periodogram = 2 * np.abs(np.fft.rfft(h)) ** 2 * dx / m  # one-sided PSD, m^3
    band = (n > 0.05) & (n < 2.0)
    slope, intercept = np.polyfit(np.log(n[band]), np.log(periodogram[band]), 1)
    assert slope == pytest.approx(-w, abs=0.05)
    assert math.exp(intercept + slope * math.log(0.1)) == pytest.approx(1024e-6, rel=0.1)


def test_iso8608_is_deterministic_per_seed():
    a, b, c = Iso8608(seed=7), Iso8608(seed=7), Iso8608(seed=8)
    x = np.linspace(0.0, 100.0, 5001)
    assert np.array_equal(a.height(x, "left"), b.height(x, "left"))
    assert np.array_equal(a.height(x, "right"), b.height(x, "right"))
    assert not np.allclose(a.height(x, "left"), c.height(x, "left"))
    assert a == b and a != c


def test_iso8608_track_correlation():
    x = 0.01 * np.arange(20_000)
    same = Iso8608(length=200.0, correlation=1.0, seed=3)
    assert np.array_equal(same.height(x, "left"), same.height(x, "right"))
    assert np.corrcoef(same.height(x, "left"), same.height(x, "right"))[0, 1] == pytest.approx(1.0, abs=1e-12)
    # A single realisation's correlation scatters (std ~0.25: its variance sits in a few long
    # waves), so average 100 seeds (std of the mean ~0.025).
    for rho in (0.0, 0.6):
        samples = []
        for seed in range(100):
            road = Iso8608(length=200.0, correlation=rho, seed=seed)
            left, right = road.height(x, "left"), road.height(x, "right")
            samples.append(np.corrcoef(left, right)[0, 1])
            if rho == 0.0:  # independent tracks with the same PSD
                assert np.var(right) == pytest.approx(np.var(left), rel=1e-9)
        assert np.mean(samples) == pytest.approx(rho, abs=0.1)


@pytest.mark.parametrize("kwargs", [{"road_class": "Z"}, {"correlation": 1.5}, {"seed": -1}, {"seed": 1.5},
                                    {"length": 0.0}, {"dx": math.nan}, {"length": 1.0, "dx": 0.5}])
def test_iso8608_rejects_bad_values(kwargs):
    with pytest.raises(ValueError):
        Iso8608(**kwargs)


def test_csv_round_trip(tmp_path):
    x, left, right = Iso8608(length=20.0, seed=1, correlation=0.3).sample(0.0, 20.0, 0.05)
    path = write_profile_csv(tmp_path / "road.csv", x, left, right)
    road = CsvProfile(path)
    assert np.array_equal(road.height(x, "left"), left) and np.array_equal(road.height(x, "right"), right)
    mid = 0.5 * (x[:-1] + x[1:])
    assert np.allclose(road.height(mid, "left"), 0.5 * (left[:-1] + left[1:]), atol=1e-15)
    assert road.height(-5.0, "left") == left[0] and road.height(99.0, "right") == right[-1]

    single = CsvProfile(write_profile_csv(tmp_path / "one.csv", x, left))
    assert np.array_equal(single.height(x, "right"), left)
    assert "road.csv" in road.describe()


@pytest.mark.parametrize("text, message", [
    ("x,h\n0,0\n1,0\n", r"bad\.csv:1: expected header"),
    ("x_m,h_m\n0,0\n1,abc\n", r"bad\.csv:3: column h_m expected a number, found 'abc'"),
    ("x_m,h_m\n0,0\n1,0,2\n", r"bad\.csv:3: expected 2 values"),
    ("x_m,h_left_m,h_right_m\n0,0,0\n1,0,0\n1,0,0\n", r"bad\.csv:4: x_m must be strictly increasing"),
    ("# comment\nx_m,h_m\n0,0\n\n2,nan\n", r"bad\.csv:5: column h_m expected a finite number"),
    ("x_m,h_m\n0,0\n", r"bad\.csv: expected a header and at least 2 data rows"),
])
def test_malformed_csv_raises_with_file_and_line(tmp_path, text, message):
    path = tmp_path / "bad.csv"
    path.write_text(text)
    with pytest.raises(UserError, match=message):
        CsvProfile(path)


def test_specs_from_strings_and_tables_agree(tmp_path):
    assert road_from_spec("bar:height_mm=10,length_mm=10") == BarCleat()
    assert road_from_spec({"kind": "bar", "height_mm": 10, "length_mm": 10, "position_m": 5}) == BarCleat()
    assert road_from_spec("haversine:height_mm=20,length_mm=300") == HaversineBump(0.02, 0.3)
    assert road_from_spec("step:height_mm=20") == Step(0.02)
    assert road_from_spec("step:height_mm=-20,position_m=2") == Step(-0.02, 2.0)
    assert road_from_spec("pothole:depth_mm=30,length_mm=500") == Pothole(0.03, 0.5)
    assert road_from_spec("iso8608:class=C,seed=1") == Iso8608("C", seed=1)
    assert road_from_spec({"kind": "iso8608", "class": "b", "length_m": 50, "correlation": 0.5}) == Iso8608(
        "B", length=50.0, correlation=0.5)
    path = write_profile_csv(tmp_path / "road.csv", [0.0, 1.0], [0.0, 0.01])
    assert road_from_spec(f"csv:path={path}").height(0.5, "left") == pytest.approx(0.005)
    assert road_from_spec("bar") == BarCleat()


@pytest.mark.parametrize("spec, message", [
    ("barr:height_mm=10", r"unknown road kind 'barr' \(did you mean 'bar'\?\); valid: bar, haversine"),
    ({"kind": "cobbles"}, r"unknown road kind 'cobbles'; valid: bar"),
    ("bar:hieght_mm=10", r"unknown key for kind 'bar': 'hieght_mm' \(did you mean 'height_mm'\?\); "
                         r"valid: height_mm, length_mm, position_m"),
    ({"kind": "bar", "height": 10}, r"unknown key .*'height' \(did you mean 'height_mm'\?\)"),
    ("iso8608:class=Q", r"road_class must be one of A, B, C, D, E, F, G, H, found 'Q'"),
    ("iso8608:seed=1.5", r"seed must be an integer, found '1.5'"),
    ("bar:height_mm=-10", r"BarCleat.rise must be > 0 m"),
    ("bar:length_mm=0", r"BarCleat.length must be > 0 m"),
    ("bar:height_mm=nan", r"height_mm must be a finite number, found 'nan'"),
    ("bar:height_mm=ten", r"height_mm must be a number, found 'ten'"),
    ("bar:height_mm=10,height_mm=20", r"'height_mm' given twice"),
    ("bar:height_mm", r"expected key=value, found 'height_mm'"),
    ("haversine:length_mm=300", r"missing required key 'height_mm' for kind 'haversine'"),
    ({"kind": "bar", "height_mm": True}, r"height_mm must be a number, found True"),
    ({"height_mm": 10}, r"missing key 'kind'"),
    ("step:height_mm=0", r"Step.rise must be non-zero"),
    ("pothole:depth_mm=2000,length_mm=500", r"Pothole.depth must be > 0 m and <= 0.5 m"),
])
def test_bad_specs_raise_value_error_naming_the_problem(spec, message):
    with pytest.raises(UserError, match=message) as info:  # a ValueError the CLI prints on one line
        road_from_spec(spec)
    assert str(info.value).startswith(f"road spec {spec!r}: ")


def test_road_file_gives_the_same_road_and_names_itself_in_errors(tmp_path):
    from ridesim.roads import RoadError, load_road_file, road_from_spec

    good = tmp_path / "bump.toml"
    good.write_text('[road]\nkind = "haversine"\nheight_mm = 15\nlength_mm = 400\n')
    road = road_from_spec(load_road_file(good))
    x = np.linspace(4.9, 5.5, 601)
    ref = road_from_spec("haversine:height_mm=15,length_mm=400")
    assert np.array_equal(road.height(x, "left"), ref.height(x, "left"))
    assert abs(road.height(np.array([5.2]), "right")[0] - 0.015) < 1e-12
    bad = tmp_path / "bad.toml"
    bad.write_text('[road]\nkind = "haversin"\n')
    with pytest.raises(RoadError, match=r"bad\.toml.*did you mean 'haversine'"):
        load_road_file(bad)
