"""The public Python API (ridesim/__init__.py): the same numbers as the CLI, as numpy and pandas."""
from __future__ import annotations

import importlib
import io
import json
import pkgutil
from contextlib import redirect_stdout

import numpy as np
import pandas as pd
import pytest

import ridesim
from ridesim.ride import metrics
from ridesim.ride.result import RunResult


@pytest.fixture(scope="module")
def run(builtin):
    return ridesim.simulate(builtin, "bar", speed_kph=40.0, duration_s=1.2)


def test_every_api_name_survives_importing_every_submodule():
    """A submodule of the same name would replace a function on the package when imported."""
    for mod in pkgutil.walk_packages(ridesim.__path__, "ridesim."):
        if mod.name != "ridesim.__main__":
            importlib.import_module(mod.name)
    for name in ridesim.__all__:
        obj = getattr(ridesim, name)
        assert not isinstance(obj, type(ridesim)), f"ridesim.{name} is a module, not the API's {name}"


def test_help_lists_the_api():
    buf = io.StringIO()
    with redirect_stdout(buf):
        help(ridesim)
    text = buf.getvalue()
    for name in ridesim.__all__:
        if not name.startswith("__"):
            assert name in text, name
        obj = getattr(ridesim, name)
        if callable(obj):
            assert (obj.__doc__ or "").strip(), f"{name} has no docstring"


def test_run_arrays_are_the_saved_run_and_metrics_recompute_from_them(run, tmp_path):
    a = run.arrays
    n = a["t"].size
    for p in ridesim.POSITIONS:
        assert a[f"acc_{p}"].shape == (n, 3)
    assert {f"tyre_load_{c}" for c in ("fl", "fr", "rl", "rr")} <= set(a)
    # one result type: the API's run is the ride code's, and its column-index form is the same RMSI
    assert isinstance(run, RunResult) and ridesim.Run is RunResult
    assert run.rmsi_mean() == run.rmsi_means() and run.rmsi_mean("x") == run.rmsi_means(axis=0)
    assert np.array_equal(run.acc("vip", "z"), run.acc["vip"][:, 2])
    # a saved run reloads to the same arrays and metrics (what `ridesim simulate -o` writes)
    back = ridesim.load_run(run.save(tmp_path / "r.npz"))
    assert set(back.arrays) == set(a) and all(np.array_equal(back.arrays[k], a[k]) for k in a)
    assert back.metrics() == run.metrics() and back.spec["road"] == "bar"
    # RMSI (Eq. 10) by hand from the DataFrame column: centred 0.04 s r.m.s., mean over the window
    df = run.to_dataframe()
    t, z = df.index.to_numpy(), df["acc_vip_z"].to_numpy()
    half = int(round(0.02 / (t[1] - t[0])))
    c = np.concatenate([[0.0], np.cumsum(z * z)])
    i = np.arange(half, t.size - half)
    rmsi_t = np.sqrt((c[i + half + 1] - c[i - half]) / (2 * half + 1))
    inner = (run.window[0], t[-1] - 0.03)  # away from the record's end, where Eq. 10's window is cut
    keep = (t[i] >= inner[0] - 1e-12) & (t[i] <= inner[1] + 1e-12)
    assert rmsi_t[keep].mean() == pytest.approx(metrics.rmsi_mean(t, z, window=inner), rel=2e-3)
    assert metrics.rmsi_mean(t, z, window=run.window) == run.rmsi_mean()["vip"]


def test_simulate_json_is_the_runs_metrics(cli, tmp_path):
    """`ridesim simulate --json` prints Run.metrics() of the run it saves, not figures of its own."""
    r = cli("simulate", "--duration", "1.2", "-o", str(tmp_path / "r.npz"), "--json")
    shown = json.loads(r.stdout)
    saved = ridesim.load_run(tmp_path / "r.npz")
    assert {k: shown[k] for k in saved.metrics()} == json.loads(json.dumps(saved.metrics()))
    assert saved.spec["road"] == shown["road"] and np.isnan(saved.max_link_violation_m)


def test_a_saved_run_with_a_foreign_array_is_refused(run, tmp_path):
    np.savez(tmp_path / "x.npz", **run.arrays, extra=np.zeros(3))
    with pytest.raises(ridesim.UserError, match="unknown array 'extra'"):
        ridesim.load_run(tmp_path / "x.npz")


def test_dataframe_has_every_time_history(run):
    df = run.to_dataframe()
    assert df.index.name == "t_s" and len(df) == run.t.size
    assert np.array_equal(df["acc_driver_z"].to_numpy(), run.arrays["acc_driver"][:, 2])
    assert np.array_equal(df["stroke_fl"].to_numpy(), run.arrays["stroke_fl"])
    assert "window" not in df and "spec_json" not in df


def test_kinematic_curves_match_the_cli(builtin, cli):
    c = ridesim.kinematic_curves(builtin, "front", travel_mm=(-40, 40, 5))
    r = cli("kinematics", "--axle", "front", "--travel", "-40:40:5", "--json")
    js = json.loads(r.stdout)["curves"]
    df = c.to_dataframe()
    assert list(df.index) == [row["travel_mm"] for row in js]
    for col in ("toe_deg", "camber_deg", "caster_deg", "kingpin_offset_mm", "wheelbase_change_mm"):
        assert df[col].tolist() == [row[col] for row in js]
    assert ridesim.performance_index(builtin, "rear")["caster"] is None


def test_sdf_design_matrix_two_methods_agree(builtin):
    ift = ridesim.compute_design_matrix(builtin, "sdf", "front")
    fd = ridesim.compute_design_matrix(builtin, "sdf", "front", method="fd", step_mm=0.05)
    assert ift.matrix.shape == (5, 21)
    scale = np.abs(ift.matrix).max(axis=1, keepdims=True)
    assert np.max(np.abs(ift.matrix - fd.matrix) / scale) < 1e-4
    df = ift.to_dataframe()
    assert isinstance(df, pd.DataFrame) and df.shape == (5, 21) and df.index[0] == "FR1 toe"


def test_sweep_rows_equal_single_runs(builtin):
    res = ridesim.run_sweep(params=["run.speed_kph=30,50"], outputs=["rmsi_mean.vip"],
                            run={"duration_s": 1.0}, executor="serial")
    assert list(res.table["status"]) == ["ok", "ok"] and res.failed == 0
    for speed, got in zip((30.0, 50.0), res.table["rmsi_mean.vip"]):
        alone = ridesim.simulate(builtin, "bar", speed_kph=speed, duration_s=1.0).rmsi_mean()["vip"]
        assert got == pytest.approx(alone, rel=1e-12)


def test_vehicle_round_trip_and_errors(builtin, tmp_path):
    path = ridesim.export_vehicle(tmp_path / "car.toml")
    assert ridesim.load_vehicle(path) == builtin
    with pytest.raises(ridesim.UserError, match="height_mm"):
        ridesim.simulate(builtin, "bar:height_mm=-3")
    with pytest.raises(ridesim.UserError, match="axle"):
        ridesim.kinematic_curves(builtin, "middle")
    with pytest.raises(ridesim.UserError, match="not a ridesim saved run|cannot read"):
        ridesim.load_run(path)
