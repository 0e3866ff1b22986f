"""Shared fixtures: the built-in vehicle, its exported TOML text, and a CLI runner (in process)."""
from __future__ import annotations

import pytest

import cli_runner
from cli_runner import run_in_process as run_cli
from ridesim.vehicle import reader as vehicle


SHARED_RESULTS = ("default_run", "quick_report")  # session fixtures that take seconds to make


def pytest_collection_modifyitems(items):
    """Under pytest-xdist (--dist loadgroup, pyproject.toml) the tests that use one of the
    SHARED_RESULTS run on one worker, which makes it once, not once per worker."""
    for item in items:
        shared = [name for name in SHARED_RESULTS if name in getattr(item, "fixturenames", ())]
        if shared:
            item.add_marker(pytest.mark.xdist_group(shared[0]))


@pytest.fixture(scope="session")
def builtin() -> vehicle.Vehicle:
    return vehicle.load()


@pytest.fixture(scope="session")
def rigid_builtin(builtin) -> vehicle.Vehicle:
    """The built-in car with rigid joints (its bushings left out), for what the rigid
    kinematics must reproduce exactly."""
    from dataclasses import replace

    for a in ("front", "rear"):
        builtin = builtin.with_axle(replace(builtin.axle(a), bushings={}))
    return builtin


@pytest.fixture(scope="session")
def exported_text(tmp_path_factory) -> str:
    """The built-in vehicle as `ridesim vehicle export` writes it."""
    path = tmp_path_factory.mktemp("export") / "paper_sedan.toml"
    r = run_cli("vehicle", "export", path)
    assert r.returncode == 0, r.stderr
    return path.read_text()


@pytest.fixture(scope="session")
def cli():
    """The CLI runner: ``cli("kinematics", "--json", cwd=tmp_path)`` gives a CliResult (returncode,
    stdout, stderr); in this process through ``python -m ridesim``'s entry point (tests/cli_runner.py;
    tests/test_cli_entry_point.py runs every command as a real process)."""
    return run_cli


@pytest.fixture()
def own_caches():
    """The test's own per-process caches (flat-road equilibria, checked steps, couplings, ...),
    empty at its start; the returned function empties them again. What other tests and the
    session fixtures share is untouched, so a test that needs an unsolved car depends on no
    other test's order."""
    with cli_runner.fresh_caches():
        yield cli_runner.clear_caches


@pytest.fixture(scope="session")
def default_run(builtin):
    """The paper's ride test on the built-in car (10 x 10 mm bar, 40 km/h, 3 s, its own 0.8 ms step):
    ``(prepared run, sensordata, RunResult)``, run once per session."""
    from ridesim.ride import run as ride

    prep = ride.prepare(builtin, ride.RunSpec())
    sd = ride.execute(prep)
    return prep, sd, ride.postprocess(prep, sd, builtin)


@pytest.fixture(scope="session")
def quick_report(tmp_path_factory):
    """`ridesim report --quick --json` once per session: (folder, JSON summary). About 15 s: the
    report runs every analysis it shows (its quickest form), which is what its tests check. On
    the serial executor (the same numbers: tests/test_sweep.py; a pool of worker processes would
    contend with pytest-xdist's other worker for the cores; the report's default, processes, runs
    in tests/test_double_wishbone.py)."""
    import json

    out = tmp_path_factory.mktemp("report") / "rep"
    r = run_cli("report", "-o", out, "--quick", "--json", "--executor", "serial", timeout=600)
    assert r.returncode == 0, r.stderr
    return out, json.loads(r.stdout)
