"""[B] The generated MJCF and its flexible body, checked against independent truths.

- the repository's mjcf/ loads in stock MuJoCo and is exactly what the generator writes now;
- the body's free-free modes: Table 14 (typed in here from the paper, not read from the
  package), shapes by MAC against the intended shapes (M-orthonormalised here from scratch),
  torsion antisymmetric and bending symmetric; a second, time-domain check (free vibration,
  FFT peaks);
- mass, CG and inertia of the body against the vehicle file;
- quasi-static toe and camber of all four corners in MuJoCo against the [A] Newton-Raphson
  solver at the same measured stroke;
- closure of the linkage during the paper's cleat run, measured against the hardpoint
  link lengths;
- static equilibrium, and refusal (exit code 2, one line, no XML) of vehicles that cannot
  stand within the travel.
"""
from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import mujoco
import numpy as np
import pytest
import scipy.linalg

from ridesim.model import modal
from ridesim.ride import run as ride
from ridesim.vehicle import reader as vehicle
from ridesim.model import builder, statics, compiled as vehicle_model
from ridesim.seats import layout as seat

REPO = Path(__file__).resolve().parents[1]
G = 9.81

# Paper Table 14: body free-free modes (Hz), test column and the paper's own model column.
TABLE14_TEST_HZ = (22.10, 24.04, 27.88, 35.42, 42.30, 47.90, 56.72)
TABLE14_PAPER_MODEL_HZ = (22.60, 24.13, 27.05, 34.41, 43.38, 51.39, 63.66)
BENDING_MODES = (2,)  # 1-based; the others are torsion modes
# left/right lump pairs (mirror images) used to classify shapes as symmetric / antisymmetric
LUMP_PAIRS = (("front_left_mount", "front_right_mount"), ("rear_left_mount", "rear_right_mount"),
              ("front_left_end", "front_right_end"), ("rear_left_end", "rear_right_end"),
              ("driver", "passenger"), ("rear_left_seat", "vip"))
SIDE = {"fl": -1.0, "fr": 1.0, "rl": -1.0, "rr": 1.0}
AXLE = {"fl": "front", "fr": "front", "rl": "rear", "rr": "rear"}


# --- fixtures ---------------------------------------------------------------------------
@pytest.fixture(scope="module")
def vm(builtin):
    """The built-in car as `ridesim generate` builds it (settled)."""
    return vehicle_model.build_vehicle_model(builtin)


@pytest.fixture(scope="module")
def body(builtin):
    """The generated body alone (core + lumps + modal couplings): spec, builder state."""
    return builder.build_body_only(builtin)


def _mac(a: np.ndarray, b: np.ndarray) -> float:
    return float((a @ b) ** 2 / ((a @ a) * (b @ b)))


def _lump_dofs(model, lumps) -> np.ndarray:
    return np.array([model.jnt_dofadr[model.joint(f"flex_{l.name}").id] for l in lumps])


def _intended_shapes(model, body_builder, veh) -> np.ndarray:
    """The intended shapes, M-orthonormalised in Table 14 order, computed here from scratch.

    Raw shapes (the torsion/bending polynomials of the lump layout) -> Gram matrix in the
    lumps' effective mass (core condensed out, from MuJoCo's mass matrix) -> Cholesky:
    Phi = S R^-1 keeps the span of the first k shapes for every k (= Gram-Schmidt in the
    builder's priority order, coupling.ORTHONORMALISE_ORDER).
    """
    from ridesim.bodies import coupling

    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    m = np.zeros((model.nv, model.nv))
    mujoco.mj_fullM(model, data, m)
    dofs = _lump_dofs(model, body_builder.body.lumps)
    rigid = np.setdiff1d(np.arange(model.nv), dofs)
    m_eff = m[np.ix_(dofs, dofs)] - m[np.ix_(dofs, rigid)] @ np.linalg.solve(m[np.ix_(rigid, rigid)],
                                                                             m[np.ix_(rigid, dofs)])
    raw = coupling.intended_shapes(body_builder.body.lumps, veh.axle("front").hardpoints["wheel_centre"][0],
                                   veh.axle("rear").hardpoints["wheel_centre"][0])
    order = list(coupling.ORTHONORMALISE_ORDER)  # Gram-Schmidt priority, then back to Table 14 order
    raw = raw[:, order]
    r = np.linalg.cholesky(raw.T @ m_eff @ raw).T
    phi = np.empty_like(raw)
    phi[:, order] = raw @ np.linalg.inv(r)
    return phi


def _antisymmetric_fraction(shape: np.ndarray, lumps) -> float:
    """Share of the paired lumps' motion that is antisymmetric (left = -right): 1 torsion, 0 bending."""
    idx = {l.name: i for i, l in enumerate(lumps)}
    left = np.array([shape[idx[a]] for a, _ in LUMP_PAIRS])
    right = np.array([shape[idx[b]] for _, b in LUMP_PAIRS])
    anti, sym = np.sum((left - right) ** 2), np.sum((left + right) ** 2)
    return float(anti / (anti + sym))


# --- 1. the repository's MJCF -----------------------------------------------------------
def test_committed_mjcf_loads_in_stock_mujoco():
    model = mujoco.MjModel.from_xml_path(str(REPO / "mjcf" / "paper_sedan.xml"))
    for name in ("chassis", "wheel_fl", "wheel_fr", "wheel_rl", "wheel_rr"):
        assert mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, name) >= 0, name
    for p in builder.SENSOR_POSITIONS:
        assert mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, f"sensor_{p}") >= 0, p
    # it steps from its settled keyframe and stays there on a flat road (ctrl 0 = road at 0)
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key("settled").id)
    qpos0 = data.qpos.copy()
    for _ in range(200):
        mujoco.mj_step(model, data)
    assert np.all(np.isfinite(data.qpos))
    assert np.abs(data.qpos[:3] - qpos0[:3]).max() < 1e-4  # chassis position within 0.1 mm


# MjSpec.to_xml writes 6 significant digits, so one rounding of the last digit is up to 1e-5
# relative: a new MuJoCo or numpy that rounds differently (the 1e-12 noise of a settled keyframe,
# -5.38828e-12 against -1.70025e-12; the settled x, y and heading, which nothing resists, to the
# rounding of the statics' finite differences: 3e-9 m with the powertrain's DOFs) stays inside RTOL
# and ATOL (1e-7 in SI: a tenth of a micron), while a real change does not (a hardpoint moved 0.1 mm
# is >= 3e-5 of any coordinate of a car 5 m long, and 1e-4 m absolute,
# test_mjcf_comparison_sees_a_hardpoint_moved_0p1mm).
MJCF_RTOL = 1e-5
MJCF_ATOL = 1e-7
STL_ATOL_M = 1e-6  # binary STL stores float32: 6e-8 m of resolution at 1 m; a micron is a real change


def _numbers(text: str) -> np.ndarray | None:
    try:
        return np.array([float(t) for t in text.split()])
    except ValueError:
        return None


def mjcf_differences(ours, theirs, path: str = "") -> list[str]:
    """What differs in meaning between two MJCF element trees: tags, child order, attribute names,
    words exactly, numbers within MJCF_RTOL / MJCF_ATOL (one line per difference)."""
    where = f"{path}/{ours.tag}" + (f"[{ours.get('name')}]" if ours.get("name") else "")
    if ours.tag != theirs.tag:
        return [f"{where}: element <{ours.tag}> against <{theirs.tag}>"]
    out = []
    if set(ours.attrib) != set(theirs.attrib):
        out.append(f"{where}: attributes {sorted(set(ours.attrib) ^ set(theirs.attrib))} in one only")
    for key in sorted(set(ours.attrib) & set(theirs.attrib)):
        a, b = ours.get(key), theirs.get(key)
        na, nb = _numbers(a), _numbers(b)
        if na is not None and nb is not None and na.shape == nb.shape:
            if not np.allclose(na, nb, rtol=MJCF_RTOL, atol=MJCF_ATOL):
                out.append(f"{where} {key}: {a!r} against {b!r}")
        elif a != b:
            out.append(f"{where} {key}: {a!r} against {b!r}")
    kids_a, kids_b = list(ours), list(theirs)
    if len(kids_a) != len(kids_b):
        out.append(f"{where}: {len(kids_a)} children against {len(kids_b)}")
    for ka, kb in zip(kids_a, kids_b):
        out.extend(mjcf_differences(ka, kb, where))
    return out


def _stl_triangles(data: bytes) -> np.ndarray:
    """A binary STL's triangles (n, 3, 3) in m."""
    n = int(np.frombuffer(data, "<u4", 1, 80)[0])
    rec = np.frombuffer(data, np.dtype([("normal", "<f4", 3), ("v", "<f4", (3, 3)), ("attr", "<u2")]), n, 84)
    return rec["v"].astype(float)


def stl_differences(ours: bytes, theirs: bytes) -> list[str]:
    """What differs in meaning between two visual meshes: the triangle count, the set of vertices
    (within STL_ATOL_M) and the surface area. Not the order of the triangles or the diagonal a quad
    is split along: trimesh 4.0 and 5.2 tessellate the same torus in another order."""
    ta, tb = _stl_triangles(ours), _stl_triangles(theirs)
    if ta.shape != tb.shape:
        return [f"{len(ta)} triangles against {len(tb)}"]
    va, vb = (np.unique(np.round(t.reshape(-1, 3) / STL_ATOL_M), axis=0) * STL_ATOL_M for t in (ta, tb))
    if va.shape != vb.shape or not np.allclose(va, vb, rtol=0.0, atol=2 * STL_ATOL_M):
        return [f"the vertices differ by more than {STL_ATOL_M:g} m"]
    area = [0.5 * np.linalg.norm(np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0]), axis=1).sum() for t in (ta, tb)]
    if not np.isclose(area[0], area[1], rtol=1e-5, atol=0.0):
        return [f"surface area {area[0]:.6g} m^2 against {area[1]:.6g}"]
    return []


def mjcf_folder_differences(ours: Path, theirs: Path) -> list[str]:
    """mjcf_differences over every file of two generated folders (XML by meaning, STL by vertices)."""
    import xml.etree.ElementTree as ET

    files_a = sorted(p.relative_to(ours).as_posix() for p in ours.rglob("*") if p.is_file())
    files_b = sorted(p.relative_to(theirs).as_posix() for p in theirs.rglob("*") if p.is_file())
    if files_a != files_b:
        return [f"files {sorted(set(files_a) ^ set(files_b))} in one folder only"]
    out = []
    for f in files_a:
        if f.endswith(".xml"):
            out.extend(f"{f}: {d}" for d in mjcf_differences(ET.parse(ours / f).getroot(), ET.parse(theirs / f).getroot()))
        elif f.endswith(".stl"):
            out.extend(f"{f}: {d}" for d in stl_differences((ours / f).read_bytes(), (theirs / f).read_bytes()))
        elif (ours / f).read_bytes() != (theirs / f).read_bytes():
            out.append(f"{f}: differs")
    return out


def test_mesh_comparison_ignores_order_and_sees_a_scaled_tyre():
    from ridesim.model import meshes

    _, data = meshes.tyre(0.3, 0.2)
    n = int(np.frombuffer(data, "<u4", 1, 80)[0])
    records = np.frombuffer(data, np.uint8, n * 50, 84).reshape(n, 50)
    shuffled = data[:84] + records[::-1].tobytes()  # the same triangles, in another order
    assert stl_differences(shuffled, data) == []
    _, bigger = meshes.tyre(0.3003, 0.2)  # 0.3 mm larger radius
    assert stl_differences(bigger, data) != []


def test_meshes_are_trimeshs_bytes():
    """ridesim makes its visual meshes with numpy (no trimesh import at start-up): the bytes
    trimesh.creation's torus and boxes export."""
    import trimesh

    from ridesim.model import meshes
    from ridesim.vehicle import reader

    for r, w in ((0.312, 0.205), (0.3, 0.2), (0.35, 0.26)):
        tube = 0.5 * w
        t = trimesh.creation.torus(major_radius=r - tube, minor_radius=tube, major_sections=48, minor_sections=16)
        t.apply_transform(trimesh.transformations.rotation_matrix(np.pi / 2, [1, 0, 0]))
        assert meshes.tyre(r, w)[1] == t.export(file_type="stl")
    v = reader.load()
    xf, xr = (float(v.axle(a).hardpoints["wheel_centre"][0]) for a in ("front", "rear"))
    length, width = (xr - xf) + 1900.0, 2.0 * float(v.axle("front").hardpoints["wheel_centre"][1]) + 150.0
    centre = np.array([(xf + xr) / 2.0 + 100.0, 0.0, 550.0])
    boxes = []
    for ext, off in (([length, width, 550.0], [0.0, 0.0, -220.0]),
                     ([0.5 * length, 0.9 * width, 450.0], [150.0, 0.0, 280.0])):
        b = trimesh.creation.box(extents=np.array(ext) / 1e3)
        b.apply_translation((centre + off) / 1e3)
        boxes.append(b)
    assert meshes.body_shell(v)[1] == trimesh.util.concatenate(boxes).export(file_type="stl")


def test_committed_mjcf_is_what_generate_writes_now(vm, tmp_path):
    """A stale mjcf/ (builder or vehicle changed, not regenerated) fails here; a MuJoCo or numpy
    release that rounds the same model differently does not (compared by meaning, not bytes)."""
    vehicle_model.write(vm, tmp_path)
    names = sorted(p.relative_to(tmp_path).as_posix() for p in tmp_path.rglob("*") if p.is_file())
    assert "paper_sedan.xml" in names and any(f.startswith("assets/") for f in names)
    stale = mjcf_folder_differences(tmp_path, REPO / "mjcf")
    assert not stale, "mjcf/ is stale (run `ridesim generate`):\n" + "\n".join(stale[:20])


def test_mjcf_comparison_sees_a_hardpoint_moved_0p1mm(builtin, vm, tmp_path):
    """The test of the test: one hardpoint 0.1 mm higher is a difference; the same car is none."""
    front = builtin.axle("front")
    x, y, z = front.hardpoints["lower_arm_rear"]
    moved = builtin.with_axle(front.with_hardpoints({"lower_arm_rear": (x, y, z + 0.1)}))
    vehicle_model.write(vm, tmp_path / "same")
    vehicle_model.write(vehicle_model.build_vehicle_model(moved), tmp_path / "moved")
    assert mjcf_folder_differences(tmp_path / "same", REPO / "mjcf") == []
    diffs = mjcf_folder_differences(tmp_path / "moved", REPO / "mjcf")
    assert any("lower_arm_rear" in d or "lower_arm" in d for d in diffs), diffs[:10]


# --- 2. body modes against Table 14 -----------------------------------------------------
def test_body_modes_match_table14_test_column(builtin):
    modes = modal.modes(builtin)
    assert [m.mode for m in modes] == list(range(1, 8))
    for m, f_test, f_paper in zip(modes, TABLE14_TEST_HZ, TABLE14_PAPER_MODEL_HZ):
        assert (m.test_hz, m.paper_model_hz) == (f_test, f_paper)
        assert abs(m.model_hz / f_test - 1.0) < 0.01, (m.mode, m.model_hz, f_test)
        assert m.matched_mode == m.mode, f"mode {m.mode} looks like intended mode {m.matched_mode}"
        assert m.mac > 0.99, (m.mode, m.mac)


def test_body_modes_independent_eigensolve(body, builtin):
    """M from MuJoCo; K assembled here from the compiled fixed tendons (sum k_j c_j c_j^T),
    not modal.py's finite differences; shapes against the intended shapes built here."""
    spec, b = body
    model = spec.compile()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    m = np.zeros((model.nv, model.nv))
    mujoco.mj_fullM(model, data, m)
    k = np.zeros_like(m)
    for t in range(model.ntendon):
        c = np.zeros(model.nv)
        for w in range(model.tendon_adr[t], model.tendon_adr[t] + model.tendon_num[t]):
            assert model.wrap_type[w] == mujoco.mjtWrap.mjWRAP_JOINT
            c[model.jnt_dofadr[model.wrap_objid[w]]] += model.wrap_prm[w]
        k += model.tendon_stiffness[t] * np.outer(c, c)
    w2, vecs = scipy.linalg.eigh(k, m)
    hz = np.sqrt(np.clip(w2, 0.0, None)) / (2 * np.pi)
    assert np.all(hz[:6] < 1e-3), "six rigid-body modes expected first"
    elastic = np.arange(6, 13)
    np.testing.assert_allclose(hz[elastic], TABLE14_TEST_HZ, rtol=0.01)
    phi = _intended_shapes(model, b, builtin)
    dofs = _lump_dofs(model, b.body.lumps)
    for n, i in enumerate(elastic):
        shape = vecs[dofs, i]
        macs = [_mac(shape, phi[:, j]) for j in range(7)]
        assert int(np.argmax(macs)) == n and macs[n] > 0.99, (n + 1, np.round(macs, 4))
        anti = _antisymmetric_fraction(shape, b.body.lumps)
        if n + 1 in BENDING_MODES:
            assert anti < 0.02, (n + 1, anti)  # bending: left and right move together
        else:
            assert anti > 0.98, (n + 1, anti)  # torsion: left and right move opposite


def test_body_modes_follow_the_paper_model_column(exported_text):
    assert exported_text.count('target = "test"') == 1
    v = vehicle.parse(exported_text.replace('target = "test"', 'target = "paper_model"'), "<paper_model>")
    modes = modal.modes(v)
    for m, f_paper in zip(modes, TABLE14_PAPER_MODEL_HZ):
        assert abs(m.model_hz / f_paper - 1.0) < 0.01, (m.mode, m.model_hz, f_paper)
        assert m.matched_mode == m.mode and m.mac > 0.99, (m.mode, m.matched_mode, m.mac)
    assert abs(modes[6].model_hz / TABLE14_TEST_HZ[6] - 1.0) > 0.1  # really the other column


# --- 3. the modes in the time domain ----------------------------------------------------
def _spectral_peaks(x: np.ndarray, dt: float, lo_hz: float, hi_hz: float, pad: int = 16):
    """Local maxima (Hz, power) of the summed Hann-windowed power spectrum of the columns of x,
    zero-padded, each refined by a parabola through the log power of its three bins."""
    n = len(x)
    xw = (x - x.mean(axis=0)) * np.hanning(n)[:, None]
    power = np.sum(np.abs(np.fft.rfft(xw, pad * n, axis=0)) ** 2, axis=1)
    f = np.fft.rfftfreq(pad * n, dt)
    idx = np.flatnonzero((f > lo_hz) & (f < hi_hz))
    peaks = idx[(power[idx] > power[idx - 1]) & (power[idx] >= power[idx + 1])]
    out = []
    for i in peaks:
        a, b, c = np.log(power[i - 1: i + 2])
        out.append((f[i] + 0.5 * (a - c) / (a - 2 * b + c) * (f[1] - f[0]), power[i]))
    return out


def test_free_vibration_spectrum_peaks_at_table14(body):
    """Zero gravity, every lump displaced at random (all modes excited), 4 s of mj_step in the
    generated body (its own timestep, integrator and 2 % modal damping); the FFT of the lump
    displacements has exactly 7 peaks between 10 and 90 Hz (the 8th family sits at 110 Hz),
    at the Table 14 test frequencies."""
    spec, b = body
    model = spec.compile()
    model.opt.gravity[:] = 0.0
    data = mujoco.MjData(model)
    qadr = np.array([model.jnt_qposadr[model.joint(f"flex_{l.name}").id] for l in b.body.lumps])
    data.qpos[qadr] = 1e-3 * np.random.default_rng(7).standard_normal(len(qadr))
    n = int(round(4.0 / model.opt.timestep))
    x = np.empty((n, len(qadr)))
    for i in range(n):
        mujoco.mj_step(model, data)
        x[i] = data.qpos[qadr]
    peaks = _spectral_peaks(x, model.opt.timestep, 10.0, 90.0)
    assert len(peaks) == 7, [round(f, 2) for f, _ in peaks]
    found = np.array(sorted(f for f, _ in peaks))
    np.testing.assert_allclose(found, TABLE14_TEST_HZ, rtol=0.01)


# --- 4. mass properties of the body -----------------------------------------------------
def test_body_mass_cg_inertia_match_the_vehicle_file(body, builtin):
    spec, b = body
    model = spec.compile()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    ch = model.body("chassis").id
    assert model.body_rootid[1:].tolist() == [ch] * (model.nbody - 1)  # the whole model is the body
    rot, origin = data.xmat[ch].reshape(3, 3), data.xpos[ch]
    # the body-only model is the structure; the seats' occupants (ridesim.seats) are part of the file's
    # body too, as point masses at their seats' floor points, and so is the powertrain (its own inertia)
    m_s, p_s = seat.point_masses(builtin)
    pt = builtin.powertrain
    masses = np.concatenate([model.body_mass[1:], m_s, [pt.mass_kg]])
    where = np.vstack([data.xipos[1:], origin + p_s @ rot.T, origin + rot @ np.array(pt.cg_mm) * 1e-3])
    mass = float(masses.sum())
    com = masses @ where / mass
    inertia = rot @ pt.inertia @ rot.T
    for i in range(1, model.nbody):
        ri = data.ximat[i].reshape(3, 3)
        inertia += ri @ np.diag(model.body_inertia[i]) @ ri.T
    for m, x in zip(masses, where):
        d = x - com
        inertia += m * (d @ d * np.eye(3) - np.outer(d, d))  # parallel axes
    inertia = rot.T @ inertia @ rot  # body axes
    cg = rot.T @ (com - origin) * 1e3  # mm, body frame
    want_m, want_cg, want_i = builtin.body.mass_kg, np.array(builtin.body.cg_mm), builtin.body.inertia_kgm2
    assert abs(mass / want_m - 1.0) < 0.005
    assert np.all(np.abs(cg - want_cg) <= 0.005 * np.abs(want_cg) + 0.5), (cg, want_cg)
    np.testing.assert_allclose(np.diag(inertia), want_i, rtol=0.005)
    off = inertia[~np.eye(3, dtype=bool)]
    assert np.abs(off).max() < 0.005 * min(want_i), inertia
    # the lumps really carry part of the body (flexibility felt at the sensors and mounts)
    lump_mass = sum(model.body_mass[model.body(f"lump_{l.name}").id] for l in b.body.lumps)
    assert 0.2 * want_m < lump_mass < 0.9 * want_m


def test_full_model_mass_and_sensor_sites(vm, builtin):
    m = vm.model
    data = vm.settled_data()
    unsprung = sum(statics.unsprung_kg(builtin, AXLE[c]) for c in SIDE)
    total = builtin.body.mass_kg + unsprung
    assert abs(m.body_subtreemass[m.body("chassis").id] / total - 1.0) < 0.005
    # the five sensor sites sit on lumped masses, at the vehicle file's positions (body frame)
    ch = m.body("chassis").id
    rot, origin = data.xmat[ch].reshape(3, 3), data.xpos[ch]
    for p in builder.SENSOR_POSITIONS:
        site = m.site(f"sensor_{p}")
        assert m.body(site.bodyid[0]).name.startswith("lump_"), p
        pos_mm = rot.T @ (data.site_xpos[site.id] - origin) * 1e3
        np.testing.assert_allclose(pos_mm, builtin.sensors[p], atol=2.0)  # settled: flexed < 2 mm
    # body-side suspension points sit on lumps too
    for name in ("tie_rod_inner_fr", "tie_rod_inner_rl", "spring_upper_rr", "upper_lateral_inner_rl"):
        assert m.body(m.site(name).bodyid[0]).name.startswith("lump_"), name
    for c in SIDE:
        assert m.body(m.body(f"strut_rod_{c}" if AXLE[c] == "front" else f"carrier_{c}").parentid[0]
                      ).name.startswith("lump_"), c


# --- 5. quasi-static kinematics against the [A] solver ----------------------------------
def _fixed_body_model(veh):
    """The full car with the body held fixed: no chassis free joint, flex joints removed
    (with their modal tendons); springs preloaded, gravity on, the generated solver settings
    (no tightening was needed: the errors are ~1e-5 deg). Without the powertrain: its mounts end on the
    flex joints removed here."""
    veh = replace(veh, powertrain=None)
    spec, b = builder.build(veh, statics.first_estimate(veh))
    spec.delete(spec.joint("chassis_free"))
    for t in [t for t in spec.tendons if t.name.startswith("body_mode_")]:
        spec.delete(t)
    for lump in b.body.lumps:
        spec.delete(spec.joint(f"flex_{lump.name}"))
    return spec.compile()


@pytest.fixture(scope="module")
def quasi_static(rigid_builtin):
    return quasi_static_sweep(rigid_builtin)


def quasi_static_sweep(builtin):
    """All four wheels driven by their tyre controls: down to rebound, then a slow ramp
    (55 mm/s) up to full bump; stroke, toe and camber sampled along the ramp."""
    model = _fixed_body_model(builtin)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    dt = model.opt.timestep
    tyres = [model.actuator(f"tyre_{c}").id for c in SIDE]
    spins = {c: model.joint(f"wheel_spin_{c}").id for c in SIDE}
    ch = model.body("chassis").id
    rot, origin = data.xmat[ch].reshape(3, 3).copy(), data.xpos[ch].copy()
    u_lo, u_hi, t_down, t_ramp = -0.08, 0.085, 1.0, 3.0
    rec = {c: [] for c in SIDE}
    for i in range(int(round((t_down + t_ramp) / dt))):
        t = i * dt
        if t < t_down:
            u = u_lo * 0.5 * (1 - np.cos(np.pi * t / t_down))
        else:
            u = u_lo + (u_hi - u_lo) * (t - t_down) / t_ramp
        data.ctrl[tyres] = u
        mujoco.mj_step(model, data)
        if t >= t_down and i % 10 == 0:
            for c in SIDE:
                axis = rot.T @ data.xaxis[spins[c]]  # spin axis in body axes
                wc = rot.T @ (data.site(f"wheel_centre_{c}").xpos - origin)
                load = data.actuator_force[model.actuator(f"tyre_{c}").id]
                rec[c].append((wc[2], *axis, load))
    out = {}
    for c in SIDE:
        r = np.array(rec[c])
        design_z = builtin.axle(AXLE[c]).hardpoints["wheel_centre"][2]
        a = r[:, 1:4].copy()
        a[:, 1] *= SIDE[c]  # mirror a left corner onto the right (docs/conventions.md (frames, SDFs))
        out[c] = {"stroke": r[:, 0] * 1e3 - design_z, "toe": np.degrees(np.arctan2(-a[:, 0], a[:, 1])),
                  "camber": np.degrees(np.arcsin(-a[:, 2])), "load": r[:, 4]}
    return out


@pytest.mark.parametrize("corner", list(SIDE))
def test_quasi_static_toe_camber_match_the_kinematics_solver(quasi_static, rigid_builtin, corner):
    q = quasi_static[corner]
    s = q["stroke"]
    assert s.min() < -60.0 and s.max() > 60.0, "the ramp must cover -60..+60 mm"
    assert q["load"].min() > 0.0, "the tyre must stay loaded (it cannot pull)"
    sel = np.abs(s) <= 60.0
    assert sel.sum() > 150
    ref = rigid_builtin.axle(AXLE[corner]).corner().curves(s[sel])
    toe_err = np.abs(q["toe"][sel] - ref["toe"]).max()
    camber_err = np.abs(q["camber"][sel] - ref["camber"]).max()
    assert toe_err < 0.01 and camber_err < 0.01, (corner, toe_err, camber_err)
    # not a flat comparison: the curves really change over the travel
    assert np.ptp(ref["toe"]) > 0.1 and np.ptp(ref["camber"]) > 0.2


# --- 6. closure during the paper's run --------------------------------------------------
def test_link_closure_in_the_cleat_run(rigid_builtin):
    """Tendon-link lengths against the hardpoint link lengths (not the run's own start) and
    ball-joint anchor separation, every step of the 40 km/h 10 mm cleat run: < 0.05 mm (the
    issue), and < 0.025 mm as the README states (the built-in car's rigid rings at their 0.8 ms
    step, whose equality time constant is 2 steps; < 0.001 mm with the envelope tyre at 0.5 ms).
    With rigid joints: a bushing makes its link elastic (no length to hold)."""
    builtin = rigid_builtin
    prep = ride.prepare(builtin, ride.RunSpec())
    sd = ride.execute(prep)
    res = ride.postprocess(prep, sd, builtin)
    model = prep.model
    worst = 0.0
    n_links = 0
    for c in SIDE:
        axle = builtin.axle(AXLE[c])
        for j in axle.template.joints:
            if j.kind != "SS":
                continue
            design_m = np.linalg.norm(np.subtract(axle.hardpoints[f"{j.name}_outer"],
                                                  axle.hardpoints[f"{j.name}_inner"])) * 1e-3
            s = model.sensor(f"length_{j.name}_{c}")
            worst = max(worst, float(np.abs(sd[:, s.adr[0]] - design_m).max()))
            n_links += 1
        if axle.template.name == "mcpherson":
            a, b = model.sensor(f"pos_lower_ball_joint_arm_{c}"), model.sensor(f"pos_lower_ball_joint_{c}")
            gap = np.linalg.norm(sd[:, a.adr[0]: a.adr[0] + 3] - sd[:, b.adr[0]: b.adr[0] + 3], axis=1)
            worst = max(worst, float(gap.max()))
    assert n_links == 2 + 10
    assert worst < 5e-5, f"closure error {worst * 1e3:.4f} mm"
    assert worst < 2.5e-5, f"README claims < 0.025 mm; found {worst * 1e3:.4f} mm"  # measured 0.0186
    assert res.max_link_violation_m < 5e-5
    # the run did load the linkage: the tyre loads swing by > 1 kN over the cleat
    assert np.ptp(res.tyre_load_n["fr"]) > 1000.0


def test_link_closure_with_the_envelope_tyre(rigid_builtin):
    """The same run on the envelope tyre (Euler, 0.5 ms, equality time constant 1 ms): < 0.001 mm."""
    res = ride.simulate(rigid_builtin, ride.RunSpec(tyre="envelope"))
    assert res.max_link_violation_m < 1e-6, res.max_link_violation_m  # measured 0.0007 mm
    assert np.ptp(res.tyre_load_n["fr"]) > 1000.0


# --- 7. static equilibrium and refusals -------------------------------------------------
def test_static_equilibrium(vm, builtin):
    info = vm.summary()
    assert set(info["static_strokes_mm"]) == set(SIDE)
    assert all(abs(s) < 2.0 for s in info["static_strokes_mm"].values()), info["static_strokes_mm"]
    # independently: strokes from the settled keyframe itself, and it is at rest
    m = vm.model
    data = vm.settled_data()
    ch = m.body("chassis").id
    rot, origin = data.xmat[ch].reshape(3, 3), data.xpos[ch]
    for c in SIDE:
        design = builder.mirror(builtin.axle(AXLE[c]).hardpoints["wheel_centre"], SIDE[c])
        z = (rot.T @ (data.site(f"wheel_centre_{c}").xpos - origin))[2] * 1e3
        assert abs(z - design[2]) < 2.0, (c, z - design[2])
        assert abs((z - design[2]) - info["static_strokes_mm"][c]) < 0.01
    assert np.abs(data.qacc[:6]).max() < 0.05, data.qacc[:6]  # chassis: no residual acceleration
    # the tyres carry the whole car's weight, split by the CG (moment balance about the axles)
    loads = np.array([info["corner_loads_n"][c] for c in ("fl", "fr", "rl", "rr")])
    weight = info["total_mass_kg"] * G
    assert abs(loads.sum() / weight - 1.0) < 0.005
    x_cg = (rot.T @ (data.subtree_com[ch] - origin))[0] * 1e3
    xf = builtin.axle("front").hardpoints["tyre_contact"][0]
    xr = builtin.axle("rear").hardpoints["tyre_contact"][0]
    front_share = (xr - x_cg) / (xr - xf)
    assert abs((loads[0] + loads[1]) / loads.sum() - front_share) < 0.01
    assert abs(loads[0] - loads[1]) < 0.01 * loads[0] and abs(loads[2] - loads[3]) < 0.01 * loads[2]


SHORT_TIE_ROD = ("tie_rod_inner = [1915.0, 330.0, 264.0]", "tie_rod_inner = [1867.0, 628.4, 264.8]")
WEAK_PRELOAD = ("rate_n_per_mm = 28.0\n", "rate_n_per_mm = 28.0\npreload_n = 10.0\n")


@pytest.mark.parametrize("edit,fragments", [
    # a 76 mm tie rod: assembles over +-20 mm (so `vehicle check` passes) but not to -80 mm
    (SHORT_TIE_ROD, ("axles.front.hardpoints", "no assembly at")),
    # a 10 N preload: the wheel would sit about 140 mm in bump, beyond the 80 mm travel
    (WEAK_PRELOAD, ("axles.front.spring.preload_n", "travel")),
], ids=["linkage-cannot-assemble-over-travel", "preload-cannot-carry-the-load"])
def test_generate_refuses_a_vehicle_that_cannot_stand(cli, exported_text, tmp_path, edit, fragments):
    old, new = edit
    assert exported_text.count(old) == 1
    bad = tmp_path / "bad.toml"
    bad.write_text(exported_text.replace(old, new))
    out = tmp_path / "out"
    r = cli("generate", "--vehicle", bad, "-o", out, cwd=tmp_path)
    assert r.returncode == 2, (r.returncode, r.stderr)
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("ridesim: error: "), r.stderr
    assert "Traceback" not in r.stderr
    for frag in fragments:
        assert frag in lines[0], lines[0]
    assert r.stdout == ""
    written = [p for p in tmp_path.rglob("*") if p.is_file() and p != bad]
    assert written == [], written
