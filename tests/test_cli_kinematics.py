"""`ridesim kinematics`, `ridesim index` and `ridesim vehicle export` from the command line.

The JSON layout is the output contract of docs/conventions.md (other tools parse it); numbers are checked against
the library, files for their content, and failures for exit code 2 with one line on stderr.
"""
from __future__ import annotations

import csv
import json
import re
import struct

import numpy as np
import pytest

from images import assert_drawn_png
from ridesim.design.performance import performance_index

CURVE_KEYS = ("travel_mm", "toe_deg", "camber_deg", "wheelbase_change_mm", "kingpin_offset_mm", "caster_deg")
SDF_OF_KEY = {"toe_deg": "toe", "camber_deg": "camber", "wheelbase_change_mm": "wheelbase_change",
              "kingpin_offset_mm": "kingpin_offset", "caster_deg": "caster"}
ONE_LINE_ASSEMBLY = re.compile(
    r"^ridesim: error: no assembly at \+\d+\.\d mm\b.*\b(tie rod SS|lower arm SR|strut SC) constraint "
    r"residual \d[\d.e+-]* mm")


def _json(r) -> dict:
    """stdout must be exactly one JSON object (and a newline)."""
    assert r.returncode == 0, r.stderr
    obj = json.loads(r.stdout)
    assert isinstance(obj, dict)
    assert r.stdout.strip().count("\n") == 0
    return obj


# ---------------------------------------------------------------------------------------
# 9. The JSON contract
# ---------------------------------------------------------------------------------------
@pytest.mark.parametrize("axle", ["front", "rear"])
def test_kinematics_json_contract(axle, builtin, cli, tmp_path):
    obj = _json(cli("kinematics", "--axle", axle, "--travel", "-80:80:41", "--json", cwd=tmp_path))
    assert set(obj) == {"axle", "curves"}
    assert obj["axle"] == axle
    rows = obj["curves"]
    assert isinstance(rows, list) and len(rows) == 41
    travel = np.linspace(-80.0, 80.0, 41)
    ref = builtin.axle(axle).corner().curves(travel)
    for i, row in enumerate(rows):
        assert set(CURVE_KEYS) <= set(row)
        assert row["travel_mm"] == pytest.approx(travel[i], abs=1e-12)
        for key, sdf in SDF_OF_KEY.items():
            if axle == "rear" and key in ("kingpin_offset_mm", "caster_deg"):
                assert row[key] is None
            else:
                assert isinstance(row[key], float)
                assert row[key] == pytest.approx(ref[sdf][i], abs=1e-12)
    assert list(tmp_path.iterdir()) == []  # --json alone writes no file
    toe80 = rows[-1]["toe_deg"]
    assert toe80 == pytest.approx(-0.54 if axle == "front" else 1.96, abs=0.01)


def test_kinematics_json_both_axles(cli):
    obj = _json(cli("kinematics", "--travel", "-80:80:5", "--json"))
    assert [a["axle"] for a in obj["axles"]] == ["front", "rear"]
    assert all(len(a["curves"]) == 5 for a in obj["axles"])


def test_index_json_contract(builtin, cli):
    obj = _json(cli("index", "--axle", "front", "--json"))
    assert set(obj) == {"axle", "index"}
    assert obj["axle"] == "front"
    assert set(obj["index"]) == {"toe", "camber", "wheelbase_change", "kingpin_offset", "caster"}
    ref = performance_index(builtin.axle("front"))
    for fr, val in obj["index"].items():
        assert isinstance(val, float) and np.isfinite(val)
        assert val == pytest.approx(ref[fr], rel=1e-12)
    rear = _json(cli("index", "--axle", "rear", "--json"))
    assert {"toe", "camber", "wheelbase_change"} <= set(rear["index"])


def test_kinematics_csv_and_plot(builtin, cli, tmp_path):
    out, png = tmp_path / "curves.csv", tmp_path / "curves.png"
    r = cli("kinematics", "--travel", "-80:80:41", "-o", out, "--plot", png, "--json", cwd=tmp_path)
    obj = _json(r)  # files and JSON together: stdout still holds only the JSON
    assert [a["axle"] for a in obj["axles"]] == ["front", "rear"]
    with out.open() as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 82
    assert {"axle", "travel_mm", "toe_deg", "camber_deg", "wheelbase_change_mm", "kingpin_offset_mm",
            "caster_deg", "kingpin_inclination_deg", "motion_ratio"} <= set(rows[0])
    travel = np.linspace(-80.0, 80.0, 41)
    for axle in ("front", "rear"):
        mine = [row for row in rows if row["axle"] == axle]
        assert len(mine) == 41
        ref = builtin.axle(axle).corner().curves(travel)
        assert np.allclose([float(row["travel_mm"]) for row in mine], travel, atol=1e-9)
        assert np.allclose([float(row["toe_deg"]) for row in mine], ref["toe"], atol=1e-8, rtol=0)
        assert np.allclose([float(row["wheelbase_change_mm"]) for row in mine], ref["wheelbase_change"],
                           atol=1e-7, rtol=0)
        if axle == "rear":
            assert all(row["caster_deg"] == "" for row in mine)
    data = png.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    width, height = struct.unpack(">II", data[16:24])
    assert width >= 800 and height >= 400, (width, height)
    assert_drawn_png(png)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["curves.csv", "curves.png"]  # no temp files


def test_kinematics_table_without_json(builtin, cli):
    r = cli("kinematics", "--axle", "front", "--travel", "-80:80:9")
    assert r.returncode == 0, r.stderr
    assert "front axle" in r.stdout and "toe_deg" in r.stdout
    lines = r.stdout.splitlines()
    head = lines[1].split()
    travel = np.linspace(-80.0, 80.0, 9)
    ref = builtin.axle("front").corner().curves(travel)  # the library's solution, to the table's 4 decimals
    for i, line in enumerate(lines[2:11]):
        row = dict(zip(head[1:], map(float, line.split())))  # "travel mm" is two words of the head
        assert set(row) >= set(SDF_OF_KEY) and float(line.split()[0]) == travel[i]
        for key, sdf in SDF_OF_KEY.items():
            assert row[key] == pytest.approx(ref[sdf][i], abs=5.01e-5), (travel[i], key)
    assert f"{ref['toe'][-1]:.4f}" in lines[10]  # toe at +80 mm (-0.5426)


# ---------------------------------------------------------------------------------------
# 5. A stroke the linkage cannot reach, from the CLI
# ---------------------------------------------------------------------------------------
@pytest.mark.parametrize("extra", [["-o", "out.csv", "--plot", "out.png"], ["--json"]])
def test_unreachable_travel_exits_2_and_writes_nothing(extra, cli, tmp_path):
    r = cli("kinematics", "--travel", "-50:400:10", *extra, cwd=tmp_path)
    assert r.returncode == 2
    assert r.stdout == ""
    assert "Traceback" not in r.stderr
    lines = r.stderr.splitlines()
    assert len(lines) == 1, r.stderr
    assert ONE_LINE_ASSEMBLY.match(lines[0]), lines[0]
    assert list(tmp_path.iterdir()) == []


def test_unknown_figure_type_exits_2(cli, tmp_path):
    r = cli("kinematics", "--axle", "front", "--plot", "curves.foo", cwd=tmp_path)
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert len(r.stderr.splitlines()) == 1, r.stderr
    assert "curves.foo" in r.stderr and ".png" in r.stderr
    assert list(tmp_path.iterdir()) == []


def test_bad_travel_option(cli, tmp_path):
    for spec in ("80:-80:41", "-80:80", "a:b:c", "-80:80:1"):
        r = cli("kinematics", "--travel", spec, "-o", "x.csv", cwd=tmp_path)
        assert r.returncode == 2 and len(r.stderr.splitlines()) == 1, (spec, r.stderr)
        assert "--travel" in r.stderr and "expected" in r.stderr
    assert list(tmp_path.iterdir()) == []


# ---------------------------------------------------------------------------------------
# 7. Export round trip, from the CLI
# ---------------------------------------------------------------------------------------
def test_exported_vehicle_gives_identical_json(builtin, cli, tmp_path):
    path = tmp_path / "f.toml"
    r = cli("vehicle", "export", path)
    assert r.returncode == 0 and r.stdout == "", r.stderr
    for command in (("kinematics", "--json"), ("index", "--json")):
        ref = cli(*command)
        got = cli(*command, "--vehicle", path)
        assert got.returncode == 0 and ref.returncode == 0, got.stderr
        assert got.stdout == ref.stdout
    # the comment-free writer gives the same results as well
    plain = tmp_path / "plain.toml"
    plain.write_text(builtin.to_toml())
    assert cli("kinematics", "--json", "--vehicle", plain).stdout == cli("kinematics", "--json").stdout


# ---------------------------------------------------------------------------------------
# 8. A zero target from the CLI
# ---------------------------------------------------------------------------------------
def test_zero_target_index_exits_2(exported_text, cli, tmp_path):
    """A zero target curve makes Eq. 5 divide by zero: the reader refuses the file for every
    command (vehicle check included), not only index and design."""
    old = "toe_deg = [-0.30, -0.35, 0.0, 0.60, 1.40]"
    assert old in exported_text
    path = tmp_path / "zero.toml"
    path.write_text(exported_text.replace(old, "toe_deg = [0.0, 0.0, 0.0, 0.0, 0.0]"))
    for args in (("index", "--vehicle", path, "--json"), ("index", "--vehicle", path, "--axle", "front"),
                 ("vehicle", "check", path)):
        r = cli(*args)
        assert r.returncode == 2
        assert r.stdout == "" and "Traceback" not in r.stderr and "NaN" not in r.stderr
        assert len(r.stderr.splitlines()) == 1
        assert "axles.rear.targets.toe_deg" in r.stderr and "not identically zero" in r.stderr
    # a vehicle built in code still gets the index's own error
    from dataclasses import replace

    from ridesim.design import performance
    from ridesim.vehicle import reader as vehicle

    v = vehicle.parse(exported_text)
    ax = v.axle("rear")
    zero = replace(ax.targets, curves={**ax.targets.curves, "toe": (0.0,) * len(ax.targets.travel_mm)})
    with pytest.raises(performance.UndefinedIndexError, match="toe target curve is identically zero"):
        performance.performance_index(replace(ax, targets=zero))
