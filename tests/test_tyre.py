"""Tandem elliptical cam enveloping model against geometric truths (SI units)."""
import math

import numpy as np
import pytest

from ridesim.errors import UserError
from ridesim.tyres.cams import (
    TandemCamParams,
    effective_profile,
    elliptical_cam_height,
    plot_envelope,
    point_follower,
)

DX = 0.25e-3  # m


def grid(x0, x1, dx=DX):
    return x0 + dx * np.arange(int(round((x1 - x0) / dx)) + 1)


def cleat(x, height=0.010, start=5.0, length=0.010):
    return np.where((x >= start - 1e-9) & (x <= start + length + 1e-9), height, 0.0)


def corner_distance_for_lift(height, a, b, c):
    """Horizontal distance (m) from a super-ellipse cam's centre to a corner of the given
    height touching its lower contour when the cam rests on the ground: the point
    (d, height - b) lies on (d/a)^c + (z/b)^c = 1."""
    return a * (1.0 - ((b - height) / b) ** c) ** (1.0 / c)


def test_defaults_are_documented_205_60r15_values():
    p = TandemCamParams()
    assert (p.radius, p.a, p.b, p.c_exp) == (0.3, 0.3, 0.3, 2.0)
    assert p.l_s == pytest.approx(0.096)
    assert TandemCamParams(radius=0.32).a == 0.32


@pytest.mark.parametrize("kwargs", [{"a": -0.1}, {"b": 0.0}, {"c_exp": 0.5}, {"l_s": 0.0}, {"radius": math.nan}])
def test_invalid_params_raise(kwargs):
    with pytest.raises(UserError):
        TandemCamParams(**kwargs)


def test_flat_road_gives_zero_everywhere():
    x = grid(0.0, 2.0, 0.7e-3)  # cam offsets l_s/2 fall between grid points
    w, slope = effective_profile(x, np.zeros_like(x))
    assert np.all(w == 0.0) and np.all(slope == 0.0)
    w, slope = effective_profile(x, np.full_like(x, 0.05))
    assert np.allclose(w, 0.05, atol=1e-15) and np.allclose(slope, 0.0, atol=1e-12)


@pytest.mark.parametrize("params", [TandemCamParams(), TandemCamParams(a=0.28, b=0.31, c_exp=2.5, l_s=0.1)])
def test_long_step_transition(params):
    height, x_step = 0.020, 5.0
    x = grid(4.0, 6.0)
    h = np.where(x >= x_step - 1e-9, height, 0.0)
    w, slope = effective_profile(x, h, params)

    reach = corner_distance_for_lift(height, params.a, params.b, params.c_exp)
    start = x_step - params.l_s / 2 - reach  # front cam first touches the step corner
    end = x_step + params.l_s / 2  # rear cam centre over the corner
    assert np.all(w[x < start - DX] == 0.0)
    assert np.all(w[x > end + DX] == pytest.approx(height, abs=1e-15))
    rising = x[(w > 1e-12) & (w < height - 1e-12)]
    transition = rising[-1] - rising[0]
    assert transition == pytest.approx(end - start, abs=2 * DX)
    assert params.l_s < transition < params.l_s + 2 * params.a
    assert np.all(np.diff(w) >= -1e-15), "effective height must rise monotonically"
    assert np.all(slope >= -1e-12)
    # The effective slope integrates to the step height.
    assert np.sum(0.5 * (slope[1:] + slope[:-1]) * np.diff(x)) == pytest.approx(height, rel=1e-3)


def test_step_down_mirrors_step_up():
    height, x_step = 0.015, 5.0
    x = grid(4.0, 6.0)  # symmetric about x_step
    up = np.where(x >= x_step - 1e-9, height, 0.0)
    down = np.where(x > x_step + 1e-9, -height, 0.0)  # step down with the corner node on the upper side
    w_up, s_up = effective_profile(x, up)
    w_down, s_down = effective_profile(x, down)
    assert np.allclose(w_down, w_up[::-1] - height, atol=1e-12)
    assert np.allclose(s_down, -s_up[::-1], atol=1e-10)


def test_cleat_is_enveloped_but_point_follower_keeps_it():
    params = TandemCamParams()
    height, length = 0.010, 0.010
    x = grid(4.5, 5.5)
    h = cleat(x, height, 5.0, length)
    w, slope = effective_profile(x, h, params)

    # At the cleat centre both cams hang on the nearest cleat corner.
    d = params.l_s / 2 - length / 2
    peak = height - (params.radius - math.sqrt(params.radius**2 - d**2))
    assert w.max() < height
    assert w.max() == pytest.approx(peak, abs=1e-9)
    base = np.count_nonzero(w > 1e-12) * DX
    expected_base = length + params.l_s + 2 * corner_distance_for_lift(height, params.a, params.b, params.c_exp)
    assert base == pytest.approx(expected_base, abs=3 * DX)
    assert base > 5 * length
    assert slope.max() > 0 > slope.min()

    raw, gradient = point_follower(x, h)
    assert raw.max() == height
    assert np.count_nonzero(raw) * DX == pytest.approx(length, abs=2 * DX)
    assert np.abs(gradient).max() == pytest.approx(height / (2 * DX))


@pytest.mark.parametrize("offset", [0.0, 0.012345678, -0.0731])
def test_circular_cam_reproduces_rigid_disc_over_cleat(offset):
    r, height, x0, length = 0.3, 0.010, 5.0, 0.010
    x = grid(4.5, 5.5)
    w = elliptical_cam_height(x, cleat(x, height, x0, length), a=r, b=r, c_exp=2.0, offset=offset)

    p = x + offset  # disc centres
    d = np.maximum.reduce([x0 - p, p - (x0 + length), np.zeros_like(p)])  # distance to the nearest corner
    # Disc resting on a corner: centre at height + sqrt(r^2 - d^2), lowest point r below it.
    touching = d < math.sqrt(2 * r * height - height**2)
    lift = np.where(touching, height - r + np.sqrt(np.maximum(r**2 - d**2, 0.0)), 0.0)
    assert np.max(np.abs(w - lift)) < 1e-9


def test_single_cam_follows_long_sinusoid():
    r, amplitude, wavelength = 0.3, 0.02, 20.0
    x = grid(0.0, 40.0, 5e-3)
    k = 2 * np.pi / wavelength
    h = amplitude * np.sin(k * x)
    w = elliptical_cam_height(x, h, a=r, b=r, c_exp=2.0)
    inner = (x > 1.0) & (x < 39.0)
    assert np.all(w >= h - 1e-12)
    assert np.max(np.abs(w - h)[inner]) < 1e-3 * amplitude
    # Circle tangent to a curve of slope h' and curvature h'': w - h = h'^2 / (2 (1/r - h'')).
    h1, h2 = amplitude * k * np.cos(k * x), -amplitude * k**2 * np.sin(k * x)
    assert np.max(np.abs(w - h - h1**2 / (2 * (1 / r - h2)))[inner]) < 1e-8


def test_cam_matches_brute_force_on_rough_profile():
    rng = np.random.default_rng(3)
    dx, a, b, c, offset = 2e-3, 0.05, 0.3, 1.8, 0.0137
    x = dx * np.arange(300)
    h = np.cumsum(rng.normal(0.0, 1e-3, x.size))
    w = elliptical_cam_height(x, h, a, b, c, offset)

    fine = np.linspace(x[0] - a, x[-1] + a, 40 * (x.size + 50) + 1)  # piecewise-linear, held beyond the ends
    h_fine = np.interp(fine, x, h)
    u = fine[None, :] - (x + offset)[:, None]
    t = np.minimum(np.abs(u) / a, 1.0)
    contour = np.where(np.abs(u) <= a, b * (1 - (1 - t**c) ** (1 / c)), np.inf)
    brute = np.max(h_fine[None, :] - contour, axis=1)
    assert np.all(w >= brute - 1e-12), "fast cam missed a contact point"
    assert np.max(w - brute) < 2e-5


@pytest.mark.parametrize("offset", [0.0, 0.06, -0.06])
def test_cam_on_long_level_road_works_only_near_relief(offset):
    """A cleat and a step far apart on 60 m of level road (the cam works only where the road has
    relief, with its reach either side): the same heights as the cam on the whole grid (to 1e-15 m:
    the grid's positions are offset from another origin) and the level road's own height elsewhere."""
    from ridesim.tyres.cams import _cam_heights, _cam_heights_on
    dx, a, b, c = 1e-3, 0.3, 0.3, 1.6
    x = dx * np.arange(60_000)
    h = cleat(x, start=20.0) + np.where(x > 45.0, 0.004, 0.0) - 0.002
    w = _cam_heights(dx, h, a, b, c, offset)
    whole = _cam_heights_on(dx, h, a, b, c, offset)
    assert np.max(np.abs(w - whole)) <= 1e-15
    assert np.all(w[x < 19.0] == -0.002) and np.all(w[x > 46.0] == 0.002)
    assert w[np.argmin(np.abs(x - 20.005 + offset))] > 0.0  # the cleat lifts the cam above it
    assert np.array_equal(_cam_heights(dx, np.full(1000, 0.003), a, b, c, offset), np.full(1000, 0.003))
    edges = [np.r_[0.01, np.zeros(4000)], np.r_[np.zeros(4000), 0.01], np.r_[np.zeros(3999), 0.01, 0.0],
             np.r_[0.0, 0.01, np.zeros(3998)], cleat(x[:200], start=0.1)]  # relief at either end; a grid inside a reach
    for h in edges:
        for off in (offset, 0.45, -0.45):  # |offset| > a too
            assert np.max(np.abs(_cam_heights(dx, h, a, b, c, off) - _cam_heights_on(dx, h, a, b, c, off))) <= 1e-15


def test_random_road_bounds_and_size():
    rng = np.random.default_rng(0)
    x = 1e-3 * np.arange(100_000)
    h = np.convolve(rng.normal(0.0, 1e-3, x.size), np.ones(50) / 50, mode="same")
    w_cam = elliptical_cam_height(x, h, 0.3, 0.3)
    assert np.all(w_cam >= h - 1e-15) and w_cam.max() <= h.max()
    w, slope = effective_profile(x, h)
    assert np.all(np.isfinite(w)) and np.all(np.isfinite(slope))
    assert h.min() <= w.min() and w.max() <= h.max()


def test_point_follower_gradient_on_ramp():
    x = grid(0.0, 1.0, 1e-2)
    height, gradient = point_follower(x, 0.03 * x)
    assert np.allclose(height, 0.03 * x) and np.allclose(gradient, 0.03)


@pytest.mark.parametrize("x, h", [(np.array([0.0, 1.0, 3.0]), np.zeros(3)), (np.arange(3.0), np.zeros(4)),
                                  (np.arange(3.0), np.array([0.0, np.nan, 0.0]))])
def test_bad_grids_raise(x, h):
    with pytest.raises(ValueError):
        effective_profile(x, h)


def test_plot_envelope_writes_png_atomically(tmp_path):
    x = grid(4.8, 5.2, 1e-3)
    h = cleat(x)
    w, _ = effective_profile(x, h)
    out = plot_envelope(x, h, w, tmp_path / "envelope.png")
    assert out == tmp_path / "envelope.png"
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert [p.name for p in tmp_path.iterdir()] == ["envelope.png"]
