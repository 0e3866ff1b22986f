"""The public Python API: what the ``ridesim`` command does, as functions returning data.

Every function takes ``vehicle`` as a :class:`~ridesim.vehicle.reader.Vehicle`, a vehicle-file
path, or ``None`` for the built-in paper sedan. Units are in the names (``_mm``, ``_kph``,
``_s``); arrays are numpy, tables pandas. Mistakes in what you pass raise
:class:`ridesim.UserError` (a ValueError) with the message the CLI would print.

Heavy modules (MuJoCo, pandas, matplotlib) are imported when a function needs them, so
``import ridesim`` stays quick.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from ridesim.ride.result import RunResult as Run

if TYPE_CHECKING:  # pragma: no cover
    import pandas

    from ridesim.design.matrix import DesignMatrix
    from ridesim.roads.profiles import Road
    from ridesim.studies.parameter_study import Outcome
    from ridesim.vehicle.reader import Vehicle

#: The five seat/floor/steering positions of a ride run (docs/conventions.md names).
POSITIONS = ("driver", "floor", "steering", "vip", "passenger")


# --- vehicles ----------------------------------------------------------------------------
def load_vehicle(path: str | Path | None = None) -> "Vehicle":
    """Read and validate a vehicle file (TOML); ``None`` gives the built-in paper sedan."""
    from ridesim.vehicle import reader as vehicle

    return vehicle.load(path)


def _vehicle(vehicle) -> "Vehicle":
    from ridesim.vehicle.reader import Vehicle

    return vehicle if isinstance(vehicle, Vehicle) else load_vehicle(vehicle)


def export_vehicle(path: str | Path, vehicle=None) -> Path:
    """Write ``vehicle`` (default: built-in) as an editable TOML vehicle file and the .tir files it
    names beside it, all or none (:class:`ridesim.outputs.OutputPlan`).

    Passed back with ``--vehicle`` (or to :func:`load_vehicle`) it gives identical results.
    """
    from ridesim import files
    from ridesim.outputs import OutputPlan
    from ridesim.vehicle.reader import export_files

    with OutputPlan() as plan:
        for dst, text in export_files(_vehicle(vehicle), path):  # .tir files it names beside it, then the file
            files.write_text(plan.file(dst, "path"), text)
    return Path(path)


# --- kinematics --------------------------------------------------------------------------
@dataclass(frozen=True)
class Curves:
    """SDF and other kinematic curves of one axle against wheel travel.

    ``data``: name -> array over ``travel_mm`` (toe_deg, camber_deg, wheelbase_change_mm,
    kingpin_offset_mm, caster_deg, kingpin_inclination_deg, mechanical_trail_mm,
    track_change_mm, spring_length_mm, motion_ratio, roll_centre_height_mm,
    wheel_rate_n_per_mm: spring and stops times MR^2); NaN where an
    axle has no steering axis. Sign conventions: docs/conventions.md.
    """

    axle: str
    travel_mm: np.ndarray
    data: dict[str, np.ndarray]
    raw: dict[str, np.ndarray]  # as the solver returns them (names without units), for the reports

    def __getitem__(self, name: str) -> np.ndarray:
        return self.data[name]

    def to_dataframe(self) -> "pandas.DataFrame":
        """One row per travel point, indexed by travel_mm."""
        import pandas as pd

        return pd.DataFrame(self.data, index=pd.Index(self.travel_mm, name="travel_mm"))


def kinematic_curves(vehicle=None, axle: str = "front", travel_mm=(-80.0, 80.0, 41)) -> Curves:
    """Solve one axle's kinematics over wheel travel (mm, + bump).

    ``travel_mm``: (min, max, n) or an array of strokes.
    """
    from ridesim.vehicle import force_elements
    from ridesim.errors import UserError
    from ridesim.reports.kinematics_figures import COLUMNS, _col

    v = _vehicle(vehicle)
    if axle not in ("front", "rear"):
        raise UserError(f"axle: found {axle!r}, expected 'front' or 'rear'")
    if isinstance(travel_mm, tuple) and len(travel_mm) == 3:
        lo, hi, n = travel_mm
        travel = np.linspace(float(lo), float(hi), int(n))
    else:
        travel = np.asarray(travel_mm, dtype=float).ravel()
    if travel.size < 1 or not np.isfinite(travel).all():
        raise UserError(f"travel_mm: found {travel_mm!r}, expected (min, max, n) or finite strokes in mm")
    raw = force_elements.with_wheel_rate(v.axle(axle), v.axle(axle).corner().curves(travel))
    return Curves(axle, travel, {_col(n): np.asarray(raw[n], float) for n in COLUMNS if n in raw}, raw)


def performance_index(vehicle=None, axle: str = "front") -> dict[str, float | None]:
    """Eq. 5 index of each SDF against the vehicle file's targets (0 = on target; None: no steering axis)."""
    from ridesim.design.performance import performance_index as index
    from ridesim.kinematics.sdf import SDF_NAMES

    idx = index(_vehicle(vehicle).axle(axle))
    return {fr: idx.get(fr) for fr in SDF_NAMES}


def roll_stiffness(vehicle=None, axle: str = "front") -> dict[str, float]:
    """Roll rates of one axle at design from the kinematics: per wheel in roll (N/mm, springs
    k MR^2 and the anti-roll bar) and the axle's roll stiffness (N m/deg); layout as the
    ``"roll"`` object of ``ridesim kinematics --json`` (docs/conventions.md)."""
    from ridesim.vehicle import roll
    from ridesim.errors import UserError

    if axle not in ("front", "rear"):
        raise UserError(f"axle: found {axle!r}, expected 'front' or 'rear'")
    return roll.roll_rates(_vehicle(vehicle).axle(axle)).as_json()


# --- ride runs ---------------------------------------------------------------------------
def run_spec(road="bar", speed_kph: float = 40.0, duration_s: float = 3.0, **options):
    """A :class:`~ridesim.ride.run.RunSpec`; ``road``: a spec string, a table (dict) or a road .toml file.

    ``options``: the other RunSpec fields (settle_s, tyre, timestep_s, ...).
    """
    from ridesim.roads import profiles as roads
    from ridesim.ride.run import RunSpec

    if isinstance(road, (str, Path)) and str(road).endswith(".toml"):
        road = roads.load_road_file(road)
    elif isinstance(road, Path):
        road = str(road)
    roads.road_from_spec(road)  # a bad road is an error now, before the model is built
    return RunSpec(road=road, speed_kph=speed_kph, duration_s=duration_s, **options)


def simulate(vehicle=None, road="bar", speed_kph: float = 40.0, duration_s: float = 3.0, *, spec=None,
             **options) -> Run:
    """One ride run (default: the paper's 10 x 10 mm bar at 40 km/h for 3 s).

    ``road``: ``"bar"``, ``"bar:height_mm=10,length_mm=10"``, ``"iso8608:class=C,seed=1"``,
    ``"crg:path=road.crg"``, a dict ``{"kind": "bar", ...}`` or a road .toml file;
    ``options``: settle_s, tyre, timestep_s (see :class:`~ridesim.ride.run.RunSpec`);
    ``spec``: a ready :func:`run_spec` instead of road, speed, duration and options.
    """
    from ridesim.ride import run as ride

    spec = spec if spec is not None else run_spec(road, speed_kph, duration_s, **options)
    return ride.simulate(_vehicle(vehicle), spec)


def load_run(path: str | Path) -> Run:
    """A saved run (``.npz`` from ``ridesim simulate -o`` or :meth:`Run.save`)."""
    from ridesim.errors import UserError

    p = Path(path)
    try:
        with np.load(p, allow_pickle=False) as z:
            arrays = {k: z[k] for k in z.files}
    except (OSError, ValueError) as err:
        raise UserError(f"{p}: cannot read the saved run ({' '.join(str(err).split())})") from None
    missing = [k for k in ("t", "window", *(f"acc_{q}" for q in POSITIONS)) if k not in arrays]
    if missing:
        raise UserError(f"{p}: not a ridesim saved run: missing {', '.join(missing)}")
    return Run.from_arrays(arrays, str(p))


# --- roads -------------------------------------------------------------------------------
def road(spec) -> "Road":
    """A road profile from a spec string, a table or a road .toml file; ``.height(x_m, 'left')`` in m."""
    from ridesim.roads import profiles as roads

    if isinstance(spec, (str, Path)) and str(spec).endswith(".toml"):
        spec = roads.load_road_file(spec)
    return roads.road_from_spec(str(spec) if isinstance(spec, Path) else spec)


def export_road(spec, path: str | Path, vehicle=None, du_mm: float | None = None,
                length_m: float | None = None) -> dict:
    """Write any road as an OpenCRG file (atomically), laid out for ``vehicle``'s tracks.

    Read back with ``road="crg:path=FILE"`` it gives the same heights under each wheel.
    ``du_mm``: spacing along the road (default 2.5 mm); ``length_m``: default the road's
    own. Returns what was written: path, road, length_m, du_m, cross_sections, v_m.
    """
    from ridesim import files
    from ridesim.roads import crg
    from ridesim.vehicle.reader import si

    files.check_writable(path)
    rd = road(spec)
    v = _vehicle(vehicle)
    tracks = [float(si(v.axle(a).design_contact_mm[1])) for a in ("front", "rear")]
    du = crg.EXPORT_DU_M if du_mm is None else 1e-3 * float(du_mm)
    info = crg.write_crg(rd, path, tracks, du, length_m)
    return {**info, "road": rd.describe()}


# --- design ------------------------------------------------------------------------------
def compute_design_matrix(vehicle=None, kind: str = "sdf", axle: str = "front", *, method: str = "ift",
                  step_mm: float | None = None, dp_set: str | None = None, dps=None, road="bar",
                  speed_kph: float = 40.0, duration_s: float = 3.0, executor: str = "processes",
                  workers: int | None = None, store: str | Path | None = None,
                  progress: bool = True) -> "DesignMatrix":
    """Design matrix A_ij = dFR_i/dDP_j of one axle (rows = FRs, columns = DPs).

    ``kind="sdf"``: Eq. 6, the SDF performance indices (1/mm), ``method`` "ift" (exact) or
    "fd" (central differences, ``step_mm`` default 0.05). ``kind="ride"``: Eq. 11, mean RMSI
    per position from +-``step_mm`` (default 1) perturbed ride runs on ``road`` at
    ``speed_kph``, run on ``executor``; ``dps`` picks columns (e.g. "9,12,21" or "1-6");
    ``store``: a result folder (finished runs are reused). ``progress``: a bar on a terminal.
    The result has ``frs``, ``dps``, ``matrix`` (numpy) and ``to_dataframe()``.
    """
    from ridesim.design import sdf_study as design
    from ridesim.studies import design_ride, sweep
    from ridesim.errors import UserError

    v = _vehicle(vehicle)
    if kind == "sdf":
        ax = v.axle(axle)
        step = design.DEFAULT_STEP_MM if step_mm is None else float(step_mm)
        if not (np.isfinite(step) and step > 0):
            raise UserError(f"step_mm: found {step_mm}, expected a positive step in mm (e.g. 0.05)")
        return design.sdf_design_matrix(ax, method, step, design.axle_dps(ax, dp_set))
    if kind != "ride":
        raise UserError(f"kind: found {kind!r}, expected 'sdf' or 'ride'")
    step = design_ride.DEFAULT_STEP_MM if step_mm is None else float(step_mm)
    if not (np.isfinite(step) and step > 0):
        raise UserError(f"step_mm: found {step_mm}, expected a positive step in mm (e.g. 1)")
    spec = run_spec(road, speed_kph, duration_s)
    numbers = design_ride.parse_dp_numbers(dps) if isinstance(dps, str) else dps
    chosen = design_ride.select_dps(v.axle(axle), numbers, dp_set)
    return design_ride.ride_matrix(v, axle, step, spec, chosen, executor, workers,
                                   sweep.Store(store) if store else None, progress)


# --- sweeps ------------------------------------------------------------------------------
@dataclass
class Sweep:
    """A finished sweep: ``table`` (pandas, one row per point: inputs, outputs, status, error,
    wall_s, key) and the :class:`~ridesim.studies.parameter_study.Outcome` behind it."""

    outcome: "Outcome"
    table: "pandas.DataFrame"

    @property
    def failed(self) -> int:
        return self.outcome.failed

    def sensitivities(self) -> dict[str, dict[str, float | None]]:
        """Linear effect of each parameter over its range on each output (the tornado chart's numbers)."""
        from ridesim.studies import parameter_study as study

        return study.sensitivities(self.outcome)


def run_sweep(study: str | Path | None = None, *, vehicle=None, params=(), outputs=None, design: str | None = None,
          samples: int | None = None, seed: int | None = None, run: dict | None = None,
          executor: str = "processes", workers: int | None = None, store: str | Path | None = None,
          scheduler: str | None = None, progress: bool = True) -> Sweep:
    """Run a study file or a sweep given as ``params`` (``"NAME=LOW:HIGH:N"``, ``"NAME=V1,V2"``).

    ``outputs``: names such as ``"rmsi_mean.vip"``, ``"index.rear.toe"``, ``"rmsi_mean.*"``;
    ``run``: base-run fields (road, speed_kph, duration_s, ...); ``store``: a result folder
    (finished runs are reused); ``scheduler``: a Dask scheduler address (executor "dask").
    ``vehicle`` here is a file path or None. ``progress``: a bar on a terminal.
    """
    import pandas as pd

    from ridesim.studies import parameter_study as study_mod
    from ridesim.studies import sweep as sweep_mod
    from ridesim.errors import UserError

    if vehicle is not None and not isinstance(vehicle, (str, Path)):
        raise UserError("sweep: vehicle must be a vehicle-file path (the runs rebuild it from the file)")
    outs = [outputs] if isinstance(outputs, str) else list(outputs) if outputs else None
    st = study_mod.from_options(str(study) if study else None, str(vehicle) if vehicle else None, list(params),
                                outs, design, samples, seed, run or {})
    st_store = sweep_mod.Store(store) if store else None
    outcome = study_mod.run(st, executor, workers, st_store, scheduler, progress)
    cols = study_mod.columns(st)
    table = pd.DataFrame([{c: r[c] for c in cols} for r in outcome.rows], columns=cols).set_index("point")
    return Sweep(outcome, table)
