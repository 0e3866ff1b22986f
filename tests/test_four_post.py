"""The four-post rig: the nonlinear car at rest on moving posts against the linear model at rest,
the quasi-static limit, a measured drive replayed, the static post loads, and bad input."""
from __future__ import annotations

import json
import os

import numpy as np
import pytest

from hostile import assert_refused, files_in, run_main
from ridesim.model import statics
from ridesim.rigs import four_post, signals


@pytest.fixture(scope="module")
def sweep(builtin):
    """1 mm heave sweep 1-25 Hz, 4 sweeps of 2 s (the first settles)."""
    sig, band, _ = four_post.make_signal(builtin, "sweep", 1.0, (1.0, 25.0), "heave", 8.0, None)
    return four_post.run(builtin, sig, band, "heave")


def test_sweep_matches_the_linear_model_at_rest(sweep):
    band = (sweep.f >= 1.0) & (sweep.f <= 20.0)
    assert band.sum() >= 30
    for p in ("driver", "floor", "steering", "vip", "passenger"):
        n = f"{p}_z"
        err = np.abs(sweep.transmissibility[n][band] / sweep.linear[n][band] - 1)
        assert err.max() < 0.10, (n, err.max())
        assert sweep.coherence[n][band].min() > 0.95, n
    # the car responds: a heave resonance above 1 at the body, isolation at 20 Hz
    t = sweep.transmissibility["driver_z"][band]
    assert t.max() > 1.2 and t[-1] < 0.3
    # the run records its settings as a saved run does (JSON): the drive by its label, not its histories
    assert sweep.run.spec["speed_kph"] == 0.0 and sweep.run.spec["signal"].startswith("sweep 1 mm")


def test_static_post_loads_are_the_statics_corner_loads(builtin, sweep):
    loads = statics.corner_loads(builtin)
    for c, (static, lo, hi) in sweep.post_force_range.items():
        assert static == pytest.approx(loads[c], rel=2e-3)
        assert lo < static < hi
    assert sweep.lift_off == {}


def test_quasi_static_heave_transmissibility(builtin):
    """Far below the 1.4 Hz heave mode the body follows the posts: T -> 1 (0.3 Hz, ~1.05)."""
    sig, band, _ = four_post.make_signal(builtin, "sine:f=0.3", 1.0, None, "heave", 14.0, None)
    r = four_post.run(builtin, sig, band, "heave")
    assert r.f.size == 1 and abs(r.f[0] - 0.3) < 0.03
    for p in ("driver", "floor", "steering", "vip", "passenger"):
        t = r.transmissibility[f"{p}_z"][0]
        assert 0.9 < t < 1.1, (p, t)
        assert t == pytest.approx(r.linear[f"{p}_z"][0], rel=0.02)


def test_random_replayed_from_csv_matches_the_sweep(builtin, sweep, tmp_path):
    sig, _, _ = four_post.make_signal(builtin, "random:seed=3", 1.0, (0.7, 25.0), "heave", 12.0, None)
    path = tmp_path / "drive.csv"
    signals.write_csv(path, sig)
    replay, band, duration = four_post.make_signal(builtin, f"csv:path={path}", None, (0.7, 25.0), "heave", None, None)
    n = replay.t.size  # the file's span: one step fewer than the run that made it
    assert duration == pytest.approx(sig.t[-1]) and np.allclose(replay.reference, sig.reference[:n], atol=1e-9)
    r = four_post.run(builtin, replay, band, "heave")
    f = sweep.f[(sweep.f >= 1.0) & (sweep.f <= 20.0)]
    for p in ("driver", "vip"):
        n = f"{p}_z"
        coh = np.interp(f, r.f, r.coherence[n])
        good = coh > 0.9
        assert good.sum() > 0.8 * f.size
        t_random = np.interp(f, r.f, r.transmissibility[n])[good]
        t_sweep = np.interp(f, sweep.f, sweep.transmissibility[n])[good]
        assert np.abs(t_random / t_sweep - 1).max() < 0.10, n


def test_phases_put_the_signs_on_the_posts_and_the_reference_recovers_the_drive():
    t = np.arange(2000) * 1e-3
    s = signals.drive("sweep", t, 1e-3, 1.0, 20.0)
    period = signals.period_steps(t.size)
    assert np.abs(s).max() == pytest.approx(1e-3)
    assert np.max(np.abs(np.diff(s))) < 2e-4  # the repeats join without a jump (whole cycles per sweep)
    assert np.allclose(s[period:2 * period], s[2 * period:3 * period], atol=1e-9)  # periodic after the fade-in
    for phase, w in signals.PHASES.items():
        sig = signals.phased(t, s, phase, "")
        assert [np.sign(sig.height[c][period + 100] / s[period + 100]) for c in signals.CORNERS] == list(w)
        assert np.allclose(signals.reference(sig.height, phase), s)
        others = [q for q in signals.PHASES if q != phase]
        assert all(np.allclose(signals.reference(sig.height, q), 0.0) for q in others)


def test_a_post_that_outruns_its_tyre_is_reported_and_the_run_goes_on(tmp_path):
    r = run_main("rig", "four-post", "--signal", "sine:f=12", "--amplitude-mm", "15", "--duration", "2", "--json",
                 cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out["lift_off"] and all(v["time_in_air_s"] > 0 for v in out["lift_off"].values())
    assert "ridesim: warning: a tyre left its post" in r.stderr
    assert min(c["min"] for c in out["post_force_n"].values()) == 0.0


@pytest.mark.parametrize("args, fragments", [
    (["--f-range", "0.5,100"], ["--f-range", "100 Hz", "62.5 Hz", "0.8 ms step"]),
    (["--f-range", "0.1,20", "--duration", "10"], ["--f-range", "0.1 Hz", "lowest"]),
    (["--f-range", "20,5"], ["--f-range", "LO <= HI"]),
    (["--f-range", "abc"], ["--f-range", "LO,HI"]),
    (["--signal", "sine:f=200"], ["--signal sine:f", "200 Hz"]),
    (["--signal", "sine"], ["--signal sine", "missing f"]),
    (["--signal", "sine:f=2", "--f-range", "1,5"], ["--f-range applies to"]),
    (["--signal", "chirp"], ["--signal", "chirp", "sweep, random"]),
    (["--signal", "sweep:f=3"], ["--signal sweep", "unknown key"]),
    (["--amplitude-mm", "0"], ["--amplitude-mm"]),
    (["--amplitude-mm", "nan"], ["--amplitude-mm"]),
    (["--phase", "bounce"], ["--phase"]),
    (["--signal", "random", "--f-range", "5.01,5.01"], ["--f-range 5.01,5.01", "none of the random drive"]),
])
def test_bad_options_are_refused(tmp_path, args, fragments):
    r = run_main("rig", "four-post", "--duration", "4", *args, "--csv", "out.csv", cwd=tmp_path)
    assert_refused(r, *fragments)
    assert files_in(tmp_path) == []


def _drive(path, header, rows):
    path.write_text(header + "\n" + "\n".join(",".join(map(str, r)) for r in rows) + "\n")
    return path


@pytest.mark.parametrize("header, rows, fragments", [
    ("time_s,fl_mm,fr_mm,rl_mm", [[0, 0, 0, 0], [1, 0, 0, 0]], ["columns", "expected time_s,fl_mm"]),
    ("t,fl,fr,rl,rr", [[0, 0, 0, 0, 0], [1, 0, 0, 0, 0]], ["columns", "expected time_s,fl_mm"]),
    ("time_s,fl_mm,fr_mm,rl_mm,rr_mm", [[0, 0, 0, 0, 0], [0, 1, 0, 0, 0]], ["time_s must increase"]),
    ("time_s,fl_mm,fr_mm,rl_mm,rr_mm", [[0, 0, 0, 0, 0], [1, "x", 0, 0, 0]], ["column fl_mm", "finite number"]),
    ("time_s,fl_mm,fr_mm,rl_mm,rr_mm", [[0, 0, 0, 0, 0], [1, 500, 0, 0, 0]], ["500 mm", "at most 100"]),
    ("time_s,fl_mm,fr_mm,rl_mm,rr_mm", [[0, 0, 0, 0, 0]], ["at least 2 rows"]),
])
def test_bad_drive_files_are_refused(tmp_path, header, rows, fragments):
    path = _drive(tmp_path / "drive.csv", header, rows)
    r = run_main("rig", "four-post", "--signal", f"csv:path={path}", "--csv", "out.csv", cwd=tmp_path)
    assert_refused(r, str(path), *fragments)
    assert files_in(tmp_path) == ["drive.csv"]


def test_drive_file_missing_a_folder_or_a_fifo_is_refused(tmp_path):
    for target in ("missing.csv", "."):
        assert_refused(run_main("rig", "four-post", "--signal", f"csv:path={target}", cwd=tmp_path), target)
    fifo = tmp_path / "pipe.csv"
    os.mkfifo(fifo)
    assert_refused(run_main("rig", "four-post", "--signal", f"csv:path={fifo}", cwd=tmp_path), "pipe.csv")
    short = _drive(tmp_path / "short.csv", ",".join(signals.CSV_COLUMNS), [[0, 0, 0, 0, 0], [1, 0, 0, 0, 0]])
    assert_refused(run_main("rig", "four-post", "--signal", f"csv:path={short}", "--duration", "8",
                            "--f-range", "1,20", cwd=tmp_path), "lasts 1 s")
    assert_refused(run_main("rig", "four-post", "--signal", f"csv:path={short}", "--amplitude-mm", "2",
                            cwd=tmp_path), "--amplitude-mm applies")
    t = np.arange(0, 10.0, 0.01)
    heave = 1e3 * signals.drive("random", t, 1e-3, 1.0, 20.0)
    path = _drive(tmp_path / "heave.csv", ",".join(signals.CSV_COLUMNS), np.column_stack([t] + [heave] * 4))
    assert_refused(run_main("rig", "four-post", "--signal", f"csv:path={path}", "--phase", "pitch",
                            "--f-range", "1,20", cwd=tmp_path), "heave.csv", "no pitch part")
    long = _drive(tmp_path / "long.csv", ",".join(signals.CSV_COLUMNS), [[0, 0, 0, 0, 0], [500, 1, 1, 1, 1]])
    assert_refused(run_main("rig", "four-post", "--signal", f"csv:path={long}", cwd=tmp_path), "lasts 500 s")


def test_cli_json_contract_csv_and_plot(tmp_path):
    r = run_main("rig", "four-post", "--signal", "sweep", "--f-range", "2,20", "--duration", "4", "--phase", "pitch",
                 "--json", "--csv", "t.csv", "--plot", "t.png", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    n = len(out["frequency_hz"])
    assert n > 10
    for key in ("transmissibility", "coherence", "linear"):
        assert set(out[key]) == {f"{p}_{a}" for p in ("driver", "floor", "steering", "vip", "passenger")
                                 for a in ("x", "z")}
        assert all(len(v) == n for v in out[key].values())
    assert set(out["post_force_n"]) == {"fl", "fr", "rl", "rr"}
    for c, pf in out["post_force_n"].items():  # the post forces agree with the linear model's (pitch)
        good = np.array(pf["coherence"]) > 0.95
        assert good.sum() > 0.8 * n
        err = np.abs(np.array(pf["per_mm"])[good] / np.array(pf["linear_per_mm"])[good] - 1)
        assert err.max() < 0.05, (c, err.max())
    rows = (tmp_path / "t.csv").read_text().splitlines()
    assert rows[0].startswith("frequency_hz,T_driver_x") and len(rows) == n + 1
    assert (tmp_path / "t.png").stat().st_size > 10000
