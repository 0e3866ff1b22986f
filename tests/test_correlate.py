"""ridesim correlate: test data against the model (issue 23).

The test data are written here with the formats' own libraries (pyuff, asammdf, the csv
module) from the model's own results, changed in known ways: modes at 1.03x their frequency
(error 1/1.03 - 1 = -2.91 %), a run x 1.1 and 0.137 s late (error 1/1.1 - 1 = -9.09 %).
"""
from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np
import pytest

pyuff = pytest.importorskip("pyuff")
asammdf = pytest.importorskip("asammdf")

from ridesim import api, cli  # noqa: E402
from ridesim.correlate.channels import G  # noqa: E402
from ridesim.model import modal  # noqa: E402
from ridesim.ride.run import POSITIONS  # noqa: E402

DELAY_S, GAIN = 0.137, 1.1
RUN_ERROR_PCT = 100.0 * (1.0 / GAIN - 1.0)  # (model - test) / test with test = 1.1 model: -9.09 %
MODE_ERROR_PCT = 100.0 * (1.0 / 1.03 - 1.0)  # -2.91 %
# Paper Table 14, test column (Hz), typed from shared/reference/paper_data.md
TABLE14_TEST_HZ = [22.10, 24.04, 27.88, 35.42, 42.30, 47.90, 56.72]
CHANNELS = [f"{p}_{a}" for p in POSITIONS for a in "xz"]  # y is ~0 on the bar (a symmetric road)
RUN_ARGS = ("--duration", "1.0")


def correlate(capsys, *args) -> tuple[int, dict | None, str]:
    rc = cli.main(["correlate", *map(str, args)])
    out = capsys.readouterr()
    return rc, (json.loads(out.out) if rc == 0 and "--json" in args else None), out.err


# --- modes -----------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def shapes(builtin):
    return modal.point_shapes(builtin)


def write_test_modes(path: Path, points: dict, hz, shapes, nodes_from: int = 101, moved: dict | None = None) -> None:
    """A test's UFF: nodes (dataset 15, mm) at the points, shapes (dataset 55) at them."""
    xyz = np.array(list(points.values()))
    n = np.arange(nodes_from, nodes_from + len(xyz))
    for k, dx in (moved or {}).items():
        xyz[k] += dx
    sets = [pyuff.prepare_15(node_nums=n, def_cs=0 * n, disp_cs=0 * n, color=1 + 0 * n,
                             x=xyz[:, 0], y=xyz[:, 1], z=xyz[:, 2])]
    for k, (f, s) in enumerate(zip(hz, shapes), 1):
        sets.append(pyuff.prepare_55(id1=f"test mode {k}", model_type=1, analysis_type=2, data_ch=2,
                                     spec_data_type=8, data_type=2, n_data_per_node=3, load_case=1, mode_n=k,
                                     freq=float(f), modal_m=1.0, modal_damp_vis=0.0, modal_damp_his=0.0,
                                     node_nums=n, r1=s[:, 0], r2=s[:, 1], r3=s[:, 2]))
    pyuff.UFF(str(path)).write_sets(sets, mode="add")


def test_test_modes_at_103_percent_pair_with_error_and_mac(tmp_path, capsys, shapes):
    path = tmp_path / "test.unv"
    write_test_modes(path, shapes.points_mm, 1.03 * shapes.hz, 2.0 * shapes.shapes)  # any scale: MAC
    out_dir = tmp_path / "rep"
    rc, doc, err = correlate(capsys, "--modes", path, "--json", "-o", out_dir)
    assert rc == 0, err
    pairs = doc["pairs"]
    assert [(p["test_mode"], p["model_mode"]) for p in pairs] == [(k, k) for k in range(1, 8)]
    for p, f in zip(pairs, shapes.hz):
        assert p["error_pct"] == pytest.approx(MODE_ERROR_PCT, abs=2e-3)  # UFF keeps 6 digits
        assert p["error_hz"] == pytest.approx(f - 1.03 * f, abs=1e-3)
        assert p["mac"] >= 0.99
    macs = np.array(doc["mac_matrix"])
    assert macs.shape == (7, 7) and np.all(np.diag(macs) >= 0.99)
    assert all(m["distance_mm"] < 0.01 for m in doc["points"]) and len(doc["points"]) == len(shapes.points_mm)
    assert json.loads((out_dir / "correlation.json").read_text()) == doc
    assert "mac.png" in (out_dir / "index.html").read_text() and (out_dir / "mac.png").stat().st_size > 0


def test_pairing_follows_shapes_not_order(tmp_path, capsys, shapes):
    """Test modes 1 and 3 carry each other's shapes (at their own frequencies): pairs 1-3 and 3-1."""
    swapped = shapes.shapes.copy()
    swapped[[0, 2]] = swapped[[2, 0]]
    path = tmp_path / "swapped.unv"
    write_test_modes(path, shapes.points_mm, 1.03 * shapes.hz, swapped)
    rc, doc, err = correlate(capsys, "--modes", path, "--json", "--plot", tmp_path / "mac.png")
    assert rc == 0, err
    assert (tmp_path / "mac.png").stat().st_size > 0
    pairs = {p["test_mode"]: p for p in doc["pairs"]}
    assert {k: p["model_mode"] for k, p in pairs.items()} == {1: 3, 2: 2, 3: 1, 4: 4, 5: 5, 6: 6, 7: 7}
    assert pairs[1]["mac"] >= 0.99 and pairs[1]["model_hz"] == pytest.approx(shapes.hz[2])
    assert pairs[1]["error_pct"] == pytest.approx(100 * (shapes.hz[2] / (1.03 * shapes.hz[0]) - 1), abs=2e-3)


def test_table14_test_column_against_the_built_in_body(tmp_path, capsys):
    """Paired by order; the model's Hz are modal --json's, errors as the report's Table 14 gives them."""
    path = tmp_path / "table14.csv"
    path.write_text("# paper Table 14, test\nmode,shape,test_hz\n" + "".join(
        f"{k},mode {k},{f}\n" for k, f in enumerate(TABLE14_TEST_HZ, 1)))
    rc, doc, err = correlate(capsys, "--modes", path, "--json")
    assert rc == 0, err
    assert cli.main(["modal", "--json"]) == 0
    model = json.loads(capsys.readouterr().out)["modes"]
    assert [p["test_hz"] for p in doc["pairs"]] == TABLE14_TEST_HZ
    for p, m, f in zip(doc["pairs"], model, TABLE14_TEST_HZ):
        assert p["model_mode"] == p["test_mode"] == m["mode"] and p["model_hz"] == pytest.approx(m["model_hz"])
        assert p["error_hz"] == pytest.approx(m["model_hz"] - f)
        assert p["error_pct"] == pytest.approx(100 * (m["model_hz"] / m["test_hz"] - 1))  # report.py's column
        assert abs(p["error_pct"]) < 0.01 and p["mac"] is None  # the body is tuned to this column
    assert doc["mac_matrix"] is None
    one_per_line = tmp_path / "t.txt"
    one_per_line.write_text("\n".join(map(str, TABLE14_TEST_HZ[:3])) + "\n")
    rc, doc3, _ = correlate(capsys, "--modes", one_per_line, "--json")
    assert rc == 0 and [p["error_hz"] for p in doc3["pairs"]] == [p["error_hz"] for p in doc["pairs"][:3]]


def test_modal_json_points_shapes_and_uff(tmp_path, capsys, builtin):
    """Points are the vehicle file's sensors and (mirrored) body-side hardpoints; --uff writes the
    same points and shapes, which pyuff reads back and correlate pairs with MAC 1 and no error."""
    path = tmp_path / "model.unv"
    assert cli.main(["modal", "--json", "--uff", str(path)]) == 0
    doc = json.loads(capsys.readouterr().out)
    points = doc["points"]
    assert points["sensors.driver"] == pytest.approx(builtin.sensors["driver"])
    right = builtin.axle("front").hardpoints["strut_top"]
    assert points["fr.strut_top"] == pytest.approx(right) and points["fl.strut_top"] == pytest.approx(
        [right[0], -right[1], right[2]])
    first = doc["modes"][0]
    assert first["name"] == "1st torsion" and set(first["shape"]) == set(points)
    # a torsion: the left and right strut tops move vertically in opposition
    assert first["shape"]["fl.strut_top"][2] * first["shape"]["fr.strut_top"][2] < 0
    sets = pyuff.UFF(str(path)).read_sets()
    nodes = next(s for s in sets if s["type"] == 15)
    assert np.allclose(np.c_[nodes["x"], nodes["y"], nodes["z"]], list(points.values()), rtol=1e-5)
    modes = [s for s in sets if s["type"] == 55]
    assert [s["freq"] for s in modes] == pytest.approx([m["model_hz"] for m in doc["modes"]], rel=1e-5)
    assert np.allclose(np.c_[modes[1]["r1"], modes[1]["r2"], modes[1]["r3"]],
                       list(doc["modes"][1]["shape"].values()), rtol=1e-5, atol=1e-9)
    rc, back, err = correlate(capsys, "--modes", path, "--json")
    assert rc == 0, err
    assert all(p["mac"] > 0.9999 and abs(p["error_pct"]) < 1e-3 for p in back["pairs"])


# --- measured runs -----------------------------------------------------------------------
@pytest.fixture(scope="module")
def saved_run(tmp_path_factory):
    """The built-in car's bar run, 1 s, saved once for the module: (path, Run)."""
    path = tmp_path_factory.mktemp("corr") / "run.npz"
    run = api.simulate(duration_s=1.0)
    run.save(path)
    return path, api.load_run(path)


UNITS = {"x": ("g", 1.0 / G), "z": ("mm/s^2", 1e3)}  # units converted back by the reader


def measured(run):
    """The test: the model x 1.1, 0.137 s late (time stamps shifted), in the units of UNITS."""
    t = run.t + DELAY_S
    return t, {f"acc_{k}": (UNITS[k[-1]][0], GAIN * UNITS[k[-1]][1] * run.acc(*k.split("_"))) for k in CHANNELS}


def write_mdf(path, run, version="4.10"):
    t, chans = measured(run)
    mdf = asammdf.MDF(version=version)
    mdf.append([asammdf.Signal(x, t, name=n, unit=u) for n, (u, x) in chans.items()])
    mdf.save(str(path), overwrite=True)


def uff58(name, unit, t, x, binary):
    return pyuff.prepare_58(binary=binary, id1=name, func_type=1, rsp_node=1, rsp_dir=3, ref_node=0, ref_dir=0,
                            ord_data_type=4, num_pts=len(x), abscissa_spacing=1, abscissa_min=float(t[0]),
                            abscissa_inc=float(t[1] - t[0]), data=x, x=t, abscissa_spec_data_type=17,
                            abscissa_len_unit_exp=0, abscissa_force_unit_exp=0, abscissa_temp_unit_exp=0,
                            abscissa_axis_units_lab="s", ordinate_spec_data_type=12, ordinate_len_unit_exp=1,
                            ordinate_force_unit_exp=0, ordinate_temp_unit_exp=0, ordinate_axis_units_lab=unit,
                            orddenom_spec_data_type=0, orddenom_len_unit_exp=0, orddenom_force_unit_exp=0,
                            orddenom_temp_unit_exp=0, orddenom_axis_units_lab="", z_axis_spec_data_type=0,
                            z_axis_len_unit_exp=0, z_axis_force_unit_exp=0, z_axis_temp_unit_exp=0,
                            z_axis_axis_units_lab="", z_axis_value=0.0)


def write_uff(path, run, binary=0):
    t, chans = measured(run)
    pyuff.UFF(str(path)).write_sets([uff58(n, u, t, x, binary) for n, (u, x) in chans.items()], mode="add")


def write_csv(path, run):
    t, chans = measured(run)
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["time [s]"] + [f"{n} [{u}]" for n, (u, _) in chans.items()])
        w.writerows(np.c_[t, np.stack([x for _, x in chans.values()], axis=1)].tolist())


WRITERS = {"run.mf4": write_mdf, "run_v3.mdf": lambda p, r: write_mdf(p, r, "3.30"), "run.unv": write_uff, "run_58b.uff": lambda p, r: write_uff(p, r, 1),
           "run.csv": write_csv}


def assert_run_errors(doc, channels=CHANNELS):
    assert doc["time_offset_s"] == pytest.approx(DELAY_S, abs=1e-3)
    assert set(doc["positions"]) == set(channels)
    for k, m in doc["positions"].items():
        assert m["rmsi_error_pct"] == pytest.approx(RUN_ERROR_PCT, abs=0.3), k
        assert m["a_w_error_pct"] == pytest.approx(RUN_ERROR_PCT, abs=0.3), k
        assert m["rmsi_test"] == pytest.approx(GAIN * m["rmsi_model"], rel=3e-3), k


@pytest.mark.parametrize("name", list(WRITERS))
def test_measured_run_x_1_1_late(tmp_path, capsys, saved_run, name):
    path = tmp_path / name
    WRITERS[name](path, saved_run[1])
    rc, doc, err = correlate(capsys, "--measured", path, "--run", saved_run[0], "--json")
    assert rc == 0, err
    assert_run_errors(doc)
    # the saved run's own metrics: the model column is what simulate reports
    assert doc["positions"]["driver_z"]["rmsi_model"] == pytest.approx(saved_run[1].rmsi_mean()["driver"], rel=1e-3)


@pytest.mark.parametrize("rate_hz", [1000.0, 5000.0])
def test_logger_at_another_rate_from_time_zero(tmp_path, capsys, saved_run, rate_hz):
    """A logger at its own rate (coarser and finer than the model's 1250 Hz), started 0.137 s
    before the run (at rest until then): the model's record interpolated onto its clock."""
    run = saved_run[1]
    t = np.arange(0.0, run.t[-1] + DELAY_S, 1.0 / rate_hz)
    path = tmp_path / "logger.csv"
    cols = {k: GAIN * np.interp(t - DELAY_S, run.t, run.acc(*k.split("_")), left=0.0) for k in CHANNELS[1::2]}

    def write(offset):
        path.write_text("t," + ",".join(f"acc_{k}" for k in cols) + "\n" + "".join(
            ",".join(f"{v:.9g}" for v in row) + "\n" for row in np.c_[t, np.stack(list(cols.values()), 1) + offset]))

    write(0.0)
    rc, doc, err = correlate(capsys, "--measured", path, "--run", saved_run[0], "--json")
    assert rc == 0, err
    assert doc["sample_rate_hz"]["common"] == pytest.approx(min(rate_hz, 1250.0))
    assert_run_errors(doc, list(cols))
    # the same logger reading gravity on z: --remove-mean takes it out (the run's mean is ~0)
    write(G)
    rc, doc, err = correlate(capsys, "--measured", path, "--run", saved_run[0], "--json", "--remove-mean")
    assert rc == 0, err
    assert_run_errors(doc, list(cols))


def test_mapping_file_and_running_the_model(tmp_path, capsys, saved_run):
    """Test channels CH1..CH4 (one with the opposite sign), mapped by a file in g; the model run
    by correlate itself (--duration 1) is the saved one; the page and its figure are written."""
    run = saved_run[1]
    t = run.t + DELAY_S
    mdf = asammdf.MDF(version="4.10")
    mapped = ["driver_z", "floor_x", "vip_z", "passenger_z"]
    sign = {k: (-1.0 if k == "vip_z" else 1.0) for k in mapped}
    mdf.append([asammdf.Signal(sign[k] * GAIN * run.acc(*k.split("_")) / G, t, name=f"CH{i}", unit="")
                for i, k in enumerate(mapped, 1)])
    path = tmp_path / "logger.mf4"
    mdf.save(str(path), overwrite=True)
    mapping = tmp_path / "map.csv"
    mapping.write_text("channel,position,axis,sign,unit\n" + "".join(
        f"CH{i},{k.split('_')[0]},{k[-1]},{sign[k]:+.0f},g\n" for i, k in enumerate(mapped, 1)))
    out = tmp_path / "page"
    rc, doc, err = correlate(capsys, "--measured", path, "--map", mapping, *RUN_ARGS, "--json", "-o", out)
    assert rc == 0, err
    assert_run_errors(doc, mapped)
    assert doc["positions"]["vip_z"]["channel"] == "CH3"
    assert json.loads((out / "correlation.json").read_text()) == doc
    assert "overlay.png" in (out / "index.html").read_text() and (out / "overlay.png").stat().st_size > 0


# --- bad input ------------------------------------------------------------------------------
def assert_refused(capsys, args, *words, out=None):
    rc = cli.main(["correlate", *map(str, args)])
    err = capsys.readouterr().err
    assert rc == 2, err
    assert err.startswith("ridesim: error: ") and err.count("\n") == 1, err
    for w in words:
        assert str(w) in err, (w, err)
    if out is not None:
        assert not Path(out).exists()


def test_bad_measured_input(tmp_path, capsys, saved_run):
    npz = saved_run[0]
    out = tmp_path / "page"
    other = tmp_path / "run.txt"
    other.write_text("t,acc_driver_z\n0,1\n")
    assert_refused(capsys, ["--measured", other, "--run", npz, "-o", out], "run.txt", "unknown format", out=out)
    fake = tmp_path / "fake.mf4"
    fake.write_text("t,acc_driver_z\n0,1\n")
    assert_refused(capsys, ["--measured", fake, "--run", npz, "-o", out], "fake.mf4", "MDF", out=out)
    fake_uff = tmp_path / "fake.unv"
    fake_uff.write_text("this is not a universal file\n")
    assert_refused(capsys, ["--measured", fake_uff, "--run", npz], "fake.unv", "UFF")
    t = np.arange(0, 1, 0.001)
    nomatch = tmp_path / "nomatch.csv"
    nomatch.write_text("t,speed,acc_seat_z\n" + "".join(f"{x},1,2\n" for x in t))
    assert_refused(capsys, ["--measured", nomatch, "--run", npz, "-o", out], "nomatch.csv", "no channel matches",
                   "acc_seat_z", out=out)
    slow = tmp_path / "slow.csv"
    slow.write_text("t,acc_driver_z\n" + "".join(f"{x},{np.sin(x)}\n" for x in np.arange(0, 1, 0.01)))
    assert_refused(capsys, ["--measured", slow, "--run", npz, "-o", out], "slow.csv", "acc_driver_z", "100 Hz",
                   out=out)
    good = tmp_path / "good.csv"
    good.write_text("t,acc_driver_z [furlong]\n" + "".join(f"{x},1\n" for x in t))
    assert_refused(capsys, ["--measured", good, "--run", npz], "good.csv", "acc_driver_z", "furlong")
    write_csv(good, saved_run[1])
    mapping = tmp_path / "map.csv"
    mapping.write_text("channel,position,axis,sign\nacc_driver_z,driver,z,1\nCH7,floor,z,1\n")
    assert_refused(capsys, ["--measured", good, "--map", mapping, "--run", npz, "-o", out], "map.csv", "CH7",
                   "good.csv", out=out)
    mapping.write_text("channel,position,axis,sign\nacc_driver_z,dashboard,z,1\n")
    assert_refused(capsys, ["--measured", good, "--map", mapping, "--run", npz], "map.csv", "dashboard")
    mapping.write_text("channel,position,axis,sign\nacc_driver_z,driver,w,1\n")
    assert_refused(capsys, ["--measured", good, "--map", mapping, "--run", npz], "map.csv", "axis")
    mapping.write_text("name,where\nacc_driver_z,driver\n")
    assert_refused(capsys, ["--measured", good, "--map", mapping, "--run", npz], "map.csv", "header")
    assert_refused(capsys, ["--measured", tmp_path / "missing.mf4", "--run", npz], "missing.mf4")
    assert_refused(capsys, ["--measured", good, "--map", tmp_path / "nomap.csv", "--run", npz], "nomap.csv")
    (tmp_path / "folder.csv").mkdir()
    assert_refused(capsys, ["--measured", tmp_path / "folder.csv", "--run", npz], "folder.csv")
    assert_refused(capsys, ["--measured", good, "--run", good], "good.csv", "saved run")
    assert_refused(capsys, ["--measured", good, "--run", npz, "--plot", tmp_path / "x.notafigure"], "x.notafigure")


def test_bad_modes_input(tmp_path, capsys, shapes):
    out = tmp_path / "page"
    far = tmp_path / "far.unv"
    write_test_modes(far, shapes.points_mm, shapes.hz, shapes.shapes, moved={3: [0.0, 0.0, 200.0]})
    assert_refused(capsys, ["--modes", far, "-o", out], "far.unv", "test node 104", "200.0 mm", "fl.strut_top",
                   out=out)
    rc, doc, err = correlate(capsys, "--modes", far, "--tolerance", "250", "--json")
    assert rc == 0, err
    assert doc["points"][3]["distance_mm"] == pytest.approx(200.0, abs=0.1)
    other = tmp_path / "modes.mf4"
    other.write_text("x")
    assert_refused(capsys, ["--modes", other], "modes.mf4", "unknown format")
    table = tmp_path / "t14.csv"
    table.write_text("\n".join(map(str, TABLE14_TEST_HZ)))
    assert_refused(capsys, ["--modes", table, "--plot", tmp_path / "mac.png"], "--plot", "no shapes",
                   out=tmp_path / "mac.png")
    assert_refused(capsys, ["--modes", table, "--map", table], "--map", "--measured")
    table = tmp_path / "bad.csv"
    table.write_text("test_hz\n22.1\n-3\n")
    assert_refused(capsys, ["--modes", table], "bad.csv", "row 3", "positive")
    table.write_text("1,2\n3,4\n")
    assert_refused(capsys, ["--modes", table], "bad.csv", "test_hz")
    only_nodes = tmp_path / "nodes.unv"
    n = np.arange(1, 4)
    pyuff.UFF(str(only_nodes)).write_sets([pyuff.prepare_15(node_nums=n, def_cs=0 * n, disp_cs=0 * n,
                                                            color=1 + 0 * n, x=1.0 * n, y=0.0 * n, z=0.0 * n)],
                                          mode="add")
    assert_refused(capsys, ["--modes", only_nodes], "nodes.unv", "dataset 55")
    elsewhere = tmp_path / "elsewhere.unv"
    write_test_modes(elsewhere, shapes.points_mm, shapes.hz, shapes.shapes)
    sets = pyuff.UFF(str(elsewhere)).read_sets()
    sets[0]["node_nums"] = [n + 1000 for n in sets[0]["node_nums"]]  # the nodes renumbered, the shapes not
    elsewhere.unlink()
    pyuff.UFF(str(elsewhere)).write_sets(sets, mode="add")
    assert_refused(capsys, ["--modes", elsewhere], "elsewhere.unv", "node 101", "dataset 15")
    flat = tmp_path / "flat.unv"  # a mode measured as all zeros (a dead channel): its MAC is 0/0
    zeroed = np.array(shapes.shapes, float)
    zeroed[2] = 0.0
    write_test_modes(flat, shapes.points_mm, shapes.hz, zeroed)
    assert_refused(capsys, ["--modes", flat], "flat.unv", "mode 3", "all zero")


def test_fe_body_shapes_are_the_fe_files_own(tmp_path):
    """An FE body: each point's shape is the FE file's mass-normalised phi (translations) at the
    node the point is mapped to, up to the sign of the mode."""
    from ridesim.examples import fe_frame

    from ridesim.bodies import fe_ritz
    from ridesim.model import builder
    from ridesim.vehicle import reader as vehicle

    frame = fe_frame.Frame()
    frame.write_npz(tmp_path / "body.npz", 22)
    (tmp_path / "car.toml").write_text(fe_frame.fe_vehicle_text(frame, "body.npz", max_hz=60.0))
    v = vehicle.load(tmp_path / "car.toml")
    got, plan = modal.point_shapes(v), fe_ritz.plan(v, builder)
    assert got.hz == pytest.approx(plan.kept.freq_hz, rel=1e-3)
    for j, shape in enumerate(got.shapes):
        want = np.stack([plan.kept.phi[j][plan.point_node[n], :3] for n in got.points_mm])
        sign = np.sign(want.ravel() @ shape.ravel())
        assert np.max(np.abs(sign * shape - want)) < 2e-3 * np.max(np.abs(want)), j
