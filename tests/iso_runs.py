"""ISO 8608 class B at 60 km/h over 300 m, in the frequency domain and as a nonlinear run: the
comparison test_linear (envelope) and test_linear_ring (rigid ring) both make."""
from __future__ import annotations

import pytest

from ridesim.linear import model as linear, response as linear_response
from ridesim.ride import metrics, run as ride
from ridesim import roads

ROAD = "iso8608:class=B,seed=1,length_m=300"
SPEED_KPH = 60.0


def class_b_runs(vehicle, tyre: str | None = None):
    """(prepared run, linear model, frequency-domain response, nonlinear RunResult) of ROAD."""
    spec = ride.RunSpec(road=ROAD, speed_kph=SPEED_KPH, duration_s=300 / (SPEED_KPH / 3.6) + 0.25, tyre=tyre)
    prep = ride.prepare(vehicle, spec)
    lm = linear.linearise(prep)
    fd = linear_response.iso8608_response(lm, vehicle, roads.road_from_spec(ROAD))
    return prep, lm, fd, ride.postprocess(prep, ride.execute(prep), vehicle)


def assert_a_w_agree(fd, td, rel_z: float = 0.05, rel_x: float = 0.10) -> None:
    """a_w from the PSD integral against the run's, z (Wk) and x (Wd) at every position (x: less
    energy, more scatter of one record)."""
    for p in ride.POSITIONS:
        a_w = metrics.summary(td.t, td.acc[p][:, 2], "Wk", window=td.window)["a_w"]
        a_w_x = metrics.summary(td.t, td.acc[p][:, 0], "Wd", window=td.window)["a_w"]
        assert fd.a_w[p] == pytest.approx(a_w, rel=rel_z), p
        assert fd.a_w_x[p] == pytest.approx(a_w_x, rel=rel_x), p
