"""Deterministic fuzz of the CLI (issue 11): a few hundred mutated vehicle files and bad
command-line values. Each must end with exit 0 or 2; a 2 is one stderr line
'ridesim: error: ...' with no traceback and no output left behind; a file that
`vehicle check` accepts must then run. Most cases go through ``ridesim.cli.main`` in this
process (the CLI's own code path, tests/hostile.py); a sample runs as real processes.
Bounded in time: about 30 s on 2 cores.
"""
from __future__ import annotations

import json
import os
import random
import re

import pytest

from cli_runner import run_subprocess
from hostile import files_in, run_main
from ridesim.ride import run as ride
from ridesim.vehicle import reader as vehicle

SEED = 11
N_VEHICLE_FILES = 300
N_FULL_CHECKS = 3  # of the files the reader accepts, this many go through `vehicle check` and a run
N_CLI_CASES = 150
N_SUBPROCESS = 4

VALUE_LINE = re.compile(r"^(\s*)([A-Za-z_][\w]*)(\s*=\s*)(.+?)(\s*(#.*)?)$")
NUMBER = re.compile(r"-?\d+(\.\d+)?([eE][-+]?\d+)?")
HOSTILE_VALUES = ["-1", "0", "0.0", "1e-300", "-1e-300", "1e300", "nan", "inf", "-inf", "9" * 400, '"x"', "true",
                  "[]", "[1.0]", "{}", "[" * 40 + "]" * 40, '"' + "a" * 5000 + '"', '"\\u0000"', '"../../x"',
                  "[1.0, 2.0, 3.0, 4.0]", "1979-05-27", '""', "[nan, 0.0, 0.0]", "[1e300, 1e300, 1e300]"]


def _mutate(text: str, rng: random.Random) -> tuple[str, str]:
    """One mutation of a vehicle file and a label for it."""
    lines = text.split("\n")
    values = [i for i, ln in enumerate(lines) if VALUE_LINE.match(ln) and not ln.lstrip().startswith("#")]
    i = rng.choice(values)
    m = VALUE_LINE.match(lines[i])
    indent, key, eq, value, tail = m.group(1), m.group(2), m.group(3), m.group(4), m.group(5) or ""
    op = rng.choice(["hostile", "hostile", "hostile", "scale", "scale", "nudge", "element", "delete",
                     "duplicate", "typo", "unknown", "truncate", "bytes", "swap"])
    if op == "hostile":
        lines[i] = f"{indent}{key}{eq}{rng.choice(HOSTILE_VALUES)}{tail}"
    elif op in ("scale", "nudge", "element"):
        nums = list(NUMBER.finditer(value))
        if not nums:
            lines[i] = f"{indent}{key}{eq}{rng.choice(HOSTILE_VALUES)}"
        else:
            n = rng.choice(nums)
            x = float(n.group())
            new = {"scale": x * rng.choice([-1.0, 0.0, 1e-6, 0.5, 1.02, 2.0, 1e6]),
                   "nudge": x + rng.choice([-1.0, -0.1, 0.1, 1.0]),
                   "element": rng.choice([x * 0.98, x * 1.02, -x, 1e9])}[op]
            value = value[:n.start()] + repr(new) + value[n.end():]
            lines[i] = f"{indent}{key}{eq}{value}{tail}"
    elif op == "delete":
        del lines[i]
    elif op == "duplicate":
        lines.insert(i, lines[i])
    elif op == "typo":
        k = rng.randrange(len(key))
        lines[i] = f"{indent}{key[:k]}{key[k + 1:]}{eq}{value}{tail}"
    elif op == "unknown":
        lines.insert(i, f"{indent}extra_key = 1.0")
    elif op == "truncate":
        return text[: rng.randrange(len(text))], op
    elif op == "bytes":
        k = rng.randrange(len(text))
        return text[:k] + rng.choice(["\x00", "\x07", "[[", "]", "=", '"', "\ufffe"]) + text[k:], op
    elif op == "swap":
        j = rng.choice(values)
        lines[i], lines[j] = lines[j], lines[i]
    return "\n".join(lines), f"{op} {key}"


def _check_outcome(r, folder, made: list[str], label: str) -> None:
    assert r.returncode in (0, 2), (label, r.returncode, r.stderr[-1500:])
    assert "Traceback" not in r.stderr, (label, r.stderr[-1500:])
    if r.returncode == 2:
        lines = r.stderr.splitlines()
        assert len(lines) == 1 and lines[0].startswith("ridesim: error: "), (label, r.stderr[-1500:])
        assert len(lines[0]) < 800, label
        assert files_in(folder) == sorted(made), (label, files_in(folder))  # nothing left behind


@pytest.fixture(scope="module")
def car_text():
    return vehicle.export_text(vehicle.load())


def test_mutated_vehicle_files(car_text, tmp_path):
    rng = random.Random(SEED)
    accepted, refused = [], 0
    for n in range(N_VEHICLE_FILES):
        text, label = _mutate(car_text, rng)
        case = tmp_path / f"v{n}"
        case.mkdir()
        (case / "car.toml").write_text(text, encoding="utf-8", errors="surrogatepass")
        r = run_main("kinematics", "--vehicle", "car.toml", "--travel", "-20:20:5", "-o", "out.csv", cwd=case)
        _check_outcome(r, case, ["car.toml"], label)
        if r.returncode == 2:
            assert "car.toml" in r.stderr, (label, r.stderr)  # names the file
            refused += 1
        else:
            assert files_in(case) == ["car.toml", "out.csv"], label
            accepted.append((case, label))
    assert refused > 0.6 * N_VEHICLE_FILES and len(accepted) >= N_FULL_CHECKS  # the fuzz does both
    ran = 0
    for case, label in random.Random(SEED).sample(accepted, N_FULL_CHECKS):
        r = run_main("vehicle", "check", "car.toml", cwd=case)
        _check_outcome(r, case, ["car.toml", "out.csv"], label)
        if r.returncode == 0:  # what check accepts, runs
            r = run_main("simulate", "--vehicle", "car.toml", "--duration", "1.0", "-o", "run.npz", "--json", cwd=case)
            assert r.returncode == 0, (label, r.stderr)
            assert json.loads(r.stdout)["rmsi_mean"]["vip"] > 0
            direct = ride.simulate(vehicle.load(case / "car.toml"), ride.RunSpec(duration_s=1.0))
            assert json.loads(r.stdout)["rmsi_mean"] == pytest.approx(direct.rmsi_means(), rel=1e-12), label
            ran += 1
    assert ran >= 1


def _cli_cases(rng: random.Random, fixtures) -> list[tuple[str, ...]]:
    """Commands with one option given a hostile value (the rest valid and quick)."""
    bad = ["", " ", "nan", "-inf", "1e999", "-1", "0", "x", "9" * 400, "1:2:3:4", "::", "a" * 20000, "-80:80:0",
           "../../etc/passwd", "/dev/zero", "/proc/x.csv", str(fixtures["fifo"]), str(fixtures["dir"]),
           str(fixtures["ro"]), "1e-300", "3.5", "bar:height_mm=1e9", "iso8608:seed=-1", "csv:path=/dev/zero",
           "iso8608:class=Z", "out.npz", "DP1-DP99999", "1-999999999999", "rmsi_mean.vipp", "*", "run.x=1,2"]
    base = {
        "simulate": (["--duration", "0.3", "-o", "r.npz"],
                     ["--speed", "--duration", "--timestep", "--road", "--tyre", "-o", "--csv", "--plot",
                      "--vehicle"]),
        "kinematics": (["--travel", "-20:20:5"], ["--travel", "--axle", "-o", "--plot", "--vehicle"]),
        "sweep": (["--param", "run.speed_kph=30", "--duration", "0.3", "--executor", "serial", "--store", "st",
                   "-o", "res.csv"],
                  ["--param", "--output", "--samples", "--seed", "--design", "--workers", "-o", "--plot",
                   "--duration", "--settle", "--road"]),
        "design-matrix": (["-o", "m.csv"], ["--step", "--method", "--dp-set", "-o", "--plot", "--sensitivities"]),
        "vehicle export": ([], ["FILE"]),
        "index": ([], ["--axle", "--vehicle"]),
    }
    cases = []
    for _ in range(N_CLI_CASES):
        cmd = rng.choice(sorted(base))
        args, options = base[cmd]
        opt, value = rng.choice(options), rng.choice(bad)
        if opt == "FILE":
            cases.append((*cmd.split(), value))
            continue
        rest = list(args)
        if opt in rest:  # replace the base value
            k = rest.index(opt)
            del rest[k: k + 2]
        cases.append((*cmd.split(), *rest, opt, value))
    return cases


@pytest.fixture()
def fixtures(tmp_path):
    f = tmp_path / "fixtures"
    f.mkdir()
    os.mkfifo(f / "fifo")
    (f / "dir").mkdir()
    (f / "ro").write_text("read-only")
    (f / "ro").chmod(0o444)
    return {"fifo": f / "fifo", "dir": f / "dir", "ro": f / "ro"}


def test_bad_cli_values(tmp_path, fixtures):
    rng = random.Random(SEED)
    outcomes = {0: 0, 2: 0}
    for n, args in enumerate(_cli_cases(rng, fixtures)):
        case = tmp_path / f"c{n}"
        case.mkdir()
        r = run_main(*args, cwd=case)
        _check_outcome(r, case, [], " ".join(args)[:300])
        outcomes[r.returncode] += 1
    assert outcomes[2] > 0.7 * N_CLI_CASES
    assert (fixtures["ro"]).read_text() == "read-only" and files_in(fixtures["dir"]) == []


def test_a_sample_as_real_processes(car_text, tmp_path, fixtures):
    rng = random.Random(SEED + 1)
    cases = []
    for n in range(N_SUBPROCESS // 2):
        text, label = _mutate(car_text, rng)
        cases.append((label, text, ("hardpoints", "--vehicle", "car.toml")))
    for args in rng.sample([a for a in _cli_cases(rng, fixtures) if "\x00" not in "".join(a)], N_SUBPROCESS // 2):
        cases.append((" ".join(args)[:200], None, args))
    for n, (label, text, args) in enumerate(cases):
        case = tmp_path / f"p{n}"
        case.mkdir()
        made = []
        if text is not None:
            (case / "car.toml").write_text(text, encoding="utf-8", errors="surrogatepass")
            made = ["car.toml"]
        r = run_subprocess(*args, cwd=case)
        _check_outcome(r, case, made, label)
