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
    from ridesim.ride.run import RunSpec
    from ridesim.roads.profiles import Road
    from ridesim.studies.parameter_study import Outcome
    from ridesim.vehicle.reader import Vehicle

#: The five seat/floor/steering positions of a ride run (docs/conventions.md names).
POSITIONS = ("driver", "floor", "steering", "vip", "passenger")


# --- vehicles ----------------------------------------------------------------------------
def load_vehicle(path: str | Path | None = None) -> "Vehicle":
    """Read and validate a vehicle file (TOML).

    Parameters
    ----------
    path : str, Path or None
        The vehicle file; None: the built-in paper sedan.

    Returns
    -------
    Vehicle
        The validated vehicle (frozen; ``with_axle``, ``with_tyre_model`` give changed copies).

    Raises
    ------
    UserError
        The file cannot be read, or a key is missing, unknown or out of its bounds.
    """
    from ridesim.vehicle import reader as vehicle

    return vehicle.load(path)


def _vehicle(vehicle) -> "Vehicle":
    from ridesim.vehicle.reader import Vehicle

    return vehicle if isinstance(vehicle, Vehicle) else load_vehicle(vehicle)


def export_vehicle(path: str | Path, vehicle=None) -> Path:
    """Write a vehicle as an editable TOML vehicle file, and the .tir files it names beside it,
    all or none (:class:`ridesim.outputs.OutputPlan`).

    Passed back with ``--vehicle`` (or to :func:`load_vehicle`) it gives identical results.

    Parameters
    ----------
    path : str or Path
        The vehicle file to write (.toml).
    vehicle : Vehicle, str, Path or None
        The vehicle (a vehicle-file path: that file's); None: the built-in paper sedan.

    Returns
    -------
    Path
        ``path``.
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
    """SDF and other kinematic curves of one axle against wheel travel (:func:`kinematic_curves`).

    ``curves["toe_deg"]`` is ``curves.data["toe_deg"]``. Sign conventions: docs/conventions.md.

    Attributes
    ----------
    axle : str
        ``"front"`` or ``"rear"``.
    travel_mm : numpy.ndarray
        Wheel travel of each point (mm, + bump).
    data : dict
        Name -> array over ``travel_mm``: toe_deg, camber_deg, wheelbase_change_mm,
        kingpin_offset_mm, caster_deg, kingpin_inclination_deg, mechanical_trail_mm,
        track_change_mm, spring_length_mm, motion_ratio, roll_centre_height_mm,
        wheel_rate_n_per_mm (spring and stops times MR^2); NaN where the axle has no
        steering axis.
    raw : dict
        The same as the solver returns them (names without units), for the reports.
    """

    axle: str
    travel_mm: np.ndarray
    data: dict[str, np.ndarray]
    raw: dict[str, np.ndarray]  # as the solver returns them (names without units), for the reports

    def __getitem__(self, name: str) -> np.ndarray:
        return self.data[name]

    def to_dataframe(self) -> "pandas.DataFrame":
        """The curves as a table.

        Returns
        -------
        pandas.DataFrame
            One row per travel point, indexed by ``travel_mm``; a column per curve of :attr:`data`.
        """
        import pandas as pd

        return pd.DataFrame(self.data, index=pd.Index(self.travel_mm, name="travel_mm"))


def kinematic_curves(vehicle=None, axle: str = "front", travel_mm=(-80.0, 80.0, 41)) -> Curves:
    """Solve one axle's kinematics over wheel travel.

    Parameters
    ----------
    vehicle : Vehicle, str, Path or None
        A :class:`~ridesim.vehicle.reader.Vehicle`, a vehicle-file path, or None for the
        built-in paper sedan.
    axle : str
        ``"front"`` or ``"rear"``.
    travel_mm : tuple or array_like
        (min, max, n) in mm (+ bump), or the strokes themselves.

    Returns
    -------
    Curves
        The SDFs and other curves at each stroke.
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
    """Eq. 5 index of each SDF against the vehicle file's desired curves (targets).

    Parameters
    ----------
    vehicle : Vehicle, str, Path or None
        A :class:`~ridesim.vehicle.reader.Vehicle`, a vehicle-file path, or None for the
        built-in paper sedan.
    axle : str
        ``"front"`` or ``"rear"``.

    Returns
    -------
    dict
        SDF (toe, camber, wheelbase_change, kingpin_offset, caster) -> index (0: on target);
        None where the axle has no steering axis.
    """
    from ridesim.design.performance import performance_index as index
    from ridesim.kinematics.sdf import SDF_NAMES

    idx = index(_vehicle(vehicle).axle(axle))
    return {fr: idx.get(fr) for fr in SDF_NAMES}


def roll_stiffness(vehicle=None, axle: str = "front") -> dict[str, float]:
    """Roll rates of one axle at design, from the kinematics.

    Parameters
    ----------
    vehicle : Vehicle, str, Path or None
        A :class:`~ridesim.vehicle.reader.Vehicle`, a vehicle-file path, or None for the
        built-in paper sedan.
    axle : str
        ``"front"`` or ``"rear"``.

    Returns
    -------
    dict
        As the ``"roll"`` object of ``ridesim kinematics --json`` (docs/conventions.md): the
        wheel rates in roll of the springs (k MR^2) and of the anti-roll bar (N/mm), the track
        (mm), and the axle's roll stiffness from each and in total (N m/deg).
    """
    from ridesim.vehicle import roll
    from ridesim.errors import UserError

    if axle not in ("front", "rear"):
        raise UserError(f"axle: found {axle!r}, expected 'front' or 'rear'")
    return roll.roll_rates(_vehicle(vehicle).axle(axle)).as_json()


# --- ride runs ---------------------------------------------------------------------------
def run_spec(road="bar", speed_kph: float = 40.0, duration_s: float = 3.0, **options) -> "RunSpec":
    """What to run: a checked :class:`~ridesim.ride.run.RunSpec`.

    Parameters
    ----------
    road : str, dict or Path
        A road spec string (``"bar"``, ``"iso8608:class=C,seed=1"``, ...), a table
        (``{"kind": "bar", ...}``) or a road .toml file.
    speed_kph : float
        Forward speed (km/h).
    duration_s : float
        Length of the run (s).
    **options
        The other RunSpec fields: settle_s, tyre, timestep_s, window_s, window_road_m.

    Returns
    -------
    RunSpec
        The run's settings; a bad road or setting raises :class:`UserError` here.
    """
    from ridesim import roads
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

    Parameters
    ----------
    vehicle : Vehicle, str, Path or None
        A :class:`~ridesim.vehicle.reader.Vehicle`, a vehicle-file path, or None for the
        built-in paper sedan.
    road : str, dict or Path
        ``"bar"``, ``"bar:height_mm=10,length_mm=10"``, ``"iso8608:class=C,seed=1"``,
        ``"crg:path=road.crg"``, a table ``{"kind": "bar", ...}`` or a road .toml file.
    speed_kph : float
        Forward speed (km/h).
    duration_s : float
        Length of the run (s).
    spec : RunSpec, optional
        A ready :func:`run_spec` instead of road, speed, duration and options.
    **options
        settle_s, tyre, timestep_s, ... (see :class:`~ridesim.ride.run.RunSpec`).

    Returns
    -------
    Run
        The time histories and their metrics.
    """
    from ridesim.ride import run as ride

    spec = spec if spec is not None else run_spec(road, speed_kph, duration_s, **options)
    return ride.simulate(_vehicle(vehicle), spec)


def load_run(path: str | Path) -> Run:
    """Read a saved run.

    Parameters
    ----------
    path : str or Path
        A ``.npz`` file from ``ridesim simulate -o`` or :meth:`Run.save`.

    Returns
    -------
    Run
        The run, with the same arrays and metrics as when it was saved.

    Raises
    ------
    UserError
        The file cannot be read or is not a ridesim saved run.
    """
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
    """A road profile.

    Parameters
    ----------
    spec : str, dict or Path
        A road spec string (``"bar"``, ``"iso8608:class=C,seed=1"``, ``"crg:path=road.crg"``,
        ...), a table (``{"kind": "bar", ...}``) or a road .toml file.

    Returns
    -------
    Road
        The profile: ``.height(x_m, "left")`` gives the height (m) under a wheel track.
    """
    from ridesim import roads

    if isinstance(spec, (str, Path)) and str(spec).endswith(".toml"):
        spec = roads.load_road_file(spec)
    return roads.road_from_spec(str(spec) if isinstance(spec, Path) else spec)


def export_road(spec, path: str | Path, vehicle=None, du_mm: float | None = None,
                length_m: float | None = None) -> dict:
    """Write any road as an OpenCRG file (atomically), laid out for a vehicle's tracks.

    Read back with ``road="crg:path=FILE"`` it gives the same heights under each wheel.

    Parameters
    ----------
    spec : str, dict or Path
        The road, as :func:`road` takes it.
    path : str or Path
        The .crg file to write.
    vehicle : Vehicle, str, Path or None
        Whose wheel tracks the file's long sections follow; None: the built-in paper sedan.
    du_mm : float, optional
        Spacing along the road (mm); default 2.5.
    length_m : float, optional
        Length written (m); default the road's own.

    Returns
    -------
    dict
        What was written: path, road, length_m, du_m, cross_sections, v_m.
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

    Parameters
    ----------
    vehicle : Vehicle, str, Path or None
        A :class:`~ridesim.vehicle.reader.Vehicle`, a vehicle-file path, or None for the
        built-in paper sedan.
    kind : str
        ``"sdf"``: Eq. 6, the SDF performance indices (1/mm); ``"ride"``: Eq. 11, the mean
        RMSI per position from perturbed ride runs (m/s^2/mm).
    axle : str
        ``"front"`` or ``"rear"``.
    method : str
        SDF only: ``"ift"`` (exact, implicit function theorem) or ``"fd"`` (central differences).
    step_mm : float, optional
        Perturbation (mm): default 0.05 for ``"fd"`` SDFs, 1 for ride runs (+- each).
    dp_set : str, optional
        ``"paper"`` (the paper's DPs) or ``"all"``; default the vehicle file's.
    dps : str or list of int, optional
        Ride only: the DP columns by number, e.g. ``"9,12,21"`` or ``"1-6"``.
    road : str, dict or Path
        Ride only: the road of the runs, as :func:`road` takes it.
    speed_kph : float
        Ride only: forward speed (km/h).
    duration_s : float
        Ride only: length of each run (s).
    executor : str
        Ride only: where the runs go (``"serial"``, ``"threads"``, ``"processes"``, ``"dask"``).
    workers : int, optional
        Ride only: parallel runs; default the executor's.
    store : str or Path, optional
        Ride only: a result folder; finished runs in it are reused.
    progress : bool
        A progress bar on a terminal.

    Returns
    -------
    DesignMatrix
        ``frs``, ``dps`` (labels), ``matrix`` (numpy, FRs x DPs), ``to_dataframe()``.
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
    """A finished sweep (:func:`run_sweep`).

    Attributes
    ----------
    outcome : Outcome
        The :class:`~ridesim.studies.parameter_study.Outcome` behind the table (its rows, the study).
    table : pandas.DataFrame
        One row per point, indexed by point: inputs, outputs, status, error, wall_s, key.
    """

    outcome: "Outcome"
    table: "pandas.DataFrame"

    @property
    def failed(self) -> int:
        """The number of points that failed (their ``status`` is not ``"ok"``)."""
        return self.outcome.failed

    def sensitivities(self) -> dict[str, dict[str, float | None]]:
        """Linear effect of each parameter over its range on each output (the tornado chart's numbers).

        Returns
        -------
        dict
            Output -> parameter -> effect over the parameter's range (the output's units); None
            where the points do not give one.
        """
        from ridesim.studies import parameter_study as study

        return study.sensitivities(self.outcome)


def run_sweep(study: str | Path | None = None, *, vehicle=None, params=(), outputs=None, design: str | None = None,
          samples: int | None = None, seed: int | None = None, run: dict | None = None,
          executor: str = "processes", workers: int | None = None, store: str | Path | None = None,
          scheduler: str | None = None, progress: bool = True) -> Sweep:
    """Run a study file, or a sweep given as parameters.

    Parameters
    ----------
    study : str or Path, optional
        A study file (.toml); the keywords below add to or replace what it says.
    vehicle : str or Path, optional
        The vehicle file (the runs rebuild the car from it); None: the study's, else the built-in.
    params : sequence of str
        ``"NAME=LOW:HIGH:N"`` or ``"NAME=V1,V2"``, e.g. ``"run.speed_kph=30,50"``.
    outputs : str or list of str, optional
        Output names such as ``"rmsi_mean.vip"``, ``"index.rear.toe"``, ``"rmsi_mean.*"``.
    design : str, optional
        How the points are chosen: ``"grid"``, ``"list"``, ``"lhs"`` or ``"sobol"``; default a grid.
    samples : int, optional
        Points of a sampled design.
    seed : int, optional
        Seed of a sampled design.
    run : dict, optional
        Base-run fields: road, speed_kph, duration_s, ...
    executor : str
        ``"serial"``, ``"threads"``, ``"processes"`` or ``"dask"``.
    workers : int, optional
        Parallel runs; default the executor's.
    store : str or Path, optional
        A result folder; finished runs in it are reused.
    scheduler : str, optional
        A Dask scheduler address (executor ``"dask"``).
    progress : bool
        A progress bar on a terminal.

    Returns
    -------
    Sweep
        The table of points and the outcome behind it.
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
