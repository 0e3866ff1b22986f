"""[U] .tir files as users hold them: PAC2002, MF 5.2, MF 6.1/6.2 and MF-Swift in one reader;
units, comments, tables, line ends; the vertical characteristic; estimates; bad input.

The property files are written here (``pac2002``, ``mf61``, ``curve_file``), each checked
against the numbers it states."""
from __future__ import annotations

import json
import math
from importlib import resources
from pathlib import Path

import numpy as np
import pytest

from ridesim.ride import tyre_rig
from ridesim.tyres import tir, vertical
from ridesim.vehicle import reader as vehicle

DATA = Path(str(resources.files("ridesim").joinpath("data")))

# A PAC2002 file of a 215/55R16 (our own numbers, in the layout of the format): no [STRUCTURAL],
# no [CONTACT_PATCH], MBELT in [INERTIA].
R0, WIDTH, FNOM, CZ, DAMP, MBELT = 0.3345, 0.215, 4500.0, 230000.0, 120.0, 6.9


def pac2002(r0=R0, cz=CZ, version="3.0", extra_vertical="", units=None) -> str:
    units = units or {"LENGTH": "'meter'", "FORCE": "'newton'", "ANGLE": "'radians'", "MASS": "'kg'", "TIME": "'second'"}
    return "\n".join([
        "[MDI_HEADER]", "FILE_TYPE                ='tir'", f"FILE_VERSION             = {version}",
        "FILE_FORMAT              ='ASCII'", "! : TIRE_VERSION :      PAC2002", "! : COMMENT : 215/55R16, ours",
        "$--------------------------------------------------------------------units", "[UNITS]",
        *(f" {k:20}= {v}" for k, v in units.items()),
        "$---------------------------------------------------------------------model", "[MODEL]",
        "PROPERTY_FILE_FORMAT     ='PAC2002'", "USE_MODE                 = 4   $Tyre use switch (IUSED)",
        "VXLOW                    = 1", "LONGVL                   = 16.6", "TYRESIDE                 = 'LEFT'",
        "[DIMENSION]", f"UNLOADED_RADIUS          = {r0}   $Free tyre radius", f"WIDTH = {WIDTH}",
        "ASPECT_RATIO = 0.55", "RIM_RADIUS = 0.2032", "RIM_WIDTH = 0.178",
        "[SHAPE]", "{radial width}", " 1.0    0.0", " 1.0    0.4", " 0.9    0.9",
        "[VERTICAL]", f"FNOMIN = {FNOM}", f"VERTICAL_STIFFNESS = {cz}   $Tyre vertical stiffness",
        f"VERTICAL_DAMPING = {DAMP}", "BREFF = 8.4", "DREFF = 0.27", "FREFF = 0.07", "Q_RE0 = 1.0", "Q_V1 = 0",
        "Q_V2 = 0", "Q_FZ2 = 0", "Q_FCX = 0", "Q_FCY = 0", "PFZ1 = 0", *([extra_vertical] if extra_vertical else []),
        "[INERTIA]", "MASS = 9.1", f"MBELT = {MBELT}", "IXX = 0.4", "IYY = 0.8",
        "[LONGITUDINAL_COEFFICIENTS]", "PCX1 = 1.65", "PDX1 = 1.2", "PKX1 = 22.0", "PKX2 = 12.0", "PKX3 = -0.5",
        "[LATERAL_COEFFICIENTS]", "PCY1 = 1.3", "PKY1 = -15.0", ""])


# An MF 6.1 file with Q_FZ1 / Q_FZ2 (and no VERTICAL_STIFFNESS) and MF-Swift's [STRUCTURAL];
# written in SI or in mm / kN / g / ms, the same tyre.
Q1, Q2 = 16.0, 15.4


def mf61(mm: bool = False) -> str:
    L, F, M, T = (1e3, 1e-3, 1e3, 1e3) if mm else (1.0, 1.0, 1.0, 1.0)
    u = ("'millimeter'", "'kilonewton'", "'gram'", "'millisecond'") if mm else ("'meter'", "'newton'", "'kg'", "'second'")
    n = lambda x: repr(float(f"{x:.12g}"))  # noqa: E731
    return "\r\n".join([
        "[MDI_HEADER]", "FILE_TYPE ='tir'", "FILE_VERSION = 3.0", "[UNITS]", f"LENGTH = {u[0]}", f"FORCE = {u[1]}",
        "ANGLE = 'radians'", f"MASS = {u[2]}", f"TIME = {u[3]}", "[MODEL]", "FITTYP = 61", f"LONGVL = {n(16.7 * L / T)}",
        "[DIMENSION]", f"UNLOADED_RADIUS = {n(0.3135 * L)}", f"WIDTH = {n(0.205 * L)}", f"RIM_RADIUS = {n(0.1905 * L)}",
        "[VERTICAL]", f"FNOMIN = {n(4000.0 * F)}", f"VERTICAL_DAMPING = {n(500.0 * F * T / L)}",
        f"Q_FZ1 = {Q1}", f"Q_FZ2 = {Q2}", "BREFF = 8.386", "DREFF = 0.25826", "FREFF = 0.07394",
        "[STRUCTURAL]", f"LONGITUDINAL_STIFFNESS = {n(381913.0 * F / L)}", "PCFX1 = 0.1", "PCFX2 = 0.0",
        f"FREQ_LONG = {n(76.63 / T)}", "DAMP_LONG = 0.0488", f"FREQ_WINDUP = {n(67.73 / T)}", "DAMP_WINDUP = 0.0516",
        "[INERTIA]", f"BELT_MASS = {n(7.698 * M)}", f"BELT_IYY = {n(0.4889 * M * L * L)}",
        "[CONTACT_PATCH]", "Q_RA1 = 0.6715", "Q_RA2 = 0.7308", "ELLIPS_LENGTH = 1.4634", "ELLIPS_HEIGHT = 0.9551",
        "ELLIPS_ORDER = 1.5257", "ELLIPS_SHIFT = 0.8328",
        "[LONGITUDINAL_COEFFICIENTS]", "PKX1 = 21.69", "PKX2 = 13.774", "PKX3 = -0.4119", ""])


# A deflection-load curve: F = k1 rho + k2 rho^2 sampled every 5 mm (the truth for the slope).
K1, K2 = 1.6e5, 2.0e6


def curve_rows(k1=K1, k2=K2) -> list[tuple[float, float]]:
    return [(r, k1 * r + k2 * r * r) for r in np.arange(0.005, 0.0601, 0.005)]


def curve_file(rows=None) -> str:
    rows = curve_rows() if rows is None else rows
    return pac2002().replace("[INERTIA]", "[DEFLECTION_LOAD_CURVE]\n{pen       fz}\n"
                             + "\n".join(f" {r:.4f}  {f:.3f}" for r, f in rows) + "\n[INERTIA]")


def _car(builtin, tmp_path, text: str, model: str = "rigid_ring", name: str = "t.tir") -> Path:
    """The built-in car with both axles' tyres from ``text`` (written beside it)."""
    (tmp_path / name).write_bytes(text.encode("latin-1") if isinstance(text, str) else text)
    car = builtin.source
    for axle in ("front", "rear"):
        car = car.replace(f'property_file = "paper_sedan_{axle}.tir"', f'property_file = "{name}"')
    car = car.replace('model = "rigid_ring"', f'model = "{model}"')
    (tmp_path / "car.toml").write_text(car)
    return tmp_path / "car.toml"


# --- formats ------------------------------------------------------------------------------
def test_pac2002_without_structural_reads_with_named_estimates():
    f = tir.parse(pac2002(), "<pac>")
    u = f.used()
    assert f.format == "PAC2002"
    assert u["DIMENSION"]["UNLOADED_RADIUS"] == R0 and u["VERTICAL"]["VERTICAL_STIFFNESS"] == CZ
    assert u["INERTIA"]["BELT_MASS"] == MBELT and "BELT_MASS" not in f.estimated  # MBELT is the belt mass
    assert f.estimated["FREQ_LONG"] == 80.0 and f.estimated["FREQ_WINDUP"] == 70.0
    assert f.estimated["DAMP_LONG"] == 0.04 and f.estimated["DAMP_WINDUP"] == 0.04
    assert f.estimated["BELT_IYY"] == pytest.approx(MBELT * (0.804 * R0) ** 2, rel=1e-3)
    assert {"ELLIPS_SHIFT", "Q_RA1", "Q_RA2"} <= set(f.estimated) and "LONGITUDINAL_STIFFNESS" not in u["STRUCTURAL"]
    assert "Q_FZ2" not in f.estimated and "BREFF" not in f.estimated  # given (Q_FZ2 = 0 is the format's linear spring)
    no_reff = tir.parse(pac2002().replace("BREFF = 8.4", ""), "<pac>")
    assert no_reff.estimated["BREFF"] == 8.386  # the ring's r_e uses it: listed
    # the characteristic: linear (Q_FZ2 = 0) with the file's stiffness
    ch = vertical.characteristic(u)
    assert ch.stiffness(1000.0) == pytest.approx(CZ) and ch.deflection(FNOM) == pytest.approx(FNOM / CZ)


def test_fortran_exponents():
    assert tir.parse(pac2002(cz="2.3D+05"), "<d>").used()["VERTICAL"]["VERTICAL_STIFFNESS"] == 230000.0


def test_format_names_and_the_shape_table_skipped():
    assert tir.parse(mf61(), "<61>").format == "MF-Swift 6.1"
    assert tir.parse(mf61().replace("FITTYP = 61", "FITTYP = 62"), "<62>").format == "MF-Swift 6.2"
    no_struct = mf61()[:mf61().index("[STRUCTURAL]")] + mf61()[mf61().index("[INERTIA]"):]
    assert tir.parse(no_struct, "<61>").format == "MF 6.1"
    mf52 = pac2002().replace("PROPERTY_FILE_FORMAT     ='PAC2002'", "FITTYP = 6")
    assert tir.parse(mf52, "<52>").format == "MF 5.2"
    assert tir.parse(DATA.joinpath("mf_swift_205_60R15.tir").read_text(), "<swift>").format == "MF-Swift 6.2"


def test_mf61_vertical_characteristic_from_q_fz1_q_fz2():
    """VERTICAL_STIFFNESS is the characteristic's slope at FNOMIN, checked by a finite difference of
    the file's own formula F = (Q_FZ1 rho/R0 + Q_FZ2 (rho/R0)^2) FNOMIN."""
    u = tir.parse(mf61(), "<61>").used()
    r0, f0 = 0.3135, 4000.0
    ch = vertical.characteristic(u)
    formula = lambda rho: (Q1 * rho / r0 + Q2 * (rho / r0) ** 2) * f0  # noqa: E731
    rho0 = ch.deflection(f0)
    assert formula(rho0) == pytest.approx(f0, rel=1e-12)
    h = 1e-7
    assert u["VERTICAL"]["VERTICAL_STIFFNESS"] == pytest.approx((formula(rho0 + h) - formula(rho0 - h)) / (2 * h), rel=1e-7)
    for fz in (500.0, 3000.0, 8000.0):
        assert ch.load(ch.deflection(fz)) == pytest.approx(fz, rel=1e-12)


def test_millimetre_twin_reads_the_same_si_values():
    si, mm = tir.parse(mf61(), "<si>"), tir.parse(mf61(mm=True), "<mm>")
    assert mm.used() == si.used()  # each converted value rounded to 12 digits: bit-identical here


def test_crlf_latin1_comments_and_table_headers(tmp_path):
    text = pac2002().replace("! : COMMENT : 215/55R16, ours", "! : COMMENT : Reifen für Sommer, 2,3 bar ±0,1")
    p = tmp_path / "latin.tir"
    p.write_bytes(text.replace("\n", "\r\n").encode("latin-1"))
    assert tir.read(p).used() == tir.parse(pac2002(), "<lf>").used()


def test_deflection_load_curve_slope_at_fnomin():
    """The curve's slope at FNOMIN is the true k1 + 2 k2 rho there (the rows sample it) within 0.5 %."""
    f = tir.parse(curve_file(), "<curve>")
    ch = vertical.characteristic(f.used())
    rho = (-K1 + math.sqrt(K1**2 + 4 * K2 * FNOM)) / (2 * K2)
    assert f.used()["VERTICAL"]["VERTICAL_STIFFNESS"] == pytest.approx(K1 + 2 * K2 * rho, rel=0.005)
    assert ch.deflection(FNOM) == pytest.approx(rho, rel=0.002)
    for r, load in curve_rows():
        assert float(ch.load(r)) == pytest.approx(load, rel=1e-9)  # through every row


# --- the car on these files --------------------------------------------------------------
def test_pac2002_car_runs_on_the_ring_and_the_envelope(builtin, cli, tmp_path):
    car = _car(builtin, tmp_path, pac2002())
    r = cli("vehicle", "check", car)
    assert r.returncode == 0, r.stderr
    assert "estimated" in r.stdout and "FREQ_LONG = 80" in r.stdout, r.stdout
    warn = [line for line in r.stderr.splitlines() if "estimates" in line]
    assert len(warn) == 1 and "t.tir" in warn[0] and "FREQ_LONG" in warn[0] and "BELT_IYY" in warn[0], r.stderr
    r = cli("tyre", "--vehicle", car, "--modes", "--json")
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out["estimated"]["FREQ_LONG"] == 80.0 and out["estimated"]["DAMP_WINDUP"] == 0.04
    assert out["vertical_stiffness_n_per_m"]["model"] == pytest.approx(CZ, rel=0.01)
    modes = {m["name"]: m for m in out["modes"]}
    assert modes["vertical"]["model_hz"] == pytest.approx(80.0, rel=0.01) and modes["vertical"]["tir_hz"] == 80.0
    env = _car(builtin, tmp_path, pac2002(), model="envelope")
    r = cli("vehicle", "check", env)
    assert r.returncode == 0 and "estimates" not in r.stderr, r.stderr  # the envelope tyre needs none
    r = cli("vehicle", "check", _car(builtin, tmp_path, mf61(), model="envelope"))
    assert r.returncode == 0 and "the envelope tyre is a linear spring of VERTICAL_STIFFNESS" in r.stderr, r.stderr


def test_rig_on_the_mf61_file_has_the_characteristics_slope_at_its_static_load(builtin, tmp_path):
    car = vehicle.load(_car(builtin, tmp_path, mf61()))
    rig = tyre_rig.build(car, "front")
    ch = rig.ring.vertical
    assert tyre_rig.vertical_stiffness(rig) == pytest.approx(ch.stiffness(rig.fz_static), rel=0.01)
    # the axle at the file's deflection for the static load carries the static load (plus a share
    # of the belt's own weight, ~0.2 %, as with a linear file)
    assert tyre_rig.static_load_at(rig, rig.ring.r0 - ch.deflection(rig.fz_static)) == pytest.approx(rig.fz_static,
                                                                                                     rel=4e-3)


def test_the_same_car_on_the_mm_twin_gives_the_same_results(builtin, tmp_path):
    import ridesim

    runs = []
    for name, text in (("si.tir", mf61()), ("mm.tir", mf61(mm=True))):
        folder = tmp_path / name.split(".")[0]
        folder.mkdir()
        v = vehicle.load(_car(builtin, folder, text, name=name))
        runs.append(ridesim.simulate(v, road="bar", speed_kph=40.0, duration_s=0.6))
    for axis in ("z", "x"):
        a, b = (r.rmsi_mean(axis) for r in runs)
        assert all(abs(a[k] - b[k]) <= 1e-9 * abs(a[k]) for k in a), (a, b)
    assert np.allclose(runs[0].acc("driver"), runs[1].acc("driver"), rtol=0, atol=1e-9)


# --- bad input -----------------------------------------------------------------------------
BAD = {
    "unknown version": (lambda: pac2002(version="7.0"), "[MDI_HEADER] FILE_VERSION: found 7"),
    "unknown fittyp": (lambda: mf61().replace("FITTYP = 61", "FITTYP = 71"), "[MODEL] FITTYP: found 71"),
    "unknown format": (lambda: pac2002().replace("'PAC2002'", "'PAC2077'"), "[MODEL] PROPERTY_FILE_FORMAT"),
    "unknown units": (lambda: pac2002(units={"LENGTH": "'furlong'"}), "[UNITS] LENGTH: found \"'furlong'\""),
    "curve not monotonic": (lambda: curve_file([(0.01, 2000.0), (0.02, 4000.0), (0.03, 3900.0), (0.04, 7000.0)]),
                            "[DEFLECTION_LOAD_CURVE]: row 3"),
    "curve without FNOMIN": (lambda: curve_file([(0.001, 100.0), (0.002, 300.0)]), "covers FNOMIN"),
    "curve with a load at zero deflection": (lambda: curve_file([(0.0, 800.0), (0.02, 4000.0), (0.04, 9000.0)]),
                                             "no load at zero deflection"),
    "rim bigger than the tyre": (lambda: pac2002(r0=0.21), "[DIMENSION] UNLOADED_RADIUS: found 0.21"),
    "no vertical stiffness": (lambda: pac2002().replace("VERTICAL_STIFFNESS = 230000.0", ""),
                              "[VERTICAL] VERTICAL_STIFFNESS: missing; expected a number in N/m, or Q_FZ1"),
    "q_fz2 too large": (lambda: pac2002(extra_vertical="").replace("Q_FZ2 = 0", "Q_FZ2 = 900"), "[VERTICAL] Q_FZ2"),
    "cut mid-line": (lambda: pac2002()[:pac2002().index("PKX1")] + "PKX1 = 2", "PKX2: missing"),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_tir_is_one_line_naming_file_and_key(case, builtin, cli, tmp_path):
    make, expect = BAD[case]
    car = _car(builtin, tmp_path, make(), model="envelope")
    r = cli("vehicle", "check", car)
    lines = r.stderr.strip().splitlines()
    assert r.returncode == 2 and len(lines) == 1 and "Traceback" not in r.stderr, r.stderr
    assert "t.tir" in lines[0] and expect in lines[0], lines[0]
    assert ("truncated" in lines[0]) == (case == "cut mid-line"), lines[0]


def test_a_missing_section_is_not_called_truncated():
    text = pac2002()
    cut = text[:text.index("[LONGITUDINAL_COEFFICIENTS]")]
    with pytest.raises(tir.TirError) as e:
        tir.parse(cut, "<t>")
    assert "[LONGITUDINAL_COEFFICIENTS] PKX1: missing" in str(e.value) and "truncated" not in str(e.value)


# --- every key that changes the physics -------------------------------------------------
def _push(rig, force_n: float = 100.0, seconds: float = 1.5) -> float:
    """Time-domain locked-rim push: a force F along X at the contact patch's bottom point (the
    slip actuator's line), rim and axle held, actuators off, integrated until at rest; the
    stiffness is F over the point's displacement (a second method beside tyre_rig's matrix)."""
    import mujoco

    m = rig.model
    # the near-massless patch is held by the slip damper in a run; here (actuators off) it gets
    # inertia and a critical damper so that it settles (neither changes the static answer)
    patch = m.jnt_dofadr[m.joint("patch_spin_rig").id]
    m.body_inertia[m.body("patch_rig").id] = [0.5, 1.0, 0.5]
    m.dof_damping[patch] = 2 * np.sqrt(m.tendon_stiffness[m.tendon("relax_rig").id] * 1.0)
    d = mujoco.MjData(m)
    m.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_ACTUATION | mujoco.mjtDisableBit.mjDSBL_GRAVITY
    try:
        mujoco.mj_forward(m, d)
        held = [m.jnt_dofadr[m.joint(n).id] for n in ("axle_x", "wheel_spin_rig")]
        held_q = [m.jnt_qposadr[m.joint(n).id] for n in ("axle_x", "wheel_spin_rig")]
        jacp, jacr = np.zeros((3, m.nv)), np.zeros((3, m.nv))
        site = m.site("patch_centre_rig").id
        gear = m.actuator("slip_rig").gear

        def jac():
            mujoco.mj_jacSite(m, d, jacp, jacr, site)
            return gear[0] * jacp[0] + gear[4] * jacr[1]
        j = jac()
        q0 = d.qpos.copy()
        for _ in range(int(seconds / m.opt.timestep)):
            d.qfrc_applied[:] = force_n * jac()
            d.qfrc_applied[held] = 0.0
            mujoco.mj_step(m, d)
            d.qvel[held], d.qpos[held_q] = 0.0, q0[held_q]
        dq = np.zeros(m.nv)
        mujoco.mj_differentiatePos(m, dq, 1.0, q0, d.qpos)
        return force_n / float(j @ dq)
    finally:
        m.opt.disableflags &= ~int(mujoco.mjtDisableBit.mjDSBL_ACTUATION | mujoco.mjtDisableBit.mjDSBL_GRAVITY)


@pytest.mark.parametrize("axle", ["front", "rear"])
def test_locked_rim_push_gives_the_files_longitudinal_stiffness(builtin, axle):
    """Built-in car (LONGITUDINAL_STIFFNESS 381913 N/m, PCFX* absent): both methods within 1 %."""
    rig = tyre_rig.build(builtin, axle)
    assert tyre_rig.longitudinal_stiffness(rig) == pytest.approx(381913.0, rel=0.01)
    assert _push(rig) == pytest.approx(381913.0, rel=0.01)


def test_pcfx_load_dependence_of_the_longitudinal_stiffness(builtin, tmp_path):
    """MF 6.1 file with PCFX1 = 0.1: C_x = LONGITUDINAL_STIFFNESS (1 + 0.1 dfz) at the corner's load."""
    car = vehicle.load(_car(builtin, tmp_path, mf61()))
    for axle in ("front", "rear"):
        rig = tyre_rig.build(car, axle)
        want = 381913.0 * (1 + 0.1 * (rig.fz_static - 4000.0) / 4000.0)
        assert _push(rig) == pytest.approx(want, rel=0.01)


def test_a_longitudinal_stiffness_the_belt_cannot_give_is_refused(builtin, cli, tmp_path):
    text = mf61().replace("LONGITUDINAL_STIFFNESS = 381913.0", "LONGITUDINAL_STIFFNESS = 5000000.0")
    r = cli("vehicle", "check", _car(builtin, tmp_path, text))
    assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1, r.stderr
    assert "[STRUCTURAL] LONGITUDINAL_STIFFNESS" in r.stderr and "expected one the belt can give" in r.stderr


def test_damp_residual_sets_the_contact_damper(builtin, tmp_path):
    """DAMP_RESIDUAL (MF-Swift: residual damping proportional to the residual stiffness) replaces
    VERTICAL_DAMPING at the contact: the normal actuator's damping is DAMP_RESIDUAL x c_vr."""
    car = vehicle.load(_car(builtin, tmp_path, pac2002(extra_vertical="DAMP_RESIDUAL = 0.002")))
    rig = tyre_rig.build(car, "front")
    i = rig.model.actuator("tyre_rig").id
    c_vr = 1.0 / (1.0 / rig.ring.stiffness(rig.fz_static) - 1.0 / rig.ring.c_belt)
    assert -rig.model.actuator_biasprm[i, 2] == pytest.approx(0.002 * c_vr, rel=1e-9)
    assert rig.model.actuator_gainprm[i, 0] == pytest.approx(c_vr, rel=1e-9)


def test_keys_that_are_not_modelled_are_named_in_one_line(builtin, cli, tmp_path):
    text = pac2002().replace("Q_V2 = 0", "Q_V2 = 0.04").replace("Q_FCX = 0", "Q_FCX = 0.1")
    r = cli("vehicle", "check", _car(builtin, tmp_path, text, model="envelope"))
    assert r.returncode == 0, r.stderr
    lines = [x for x in r.stderr.splitlines() if "not modelled" in x]
    assert len(lines) == 1 and "Q_V2 = 0.04" in lines[0] and "Q_FCX = 0.1" in lines[0] and "t.tir" in lines[0]
    assert "not modelled: Q_V2 = 0.04" in r.stdout


def test_tyre_json_reports_both_stiffnesses(builtin, cli, tmp_path):
    r = cli("tyre", "--axle", "rear", "--modes", "--json")
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    kx = out["longitudinal_stiffness_n_per_m"]
    assert kx["tir"] == 381913.0 and kx["model"] == pytest.approx(381913.0, rel=0.01)
    assert out["estimated"] == {} and set(out["vertical_stiffness_n_per_m"]) >= {"model", "tir"}


@pytest.mark.parametrize("make", [mf61, curve_file], ids=["q_fz1_q_fz2", "deflection_load_curve"])
def test_rig_vertical_force_follows_the_files_law_from_0_to_2_fnomin(make, builtin, tmp_path):
    """The rig (gravity off: the law is the spring's, without the belt's own weight) at the axle
    heights r0 - rho(F) for F in 0.1..2 FNOMIN carries F within 1 % (for the MF 6.1 file the law
    is (Q_FZ1 rho/R0 + Q_FZ2 (rho/R0)^2) FNOMIN, evaluated here from the file's numbers), and
    nothing off the road."""
    car = vehicle.load(_car(builtin, tmp_path, make()))
    rig = tyre_rig.build(car, "front")
    rig.model.opt.gravity[:] = 0.0
    f0 = rig.ring.fz_nominal
    for frac in (0.1, 0.25, 0.5, 1.0, 1.5, 2.0):
        rho = rig.ring.deflection(frac * f0)
        if make is mf61:
            assert (Q1 * rho / 0.3135 + Q2 * (rho / 0.3135) ** 2) * f0 == pytest.approx(frac * f0, rel=1e-9)
        assert tyre_rig.static_load_at(rig, rig.ring.r0 - rho) == pytest.approx(frac * f0, rel=0.01)
    assert tyre_rig.static_load_at(rig, rig.ring.r0 + 0.005) == 0.0  # lifted off: the cable is slack


@pytest.mark.parametrize("make", [mf61, curve_file, pac2002], ids=["q_fz1_q_fz2", "curve", "pac2002"])
def test_export_keeps_the_files_characteristic_and_estimates(make, builtin, tmp_path):
    """`vehicle export` writes the .tir keys inline ([tyre.tir]); read back, the tyre is the same."""
    car = vehicle.load(_car(builtin, tmp_path, make()))
    back = vehicle.parse(car.to_toml(), "<exported>", tmp_path)
    for axle in ("front", "rear"):
        assert back.axle(axle).tyre.tir == car.axle(axle).tyre.tir
        ch, ch2 = car.axle(axle).tyre.ring().vertical, back.axle(axle).tyre.ring().vertical
        assert ch2.stiffness(3000.0) == ch.stiffness(3000.0)


def test_a_large_tyre_runs_on_the_builtin_car_with_its_belt_inertia_held_to_the_wheels(builtin):
    """A 440 mm tyre (an SUV's, 118 mm over the rear design radius): the size estimate of BELT_IYY
    (6.9 kg at 0.804 R0: 0.86 kg m^2) would exceed the car's 0.85 kg m^2 wheel; it is held to 0.6 of it."""
    from ridesim.ride import vehicle_check

    import tempfile
    with tempfile.TemporaryDirectory() as d:
        car = vehicle.load(_car(builtin, Path(d), pac2002(r0=0.44)))
        vehicle_check.check(car)
    for axle in ("front", "rear"):
        t = car.axle(axle).tyre
        want = float(f"{0.6 * car.axle(axle).masses.wheel_inertia_kgm2[1]:.4g}")
        assert t.estimated["BELT_IYY"] == want == t.tir["INERTIA"]["BELT_IYY"]
        assert MBELT * (0.804 * 0.44) ** 2 > want


def test_zero_means_not_given_and_a_softening_q_fz2():
    text = pac2002().replace(f"MBELT = {MBELT}", "MBELT = 0").replace("MASS = 9.1", "MASS = 0").replace(
        "RIM_RADIUS = 0.2032", "RIM_RADIUS = 0")
    f = tir.parse(text, "<zeros>")
    assert "BELT_MASS" in f.estimated and "MASS" not in f.used()["INERTIA"] and "RIM_RADIUS" not in f.used()["DIMENSION"]
    soft = vertical.characteristic(tir.parse(pac2002().replace("Q_FZ2 = 0", "Q_FZ2 = -5"), "<soft>").used())
    assert soft.stiffness(FNOM) == pytest.approx(CZ) and soft.stiffness(0.5 * FNOM) > soft.stiffness(2 * FNOM)
    with pytest.raises(tir.TirError, match=r"\[VERTICAL\] Q_FZ2: .*stops rising"):
        tir.parse(mf61().replace("Q_FZ2 = 15.4", "Q_FZ2 = -40"), "<too soft>")
