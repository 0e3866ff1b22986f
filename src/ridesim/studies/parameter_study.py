"""Sweep studies: parameters x design -> sweep tasks -> one row per run, figures, sensitivities.

A study names its parameters, a design over them and the outputs to report; it comes from a
TOML file or from ``ridesim sweep`` flags. Parameter names (all numbers):

* a vehicle-file key path, the value set as given: ``axles.rear.spring.rate_n_per_mm``,
  ``axles.front.tyre.stiffness_n_per_mm``, ``body.flex.damping_ratio``, ``body.cg_mm.x``
  (``.x/.y/.z`` or ``.0, .1, ...`` index a list), ``axles.rear.spring.preload_n``;
* a hardpoint move in mm from the design (a DP; the left corner mirrors it):
  ``dp.front.lower_ball_joint.z`` or by number ``dp.front.DP9`` (paper numbering);
* a run parameter: ``run.speed_kph``, ``run.duration_s``, ``run.settle_s``, ``run.timestep_s``;
* a key of the study's road spec: ``road.height_mm``, ``road.length_mm``, ``road.seed``, ...

Designs: ``grid`` (full factorial of each parameter's values, the first parameter slowest),
``list`` (explicit rows), ``lhs`` (Latin hypercube) and ``sobol`` (scrambled Sobol), both
seeded (scipy.stats.qmc) and scaled to each parameter's [low, high]. Outputs: the ride run's
(:func:`ridesim.studies.sweep.outputs_of`: ``rmsi_mean.<pos>``, ``a_w.<pos>``, ``vdv.<pos>``,
``mtvv.<pos>``, ``max_link_violation_mm``) and the kinematic performance indices (Eq. 5)
``index.<axle>.<fr>``; ``*`` patterns select several (``rmsi_mean.*``). A study with only
kinematic outputs does no ride runs.

Each point is one :class:`ridesim.studies.sweep.Task` (the vehicle TOML with the point applied); a
value the vehicle file rejects or a linkage that cannot assemble is that point's failed row
(status ``failed`` with the error), never the end of the study. Points that move only
vehicle data use the unmodified vehicle as the task's reference (warm-started equilibrium).

Study file::

    name = "rear spring"
    design = "grid"                    # grid | list | lhs | sobol
    outputs = ["rmsi_mean.vip", "index.rear.toe"]
    # vehicle = "car.toml"             # relative to this file; default: the built-in sedan
    # samples = 16, seed = 0           # lhs / sobol
    # points = [[18.0, 30.0], ...]     # list: one row per run, in parameter order

    [run]                              # the base run (ridesim.ride.run.RunSpec fields)
    road = "bar:height_mm=10,length_mm=10"
    speed_kph = 40.0
    duration_s = 3.0

    [[parameter]]
    name = "axles.rear.spring.rate_n_per_mm"
    low = 18.0
    high = 30.0
    n = 5                              # grid: n values low..high (or values = [...])
"""
from __future__ import annotations

import copy
import csv
import difflib
import fnmatch
import importlib.util
import io
import itertools
import math
import warnings
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ridesim import inputs
from ridesim import roads
from ridesim.roads import specs
from ridesim.studies import sweep
from ridesim.errors import UserError
from ridesim.files import atomic_path, write_text
from ridesim.model.builder import SENSOR_POSITIONS
from ridesim.vehicle.reader import Vehicle

DESIGNS = ("grid", "list", "lhs", "sobol")
RUN_PARAMETERS = ("speed_kph", "duration_s", "settle_s", "timestep_s")
RUN_OUTPUTS = tuple(f"rmsi_mean.{p}" for p in SENSOR_POSITIONS) + tuple(
    f"rmsi_mean_x.{p}" for p in SENSOR_POSITIONS) + tuple(
    f"{k}.{p}" for p in SENSOR_POSITIONS for k in ("a_w", "vdv", "mtvv")) + ("max_link_violation_mm",)
DEFAULT_OUTPUTS = ("rmsi_mean.*",)
MAX_POINTS = 100_000
_XYZ = "xyz"
_FILE_KEYS = ("name", "vehicle", "design", "samples", "seed", "outputs", "points", "run", "parameter")
_PARAM_KEYS = ("name", "low", "high", "n", "values")
_RUN_KEYS = ("road", "speed_kph", "duration_s", "settle_s", "tyre", "timestep_s", "window_s", "window_road_m")
_OPTIONAL_VEHICLE_KEYS = ("spring.preload_n",)  # per axle: keys a vehicle file may leave out


class StudyError(UserError):
    """A study that cannot be set up (a name, range or design); one line, says what and where."""


def _unknown(what: str, found: str, valid) -> StudyError:
    valid = list(valid)
    close = difflib.get_close_matches(found, valid, n=1, cutoff=0.6)
    hint = f" (did you mean '{close[0]}'?)" if close else ""
    return StudyError(f"unknown {what} '{found}'{hint}")


def _number(where: str, x) -> float:
    if isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(float(x)):
        raise StudyError(f"{where}: found {x!r}, expected a finite number")
    return float(x)


# --- parameters --------------------------------------------------------------------------------
@dataclass(frozen=True)
class Parameter:
    """One study parameter. ``kind``: vehicle | dp | run | road; ``target``: where it goes.

    vehicle: (key path tuple into Vehicle.to_dict()); dp: (axle, hardpoint, coordinate);
    run: (RunSpec field,); road: (road spec key,). Values: ``values`` (grid / list) or
    [``low``, ``high``] (lhs / sobol; grid with ``n``).
    """

    name: str
    kind: str
    target: tuple
    low: float | None = None
    high: float | None = None
    n: int | None = None
    values: tuple[float, ...] | None = None

    @property
    def unit(self) -> str:
        if self.kind == "dp":
            return "mm (move)"
        leaf = [str(t) for t in self.target if isinstance(t, str)][-1]
        for suffix, unit in (("_n_per_mm", "N/mm"), ("_ns_per_m", "N s/m"), ("_kgm2", "kg m^2"), ("_mm", "mm"),
                             ("_kph", "km/h"), ("_s", "s"), ("_kg", "kg"), ("_n", "N"), ("_m", "m")):
            if leaf.endswith(suffix):
                return unit
        return ""

    def grid_values(self) -> tuple[float, ...]:
        if self.values is not None:
            return self.values
        if self.n is None or self.low is None:
            raise StudyError(f"parameter {self.name}: the grid design needs values or low, high and n")
        return tuple(float(x) for x in np.linspace(self.low, self.high, self.n))

    def bounds(self) -> tuple[float, float]:
        if self.low is None or self.high is None:
            raise StudyError(f"parameter {self.name}: this design needs low and high (LOW:HIGH on the command line)")
        return self.low, self.high


def _vehicle_paths(d, prefix: str = "") -> dict[str, tuple]:
    """Every numeric leaf of a vehicle dict: 'a.b.c' -> key path; lists by .x/.y/.z or .i."""
    out: dict[str, tuple] = {}
    for k, v in d.items():
        name = f"{prefix}{k}"
        if isinstance(v, dict):
            out.update({n: (k,) + p for n, p in _vehicle_paths(v, name + ".").items()})
        elif isinstance(v, (list, tuple)):
            for i, x in enumerate(v):
                if isinstance(x, (int, float)) and not isinstance(x, bool):
                    out[f"{name}.{i}"] = (k, i)
                    if len(v) == 3:
                        out[f"{name}.{_XYZ[i]}"] = (k, i)
        elif isinstance(v, (int, float)) and not isinstance(v, bool):
            out[name] = (k,)
    return out


def _road_kind_keys(road_spec) -> tuple[str, dict]:
    """(kind, {key: value}) of a road spec string or table (values as given)."""
    if isinstance(road_spec, dict):
        vals = dict(road_spec)
        kind = str(vals.pop("kind", "")).strip().lower()
    else:
        kind, _, rest = str(road_spec).partition(":")
        kind = kind.strip().lower()
        vals = {}
        for item in filter(None, (i.strip() for i in rest.split(","))):
            k, _, v = item.partition("=")
            vals[k.strip()] = v.strip()
    return kind, vals


def _road_numeric_keys(kind: str) -> dict[str, bool]:
    """Numeric keys of a road kind -> True when the key takes an integer."""
    if kind not in specs._SPECS:
        return {}
    return {k: conv is specs._integer for k, (_, conv) in specs._SPECS[kind][1].items()
            if conv in (specs._mm, specs._number, specs._integer)}


class Names:
    """What a study may vary and report for one vehicle and road (for did-you-mean)."""

    def __init__(self, vehicle: Vehicle, road_spec):
        from ridesim.design.matrix import axle_dps

        self.vehicle = vehicle
        d = vehicle.to_dict()
        self.vehicle_paths = _vehicle_paths(d)
        for pos in vehicle.axles:
            for opt in _OPTIONAL_VEHICLE_KEYS:
                self.vehicle_paths.setdefault(f"axles.{pos}.{opt}", ("axles", pos) + tuple(opt.split(".")))
        self.dps: dict[str, tuple] = {}
        for pos, ax in vehicle.axles.items():
            for name in ax.hardpoints:
                for c in range(3):
                    self.dps[f"dp.{pos}.{name}.{_XYZ[c]}"] = (pos, name, c)
            for dp in axle_dps(ax, "all"):
                self.dps[f"dp.{pos}.DP{dp.number}"] = (pos, dp.hardpoint, dp.coord)
        self.road_kind, _ = _road_kind_keys(road_spec)
        self.road_keys = _road_numeric_keys(self.road_kind)
        self.outputs = RUN_OUTPUTS + tuple(f"index.{pos}.{fr}" for pos, ax in vehicle.axles.items() for fr in ax.frs)

    def parameter_names(self) -> list[str]:
        return (list(self.vehicle_paths) + list(self.dps) + [f"run.{k}" for k in RUN_PARAMETERS]
                + [f"road.{k}" for k in self.road_keys])

    def parameter(self, name: str, **kw) -> Parameter:
        name = name.strip()
        if name.startswith("dp."):
            if name not in self.dps:
                raise _unknown("DP parameter", name, self.dps)
            return Parameter(name, "dp", self.dps[name], **kw)
        if name.startswith("run."):
            key = name[4:]
            if key not in RUN_PARAMETERS:
                raise _unknown("run parameter", name, [f"run.{k}" for k in RUN_PARAMETERS])
            return Parameter(name, "run", (key,), **kw)
        if name.startswith("road."):
            key = name[5:]
            if key not in self.road_keys:
                raise _unknown(f"road parameter (road kind {self.road_kind!r})", name,
                               [f"road.{k}" for k in self.road_keys])
            return Parameter(name, "road", (key,), **kw)
        if name not in self.vehicle_paths:
            raise _unknown("parameter", name, self.parameter_names())
        return Parameter(name, "vehicle", self.vehicle_paths[name], **kw)

    def expand_outputs(self, names) -> tuple[str, ...]:
        out: list[str] = []
        for raw in names:
            for name in filter(None, (n.strip() for n in str(raw).split(","))):
                hits = fnmatch.filter(self.outputs, name) if any(ch in name for ch in "*?[") else (
                    [name] if name in self.outputs else [])
                if not hits:
                    raise _unknown("output", name, self.outputs)
                out.extend(h for h in hits if h not in out)
        if not out:
            raise StudyError("a study needs at least one output")
        return tuple(out)


# --- the study --------------------------------------------------------------------------------
@dataclass
class Study:
    """A study ready to run: its points (rows, in parameter order) and what to report."""

    name: str
    vehicle: Vehicle
    run: dict
    parameters: tuple[Parameter, ...]
    design: str
    points: np.ndarray
    outputs: tuple[str, ...]
    samples: int | None = None
    seed: int | None = None
    base_toml: str = field(default="", repr=False)

    def __post_init__(self):
        if not self.base_toml:
            self.base_toml = self.vehicle.to_toml()

    @property
    def ride_outputs(self) -> tuple[str, ...]:
        return tuple(o for o in self.outputs if not o.startswith("index."))

    @property
    def kinematic_axles(self) -> tuple[str, ...]:
        axles = [o.split(".")[1] for o in self.outputs if o.startswith("index.")]
        return tuple(a for a in self.vehicle.axles if a in axles)

    def point_inputs(self, i: int) -> dict[str, float]:
        return {p.name: float(x) for p, x in zip(self.parameters, self.points[i])}

    def task(self, i: int) -> sweep.Task:
        """The sweep task of point i (never raises for a bad value: the run reports it)."""
        row = self.points[i]
        run = copy.deepcopy(self.run)
        doc = None
        road_changes = {}
        for p, x in zip(self.parameters, row):
            x = float(x)
            if p.kind == "run":
                run[p.target[0]] = x
            elif p.kind == "road":
                road_changes[p.target[0]] = x
            else:
                doc = doc if doc is not None else self.vehicle.to_dict()
                _apply(doc, p, x)
        if road_changes:
            run["road"] = _road_with(run["road"], road_changes)
        toml = self.base_toml if doc is None else _dumps(doc)
        ref = self.base_toml if toml != self.base_toml else None
        return sweep.Task(toml, run if self.ride_outputs else None, ref, self.point_inputs(i), self.kinematic_axles)

    def tasks(self) -> list[sweep.Task]:
        return [self.task(i) for i in range(len(self.points))]

    def describe(self) -> str:
        ps = ", ".join(p.name for p in self.parameters)
        extra = f", {self.samples} samples, seed {self.seed}" if self.design in ("lhs", "sobol") else ""
        return f"study {self.name!r}: {self.design} design over {ps}{extra}: {len(self.points)} points"


def _dumps(doc: dict) -> str:
    import tomli_w

    return tomli_w.dumps(doc)


def _apply(doc: dict, p: Parameter, x: float) -> None:
    if p.kind == "dp":
        pos, name, c = p.target
        hp = doc["axles"][pos]["hardpoints"][name]
        hp[c] = float(hp[c]) + x
        return
    node = doc
    for k in p.target[:-1]:
        node = node[k]
    node[p.target[-1]] = x


def _road_with(road_spec, changes: dict[str, float]) -> dict:
    kind, vals = _road_kind_keys(road_spec)
    ints = _road_numeric_keys(kind)
    for k, x in changes.items():
        vals[k] = int(round(x)) if ints.get(k) and float(x).is_integer() else x
    return {"kind": kind, **vals}


def design_points(parameters: tuple[Parameter, ...], design: str, samples: int | None = None,
                  seed: int | None = None, rows=None) -> np.ndarray:
    """The study's points (n x len(parameters)) for a design; ``rows`` for the list design."""
    k = len(parameters)
    if not isinstance(design, str):
        raise StudyError(f"design: found {inputs.shorten(design)}, expected one of {', '.join(DESIGNS)}")
    if design not in DESIGNS:
        raise _unknown("design", design, DESIGNS)
    if k == 0:
        raise StudyError("a study needs at least one parameter")
    if design == "grid":
        axes = [p.grid_values() for p in parameters]
        n = math.prod(len(a) for a in axes)
        if n > MAX_POINTS:
            raise StudyError(f"the grid has {n} points (more than {MAX_POINTS}); use fewer values or lhs/sobol")
        return np.array(list(itertools.product(*axes)), float).reshape(n, k)
    if design == "list":
        if rows is None:
            lens = {len(p.values or ()) for p in parameters}
            if len(lens) != 1 or 0 in lens:
                raise StudyError("the list design needs the same number of values for every parameter "
                                 f"(found {', '.join(f'{p.name}: {len(p.values or ())}' for p in parameters)})")
            rows = list(zip(*(p.values for p in parameters)))
        if not isinstance(rows, (list, tuple)):
            raise StudyError(f"points: found {inputs.shorten(rows)}, expected a list of rows [[...], ...] "
                             "(one row per run, parameter order)")
        if len(rows) > MAX_POINTS:
            raise StudyError(f"points: found {len(rows)} rows, expected at most {MAX_POINTS}")
        pts = []
        for i, r in enumerate(rows):
            if not isinstance(r, (list, tuple)) or len(r) != k:
                raise StudyError(f"points[{i}]: found {inputs.shorten(r)}, expected a list of {k} numbers "
                                 "(one per parameter)")
            pts.append([_number(f"points[{i}]", x) for x in r])
        if not pts:
            raise StudyError("the list design needs at least one point")
        return np.array(pts, float)
    if samples is None or isinstance(samples, bool) or not isinstance(samples, int) or samples < 1:
        raise StudyError(f"samples: found {inputs.shorten(samples)}, expected the number of {design} points (>= 1)")
    if samples > MAX_POINTS:
        raise StudyError(f"samples: found {samples}, expected at most {MAX_POINTS}")
    from scipy.stats import qmc

    lo, hi = np.array([p.bounds() for p in parameters], float).T
    seed = 0 if seed is None else seed
    if design == "lhs":
        unit = qmc.LatinHypercube(d=k, rng=seed).random(samples)
    else:
        with warnings.catch_warnings():  # balance needs a power of 2; any n still gives a valid sample
            warnings.simplefilter("ignore", UserWarning)
            unit = qmc.Sobol(d=k, scramble=True, rng=seed).random(samples)
    return lo + unit * (hi - lo)


def _parameter_from_table(names: Names, d, i: int) -> Parameter:
    where = f"parameter[{i}]"
    if not isinstance(d, dict):
        raise StudyError(f"{where}: found {inputs.shorten(d)}, expected a table with name and low/high or values")
    for key in d:
        if key not in _PARAM_KEYS:
            raise _unknown(f"key in {where}", key, _PARAM_KEYS)
    if "name" not in d or not isinstance(d["name"], str):
        raise StudyError(f"{where}: missing name (e.g. name = \"axles.rear.spring.rate_n_per_mm\")")
    kw = {}
    if "values" in d:
        vals = d["values"]
        if not isinstance(vals, list) or not vals:
            raise StudyError(f"{where}.values: found {inputs.shorten(vals)}, expected a non-empty list of numbers")
        kw["values"] = tuple(_number(f"{where}.values", x) for x in vals)
    for key in ("low", "high"):
        if key in d:
            kw[key] = _number(f"{where}.{key}", d[key])
    if ("low" in kw) != ("high" in kw):
        raise StudyError(f"{where}: give both low and high")
    if "low" in kw and not kw["low"] < kw["high"]:
        raise StudyError(f"{where}: found low {kw['low']:g} >= high {kw['high']:g}, expected low < high")
    if "n" in d:
        n = d["n"]
        if isinstance(n, bool) or not isinstance(n, int) or not 1 <= n <= MAX_POINTS or "low" not in kw:
            raise StudyError(f"{where}.n: found {inputs.shorten(n)}, expected an integer in 1..{MAX_POINTS} "
                             "with low and high")
        kw["n"] = n
    return names.parameter(d["name"], **kw)


def parse_param_flag(names: Names, text: str) -> Parameter:
    """'NAME=LOW:HIGH:N' (grid), 'NAME=LOW:HIGH' (lhs/sobol), 'NAME=V1,V2,...' (values)."""
    name, sep, spec = text.partition("=")
    if not sep or not name.strip() or not spec.strip():
        raise StudyError(f"--param: found {inputs.shorten(text)}, expected NAME=LOW:HIGH:N, NAME=LOW:HIGH or "
                         "NAME=V1,V2,...")
    spec = spec.strip()
    if len(text) > 10000:
        raise StudyError(f"--param: found {inputs.shorten(text)} ({len(text)} characters), expected NAME=LOW:HIGH:N, "
                         "NAME=LOW:HIGH or NAME=V1,V2,...")
    syntax = StudyError(f"--param: found {inputs.shorten(text)}, expected NAME=LOW:HIGH:N (N >= 1), NAME=LOW:HIGH or "
                        "NAME=V1,V2,... with finite numbers")
    try:
        nums = [float(x) for x in spec.split(":" if ":" in spec else ",")]
    except ValueError:
        raise syntax from None
    if not all(math.isfinite(v) for v in nums):
        raise syntax
    if ":" in spec:
        if len(nums) not in (2, 3) or (len(nums) == 3 and not (nums[2].is_integer() and nums[2] >= 1)):
            raise syntax
        if len(nums) == 3 and nums[2] > MAX_POINTS:
            raise StudyError(f"--param {inputs.shorten(text)}: N = {nums[2]:g}, expected at most {MAX_POINTS} points")
        if not nums[0] < nums[1]:
            raise StudyError(f"--param {text}: expected LOW < HIGH")
        kw = {"low": nums[0], "high": nums[1], "n": int(nums[2]) if len(nums) == 3 else None}
    else:
        kw = {"values": tuple(nums)}
    return names.parameter(name, **kw)


def _base_run(d: dict | None, where: str, folder: Path | None = None) -> dict:
    """The study's base run as RunSpec fields; a road given as a .toml file is read here
    (relative to ``folder``), so every worker gets the road itself."""
    from ridesim.ride.run import RunSpec

    d = dict(d or {})
    for key in d:
        if key not in _RUN_KEYS:
            raise _unknown(f"key in {where}", key, _RUN_KEYS)
    road = d.get("road")
    if isinstance(road, str) and road.strip().lower().endswith(".toml") and hasattr(roads, "load_road_file"):
        path = Path(road.strip())
        d["road"] = roads.load_road_file(path if path.is_absolute() or folder is None else folder / path)
    try:
        spec = RunSpec(**d)
        roads.road_from_spec(spec.road)  # a bad road is one error now, not a failed row per point
        return spec.as_dict()
    except (TypeError, ValueError) as e:
        raise StudyError(f"{where}: {e}") from None


def build(vehicle: Vehicle, parameters_spec, outputs, design: str = "grid", samples: int | None = None,
          seed: int | None = None, run: dict | None = None, rows=None, name: str = "sweep",
          param_flags: bool = False, folder: Path | None = None) -> Study:
    """A study from parts: ``parameters_spec`` is a list of tables (file) or flag strings.

    ``folder``: where relative files named in ``run`` (a road .toml) are (default: here)."""
    run_d = _base_run(run, "run", folder)
    names = Names(vehicle, run_d["road"])
    if param_flags:
        params = tuple(parse_param_flag(names, s) for s in parameters_spec)
    else:
        params = tuple(_parameter_from_table(names, d, i) for i, d in enumerate(parameters_spec))
    seen = set()
    for p in params:
        if p.name in seen:
            raise StudyError(f"parameter {p.name} is given twice")
        seen.add(p.name)
    dp_targets = [p.target for p in params if p.kind == "dp"]
    if len(set(dp_targets)) != len(dp_targets):
        raise StudyError("two DP parameters move the same hardpoint coordinate")
    if seed is not None and (isinstance(seed, bool) or not isinstance(seed, int) or not 0 <= seed <= 2**53):
        raise StudyError(f"seed: found {inputs.shorten(seed)}, expected an integer in 0..2^53")
    if design in ("lhs", "sobol") and seed is None:
        seed = 0
    if outputs is not None and not outputs:
        raise StudyError("outputs: found [], expected at least one output name (or leave it out for the default "
                         f"{', '.join(DEFAULT_OUTPUTS)})")
    outs = names.expand_outputs(DEFAULT_OUTPUTS if outputs is None else outputs)
    pts = design_points(params, design, samples, seed, rows)
    return Study(name, vehicle, run_d, params, design, pts, outs, samples, seed)


def load(path: str | Path, vehicle_path: str | None = None, overrides: dict | None = None) -> Study:
    """A study from its TOML file; ``vehicle_path`` (--vehicle) and ``overrides`` win over it.

    ``overrides``: design, samples, seed, outputs (list) and run (a dict of RunSpec fields).
    """
    from ridesim.vehicle import reader as vehicle_mod

    p = Path(path)
    try:
        doc = inputs.load_toml(p, "study file")
    except UserError as e:
        raise StudyError(str(e)) from None
    for key in doc:
        if key not in _FILE_KEYS:
            raise _unknown(f"key in {p}", key, _FILE_KEYS)
    ov = dict(overrides or {})
    if vehicle_path is None and "vehicle" in doc:
        if not isinstance(doc["vehicle"], str):
            raise StudyError(f"{p}: vehicle: found {doc['vehicle']!r}, expected a file path")
        vehicle_path = str((p.parent / doc["vehicle"]).resolve())
    v = vehicle_mod.load(vehicle_path)
    if not isinstance(doc.get("run", {}), dict):
        raise StudyError(f"{p}: run: expected a [run] table")
    run = dict(doc.get("run") or {})
    if isinstance(run.get("road"), str) and run["road"].strip().lower().endswith(".toml"):
        run["road"] = str(p.parent / run["road"].strip()) if not Path(run["road"].strip()).is_absolute() else run["road"]
    run.update(ov.get("run") or {})  # a --road flag is relative to here
    params = doc.get("parameter", [])
    if not isinstance(params, list) or not params:
        raise StudyError(f"{p}: expected at least one [[parameter]] table")
    outputs = ov["outputs"] if ov.get("outputs") else doc.get("outputs")
    if outputs is not None and (not isinstance(outputs, list) or not all(isinstance(o, str) for o in outputs)):
        raise StudyError(f"{p}: outputs: found {outputs!r}, expected a list of output names")
    design = ov.get("design") or doc.get("design", "grid")
    rows = doc.get("points") if design == "list" else None
    if design == "list" and rows is None:
        raise StudyError(f"{p}: the list design needs points = [[...], ...] (one row per run, parameter order)")
    try:
        return build(v, params, outputs, design, ov.get("samples", doc.get("samples")),
                     ov.get("seed", doc.get("seed")), run, rows, str(doc.get("name", p.stem)))
    except StudyError as e:
        raise StudyError(f"{p}: {e}") from None


def from_options(study_path: str | None, vehicle_path: str | None, params=None, outputs=None, design=None,
                 samples=None, seed=None, run_overrides: dict | None = None) -> Study:
    """A study from a file (flags override its design, samples, seed, outputs and run) or from flags."""
    run_overrides = {k: v for k, v in (run_overrides or {}).items() if v is not None}
    if study_path:
        if params:
            raise StudyError("--param: give the parameters in the study file or as flags, not both")
        ov = {"design": design, "samples": samples, "seed": seed, "outputs": outputs or None, "run": run_overrides}
        return load(study_path, vehicle_path, {k: v for k, v in ov.items() if v is not None})
    if not params:
        raise StudyError("give a study file or at least one --param NAME=LOW:HIGH:N")
    from ridesim.vehicle import reader as vehicle_mod

    return build(vehicle_mod.load(vehicle_path), params, outputs, design or "grid", samples, seed, run_overrides,
                 name="sweep", param_flags=True)


# --- running and results ----------------------------------------------------------------------
@dataclass
class Outcome:
    """A study's results: one row per point, in point order."""

    study: Study
    rows: list[dict]
    stats: dict
    wall_s: float

    @property
    def failed(self) -> int:
        return sum(r["status"] != "ok" for r in self.rows)


def run(st: Study, executor: str = "processes", workers: int | None = None, store: sweep.Store | None = None,
        scheduler: str | None = None, progress: bool = True) -> Outcome:
    """Run every point (finished ones come from the store) and tabulate the rows."""
    import time

    tasks = st.tasks()
    stats: dict = {}
    t0 = time.perf_counter()
    results = sweep.run_tasks(tasks, executor, workers, store, scheduler, progress, label=st.name, stats=stats)
    wall = time.perf_counter() - t0
    rows = []
    for i, (t, r) in enumerate(zip(tasks, results)):
        row = {"point": i, **st.point_inputs(i)}
        outs = r.get("outputs") or {}
        for o in st.outputs:
            row[o] = outs.get(o) if r["status"] == "ok" else None
        row.update(status=r["status"], error=r.get("error", ""), wall_s=float(r.get("wall_s", 0.0)), key=t.key)
        rows.append(row)
    return Outcome(st, rows, stats, wall)


def columns(st: Study) -> list[str]:
    return ["point", *(p.name for p in st.parameters), *st.outputs, "status", "error", "wall_s", "key"]


def to_csv(outcome: Outcome) -> str:
    """One row per point; floats in full (round-trip) precision, empty where a point failed."""
    buf = io.StringIO()
    cols = columns(outcome.study)
    w = csv.writer(buf)
    w.writerow(cols)
    for r in outcome.rows:
        w.writerow(["" if r[c] is None else (repr(r[c]) if isinstance(r[c], float) else r[c]) for c in cols])
    return buf.getvalue()


PARQUET = importlib.util.find_spec("pyarrow") is not None  # results also as .parquet


def write_results(path: str | Path, outcome: Outcome, parquet: str | Path | None = None) -> Path | None:
    """CSV at ``path``, plus ``parquet`` (default: ``.parquet`` beside it) when pyarrow is
    installed (its path, else None)."""
    write_text(path, to_csv(outcome))
    if not PARQUET:
        return None
    import pyarrow as pa
    import pyarrow.parquet as pq

    cols = columns(outcome.study)
    table = pa.table({c: [r[c] for r in outcome.rows] for c in cols})
    out = Path(path).with_suffix(".parquet") if parquet is None else Path(parquet)
    with atomic_path(out) as tmp:
        pq.write_table(table, tmp)
    return out


def sensitivities(outcome: Outcome) -> dict[str, dict[str, float | None]]:
    """Linear effect of each parameter over its studied range, per output.

    Least squares y = b0 + sum_j b_j (x_j - min_j) / (max_j - min_j) over the finished points:
    b_j is the change of the output when parameter j goes from the lowest to the highest
    value studied, the others held (exact for a linear response; for a grid it is the main
    effect). None where a parameter does not vary or too few points finished.
    """
    st = outcome.study
    ok = [r for r in outcome.rows if r["status"] == "ok"]
    names = [p.name for p in st.parameters]
    out: dict[str, dict[str, float | None]] = {}
    if not ok:
        return {o: {n: None for n in names} for o in st.outputs}
    x = np.array([[r[n] for n in names] for r in ok], float)
    lo, hi = x.min(axis=0), x.max(axis=0)
    varies = hi > lo
    xn = np.where(varies, (x - lo) / np.where(varies, hi - lo, 1.0), 0.0)[:, varies]
    a = np.column_stack([np.ones(len(ok)), xn])
    for o in st.outputs:
        y = np.array([r[o] for r in ok], float)
        res = {n: None for n in names}
        if len(ok) >= a.shape[1] and np.linalg.matrix_rank(a) == a.shape[1]:
            b = np.linalg.lstsq(a, y, rcond=None)[0][1:]
            for n, bj in zip([n for n, v in zip(names, varies) if v], b):
                res[n] = float(bj)
        out[o] = res
    return out


def table(outcome: Outcome, max_rows: int = 40) -> str:
    st = outcome.study
    cols = ["point", *(p.name for p in st.parameters), *st.outputs, "status", "wall_s"]
    width = {c: max(8, min(40, len(c))) for c in cols}
    lines = ["  ".join(f"{c if len(c) <= width[c] else '~' + c[1 - width[c]:]:>{width[c]}}" for c in cols)]
    rows = outcome.rows
    shown = rows if len(rows) <= max_rows else rows[: max_rows - 5] + [None] + rows[-5:]
    for r in shown:
        if r is None:
            lines.append(f"  ... {len(rows) - max_rows + 5} more rows in the results file")
            continue
        cells = []
        for c in cols:
            v = r[c]
            s = "-" if v is None else (f"{v:.5g}" if isinstance(v, float) else str(v))
            cells.append(f"{s:>{width[c]}}")
        lines.append("  ".join(cells))
    for r in rows:
        if r["status"] != "ok":
            lines.append(f"point {r['point']} failed: {r['error']}")
    return "\n".join(lines)


def as_json(outcome: Outcome, results_path, parquet_path, store_path, executor: str, workers: int,
            figures: dict) -> dict:
    st = outcome.study

    def clean(v):
        return None if isinstance(v, float) and not math.isfinite(v) else v

    return {
        "study": st.name, "design": st.design, "points": len(st.points), "runs": len({r["key"] for r in outcome.rows}),
        "reused": outcome.stats.get("reused", 0), "ran": outcome.stats.get("ran", 0), "failed": outcome.failed,
        "executor": executor, "workers": workers, "wall_s": outcome.wall_s,
        "parameters": [{"name": p.name, "kind": p.kind, "unit": p.unit} for p in st.parameters],
        "outputs": list(st.outputs),
        "results": str(results_path), "parquet": str(parquet_path) if parquet_path else None,
        "store": str(store_path) if store_path else None, "figures": {k: str(v) for k, v in figures.items()},
        "sensitivities": sensitivities(outcome),
        "rows": [{k: clean(v) for k, v in r.items()} for r in outcome.rows],
    }


def summary(outcome: Outcome, results_path, parquet_path, store_path, executor: str, figures: dict) -> str:
    st, s = outcome.study, outcome.stats
    runs = len({r["key"] for r in outcome.rows})
    lines = [f"{len(st.points)} points, {runs} runs: {s.get('reused', 0)} from the store, {s.get('ran', 0)} run now "
             f"on {executor} in {outcome.wall_s:.1f} s; {outcome.failed} failed",
             f"results: {results_path}" + (f" and {parquet_path}" if parquet_path else "") + f"; store: {store_path}"]
    lines += [f"{k}: {v}" for k, v in figures.items()]
    return "\n".join(lines)


def results_path(given: str | None, study_path: str | None) -> Path:
    """-o as given; else STUDY_results.csv beside the study file, or sweep_results.csv here."""
    if given:
        return Path(given)
    if study_path:
        p = Path(study_path)
        return p.with_name(f"{p.stem}_results.csv")
    return Path("sweep_results.csv")


def default_store(results_path: str | Path) -> Path:
    p = Path(results_path)
    return p.with_name(f"{p.stem}.store")

