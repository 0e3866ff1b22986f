"""Every suspension template x tyre model x body source x method: the short paper test (the 10 mm bar
at 40 km/h, 1.5 s: both axles cross it) runs, or the combination is refused in one line naming why.

Templates: the built-in car (McPherson front, five-link rear) and docs/examples/sla_sedan.toml
(double wishbone both axles; given the published MF-Swift 205/60R15 .tir, which it lacks, so that
its rigid ring is tried, not refused for a missing file). Bodies: the car's own lumps, and the same
lumps exported as FE modes (``body export-npz``) and brought back as ``source = "fe"`` (every
body-side hardpoint and sensor on its lump's node). Methods: the nonlinear run; the linear model on
a 0.1 mm bar (its small-amplitude limit), checked against the nonlinear run of the same road. No
combination is refused by assumption: a refusal passes only when REFUSED lists it with its reason.
"""
from __future__ import annotations

import tomllib
from importlib import resources
from pathlib import Path

import numpy as np
import pytest
import tomli_w

from ridesim.errors import UserError
from ridesim.examples import fe_frame
from ridesim.linear import model as linear
from ridesim.model import builder, modal
from ridesim.ride import run as ride
from ridesim.tyres import TYRES
from ridesim.vehicle import reader as vehicle

ROOT = Path(__file__).resolve().parents[1]
CARS = {"mcpherson+five_link": None, "double_wishbone": ROOT / "docs" / "examples" / "sla_sedan.toml"}
PAPER = ride.RunSpec(duration_s=1.5)
SMALL = ride.RunSpec(road="bar:height_mm=0.1", duration_s=1.5)
LINEAR_TOL = 0.01  # the linear run's mean RMSI against the nonlinear run's on the 0.1 mm bar


def _fe_twin(v: vehicle.Vehicle, folder: Path):
    """A loader tyre -> ``v`` with that tyre model on both axles and its lumped body exported as FE
    modes and read back as source = "fe" (vehicle.load of the file a user would write)."""
    doc = tomllib.loads(v.to_toml())
    # a seat stands on a body lump (ridesim.seats), which an FE body has not: the twin is the
    # seatless car, its occupants' mass left out of the body as the export leaves it out
    doc.pop("seats", None)
    seatless = vehicle.parse(tomli_w.dumps(doc), "<seatless twin>", v.folder)
    modal.export_npz(seatless.with_tyre_model("envelope"), folder / "lumps.npz")
    doc["body"]["flex"] = fe_frame.lumped_fe_flex(doc, _lumps(v))

    def load(tyre: str) -> vehicle.Vehicle:
        for axle in doc["axles"].values():
            axle["tyre"]["model"] = tyre
        path = folder / f"fe_{tyre}.toml"
        path.write_text(tomli_w.dumps(doc))
        return vehicle.load(path)
    return load


def _lumps(v):
    return builder.build_body_only(v)[1].body.lumps


def _with_tir(path: Path, folder: Path) -> vehicle.Vehicle:
    """The car of ``path`` with the published MF-Swift 205/60R15 .tir as both axles' property file (its
    own radius and stiffness keys still override the file's), so that its rigid ring can be asked for."""
    tir = "mf_swift_205_60R15.tir"
    (folder / tir).write_text(resources.files("ridesim").joinpath(f"data/{tir}").read_text())
    doc = tomllib.loads(path.read_text())
    for axle in doc["axles"].values():
        axle["tyre"]["property_file"] = tir
    (folder / path.name).write_text(tomli_w.dumps(doc))
    return vehicle.load(folder / path.name)


@pytest.fixture(scope="module")
def cars(tmp_path_factory):
    out = {}
    for name, path in CARS.items():
        v = vehicle.load(path) if path is None else _with_tir(path, tmp_path_factory.mktemp(f"{name}_tir"))
        out[(name, "lumps")] = v.with_tyre_model
        out[(name, "fe")] = _fe_twin(v, tmp_path_factory.mktemp(name))
    return out


def _attempt(fn):
    """('ok', value) or ('refused', message): a refusal must be a UserError of one line."""
    try:
        return "ok", fn()
    except UserError as err:
        msg = str(err)
        assert msg and "\n" not in msg, msg
        return "refused", msg


# Combinations refused on purpose, each with the words of its measured reason. None since the FE
# body runs on the rigid ring: every template x tyre x body x method runs; any refusal fails.
REFUSED: dict[tuple[str, str, str, str], str] = {}


@pytest.mark.parametrize("method", ["nonlinear", "linear"])
@pytest.mark.parametrize("body", ["lumps", "fe"])
@pytest.mark.parametrize("tyre", TYRES.names())
@pytest.mark.parametrize("car", list(CARS))
def test_every_combination_runs_or_is_refused_in_one_line(cars, car, tyre, body, method):
    status, out = _attempt(lambda: cars[(car, body)](tyre))
    if status == "ok":
        v = out
        status, out = _attempt((lambda: ride.simulate(v, PAPER)) if method == "nonlinear"
                               else (lambda: linear.simulate(v, SMALL)))
    if status == "refused":  # only a refusal listed here, with its reason, passes
        assert (car, tyre, body, method) in REFUSED, f"refused: {car} x {tyre} x {body} x {method}: {out}"
        assert REFUSED[(car, tyre, body, method)] in out, out
        return
    res = out
    if method == "nonlinear":
        rmsi = res.rmsi_means()
        assert all(np.isfinite(x) and 0.01 < x < 5.0 for x in rmsi.values()), rmsi
        assert res.max_link_violation_m < ride.MAX_LINK_VIOLATION_M
        return
    lin, validity = res
    nonlin = ride.simulate(v, SMALL)
    for axis in (2, 0):
        a, b = lin.rmsi_means(axis), nonlin.rmsi_means(axis)
        for p in ride.POSITIONS:
            assert a[p] == pytest.approx(b[p], rel=LINEAR_TOL), (axis, p)
    assert validity.holds
