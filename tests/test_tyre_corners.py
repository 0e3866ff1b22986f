"""[U] Each corner's tyre quantities from its own static load, and the effective rolling radius
r_e(F_z) at that load (a flat-road load sweep on the rig)."""
from __future__ import annotations

import numpy as np
import pytest

from ridesim.model import builder, statics
from ridesim.ride import tyre_rig
from ridesim.vehicle import reader as vehicle
from ridesim.tyres.ring_parameters import RingTyre


def test_an_asymmetric_car_gives_each_corner_its_own_tyre(builtin):
    """CG 60 mm right of the centreline: the right tyres carry more; each corner's slip lever
    (r_e), contact stiffness (K_x / sigma_c) and normal spring are its own load's."""
    car = vehicle.parse(builtin.source.replace("cg_mm = [2856.0, 0.0, 480.0]", "cg_mm = [2856.0, 60.0, 480.0]"),
                        "<asym>", builtin.folder)
    loads = statics.corner_loads(car)
    assert loads["fr"] > 1.03 * loads["fl"] and loads["rr"] > 1.03 * loads["rl"]
    model = builder.build(car)[0].compile()
    for c, axle in (("fl", "front"), ("fr", "front"), ("rl", "rear"), ("rr", "rear")):
        rt: RingTyre = car.axle(axle).tyre.ring()
        fz = loads[c]
        assert -model.actuator(f"slip_{c}").gear[4] == pytest.approx(rt.rolling_radius(fz), rel=1e-6)
        k = model.tendon_stiffness[model.tendon(f"relax_{c}").id]
        assert k == pytest.approx(rt.slip_stiffness(fz) / rt.relaxation_length(fz) * rt.rolling_radius(fz) ** 2,
                                  rel=1e-6)
    # and the two sides differ (the left corner's values were used for both before)
    assert model.actuator("slip_fl").gear[4] != model.actuator("slip_fr").gear[4]


@pytest.mark.parametrize("fz", [2000.0, 3000.0, 4000.0, 5000.0, 6000.0])
def test_flat_road_load_sweep_rolls_at_the_effective_rolling_radius(builtin, fz):
    """The rig at loads 2-6 kN on a flat road at 60 km/h: the rim spins at V / r_e(F_z) with
    MF 6's r_e(F_z) = r0 - (FNOMIN/C_z)(DREFF atan(BREFF F_z/FNOMIN) + FREFF F_z/FNOMIN), within 0.1 %."""
    r = tyre_rig.run(builtin, "front", "bar:position_m=500", 60.0, duration_s=1.0, fz_static=fz)
    v = builtin.axle("front").tyre.tir["VERTICAL"]
    r0 = builtin.axle("front").tyre.tir["DIMENSION"]["UNLOADED_RADIUS"]
    rho = fz / v["FNOMIN"]
    r_e = r0 - v["FNOMIN"] / v["VERTICAL_STIFFNESS"] * (v["DREFF"] * np.arctan(v["BREFF"] * rho) + v["FREFF"] * rho)
    late = r.t > 0.5
    assert np.abs(r.omega[late] * r_e / r.speed_mps - 1).max() < 1e-3
    assert np.abs(r.fz[late] / fz - 1).max() < 0.01  # at the load asked for
