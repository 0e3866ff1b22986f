"""Shared fixtures: the built-in vehicle, its exported TOML text, and a CLI runner."""
from __future__ import annotations

import os
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import pytest

from ridesim.vehicle import vehicle


@dataclass
class CliResult:
    returncode: int
    stdout: str
    stderr: str


def run_cli(*args: str, cwd: Path | None = None, timeout: float = 120.0) -> CliResult:
    """Run ``python -m ridesim ARGS`` in a fresh process (the installed package)."""
    env = dict(os.environ, MPLBACKEND="Agg")
    proc = subprocess.run([sys.executable, "-m", "ridesim", *map(str, args)], cwd=cwd, env=env,
                          capture_output=True, text=True, timeout=timeout)
    return CliResult(proc.returncode, proc.stdout, proc.stderr)


@pytest.fixture(scope="session")
def builtin() -> vehicle.Vehicle:
    return vehicle.load()


@pytest.fixture(scope="session")
def exported_text(tmp_path_factory) -> str:
    """The built-in vehicle as `ridesim vehicle export` writes it."""
    path = tmp_path_factory.mktemp("export") / "paper_sedan.toml"
    r = run_cli("vehicle", "export", path)
    assert r.returncode == 0, r.stderr
    return path.read_text()


@pytest.fixture(scope="session")
def cli():
    """The CLI runner: ``cli("kinematics", "--json", cwd=tmp_path)``."""
    return run_cli


@pytest.fixture(scope="session")
def default_run(builtin):
    """The paper's ride test on the built-in car (10 x 10 mm bar, 40 km/h, 3 s, its own 0.8 ms step):
    ``(prepared run, sensordata, RunResult)``, run once per session."""
    from ridesim.ride import ride

    prep = ride.prepare(builtin, ride.RunSpec())
    sd = ride.execute(prep)
    return prep, sd, ride.postprocess(prep, sd, builtin)


@pytest.fixture(scope="session")
def quick_report(tmp_path_factory):
    """`ridesim report --quick --json` once per session: (folder, JSON summary)."""
    import json

    out = tmp_path_factory.mktemp("report") / "rep"
    r = run_cli("report", "-o", out, "--quick", "--json", timeout=600)
    assert r.returncode == 0, r.stderr
    return out, json.loads(r.stdout)
