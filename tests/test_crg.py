"""OpenCRG roads (ridesim.roads.crg): files written here with pycrg ride like the built-in roads.

The truth is the same road given another way: a built-in road (or a CSV profile) of the
same heights. A file with the sides swapped must ride differently, so the test can fail.
"""
from __future__ import annotations

import numpy as np
import pycrg
import pytest

import ridesim
from ridesim import roads
from ridesim.vehicle.reader import si

RUN = dict(speed_kph=40.0, duration_s=1.6)


def _rmsi(road, vehicle):
    return ridesim.simulate(vehicle, road, **RUN).rmsi_mean()


def _close(a: dict, b: dict, rel: float) -> float:
    worst = max(abs(a[p] / b[p] - 1) for p in b)
    assert worst <= rel, (a, b)
    return worst


def test_bar_cleat_written_with_pycrg_gives_the_builtin_rmsi(tmp_path, builtin):
    du = 0.002  # not the runs' 2.5 mm sampling
    u = du * np.arange(int(12 / du) + 1)
    h = np.where((u >= 5.0 - 1e-9) & (u <= 5.010 + 1e-9), 0.010, 0.0)
    path = tmp_path / "cleat.crg"
    pycrg.write(path, np.column_stack([h, h, h]), du=du, v=[-1.5, 0.0, 1.5], comment="10 x 10 mm bar at 5 m")
    crg = _rmsi(f"crg:path={path}", builtin)
    bar = _rmsi("bar:height_mm=10,length_mm=10,position_m=5", builtin)
    _close(crg, bar, 0.005)


def test_left_track_is_positive_v_and_offset_moves_the_car(tmp_path, builtin):
    """A bump under the left wheels only (v > 0, OpenCRG's left) rides like a CSV road with
    that bump on h_left; the car moved by offset_m onto a file whose bump is elsewhere too."""
    du = 0.005
    u = du * np.arange(int(12 / du) + 1)
    bump = np.where((u >= 5.0) & (u <= 5.3), 0.020 * np.sin(np.pi * (u - 5.0) / 0.3) ** 2, 0.0)
    flat = np.zeros_like(u)
    path = tmp_path / "left_bump.crg"
    pycrg.write(path, np.column_stack([flat, flat, bump, bump]), du=du, v=[-2.0, 0.05, 0.15, 2.0])
    csv_left = roads.write_profile_csv(tmp_path / "left.csv", u, bump, flat)
    csv_right = roads.write_profile_csv(tmp_path / "right.csv", u, flat, bump)
    crg = _rmsi(f"crg:path={path}", builtin)
    left = _rmsi(f"csv:path={csv_left}", builtin)
    right = _rmsi(f"csv:path={csv_right}", builtin)
    _close(crg, left, 0.005)
    assert max(abs(crg[p] / right[p] - 1) for p in crg) > 0.05  # sides swapped would be seen
    # the same file, the car 0.8 m to the right: both tracks now on the flat side
    quiet = ridesim.simulate(builtin, f"crg:path={path},offset_m=-0.8", **RUN).rmsi_mean()
    assert max(quiet.values()) < 0.2 * min(crg.values())


def test_road_export_round_trip(tmp_path, builtin, cli):
    out = tmp_path / "iso.crg"
    spec = "iso8608:class=C,seed=3,length_m=40,correlation=0.5"
    r = cli("road", "export", "--road", spec, "-o", out, "--json")
    assert r.returncode == 0, r.stderr
    back = roads.road_from_spec(f"crg:path={out}")
    ref = roads.road_from_spec(spec)
    x = np.linspace(0.0, 40.0, 3001)
    for axle in ("front", "rear"):
        ht = float(si(builtin.axle(axle).design_contact_mm[1]))
        for track in roads.TRACKS:
            err = np.max(np.abs(back.height(x, track, ht) - ref.height(x, track)))
            assert err < 2e-6, (axle, track, err)  # float32 heights, linear between 2.5 mm nodes
    bar = tmp_path / "bar.crg"
    assert cli("road", "export", "--road", "bar", "-o", bar).returncode == 0
    _close(_rmsi(f"crg:path={bar}", builtin), _rmsi("bar", builtin), 0.005)


def _bad_files(tmp_path, good):
    data = good.read_bytes()
    cut = tmp_path / "truncated.crg"
    cut.write_bytes(data[: len(data) - 4000])
    header = tmp_path / "wrong_header.crg"
    header.write_bytes(data.replace(b"#:KRBI", b"#:QQQQ"))
    no_definition = tmp_path / "no_definition.crg"
    no_definition.write_bytes(data.replace(b"$KD_DEFINITION", b"$KD_DEFINITXXX"))
    text = tmp_path / "not_crg.crg"
    text.write_text("x_m,h_m\n0,0\n1,0\n")
    return {"missing": tmp_path / "missing.crg", "truncated": cut, "wrong header": header, "no data definition": no_definition, "not a CRG": text,
            "a folder": tmp_path}


def test_bad_crg_is_one_line_naming_the_file_exit_2_nothing_written(tmp_path, cli):
    good = tmp_path / "good.crg"
    assert cli("road", "export", "--road", "bar", "-o", good).returncode == 0
    bad = _bad_files(tmp_path, good)
    for what in ("missing", "truncated", "wrong header"):  # through the CLI
        path, out = bad[what], tmp_path / f"run_{what.replace(' ', '_')}.npz"
        r = cli("simulate", "--road", f"crg:path={path}", "-o", out, "--json")
        lines = [ln for ln in r.stderr.splitlines() if ln.strip()]
        assert r.returncode == 2 and r.stdout == "", (what, r.stderr)
        assert len(lines) == 1 and lines[0].startswith("ridesim: error: ") and str(path) in lines[0], (what, lines)
        assert not out.exists()
    for what, path in bad.items():  # every kind, in process: the same error, naming the file
        with pytest.raises(ridesim.UserError, match=str(path)):
            ridesim.road(f"crg:path={path}")
    with pytest.raises(ridesim.UserError, match="outside the road's width"):  # a track off the file
        ridesim.simulate(road=f"crg:path={good},offset_m=5", duration_s=0.5)
    r = cli("road", "export", "--road", "bar", "-o", tmp_path / "road.txt")
    assert r.returncode == 2 and not (tmp_path / "road.txt").exists()
    assert sorted(p.name for p in tmp_path.iterdir() if p.name.startswith(".")) == []  # no temp files left


def test_crg_roads_in_process_api_errors(tmp_path):
    with pytest.raises(ridesim.UserError, match="missing.crg"):
        ridesim.road(f"crg:path={tmp_path / 'missing.crg'}")
    with pytest.raises(ridesim.UserError, match="offset_m"):
        ridesim.road(f"crg:path={tmp_path / 'x.crg'},offset_m=abc")
