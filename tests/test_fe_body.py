"""[G] The body from the user's own FE modes (NPZ, Nastran OP2 + BDF), against truths built here.

- the beam element against the analytic free-free beam (beta L = 4.730, 7.853, 10.996);
- a beam-frame car body (ridesim.examples.fe_frame) written as NPZ and as OP2 + BDF (pyNastran;
  rear grids in a rotated local system, mm-t-s units), imported: every kept mode's
  compiled-model frequency within 1 % of the frame's own eigensolve, MAC >= 0.95 at the
  attachment nodes; the same from free vibration of the compiled model (one
  mode excited at a time: period, shape and decay); mass, CG and inertia within 0.5 %;
- the built-in lumped body exported (`ridesim body export-npz`) and brought back as an
  FE body: the paper's ride test gives the lumped car's mean RMSI within 1 % on the rigid
  ring (0.8 ms, implicitfast) and on the envelope tyre; the same for the examples' cars;
- the full car with the beam-frame body runs the paper's test on the rigid ring, and its
  linearised step has no growing mode;
- bad input: one line, exit 2, nothing written.
"""
from __future__ import annotations

import json
import sys
import tomllib
from importlib import resources
from pathlib import Path

import mujoco
import numpy as np
import pytest
import tomli_w

from ridesim import cli
from ridesim.bodies import fe_modes, fe_ritz, lumped as lumped_body
from ridesim.examples import fe_frame
from ridesim.model import builder, modal
from ridesim.tyres import TYRES
from ridesim.ride import run as ride
from ridesim.vehicle import reader as vehicle

N_FILE_MODES = 22  # 6 rigid + 16 elastic written to the files
MAX_HZ = 80.0  # the vehicles keep the modes up to here (10 elastic modes)
ZETA = [0.01 + 0.004 * j for j in range(10)]  # the NPZ car's modal damping, one per kept mode


@pytest.fixture(scope="module")
def frame():
    return fe_frame.Frame()


@pytest.fixture(scope="module")
def files(frame, tmp_path_factory):
    """The frame's body as NPZ and as BDF + OP2, and a vehicle file for each."""
    d = tmp_path_factory.mktemp("fe")
    frame.write_npz(d / "body.npz", N_FILE_MODES)
    frame.write_nastran(d / "body.bdf", d / "body.op2", N_FILE_MODES)
    (d / "npz.toml").write_text(fe_frame.fe_vehicle_text(frame, "body.npz", max_hz=MAX_HZ, damping_ratio=ZETA))
    (d / "op2.toml").write_text(fe_frame.fe_vehicle_text(frame, "body.op2", grid_file="body.bdf",
                                                         length_unit="mm", max_hz=MAX_HZ))
    return d


def _body_model(v):
    spec, b = builder.build_body_only(v)
    return spec.compile(), b


# --- the beam element ------------------------------------------------------------------
def test_beam_element_matches_the_analytic_free_free_beam():
    beta_l, f = fe_frame.straight_beam_beta_l()
    assert np.all(f[:6] < 1e-2 * f[6])  # six rigid-body modes
    analytic = np.repeat([4.7300, 7.8532, 10.9956], 2)  # each bending mode twice (two planes, same I)
    assert np.allclose(beta_l[6:12], analytic, rtol=1e-3), beta_l[6:12]


# --- the imported body -----------------------------------------------------------------
@pytest.mark.parametrize("kind", ["npz", "op2"])
def test_imported_modes_match_the_fe_model(frame, files, kind, capsys):
    v = vehicle.load(files / f"{kind}.toml")
    modes = modal.modes(v)
    want = np.flatnonzero((frame.freq_hz > 1.0) & (frame.freq_hz <= MAX_HZ))
    assert [m.mode for m in modes] == list(want + 1)
    for m, i in zip(modes, want):
        assert abs(m.fe_hz / frame.freq_hz[i] - 1) < 1e-5  # the file held the frame's frequency
        assert abs(m.model_hz / frame.freq_hz[i] - 1) < 0.01, (m.mode, m.model_hz, frame.freq_hz[i])
        assert m.mac >= 0.95, (m.mode, m.mac)
    assert cli.main(["vehicle", "check", str(files / f"{kind}.toml")]) == 0
    assert "OK" in capsys.readouterr().out
    assert cli.main(["modal", "--vehicle", str(files / f"{kind}.toml"), "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)["modes"]
    assert {"mode", "fe_hz", "model_hz", "mac"} <= set(rows[0]) and len(rows) == len(want)


def test_free_vibration_of_the_compiled_body(frame, files):
    """Each kept mode excited alone in the compiled model (its own time step, gravity off):
    the node motion oscillates at the FE frequency, keeps the FE shape (MAC against the
    frame's own shape along the node slides) and decays at its own modal damping ratio.
    The start is the mode's own state in the model's DOFs: node slides u = phi along each
    slide, the modal DOFs p = T^-1 e_j (q = T p, fe_ritz.elastic_split)."""
    v = vehicle.load(files / "npz.toml")
    model, b = _body_model(v)
    model.opt.gravity[:] = 0.0
    plan = b.body.plan
    slides = [n for k, rows in b.body.node_axes.items() for n in fe_ritz.slide_names(plan, k, rows)]
    qadr = np.array([model.jnt_qposadr[model.joint(n).id] for n in slides])
    padr = np.array([model.jnt_qposadr[model.joint(f"fe_coord_{i + 1}").id] for i in range(len(plan.kept.mode_id))])
    data = mujoco.MjData(model)
    for j, mid in enumerate(plan.kept.mode_id):
        # the frame's own shape (not the file's) along the model's node slides
        shape = np.concatenate([rows @ frame.phi[mid - 1][k, :6] for k, rows in b.body.node_axes.items()])
        mujoco.mj_resetData(model, data)
        amp = 1e-3 / np.abs(shape).max()  # 1 mm at the largest node motion
        data.qpos[padr] = np.linalg.solve(b.body.coords, amp * np.eye(len(padr))[j])
        data.qpos[qadr] = amp * shape
        n = int(round(0.6 / model.opt.timestep))
        u = np.zeros((n, len(qadr)))
        for s in range(n):
            mujoco.mj_step(model, data)
            u[s] = data.qpos[qadr]
        t = (np.arange(n) + 1) * model.opt.timestep
        y = u @ shape
        up = np.flatnonzero((y[:-1] < 0) & (y[1:] >= 0))
        tc = t[up] - y[up] * (t[up + 1] - t[up]) / (y[up + 1] - y[up])
        f_meas = (len(tc) - 1) / (tc[-1] - tc[0])
        f_fe = frame.freq_hz[mid - 1]
        assert abs(f_meas / f_fe - 1) < 0.01, (mid, f_meas, f_fe)
        i_peak = np.argmax(np.abs(y[: len(y) // 4]))
        mac = (u[i_peak] @ shape) ** 2 / ((u[i_peak] @ u[i_peak]) * (shape @ shape))
        assert mac >= 0.95, (mid, mac)
        peaks = np.array([np.abs(y[a:c]).max() for a, c in zip(up[:-1], up[1:])])
        zeta = np.log(peaks[0] / peaks[-1]) / (2 * np.pi * (len(peaks) - 1))
        assert abs(zeta / ZETA[j] - 1) < 0.1, (mid, zeta, ZETA[j])


def test_a_sensor_on_the_core_reads_its_node_s_elastic_motion(frame, files):
    """A sensor whose node carries nothing else rides on the core: in each kept mode alone (the
    modal DOFs p = T^-1 e_j, q = e_j) the elastic tendons ``elastic_<sensor>_x|y|z`` read the
    frame's own mode shape at the sensor's node (its translation, body axes); the run adds their
    rates, turned to the world, to the site's velocity (ride.run.world_velocity)."""
    v = vehicle.load(files / "npz.toml")
    model, b = _body_model(v)
    plan = b.body.plan
    on_core = [s for s in v.sensors if plan.point_node[f"sensors.{s}"] in plan.sensor_nodes]
    assert on_core and all(model.site(f"sensor_{s}").bodyid == model.body("chassis").id for s in on_core)
    padr = np.array([model.jnt_qposadr[model.joint(f"fe_coord_{i + 1}").id] for i in range(len(plan.kept.mode_id))])
    data = mujoco.MjData(model)
    for j, mid in enumerate(plan.kept.mode_id):
        data.qpos[:] = model.qpos0
        data.qpos[padr] = np.linalg.solve(b.body.coords, np.eye(len(padr))[j])
        mujoco.mj_kinematics(model, data)
        mujoco.mj_tendon(model, data)
        for s in on_core:
            want = frame.phi[mid - 1][plan.point_node[f"sensors.{s}"], :3]
            got = [data.ten_length[model.tendon(f"elastic_{s}_{a}").id] for a in "xyz"]
            assert np.allclose(got, want, rtol=1e-9, atol=1e-12 * np.abs(frame.phi[mid - 1]).max()), (mid, s)


def test_the_run_s_velocity_of_a_sensor_on_the_core_is_its_point_s(files):
    """ride.run.world_velocity of such a sensor (the site's velocity plus R times its node's elastic
    velocity) against a central difference of where the point is (the site plus R times its node's
    elastic displacement) along a random velocity of the whole car, modal DOFs included (at the
    undeformed state, where the core's turn times the deflection, which the run leaves out, is 0)."""
    v = vehicle.load(files / "npz.toml")
    model = ride.prepare(v, ride.RunSpec(duration_s=0.3)).model
    plan = fe_ritz.plan(v, builder)
    on_core = [s for s in v.sensors if plan.point_node[f"sensors.{s}"] in plan.sensor_nodes]
    rng = np.random.default_rng(7)
    data = mujoco.MjData(model)
    data.qpos[:] = model.qpos0
    data.qvel[:] = rng.normal(0.0, 0.05, model.nv)
    mujoco.mj_forward(model, data)
    rot = ride._rotations(ride._sensor(model, data.sensordata[None], "chassis_quat"))

    def where(q, s):
        d = mujoco.MjData(model)
        d.qpos[:] = q
        mujoco.mj_kinematics(model, d)
        mujoco.mj_tendon(model, d)
        u = [d.ten_length[model.tendon(f"elastic_{s}_{a}").id] for a in "xyz"]
        return d.site(f"sensor_{s}").xpos + d.body("chassis").xmat.reshape(3, 3) @ np.array(u)

    eps = 1e-6
    for s in on_core:
        qp, qm = model.qpos0.copy(), model.qpos0.copy()
        mujoco.mj_integratePos(model, qp, data.qvel, eps)
        mujoco.mj_integratePos(model, qm, data.qvel, -eps)
        fd = (where(qp, s) - where(qm, s)) / (2 * eps)
        got = ride.world_velocity(model, data.sensordata[None], f"vel_{s}", rot)[0]
        assert np.abs(got - fd).max() < 1e-6 * np.abs(fd).max(), (s, got, fd)


@pytest.mark.parametrize("kind", ["npz", "op2"])
def test_body_mass_cg_inertia_are_the_fe_models(frame, files, kind):
    """The compiled body's mass, CG and inertia (summed here over its bodies) against the
    frame's nodal masses."""
    v = vehicle.load(files / f"{kind}.toml")
    model, _ = _body_model(v)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    ch = model.body("chassis").id
    rot = data.xmat[ch].reshape(3, 3)
    ids = [i for i in range(model.nbody) if model.body_rootid[i] == ch]
    m = model.body_mass[ids]
    x = np.array([rot.T @ (data.xipos[i] - data.xpos[ch]) for i in ids])
    cg = m @ x / m.sum()
    inertia = np.zeros((3, 3))
    for i, mi, xi in zip(ids, m, x):
        r = rot.T @ data.ximat[i].reshape(3, 3)
        d = xi - cg
        inertia += r @ np.diag(model.body_inertia[i]) @ r.T + mi * (d @ d * np.eye(3) - np.outer(d, d))
    m_fe, cg_fe, i_fe = frame.rigid()
    # the body alone gives up the powertrain, which hangs on its mounts in the car (the frame's
    # masses are the whole body, as body.mass_kg is): it and the bodies together are the frame
    m_all, cg, inertia = fe_modes.with_powertrain(m.sum(), cg, inertia, v.powertrain)
    assert abs(m_all / m_fe - 1) < 0.005
    assert np.linalg.norm(cg - cg_fe) < 0.005 * np.linalg.norm(cg_fe)
    assert np.abs(inertia - i_fe).max() < 0.005 * np.abs(i_fe).max()
    assert np.allclose(np.diag(inertia), np.diag(i_fe), rtol=0.005)


# --- the full car ----------------------------------------------------------------------
EXAMPLES = Path(__file__).resolve().parents[1] / "docs" / "examples"


def _ring_tyres(doc: dict) -> None:
    """Give a vehicle document the built-in car's rigid-ring tyres (its .tir files, by path)."""
    base = tomllib.loads(resources.files("ridesim").joinpath("data/paper_sedan.toml").read_text())
    for name, axle in doc["axles"].items():
        axle["tyre"] = dict(base["axles"][name]["tyre"])


def _lumped_as_fe(tmp_path: Path, source: Path | None = None, ring: bool = False) -> tuple[Path, Path]:
    """A vehicle file (the built-in car, or ``source``) and the same car with its lumped body
    brought back from `ridesim body export-npz`: every body-side hardpoint on its corner's
    mount lump, each sensor on its lump (by id); both without seats. ``ring``: both on the
    built-in car's rigid-ring tyres. Returns (lumped file, FE file)."""
    builtin = resources.files("ridesim").joinpath("data/paper_sedan.toml").read_text()
    doc = tomllib.loads(source.read_text() if source else builtin)
    doc.pop("seats", None)  # a seat stands on a body lump (ridesim.seats): an FE body has none
    if ring or source is None:
        _ring_tyres(doc)
        for axle in doc["axles"].values():  # the .tir beside the built-in file, by absolute path
            axle["tyre"]["property_file"] = str(resources.files("ridesim").joinpath("data",
                                                                                   axle["tyre"]["property_file"]))
    lumped = tmp_path / "lumped.toml"
    lumped.write_text(tomli_w.dumps(doc))
    assert cli.main(["body", "export-npz", "--vehicle", str(lumped), str(tmp_path / "lumps.npz")]) == 0
    doc["body"]["flex"] = fe_frame.lumped_fe_flex(doc, lumped_body.layout(vehicle.load(lumped)))
    path = tmp_path / "fe.toml"
    path.write_text(tomli_w.dumps(doc))
    return lumped, path


@pytest.mark.parametrize("tyre", ["rigid_ring", "envelope"])
def test_lumped_body_round_trip_gives_the_lumped_cars_ride(builtin, tmp_path, tyre):
    """The built-in car's lumped body (its bushings, powertrain mounts and all) as FE modes (all
    15 elastic modes, six rigid ones dropped) in the modal-coordinate model: the paper's test,
    at the model's own step, gives the lumped car's mean RMSI within 1 % on either tyre (the
    rigid ring: 0.8 ms, implicitfast). The bushings strain with the mount lump's rotation,
    which the FE node passes on through its hinges (without them: 1.4 % off on the ring)."""
    lumped_path, path = _lumped_as_fe(tmp_path)
    v = vehicle.load(path).with_tyre_model(tyre)
    modes = modal.modes(v)
    assert len(modes) == 15
    for m in modes[:7]:  # Table 14's seven (the other eight share one frequency: no unique shape)
        assert abs(m.model_hz / m.fe_hz - 1) < 0.01 and m.mac >= 0.95
    fe_run = ride.simulate(v)
    lumped = ride.simulate(vehicle.load(lumped_path).with_tyre_model(tyre))
    assert fe_run.spec["timestep_s"] == lumped.spec["timestep_s"] == builder.timestep(v)
    want = lumped.rmsi_means()
    for p, val in fe_run.rmsi_means().items():
        assert abs(val / want[p] - 1) < 0.01, (p, val, want[p])
    assert fe_run.max_link_violation_m < 1e-4


def test_the_car_with_the_beam_frame_body_runs_the_paper_test(files):
    v = vehicle.load(files / "op2.toml")
    assert all(ax.tyre.model == "rigid_ring" for ax in v.axles.values())  # the built-in car's tyre
    r = ride.simulate(v)
    rmsi = r.rmsi_means()
    assert all(np.isfinite(x) and 0.005 < x < 2.0 for x in rmsi.values()), rmsi
    assert r.max_link_violation_m < 1e-4  # links and node equalities hold
    # the front seats feel the flexible body: its modes are in the seat signals
    acc = r.acc["driver"][:, 2]
    spec = np.abs(np.fft.rfft(acc - acc.mean()))
    hz = np.fft.rfftfreq(len(acc), r.t[1] - r.t[0])
    assert spec[(hz > 15) & (hz < 90)].sum() > 0.2 * spec[hz < 90].sum()


def test_the_fe_car_on_the_ring_has_no_growing_mode(files):
    """The linearised step of the beam-frame car on the rigid ring at its settled state at
    40 km/h (mjd_transitionFD, the model's own 0.8 ms step, implicitfast): no oscillatory
    eigenvalue outside the unit circle. (0.01 kg node bodies gave one at +10 to +22 1/s.)"""
    v = vehicle.load(files / "npz.toml")
    prep = ride.prepare(v, ride.RunSpec())
    m = prep.model
    assert m.opt.integrator == mujoco.mjtIntegrator.mjINT_IMPLICITFAST and m.opt.timestep == TYRES["rigid_ring"].timestep_s
    d = mujoco.MjData(m)
    mujoco.mj_setState(m, d, prep.initial_state, mujoco.mjtState.mjSTATE_FULLPHYSICS)
    mujoco.mj_setState(m, d, prep.control[0, 0], prep.control_spec)
    mujoco.mj_forward(m, d)
    a = np.zeros((2 * m.nv + m.na, 2 * m.nv + m.na))
    mujoco.mjd_transitionFD(m, d, 1e-6, 1, a, None, None, None)
    s = np.log(np.linalg.eigvals(a).astype(complex)) / m.opt.timestep
    oscillatory = s[np.abs(s.imag) > 2 * np.pi * 1.0]
    assert oscillatory.real.max() < 0.0, sorted(oscillatory.real)[-3:]


def test_node_slides_follow_what_hangs_on_each_node(files):
    """x, y, z where a part rides on a node (the strut rod on its ball joint, or on bushing
    slides that pass force), one slide along a link that ends on it, none where the five-link
    carrier hangs (three free slides and a ball pass no force): the beam-frame car, and the
    same with the force-element example's strut-top bushing."""
    doc = tomllib.loads((files / "npz.toml").read_text())
    plain = vehicle.parse(tomli_w.dumps(doc), str(files / "plain.toml"))
    bush = tomllib.loads((EXAMPLES / "sedan_force_elements.toml").read_text())["axles"]["front"]["bushings"]
    doc["axles"]["front"]["bushings"] = {"strut_top": bush["strut_top"]}
    bushed = vehicle.parse(tomli_w.dumps(doc), str(files / "bushed.toml"))
    for v in (plain, bushed):
        b = builder.build(v, textures=False)[1]
        node = {key: b.body.plan.point_node[key] for key in ("fr.strut_top", "fr.tie_rod_inner", "rr.spring_upper")}
        assert np.allclose(b.body.node_axes[node["fr.strut_top"]], np.eye(6))  # the strut turns with its node
        assert b.body.node_axes[node["fr.tie_rod_inner"]].shape == (1, 6)
        assert not b.body.node_axes[node["fr.tie_rod_inner"]][0, 3:].any()  # a link's end: a slide along it
        assert b.body.node_axes[node["rr.spring_upper"]].shape == (1, 6)  # the spring; its carrier rides free


@pytest.mark.parametrize("example, step_s", [("sla_sedan.toml", None), ("sedan_force_elements.toml", 0.0005)])
def test_fe_copies_of_the_examples_run_on_the_ring(tmp_path, example, step_s):
    """Double wishbones with anti-roll bars (sla_sedan) and McPherson/five-link with bushings,
    dampers and stops (sedan_force_elements), each with its lumped body brought back as an FE
    body, on the built-in car's rigid-ring tyres: the paper's test runs and gives the lumped
    car's mean RMSI within 2 % (measured: sla_sedan +0.5 to +1.0 %; sedan_force_elements -1.0
    to -1.4 %, the same at 0.25 ms, and 0.0 to -0.1 % on the envelope tyre; not explained yet,
    see docs/fe-body.md). (Run at 0.5 ms, chosen when its lower-arm bushing was refused at the
    ring's own 0.8 ms; bushing_step now fits it to 0.8 ms as well.)"""
    lumped, fe = _lumped_as_fe(tmp_path, EXAMPLES / example, ring=True)
    spec = ride.RunSpec(timestep_s=step_s)
    a, b = ride.simulate(vehicle.load(fe), spec), ride.simulate(vehicle.load(lumped), spec)
    assert a.spec["timestep_s"] == (step_s or TYRES["rigid_ring"].timestep_s)
    want = b.rmsi_means()
    for p, val in a.rmsi_means().items():
        assert abs(val / want[p] - 1) < 0.02, (p, val, want[p])
    assert a.max_link_violation_m < 1e-4


# --- the lump layout in the vehicle file -----------------------------------------------
def test_lumps_are_read_from_the_vehicle_file(exported_text):
    doc = tomllib.loads(exported_text)
    assert len(doc["body"]["flex"]["lumps"]) == 15
    doc["body"]["flex"]["lumps"][8]["mass_kg"] = 100.0  # the engine
    v = vehicle.parse(tomli_w.dumps(doc), "edited.toml")
    model, b = _body_model(v)
    assert model.body_mass[model.body("lump_engine").id] == 100.0
    del doc["body"]["flex"]["lumps"][0]
    with pytest.raises(vehicle.VehicleError, match="front_left_mount"):
        vehicle.parse(tomli_w.dumps(doc), "edited.toml")


# --- bad input -------------------------------------------------------------------------
def _bad(tmp_path: Path, frame, capsys, flex=None, text=None, **arrays) -> str:
    """Write an FE vehicle (NPZ with ``arrays`` overrides), run `ridesim simulate -o`: exit 2,
    one stderr line, no output file; returns the line."""
    if text is None:
        frame.write_npz(tmp_path / "body.npz", N_FILE_MODES, **arrays)
        text = fe_frame.fe_vehicle_text(frame, "body.npz", **(flex or {"max_hz": MAX_HZ}))
    (tmp_path / "car.toml").write_text(text)
    before = sorted(p.name for p in tmp_path.iterdir())
    code = cli.main(["simulate", "--vehicle", str(tmp_path / "car.toml"), "-o", str(tmp_path / "out.npz")])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and err[0].startswith("ridesim: error:"), err
    assert sorted(p.name for p in tmp_path.iterdir()) == before
    return err[0]


def test_bad_npz_files_are_refused(frame, tmp_path, capsys):
    phi = frame.phi[:N_FILE_MODES]
    assert "phi: found shape (22, 59, 6)" in _bad(tmp_path, frame, capsys, phi=phi[:, :-1])
    nan = phi.copy()
    nan[7, 3, 2] = np.nan
    assert "phi: found a non-finite value" in _bad(tmp_path, frame, capsys, phi=nan)
    assert "modal mass" in _bad(tmp_path, frame, capsys, phi=phi * 1000.0)  # e.g. mm shapes as m
    (tmp_path / "junk.npz").write_bytes(b"PK\x03\x04 this is not a zip archive")
    text = fe_frame.fe_vehicle_text(frame, "junk.npz")
    assert "cannot read it as an NPZ file" in _bad(tmp_path, frame, capsys, text=text)
    text = fe_frame.fe_vehicle_text(frame, "missing.npz")
    assert "missing.npz: cannot read the FE body file" in _bad(tmp_path, frame, capsys, text=text)


def test_bad_settings_are_refused(frame, tmp_path, capsys):
    line = _bad(tmp_path, frame, capsys, flex={"modes": [7, 99]})
    assert "body.flex.modes: mode 99 is not in" in line
    line = _bad(tmp_path, frame, capsys, flex={"max_hz": MAX_HZ, "node_tolerance_mm": 5.0})
    assert "axles.front.hardpoints.strut_top (fr corner)" in line and "12.0 mm away" in line
    freq = frame.freq_hz[:N_FILE_MODES].copy()
    freq[-1] = 400.0  # above 0.25 / 0.8 ms = 312 Hz (the ring's step), below 0.25 / 0.5 ms = 500 Hz
    line = _bad(tmp_path, frame, capsys, flex={"max_hz": 450.0}, freq_hz=freq)
    assert f"mode {N_FILE_MODES} at 400 Hz is above 312 Hz" in line and "0.8 ms time step" in line
    text = fe_frame.fe_vehicle_text(frame, "body.npz", max_hz=MAX_HZ).replace("mass_kg = 1027.0", "mass_kg = 1500.0")
    assert "body.mass_kg: found 1500 kg" in _bad(tmp_path, frame, capsys, text=text)
    # a powertrain mount's node named for a mount the car does not have
    line = _bad(tmp_path, frame, capsys, flex={"max_hz": MAX_HZ, "nodes": {"powertrain": {"no_such_mount": 1}}})
    assert "body.flex.nodes.powertrain.no_such_mount: not a body-side point of that group" in line
    assert "engine_right" in line  # the mounts it could name


def test_bad_nastran_input_is_refused(frame, files, tmp_path, capsys):
    (tmp_path / "body.bdf").write_text((files / "body.bdf").read_text())
    (tmp_path / "body.op2").write_bytes((files / "body.op2").read_bytes()[:3000])  # truncated
    text = fe_frame.fe_vehicle_text(frame, "body.op2", grid_file="body.bdf", max_hz=MAX_HZ)
    assert "cannot read it as a Nastran OP2 file" in _bad(tmp_path, frame, capsys, text=text)
    text = fe_frame.fe_vehicle_text(frame, "body.op2", max_hz=MAX_HZ)
    assert "body.flex.grid_file" in _bad(tmp_path, frame, capsys, text=text)


def test_without_pynastran_an_op2_body_says_what_to_install(files, cli, tmp_path):
    import subprocess

    code = ("import sys; sys.modules['pyNastran'] = None; from ridesim.cli import main; "
            f"sys.exit(main(['simulate', '--vehicle', {str(files / 'op2.toml')!r}, '-o', 'out.npz']))")
    r = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1, r.stderr
    assert "pip install 'ridesim[fe]'" in r.stderr
    assert not list(tmp_path.iterdir())
