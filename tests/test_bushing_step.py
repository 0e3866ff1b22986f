"""Stiff bushings fit to the step (ridesim.model.bushing_step): analytic one-DOF cases, and a
step too coarse to scale is shrunk and said."""
from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest

from pathlib import Path

from ridesim.model import bushing_step
from ridesim.ride import run as ride

EXAMPLE = Path(__file__).resolve().parents[1] / "docs/examples/sedan_force_elements.toml"

SLIDE = """<mujoco><worldbody><site name="s0"/><body><joint name="arm_bush_x_fl" type="slide" axis="1 0 0"
 stiffness="{k}"/><geom size=".05" mass="{m}"/><site name="s1" pos="0.5 0 0"/></body></worldbody></mujoco>"""
LINK = """<mujoco><worldbody><site name="s0"/><body><joint name="slide" type="slide" axis="1 0 0"/>
 <geom size=".05" mass="{m}"/><site name="s1" pos="0.5 0 0"/></body></worldbody>
 <tendon><spatial name="lower_lateral_fl" stiffness="{k}" springlength="0.5"><site site="s0"/><site site="s1"/>
 </spatial></tendon></mujoco>"""


@pytest.mark.parametrize("xml, where", [(SLIDE, "dof"), (LINK, "tendon")])
def test_one_mass_on_a_bushing_gets_the_armature_that_puts_it_at_the_accurate_frequency(xml, where):
    """m on k: sqrt(k / (m + a)) = ACCURATE_OMEGA_DT / h, so a = k h^2 / 0.6^2 - m (analytic),
    whether the bushing is a joint's stiffness or an elastic link's."""
    k, m, h = 4.0e6, 3.5, 0.0008
    model = mujoco.MjModel.from_xml_string(xml.format(k=k, m=m))
    fit = bushing_step.fit(model, h)
    want = k * h**2 / bushing_step.ACCURATE_OMEGA_DT**2 - m
    got = model.dof_armature[0] if where == "dof" else model.tendon_armature[0]
    assert got == pytest.approx(want, rel=0.01)
    assert fit.before_hz == pytest.approx(math.sqrt(k / m) / (2 * math.pi), rel=1e-4)
    assert fit.after_hz == pytest.approx(bushing_step.ACCURATE_OMEGA_DT / h / (2 * math.pi), rel=0.01)


def test_a_slow_enough_bushing_is_left_as_it_is():
    model = mujoco.MjModel.from_xml_string(SLIDE.format(k=1.0e5, m=3.5))  # 27 Hz
    assert bushing_step.fit(model, 0.0008) is None and model.dof_armature[0] == 0.0


def test_a_step_too_coarse_to_scale_is_shrunk_and_said(own_caches, cli):
    """At --timestep 2 ms the accurate frequency (48 Hz) is inside the ride band: a car with
    bushings runs at the largest step that keeps it above BAND_FLOOR_HZ instead, and says so;
    the car without bushings keeps the step it asked for."""
    from dataclasses import replace

    from ridesim.vehicle import reader as vehicle

    example = vehicle.load(EXAMPLE)
    spec = ride.RunSpec(timestep_s=0.002, duration_s=0.6)
    prep = ride.prepare(example, spec)
    largest = bushing_step.largest_scalable_step()
    assert prep.model.opt.timestep == prep.spec.timestep_s == largest
    assert largest * 2 * math.pi * bushing_step.BAND_FLOOR_HZ == pytest.approx(bushing_step.ACCURATE_OMEGA_DT)
    assert prep.nstep == int(round(0.6 / largest))
    from ridesim import notes

    said = notes.take()
    assert any("the 2 ms step would put their modes below 100 Hz" in n for n in said), said
    rigid = vehicle.load()
    for a in ("front", "rear"):
        rigid = rigid.with_axle(replace(rigid.axle(a), bushings={}))
    plain = ride.prepare(rigid, ride.RunSpec(timestep_s=0.002, duration_s=0.6, tyre="envelope"))
    assert plain.model.opt.timestep == 0.002
    assert np.isfinite(prep.initial_state).all()
    r = cli("simulate", "--vehicle", str(EXAMPLE), "--timestep", "0.002", "--duration", "0.6", "--json")
    assert r.returncode == 0, r.stderr
    assert "ridesim: note: " in r.stderr and "running at 1.19 ms" in r.stderr, r.stderr


@pytest.mark.parametrize("path", [None, EXAMPLE], ids=["builtin", "force_elements"])
def test_the_fit_is_the_cars_whichever_run_makes_it(own_caches, path):
    """A run fits its bushings on a copy of its own model (no second build): whether that run is
    the car's first (its model solved in place by the statics) or a later one, on whatever road,
    speed and textures, the armature is bitwise the one fitted on the car's flat-road model at the
    design speed, built afresh."""
    from ridesim.model import builder
    from ridesim.roads.specs import road_from_spec
    from ridesim.vehicle import reader as vehicle

    car = vehicle.load(path)
    step = 0.0008
    runs = [("bar", 40.0, False), ("iso8608:class=C", 72.0, False), ("bar", 15.0, True), (None, 100.0, False)]
    fits = []
    for i, (road, kph, textures) in enumerate(runs):
        if i == 0:
            own_caches()  # the first run: no equilibrium yet, its model is the one the statics solved
        ride._BUSHING_FITS.clear()
        _, eq = ride._run_model(car, None, road_from_spec(road) if road else None, kph / 3.6, textures, step)
        fits.append(ride._BUSHING_FITS[(ride._equilibrium_key(car, None), step)])
    fresh = builder.build(car, eq.preloads)[0].compile()
    before = fresh.dof_armature.copy(), fresh.tendon_armature.copy()
    assert bushing_step.fit(fresh, step) is not None
    want = fresh.dof_armature - before[0], fresh.tendon_armature - before[1]
    assert want[0].sum() + want[1].sum() > 1.0  # kg (kg m^2): the cars' bushing modes are too fast for 0.8 ms
    for got in fits:
        assert np.array_equal(got[0], want[0]) and np.array_equal(got[1], want[1])
