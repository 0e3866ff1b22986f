"""[O] The powertrain on its mounts, against independent truths.

- each built-in mount on the MuJoCo rig (sine excitation, steady state) against its closed form:
  dynamic stiffness within 3 %, loss angle within 2 deg, 0.5-50 Hz; the rubber mount's fit meets
  the ratio and angle its file asks for; the hydromount's loss angle peaks at 5-20 Hz; at the
  rigid ring's 0.8 ms step, fit to it as a run is, the rig still gives the closed form;
- the six modes with the body held, from the compiled car, against a 6 x 6 eigen-solution typed
  in here from the vehicle file's numbers (M = diag(m, m, m, I), K = sum T^T k T);
- the car's mass, CG and inertia with the powertrain equal those without it, Table 14 holds,
  and the design position is at rest on the mounts;
- bad [powertrain] tables: one line naming the key, exit 2.
"""
from __future__ import annotations

import tomllib
from dataclasses import replace
from importlib import resources

import mujoco
import numpy as np
import pytest
import scipy.linalg
import tomli_w
from scipy.spatial.transform import Rotation

from ridesim import powertrain
from ridesim.errors import UserError
from ridesim.model import builder, modal
from ridesim.powertrain import assembly
from ridesim.tyres import TYRES
from ridesim.vehicle import reader as vehicle

TABLE14_TEST_HZ = (22.10, 24.04, 27.88, 35.42, 42.30, 47.90, 56.72)


@pytest.fixture(scope="module")
def doc() -> dict:
    return tomllib.loads(resources.files("ridesim").joinpath("data", "paper_sedan.toml").read_text())


@pytest.fixture(scope="module")
def car(builtin):
    return builder.build(builtin, textures=False)[0].compile()


@pytest.fixture(scope="module")
def sweeps(builtin):
    return {m.name: powertrain.sweep(m) for m in builtin.powertrain.mounts}


def test_the_rig_measures_the_closed_form(sweeps):
    for name, s in sweeps.items():
        k, rig = np.array(s["dynamic_stiffness_n_per_mm"]), np.array(s["rig_dynamic_stiffness_n_per_mm"])
        assert s["frequency_hz"][0] == 0.5 and s["frequency_hz"][-1] == 50.0
        assert np.max(np.abs(rig / k - 1.0)) < 0.03, name
        assert np.max(np.abs(np.array(s["rig_loss_angle_deg"]) - s["loss_angle_deg"])) < 2.0, name


def test_the_mounts_fit_to_a_run_s_step_give_the_closed_form(builtin):
    """At 0.8 ms: within 0.07 % and 0.04 deg measured (unfit, the step's implicit dampers put the
    hydromount 2 % off at 12-14 Hz); a step too coarse for a fluid column is one line naming it."""
    step = TYRES["rigid_ring"].timestep_s
    for m in builtin.powertrain.mounts:
        model = powertrain.MOUNTS[m.model]
        k, rig = model.stiffness(m, 2, assembly.RIG_FREQUENCIES_HZ), assembly.rig(m, model, 2, step_s=step)
        assert np.max(np.abs(np.abs(rig) / np.abs(k) - 1.0)) < 0.002, m.name
        assert np.max(np.abs(np.degrees(np.angle(rig / k)))) < 0.1, m.name
    with pytest.raises(UserError, match=r"^<b>: powertrain\.mounts \(engine_right\)\.track_damping_ns_per_m: the 20 ms "
                                        r"step does not resolve the fluid column .* expected a step below 11\.2 ms"):
        powertrain.fit_step(builder.build(builtin, textures=False)[0].compile(), builtin.powertrain, 0.02, "<b>")


def test_the_hydromount_loss_angle_peaks_against_engine_bounce(sweeps, doc):
    hydro = next(m for m in doc["powertrain"]["mounts"] if m["model"] == "hydro")
    s = sweeps[hydro["name"]]
    for key in ("loss_angle_deg", "rig_loss_angle_deg"):
        loss = np.array(s[key])
        peak = int(np.argmax(loss))
        assert 5.0 <= s["frequency_hz"][peak] <= 20.0, key
        assert loss[peak] - max(loss[0], loss[-1]) >= 20.0, key
    # dynamic hardening above the peak: 2-3 x the static rate (reference/ride_components.md)
    k = np.array(s["dynamic_stiffness_n_per_mm"])
    assert 2.0 <= k[-1] / k[0] <= 3.0


def test_the_rubber_fit_gives_what_the_file_asks(builtin, doc):
    for m, d in zip(builtin.powertrain.mounts, doc["powertrain"]["mounts"]):
        if d["model"] != "rubber":
            continue
        for axis in range(3):
            k = powertrain.MOUNTS["rubber"].stiffness(m, axis, np.array(d["fit_hz"]))
            k0 = d["stiffness_n_per_mm"][axis] * 1e3
            np.testing.assert_allclose(np.abs(k) / k0, d["dynamic_ratio"], rtol=1e-5)
            np.testing.assert_allclose(np.degrees(np.angle(k)), d["loss_angle_deg"], atol=1e-4)


def _by_hand(doc) -> tuple[np.ndarray, np.ndarray]:
    """M and K of the rigid powertrain about its CG from the vehicle file's numbers."""
    p = doc["powertrain"]
    (ixx, iyy, izz), (ixy, ixz, iyz) = p["inertia_kgm2"], p.get("inertia_products_kgm2", [0, 0, 0])
    m = np.zeros((6, 6))
    m[:3, :3] = p["mass_kg"] * np.eye(3)
    m[3:, 3:] = [[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]]
    k = np.zeros((6, 6))
    for mt in p["mounts"]:
        rates = np.array(mt["stiffness_n_per_mm"], float) * 1e3
        if mt["model"] == "hydro":  # the fluid path's static share: k1 and k2 in series
            k1, k2 = mt["chamber_stiffness_n_per_mm"] * 1e3, mt["bellows_stiffness_n_per_mm"] * 1e3
            rates[2] += k1 * k2 / (k1 + k2)
        r = (np.array(mt["position_mm"]) - np.array(p["cg_mm"])) * 1e-3
        skew = np.array([[0, -r[2], r[1]], [r[2], 0, -r[0]], [-r[1], r[0], 0]])
        axes = Rotation.from_euler("xyz", mt.get("axes_deg", [0, 0, 0]), degrees=True).as_matrix()
        t = np.hstack([axes.T, -axes.T @ skew])  # displacement u + theta x r along each axis
        k += t.T @ np.diag(rates) @ t
    return m, k


def test_powertrain_modes_match_a_six_by_six_by_hand(car, doc):
    rows = powertrain.modes(car)
    m, k = _by_hand(doc)
    lam, vec = scipy.linalg.eigh(k, m)
    want = np.sqrt(lam) / (2 * np.pi)
    got = np.array([r["hz"] for r in rows])
    np.testing.assert_allclose(got, want, rtol=0.01)
    energy = np.abs(vec * (m @ vec))
    main = ["fore-aft", "lateral", "bounce", "roll", "pitch", "yaw"]
    assert sorted(r["name"] for r in rows) == sorted(main)
    for j, r in enumerate(rows):  # each named by its largest energy share, where that is clear
        if energy[:, j].max() > 0.6 * energy[:, j].sum():
            assert r["name"] == main[int(np.argmax(energy[:, j]))], (r, energy[:, j])
    # where the ride-components note places them: 5-16 Hz, bounce 8-12 Hz
    assert 5.0 < got.min() and got.max() < 16.0
    assert 8.0 <= next(r["hz"] for r in rows if r["name"] == "bounce") <= 12.0


def test_turned_mount_frames_give_the_hand_six_by_six_too(doc, tmp_path):
    """The built-in mounts all have axes_deg = 0: the same car with each mount frame turned
    (extrinsic x-y-z degrees) against the hand solution that turns them with scipy."""
    d = tomllib.loads(tomli_w.dumps(doc))
    for i, m in enumerate(d["powertrain"]["mounts"]):
        m["axes_deg"] = [10.0 * (i + 1), -25.0 + 7.0 * i, 40.0 - 15.0 * i]
    for axle in d["axles"].values():  # the .tir beside the built-in file, by absolute path
        axle["tyre"]["property_file"] = str(resources.files("ridesim").joinpath("data", axle["tyre"]["property_file"]))
    v = vehicle.parse(tomli_w.dumps(d), str(tmp_path / "turned.toml"))
    got = np.array([r["hz"] for r in powertrain.modes(builder.build(v, textures=False)[0].compile())])
    m, k = _by_hand(d)
    np.testing.assert_allclose(got, np.sqrt(scipy.linalg.eigh(k, m, eigvals_only=True)) / (2 * np.pi), rtol=0.01)


def _sprung(model: mujoco.MjModel) -> tuple[float, np.ndarray, np.ndarray]:
    """Mass, CG and inertia about it (world axes) of the chassis subtree at the design pose."""
    d = mujoco.MjData(model)
    mujoco.mj_forward(model, d)
    ch = model.body("chassis").id
    ids = [i for i in range(model.nbody) if model.body_rootid[i] == ch]
    m = model.body_mass[ids]
    com = m @ d.xipos[ids] / m.sum()
    inertia = np.zeros((3, 3))
    for i in ids:
        r = d.ximat[i].reshape(3, 3)
        x = d.xipos[i] - com
        inertia += r @ np.diag(model.body_inertia[i]) @ r.T + model.body_mass[i] * (x @ x * np.eye(3) - np.outer(x, x))
    return float(m.sum()), com, inertia


def test_the_car_weighs_and_balances_as_without_a_powertrain(builtin, car):
    without = builder.build(replace(builtin, powertrain=None), textures=False)[0].compile()
    (m1, c1, i1), (m0, c0, i0) = _sprung(car), _sprung(without)
    assert abs(m1 / m0 - 1.0) < 1e-12
    np.testing.assert_allclose(c1, c0, atol=1e-9)
    np.testing.assert_allclose(i1, i0, atol=1e-7 * np.abs(i0).max())
    # the body's free-free modes (the structure without its powertrain) are still Table 14's
    np.testing.assert_allclose([x.model_hz for x in modal.modes(builtin)], TABLE14_TEST_HZ, rtol=1e-6)


def test_the_design_position_is_at_rest_on_the_mounts(builtin):
    spec, _ = builder.build(builtin, textures=False)
    spec.delete(spec.joint("chassis_free"))  # the body held where the builder puts it
    model = spec.compile()
    d = mujoco.MjData(model)
    mujoco.mj_forward(model, d)
    dofs = [model.jnt_dofadr[model.joint(n).id] for n in powertrain.assembly.JOINTS]
    f = d.qfrc_passive[dofs] - d.qfrc_bias[dofs]  # the mounts' preloads against gravity
    assert np.abs(f[:3]).max() < 1e-6 * builtin.powertrain.mass_kg * 9.81
    assert np.abs(f[3:]).max() < 1e-6 * builtin.powertrain.mass_kg * 9.81


def _edit(doc: dict, change) -> str:
    d = tomllib.loads(tomli_w.dumps(doc))
    change(d["powertrain"])
    return tomli_w.dumps(d)


def _set(i: int, key: str, value):
    def change(p):
        p["mounts"][i][key] = value
    return change


BAD = {
    "two mounts": (lambda p: p.__setitem__("mounts", p["mounts"][:2]), "powertrain.mounts: found '2 mount(s)'"),
    "in a line": (lambda p: [m.__setitem__("position_mm", [1500.0 + 100 * i, 10.0 * i, 400.0])
                             for i, m in enumerate(p["mounts"])], "powertrain.mounts: found 'position_mm of every mount on one line'"),
    "unrestrained": (lambda p: [m.__setitem__("stiffness_n_per_mm", [0.0, 0.0, 200.0]) for m in p["mounts"]],
                     "powertrain.mounts: found 'rates that give the"),
    "negative rate": (_set(1, "stiffness_n_per_mm", [100.0, -5.0, 200.0]), "powertrain.mounts[1].stiffness_n_per_mm"),
    "nan rate": (_set(2, "damping_ns_per_m", float("nan")), "powertrain.mounts[2].damping_ns_per_m"),
    "no resonance": (_set(0, "track_damping_ns_per_m", 500.0), "powertrain.mounts[0].track_damping_ns_per_m"),
    "unknown model": (_set(3, "model", "foam"), "powertrain.mounts[3].model"),
    "a name with a slash": (_set(3, "name", "rear roll/x"), "powertrain.mounts[3].name"),
    "a mount far from the unit": (_set(3, "position_mm", [9000.0, 0.0, 300.0]), "powertrain.mounts[3].position_mm"),
}


@pytest.mark.parametrize("kind", list(BAD))
def test_bad_powertrain_is_one_line_naming_the_key(kind, doc):
    change, key = BAD[kind]
    with pytest.raises(vehicle.VehicleError) as err:
        vehicle.parse(_edit(doc, change), "bad.toml")
    msg = str(err.value)
    assert msg.startswith(f"bad.toml: {key}") and "\n" not in msg, msg


def test_bad_powertrain_exits_2_from_the_cli(doc, tmp_path, cli):
    path = tmp_path / "bad.toml"
    path.write_text(_edit(doc, BAD["no resonance"][0]))
    r = cli("vehicle", "check", path, cwd=tmp_path)
    assert r.returncode == 2 and r.stdout == "" and len(r.stderr.splitlines()) == 1, r.stderr
    assert "track_damping_ns_per_m" in r.stderr


def test_mounts_too_stiff_for_the_step_are_refused_before_the_run(doc, tmp_path, cli):
    """Mounts of 1e5 N/mm put the powertrain's modes near 400 Hz: at 0.8 ms (2 pi f h ~ 2) the run
    diverged and blamed the body; the run now refuses them, naming the mounts' rates."""
    def stiff(p):
        for m in p["mounts"]:
            m["stiffness_n_per_mm"] = [1e5, 1e5, 1e5]
    path = tmp_path / "stiff.toml"
    path.write_text(_edit(doc, stiff))
    r = cli("simulate", "--vehicle", path, "--duration", "1", "-o", tmp_path / "run.npz", cwd=tmp_path)
    errors = [line for line in r.stderr.splitlines() if line.startswith("ridesim: error:")]
    assert r.returncode == 2 and len(errors) == 1 and "Traceback" not in r.stderr, r.stderr
    assert "powertrain.mounts: stiffness_n_per_mm" in errors[0] and not (tmp_path / "run.npz").exists()


def test_mount_and_modal_json(cli, tmp_path, car):
    r = cli("mount", "gearbox_left", "--json", "--plot", tmp_path / "m.png", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    import json

    out = json.loads(r.stdout)
    assert {"frequency_hz", "dynamic_stiffness_n_per_mm", "loss_angle_deg", "rig_dynamic_stiffness_n_per_mm",
            "rig_loss_angle_deg"} <= set(out) and (tmp_path / "m.png").stat().st_size > 0
    r = cli("modal", "--powertrain", "--json", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    np.testing.assert_allclose([m["hz"] for m in json.loads(r.stdout)["powertrain_modes"]],
                               [m["hz"] for m in powertrain.modes(car)], rtol=1e-9)
    r = cli("mount", "nope", cwd=tmp_path)
    assert r.returncode == 2 and "engine_right" in r.stderr


def test_mount_axes_are_scipys_extrinsic_xyz():
    """The mount frame without scipy on the run's path: the same matrix as scipy's Rotation."""
    from scipy.spatial.transform import Rotation

    from ridesim.powertrain.base import euler_xyz

    rng = np.random.default_rng(3)
    for deg in rng.uniform(-360, 360, (20, 3)):
        np.testing.assert_allclose(euler_xyz(deg), Rotation.from_euler("xyz", deg, degrees=True).as_matrix(),
                                   atol=1e-12)
