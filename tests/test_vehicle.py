"""Vehicle files: malformed files rejected by the CLI with one clear line; TOML round trips.

Every malformed file starts from `ridesim vehicle export` of the built-in vehicle with one
edit, and goes through both `ridesim vehicle check FILE` and
`ridesim kinematics --vehicle FILE -o out.csv` in a fresh process: exit code 2, one line on
stderr naming the file, the key path and what was expected, no traceback, no output file.
"""
from __future__ import annotations

import re
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

import numpy as np
import pytest

from ridesim.vehicle import reader as vehicle
from ridesim.vehicle.reader import VehicleError


@dataclass(frozen=True)
class Bad:
    """One malformed file: replace ``old`` by ``new`` (first occurrence after ``after``)."""

    old: str
    new: str
    expect: tuple[str, ...]  # fragments the one-line message must hold (key path, expected)
    after: str = ""


FRONT_TIE_INNER = "tie_rod_inner = [1915.0, 330.0, 264.0]"
BAD_FILES = {
    "unknown key (did you mean)": Bad(
        "static_toe_deg = 0.0", "static_tow_deg = 0.0",
        ("axles.front.static_tow_deg", "unknown key", "did you mean 'static_toe_deg'", "expected one of")),
    "unknown table (did you mean)": Bad(
        "[axles.rear.tyre]", "[axles.rear.tyres]",
        ("axles.rear.tyres", "unknown key", "did you mean 'tyre'")),
    "missing hardpoint": Bad(
        "strut_top = [1756.0, 582.0, 787.0]\n", "",
        ("axles.front.hardpoints.strut_top", "missing", "expected", "mm")),
    "missing rear hardpoint": Bad(
        "upper_trailing_inner = [4350.0, 561.0, 620.0]\n", "",
        ("axles.rear.hardpoints.upper_trailing_inner", "missing", "expected")),
    "wrong vector length": Bad(
        "strut_top = [1756.0, 582.0, 787.0]", "strut_top = [1756.0, 582.0]",
        ("axles.front.hardpoints.strut_top", "found [1756.0, 582.0]", "expected a list of 3 numbers")),
    "nan coordinate": Bad(
        "lower_ball_joint = [1716.0, 738.0, 135.0]", "lower_ball_joint = [nan, 738.0, 135.0]",
        ("axles.front.hardpoints.lower_ball_joint", "nan", "expected a list of 3 finite numbers")),
    "infinite mass": Bad(
        "mass_kg = 1280.0", "mass_kg = inf", ("body.mass_kg", "found inf", "expected a finite number")),
    "negative mass": Bad(
        "carrier_kg = 16.0", "carrier_kg = -16.0",
        ("axles.front.masses.carrier_kg", "found -16.0", "expected a number >= 0.1 and <= 1000 kg")),
    "mass of the wrong type": Bad(
        "wheel_kg = 18.0", 'wheel_kg = "heavy"', ("axles.rear.masses.wheel_kg", "'heavy'", "expected a number")),
    "zero-length link": Bad(
        FRONT_TIE_INNER, "tie_rod_inner = [1855.0, 703.0, 265.0]",
        ("axles.front.hardpoints.tie_rod_inner", "zero length", "expected >= 1 mm")),
    "coincident bush axis points": Bad(
        "lower_arm_rear = [2079.0, 358.0, 152.0]", "lower_arm_rear = [1765.0, 375.0, 143.0]",
        ("axles.front.hardpoints.lower_arm_rear", "coincide", "expected two distinct points")),
    "contact point at the wheel centre (radius 0)": Bad(
        "tyre_contact = [1724.0, 772.0, -67.4]", "tyre_contact = [1724.0, 772.0, 256.0]",
        ("axles.front.hardpoints.tyre_contact", "expected a contact point >= 100 mm below the wheel centre")),
    "tyre radius 0": Bad(
        'property_file = "paper_sedan_front.tir"', 'property_file = "paper_sedan_front.tir"\nfree_radius_mm = 0.0',
        ("axles.front.tyre.free_radius_mm", "found 0.0", "expected a number >= 100")),
    "TOML syntax error": Bad(
        "[axles.front.spring]", "[axles.front.spring", ("TOML syntax error", "line")),
    "wrong suspension type": Bad(
        'suspension = "five_link"', 'suspension = "de_dion"',
        ("axles.rear.suspension", "'de_dion'", "expected one of 'mcpherson', 'five_link'")),
    "non-increasing target travel": Bad(
        "travel_mm = [-80.0, -40.0, 0.0, 40.0, 80.0]", "travel_mm = [-80.0, -40.0, 0.0, 0.0, 80.0]",
        ("axles.front.targets.travel_mm", "expected strictly increasing strokes")),
    "target of the wrong length": Bad(
        "toe_deg = [-0.15, -0.03, 0.0, -0.09, -0.35]", "toe_deg = [-0.15, -0.03, 0.0, -0.09]",
        ("axles.front.targets.toe_deg", "expected a list of 5 numbers")),
    "a linkage that cannot assemble": Bad(
        FRONT_TIE_INNER, "tie_rod_inner = [1855.0, 703.0, 260.0]",
        ("axles.front.hardpoints", "no assembly at", "constraint residual", "expected")),
    "left-side hardpoint (y < 0)": Bad(
        "strut_top = [1756.0, 582.0, 787.0]", "strut_top = [1756.0, -582.0, 787.0]",
        ("axles.front.hardpoints.strut_top", "expected the right corner (y > 0 mm)")),
    "unknown dp set": Bad(
        'dp_set = "paper"', 'dp_set = "most"', ("axles.front.dp_set", "expected one of 'paper', 'all'")),
}


def _edit(text: str, bad: Bad) -> str:
    assert text.count(bad.old) >= 1, f"the exported file no longer holds {bad.old!r}"
    return text.replace(bad.old, bad.new, 1)


def test_there_are_at_least_ten_kinds_each_its_own_mistake_over_the_whole_file(exported_text):
    """Ten kinds or more, and each a real, different one: its own edit of the exported file,
    drawing its own message; together they reach the body and both axles."""
    assert len(BAD_FILES) >= 10
    edited = [_edit(exported_text, bad) for bad in BAD_FILES.values()]
    assert len(set(edited)) == len(BAD_FILES) and exported_text not in edited
    messages = []
    for text in edited:
        with pytest.raises(VehicleError) as err:
            vehicle.parse(text, "bad.toml")
        messages.append(str(err.value))
    assert len(set(messages)) == len(BAD_FILES), messages
    keys = [m.split(": ")[1] for m in messages if m.count(": ") >= 2]
    sections = {".".join(k.split(".")[:2]) if k.startswith("axles.") else k.split(".")[0] for k in keys}
    assert {"body", "axles.front", "axles.rear"} <= sections, sections


@pytest.mark.parametrize("kind", list(BAD_FILES))
def test_malformed_file_rejected_by_the_cli(kind, exported_text, tmp_path, cli):
    bad = BAD_FILES[kind]
    path = tmp_path / "bad_vehicle.toml"
    path.write_text(_edit(exported_text, bad))
    commands = (("vehicle", "check", path), ("kinematics", "--vehicle", path, "-o", tmp_path / "out.csv"))
    with ThreadPoolExecutor(2) as pool:
        results = list(pool.map(lambda c: cli(*c, cwd=tmp_path), commands))
    for cmd, r in zip(commands, results):
        assert r.returncode == 2, (kind, cmd, r.stderr)
        assert r.stdout == "", (kind, cmd)
        assert "Traceback" not in r.stderr
        lines = r.stderr.splitlines()
        assert len(lines) == 1, (kind, cmd, r.stderr)
        msg = lines[0]
        assert msg.startswith(f"ridesim: error: {path}: "), msg
        for fragment in bad.expect:
            assert fragment in msg, (kind, fragment, msg)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad_vehicle.toml"]  # no output, no temp file


@pytest.mark.parametrize("kind", list(BAD_FILES))
def test_malformed_file_is_a_vehicle_error_in_process(kind, exported_text):
    with pytest.raises(VehicleError, match=re.escape("bad.toml: ")):
        vehicle.parse(_edit(exported_text, BAD_FILES[kind]), "bad.toml")


def test_unreadable_file(tmp_path, cli):
    r = cli("vehicle", "check", tmp_path / "nowhere.toml")
    assert r.returncode == 2 and len(r.stderr.splitlines()) == 1
    assert "nowhere.toml" in r.stderr and "cannot read" in r.stderr and "Traceback" not in r.stderr


@pytest.mark.parametrize("content,expect", [
    (b'name = "\xff\xfe"\n', ("not UTF-8", "expected a TOML vehicle file")),
    (b"", ("name: missing", "expected the vehicle's name")),
    (b'name = "x"\nbody = 3\naxles = {}\nsensors = {}\n', ("body: found 3", "expected a table")),
])
def test_unusable_file_contents(content, expect, tmp_path, cli):
    path = tmp_path / "odd.toml"
    path.write_bytes(content)
    r = cli("kinematics", "--vehicle", path, "-o", tmp_path / "out.csv")
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert len(r.stderr.splitlines()) == 1, r.stderr
    assert r.stderr.startswith(f"ridesim: error: {path}: ")
    for fragment in expect:
        assert fragment in r.stderr, r.stderr
    assert not (tmp_path / "out.csv").exists()


def test_builtin_export_checks_ok(exported_text, tmp_path, cli):
    path = tmp_path / "good.toml"
    path.write_text(exported_text)
    r = cli("vehicle", "check", path)
    assert r.returncode == 0, r.stderr
    assert "OK" in r.stdout
    assert "defaults" not in r.stdout  # the exported file gives every key


def test_check_lists_the_keys_left_at_their_default(exported_text, tmp_path, cli):
    path = tmp_path / "short.toml"
    path.write_text(exported_text.replace("static_toe_deg = 0.0\n", "", 1).replace('dp_set = "paper"', "", 1))
    r = cli("vehicle", "check", path)
    assert r.returncode == 0, r.stderr
    assert 'defaults (keys not given; docs/vehicle-file.md): axles.front.static_toe_deg = 0.0, axles.front.dp_set = ' \
        '"paper"' in r.stdout


# ---------------------------------------------------------------------------------------
# 7. TOML round trips
# ---------------------------------------------------------------------------------------
def test_export_of_the_builtin_parses_back_equal(builtin, exported_text):
    assert vehicle.parse(exported_text, "x.toml") == builtin
    # the plain writer (no comments) round-trips too
    assert vehicle.parse(builtin.to_toml(), "y.toml") == builtin


def test_modified_vehicle_to_toml_round_trip(builtin):
    front = builtin.axle("front").with_hardpoints({"strut_top": (1761.5, 579.25, 791.0),
                                                   "lower_ball_joint": (1714.0, 740.0, 133.5)})
    rear = builtin.axle("rear").with_hardpoints({"upper_trailing_inner": (4352.0, 560.0, 623.0)})
    modified = builtin.with_axle(front).with_axle(rear)
    assert modified != builtin
    text = modified.to_toml()
    assert vehicle.export_text(modified) == text  # a modified vehicle has no source text
    back = vehicle.parse(text, "modified.toml")
    assert back == modified
    assert back.axle("front").hardpoints["strut_top"] == (1761.5, 579.25, 791.0)
    travel = np.linspace(-80.0, 80.0, 9)
    for pos in ("front", "rear"):
        a = modified.axle(pos).corner().curves(travel, extras=False)
        b = back.axle(pos).corner().curves(travel, extras=False)
        c = builtin.axle(pos).corner().curves(travel, extras=False)
        for name in a:
            assert np.array_equal(a[name], b[name], equal_nan=True), (pos, name)
        assert np.max(np.abs(a["toe"] - c["toe"])) > 1e-3  # the change is real


def test_builtin_file_marks_the_assumptions(exported_text):
    """The paper's values are kept; what the paper lacks is marked as ours."""
    assert exported_text.count("ASSUMPTION") >= 5
    assert "reconstructed" in exported_text


def test_spring_free_length_gives_the_preload_and_round_trips(exported_text):
    """preload = rate x (free length - installed length between the spring points)."""
    from ridesim.vehicle import reader as vmod

    text = exported_text.replace("rate_n_per_mm = 24.0", "rate_n_per_mm = 24.0\nfree_length_mm = 500.0", 1)
    v = vmod.parse(text, "t.toml")
    hp = v.axle("rear").hardpoints
    installed = ((hp["spring_upper"][0] - hp["spring_lower"][0]) ** 2 + (hp["spring_upper"][1] - hp["spring_lower"][1]) ** 2
                 + (hp["spring_upper"][2] - hp["spring_lower"][2]) ** 2) ** 0.5
    assert abs(v.axle("rear").spring.preload_n - 24.0 * (500.0 - installed)) < 1e-9
    again = vmod.parse(v.to_toml(), "again.toml")
    assert again.axle("rear").spring == v.axle("rear").spring
    with pytest.raises(vmod.VehicleError, match=r"free_length_mm.*installed length"):
        vmod.parse(text.replace("free_length_mm = 500.0", "free_length_mm = 100.0"), "short.toml")
    with pytest.raises(vmod.VehicleError, match="both preload_n and free_length_mm"):
        vmod.parse(text.replace("free_length_mm = 500.0", "free_length_mm = 500.0\npreload_n = 10.0"), "both.toml")


def test_export_of_a_changed_vehicle_is_not_its_stale_source():
    """A vehicle changed after reading (any dataclass replace) exports what it now is."""
    import dataclasses

    from ridesim.vehicle import reader as vmod

    v = vmod.load()
    assert vmod.export_text(v) == v.source  # unchanged: the commented source is kept
    renamed = dataclasses.replace(v, name="renamed-car")
    again = vmod.parse(vmod.export_text(renamed), "again.toml")
    assert again.name == "renamed-car" and again == renamed
