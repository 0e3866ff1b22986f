"""Seats with occupants: the cushion model against its closed form, the car's mass kept, the
seat's own transmissibility in the car, SEAT in the outputs, and bad [seats] tables."""
from __future__ import annotations

import json

import mujoco
import numpy as np
import pytest

from hostile import assert_refused, run_main
from ridesim.seats.cushion import G, CushionSeat
from ridesim.vehicle import reader as vehicle

SEAT = {"model": "cushion", "cushion_stiffness_n_per_mm": 80.0, "cushion_damping_ns_per_m": 500.0,
        "frame_mass_kg": 2.0, "occupant_mass_kg": 55.0, "occupant_rigid_fraction": 0.2, "occupant_hz": 5.0,
        "occupant_damping_ratio": 0.475}


def _table(position: str, values: dict) -> str:
    return f"\n[seats.{position}]\n" + "".join(
        f"{k} = {json.dumps(v)}\n" for k, v in values.items())


@pytest.fixture(scope="module")
def plain_text(exported_text) -> str:
    """The built-in car's file without any [seats] table (whatever the built-in car has)."""
    v = vehicle.parse(exported_text)
    import tomli_w

    d = v.to_dict()
    d.pop("seats", None)
    return tomli_w.dumps(d)


@pytest.fixture(scope="module")
def seated(plain_text, tmp_path_factory):
    folder = tmp_path_factory.mktemp("seated")
    text = plain_text + _table("driver", SEAT) + _table("vip", {**SEAT, "occupant_mass_kg": 45.0})
    path = folder / "seated.toml"
    path.write_text(text)
    return path, vehicle.load(path)


def _rigid_floor_response(s: CushionSeat, f: float, dt: float = 1e-4) -> complex:
    """x_seat / x_floor of the MuJoCo seat on a rigid floor moving A sin(2 pi f t), in the floor's
    frame: the floor's acceleration a_f enters as gravity -g - a_f (set at each step's midpoint; RK4),
    the seat surface's travel q on its slide is relative, x_seat = x_floor + q (last 4 periods).
    12 periods, but at most 4 after 2 s: the start's transient is gone after ~1 s whatever f (at
    1 Hz, 6 periods give the closed form to 6e-10, 12 to 5e-10; measured)."""
    spec = mujoco.MjSpec()
    spec.option.timestep, spec.option.integrator = dt, mujoco.mjtIntegrator.mjINT_RK4
    s.add(spec, spec.worldbody, "driver")
    model = spec.compile()
    data = mujoco.MjData(model)
    amp, w = 1e-3, 2 * np.pi * f
    periods = min(12, 4 + int(np.ceil(2.0 * f)))
    n = int(round(periods / (f * dt)))
    t = np.arange(1, n + 1) * dt
    q = np.empty(n)
    adr = model.joint("seat_cushion_driver").qposadr[0]
    for k in range(n):
        model.opt.gravity[2] = -G + amp * w**2 * np.sin(w * (k + 0.5) * dt)  # -g - a_f
        mujoco.mj_step(model, data)
        q[k] = data.qpos[adr]
    tail = t > t[-1] - 4 / f
    basis = np.column_stack([np.sin(w * t[tail]), np.cos(w * t[tail]), np.ones(tail.sum())])
    c = np.linalg.lstsq(basis, q[tail], rcond=None)[0]
    return 1.0 + (c[0] + 1j * c[1]) / amp


@pytest.mark.parametrize("f", [1.0, 3.0, 4.0, 6.0, 12.0])
def test_seat_model_on_a_rigid_floor_matches_its_closed_form(f):
    s = CushionSeat(**{k: v for k, v in SEAT.items() if k != "model"})
    got = _rigid_floor_response(s, f)
    want = complex(s.transmissibility(np.array([f]))[0])
    assert abs(got - want) / abs(want) < 0.01, (f, got, want)


def test_the_seat_is_static_at_zero_travel_and_the_car_keeps_its_mass(plain_text, seated):
    from ridesim.model import builder
    from ridesim.ride import run as ride

    _, v = seated
    bare = vehicle.parse(plain_text)
    masses = []
    for car in (bare, v):
        spec, _ = builder.build(car, textures=False)
        m = spec.compile()
        masses.append(float(m.body_subtreemass[0]))
    assert masses[1] == pytest.approx(masses[0], rel=1e-9)
    eq_bare, eq_seat = ride.equilibrium(bare), ride.equilibrium(v)
    for c in eq_bare.tyre_loads_n:  # same mass, same CG: the same static tyre loads
        assert eq_seat.tyre_loads_n[c] == pytest.approx(eq_bare.tyre_loads_n[c], abs=0.5)
    spec, _ = builder.build(v, eq_seat.preloads, textures=False)
    m = spec.compile()
    d = mujoco.MjData(m)
    d.qpos[:] = eq_seat.qpos
    for name in ("seat_cushion_driver", "occupant_driver"):
        assert abs(d.qpos[m.joint(name).qposadr[0]]) < 2e-4  # m: the springs' references carry the weight


def test_seat_transmissibility_in_the_car_peaks_at_3_to_6_hz(seated):
    from ridesim.rigs import four_post

    _, v = seated
    sig, band, _ = four_post.make_signal(v, "sweep", 1.0, (1.0, 20.0), "heave", 8.0, None)
    r = four_post.run(v, sig, band, "heave")
    for pos in ("driver", "vip"):
        t = r.seat[pos]
        assert 3.0 <= r.f[int(np.argmax(t))] <= 6.0 and t.max() > 1.3, pos
        s = v.seats[pos]
        closed = np.abs(s.transmissibility(r.f))
        assert np.max(np.abs(t / closed - 1)) < 0.05, pos  # the floor beneath it is its base
        assert r.seat_coherence[pos].min() > 0.95


def test_simulate_json_has_seat_and_the_sweep_outputs(seated, tmp_path):
    path, v = seated
    r = run_main("simulate", "--vehicle", path, "--duration", "1.0", "--json", "-o", "run.npz", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert set(out["seat"]) == {"driver", "vip"}
    for pos, m in out["seat"].items():
        assert m["a_w_floor"] == pytest.approx(out["iso2631_wk"][pos]["a_w"], rel=1e-12)  # the floor beneath
        assert m["seat_pct"] == pytest.approx(100 * m["a_w_seat"] / m["a_w_floor"])
        assert 0 < m["a_w_seat"]
    saved = np.load(tmp_path / "run.npz")
    assert saved["acc_seat_driver"].shape == saved["acc_driver"].shape
    from ridesim.ride import run as ride
    from ridesim.studies import sweep

    outputs = sweep.outputs_of(ride.simulate(v, ride.RunSpec(duration_s=0.5)))
    assert {"seat_pct.driver", "a_w_seat.driver", "seat_pct.vip", "a_w_seat.vip"} <= set(outputs)
    assert "seat_pct.passenger" not in outputs


def test_export_round_trip_keeps_the_seats(seated, tmp_path):
    _, v = seated
    again = vehicle.parse(v.to_toml())
    assert again.seats == v.seats


@pytest.mark.parametrize("table, fragments", [
    (_table("rear_left", SEAT), ["seats.rear_left", "unknown seat position", "driver, passenger, vip"]),
    (_table("driver", {**SEAT, "model": "foam"}), ["seats.driver.model", "'foam'", "cushion"]),
    (_table("driver", {**SEAT, "model": []}), ["seats.driver.model", "[]", "cushion"]),  # unhashable (fuzz)
    (_table("driver", {k: v for k, v in SEAT.items() if k != "occupant_hz"}), ["seats.driver", "occupant_hz"]),
    (_table("driver", {**SEAT, "cushion_stiffness_n_per_mm": -5.0}),
     ["seats.driver.cushion_stiffness_n_per_mm", "-5.0", "1..1000"]),
    (_table("driver", {**SEAT, "occupant_mass_kg": "heavy"}), ["seats.driver.occupant_mass_kg", "'heavy'"]),
    (_table("driver", {**SEAT, "occupant_rigid_fraction": 1.5}), ["occupant_rigid_fraction", "0..0.9"]),
    (_table("driver", {**SEAT, "stiffnes": 1.0}), ["seats.driver.stiffnes", "unknown key"]),
    ("\nseats = 3\n", ["seats", "a table"]),
])
def test_bad_seat_tables_are_refused(plain_text, tmp_path, table, fragments):
    path = tmp_path / "bad.toml"
    path.write_text(table + plain_text if table.startswith("\nseats =") else plain_text + table)
    r = run_main("vehicle", "check", path, cwd=tmp_path)
    assert_refused(r, str(path), *fragments)


def test_linear_modes_name_the_seats(seated):
    from ridesim.linear import model as linear
    from ridesim.ride import run as ride

    _, v = seated
    modes = linear.modes(linear.prepare(v, ride.RunSpec(tyre="envelope", duration_s=0.5)))
    seats = [m for m in modes if m.name.startswith("seat")]
    assert len(seats) == 4  # two seats, each a seat-surface and an occupant mode
    low = [m for m in seats if m.hz < 8.0]
    assert len(low) == 2 and all(3.0 < m.hz < 6.0 for m in low)
    assert {p for m in seats for p in m.name.removeprefix("seat ").split("+")} == {"driver", "vip"}
    assert sum(m.name.startswith("body flexible") for m in modes) == 7  # the seats are not body modes


def test_the_body_coupling_is_tuned_for_the_car_with_its_occupants(plain_text, seated):
    """The body-only model's core gives up the occupants' mass: a seatless twin's coupling (same body
    data) is not reused for it (a process that ran both once gave the seated car the wrong one)."""
    from ridesim.bodies import lumped
    from ridesim.model import builder

    _, v = seated
    bare = vehicle.parse(plain_text)
    coupling = lambda car: lumped.SOURCE.coupling(car, builder)  # noqa: E731
    assert coupling(bare) is not coupling(v)
    assert not np.allclose(coupling(bare).coefficients, coupling(v).coefficients)


def test_seats_on_an_fe_body_are_refused(plain_text, tmp_path):
    import tomllib

    import tomli_w

    doc = tomllib.loads(plain_text + _table("driver", SEAT))
    doc["body"]["flex"] = {"source": "fe", "modes_file": "body.npz"}
    for axle in doc["axles"].values():
        axle["tyre"]["model"] = "envelope"
    path = tmp_path / "fe.toml"
    path.write_text(tomli_w.dumps(doc))
    assert_refused(run_main("vehicle", "check", path, cwd=tmp_path), str(path), "seats", "body.flex.source")
