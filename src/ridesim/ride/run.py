"""Ride runs: a road, a speed and a duration -> time histories of the generated car.

A run starts from the flat-road static equilibrium (keyframe ``settled``) with every
body moving at the forward speed, so it starts at rest in the car's frame; the first
``settle_s`` seconds are outside the metrics window all the same. A velocity servo on
the chassis holds the speed. The step loop is ``mujoco.rollout`` (no Python callback).
"""
from __future__ import annotations

import copy
import dataclasses
import hashlib
from dataclasses import dataclass
from typing import ClassVar

import mujoco
import numpy as np
from mujoco import rollout

from ridesim import blas, inputs, interrupts, mjlog, notes, powertrain, tyres
from ridesim.vehicle import bounds
from ridesim.bodies.base import elastic_velocity_sensors
from ridesim.errors import UserError
from ridesim.model import builder, bushing_step, solver, statics
from ridesim.ride.result import RunResult
from ridesim.ride.road_input import RoadInput, road_input
from ridesim.vehicle.reader import Vehicle, si, to_mm

POSITIONS = builder.SENSOR_POSITIONS
MAX_LINK_VIOLATION_M = 0.005  # beyond this a run is a runaway, not a result
RUN_BOUNDS = bounds.RUN
MAX_RUN_STEPS = bounds.MAX_RUN_STEPS
MIN_WINDOW_S = bounds.MIN_WINDOW_S


class RunError(UserError):
    """A run that diverged or cannot be set up; the message names the time and cause."""


@dataclass(frozen=True)
class RunSpec:
    """What to run. The default is the paper's test: 10 x 10 mm bar at 40 km/h for 3 s.

    ``tyre``: None runs each axle's own tyre model (the vehicle file's); a model name
    replaces both axles' (``--tyre``). ``timestep_s``: None takes the model's own step
    (builder.timestep: 0.5 ms, 0.8 ms with a rigid-ring tyre); ``prepare`` fills it in.
    The metrics window is settle_s .. the end unless ``window_s`` (start, end in s) or
    ``window_road_m`` (u0, u1 in m of road: from the front axle reaching u0 until the rear
    axle leaves u1; u as the road's own, a CRG file's u with its start_m) says otherwise."""

    road: str | dict = "bar"
    speed_kph: float = 40.0
    duration_s: float = 3.0
    settle_s: float = 0.25
    tyre: str | None = None
    timestep_s: float | None = None
    window_s: tuple[float, float] | None = None
    window_road_m: tuple[float, float] | None = None
    bounds: ClassVar[dict] = RUN_BOUNDS  # a run at rest (rigs.four_post) narrows speed_kph to 0

    def __post_init__(self):
        for name in ("window_s", "window_road_m"):
            w = getattr(self, name)
            if w is None:
                continue
            ok = isinstance(w, (list, tuple)) and len(w) == 2 and all(
                isinstance(x, (int, float, np.floating, np.integer)) and not isinstance(x, bool) and np.isfinite(x)
                for x in w) and w[0] < w[1]
            if not ok:
                raise RunError(f"{name}: found {inputs.shorten(w)}, expected (start, end), two finite numbers, "
                               "start < end")
            object.__setattr__(self, name, (float(w[0]), float(w[1])))
        if self.window_s is not None and self.window_road_m is not None:
            raise RunError("window_s and window_road_m: give one metrics window, not both")
        if self.window_s is not None and not (self.settle_s <= self.window_s[0]
                                              and self.window_s[1] - self.window_s[0] >= MIN_WINDOW_S
                                              and self.window_s[1] <= self.duration_s + 1e-12):
            raise RunError(f"window_s: found {self.window_s[0]:g}..{self.window_s[1]:g} s, expected a window of at "
                           f"least {MIN_WINDOW_S:g} s within settle_s {self.settle_s:g} .. duration_s "
                           f"{self.duration_s:g} s")
        if self.tyre is not None and self.tyre not in tyres.TYRES:
            raise RunError(f"tyre model: found {self.tyre!r}, expected one of {', '.join(tyres.TYRES.names())}")
        for name, (lo, hi) in self.bounds.items():
            v = getattr(self, name)
            if v is None and name == "timestep_s":
                continue
            if isinstance(v, bool) or not isinstance(v, (int, float, np.floating, np.integer)):
                raise RunError(f"{name}: found {inputs.shorten(v)}, expected a number in {lo:g}..{hi:g}")
            if not (np.isfinite(v) and lo <= v <= hi):
                raise RunError(f"{name}: found {v!r}, expected a number in {lo:g}..{hi:g}")
        if self.settle_s >= self.duration_s:
            raise RunError(f"settle_s ({self.settle_s:g} s) must be shorter than duration_s ({self.duration_s:g} s)")
        # the step is the model's own when None: check each a model can have (builder.timestep)
        steps = sorted({k.timestep_s for k in tyres.TYRES.values()}) if self.timestep_s is None else (self.timestep_s,)
        for dt in steps:
            nstep = int(round(self.duration_s / dt))
            if nstep > MAX_RUN_STEPS:
                raise RunError(f"duration_s {self.duration_s:g} s at timestep_s {dt:g} s is {nstep} steps; "
                               f"expected at most {MAX_RUN_STEPS} (a shorter run or a longer timestep)")
            if nstep * dt - self.settle_s < MIN_WINDOW_S - 1e-12:
                raise RunError(f"duration_s {self.duration_s!r} s leaves {nstep * dt - self.settle_s:.4g} s "
                               f"after settle_s {self.settle_s:g} s at a {dt * 1e3:g} ms step; expected a metrics "
                               f"window of at least {MIN_WINDOW_S:g} s (one RMSI interval)")

    @property
    def speed_mps(self) -> float:
        return self.speed_kph / 3.6

    def as_dict(self) -> dict:
        return dataclasses.asdict(self)

    def road_input(self, vehicle: Vehicle, t: np.ndarray):
        """Each corner's road input at the step times t (s): the road travelled at the run's speed."""
        return road_input(vehicle, self.road, self.speed_mps, t)

    def vehicle(self, vehicle: Vehicle) -> Vehicle:
        """The vehicle this run uses: ``vehicle`` with the run's tyre model, if it names one."""
        return vehicle if self.tyre is None else vehicle.with_tyre_model(self.tyre)

    def metric_window(self, vehicle: Vehicle, road, t_end: float) -> tuple[float, float]:
        """The metrics window (s) of this run of ``vehicle`` on ``road`` ending at ``t_end`` (s)."""
        if self.window_s is not None:
            return self.window_s[0], min(self.window_s[1], t_end)
        if self.window_road_m is None:
            return self.settle_s, t_end
        if self.speed_mps <= 0.0:  # a car at rest (rigs.four_post) covers no road
            raise RunError("window_road_m: the car does not move (speed 0); give window_s (s) instead")
        from ridesim.ride.road_input import CORNER_TRACKS, corner_offset_m

        u_start = float(getattr(road, "start_m", 0.0))  # road u under the front axle at t = 0
        behind = max(corner_offset_m(vehicle, c) for c in CORNER_TRACKS)
        u0, u1 = self.window_road_m
        t0, t1 = (u0 - u_start) / self.speed_mps, (u1 - u_start + behind) / self.speed_mps
        lo, hi = max(t0, self.settle_s), min(t1, t_end)
        if hi - lo < MIN_WINDOW_S:
            raise RunError(f"window_road_m: road {u0:g}..{u1:g} m is under the car at t = {t0:.3g}..{t1:.3g} s "
                           f"(front axle at u = {u_start:g} m at t = 0, {self.speed_kph:g} km/h); expected it within "
                           f"the run's settle_s {self.settle_s:g} .. {t_end:g} s for at least {MIN_WINDOW_S:g} s "
                           "(a longer duration, or a CRG road's start_m)")
        return lo, hi

    def resolved(self, vehicle: Vehicle) -> "RunSpec":
        """This spec with its time step filled in for ``vehicle`` (the run's, from ``vehicle()``)."""
        if self.timestep_s is not None:
            return self
        return dataclasses.replace(self, timestep_s=builder.timestep(vehicle))


# --- set-up ----------------------------------------------------------------------------
_EQUILIBRIA: dict[str, statics.Equilibrium] = {}
_BUSHING_FITS: dict[tuple[str, float], tuple[np.ndarray, np.ndarray]] = {}  # (equilibrium key, step): armature added
_NOTED_STEPS: set[float] = set()  # steps whose bushing fit was said on stderr


def _equilibrium_key(vehicle: Vehicle, reference: Vehicle | None) -> str:
    blob = vehicle.to_toml() + "\0" + (reference.to_toml() if reference is not None else "")
    return hashlib.sha256(blob.encode()).hexdigest()  # cold and warm-started are different starts


def equilibrium(vehicle: Vehicle, reference: Vehicle | None = None) -> statics.Equilibrium:
    """Flat-road static equilibrium of a vehicle, computed once per process.

    ``reference``: a nearby design (e.g. the unperturbed car of a DP study) whose own
    equilibrium warm-starts this one; deterministic, since the reference's is.
    """
    key = _equilibrium_key(vehicle, reference)
    if key not in _EQUILIBRIA:
        warm = equilibrium(reference) if reference is not None else None
        _EQUILIBRIA[key] = statics.flat_road(vehicle, warm)
    return _EQUILIBRIA[key]


def _run_model(vehicle: Vehicle, reference: Vehicle | None, road, speed_mps: float, textures: bool,
               step_s: float):
    """The run's compiled model (road, speed) at its flat-road equilibrium: (model, equilibrium),
    its bushings fit to the run's step ``step_s`` (bushing_step.fit: armature on the bushing modes
    too fast for it; not the model's own step: 0.8 ms with rigid rings, where a run at 0.5 ms
    asks for less).

    One build and compile: a car whose equilibrium is not known yet is solved on this very model
    (statics.solved_model, which statics.flat_road is too)."""
    key = _equilibrium_key(vehicle, reference)
    eq = _EQUILIBRIA.get(key)
    if eq is not None:
        spec, _ = builder.build(vehicle, eq.preloads, road=road, speed_mps=speed_mps, textures=textures)
        model = spec.compile()
    else:
        warm = equilibrium(reference) if reference is not None else None
        model, eq = statics.solved_model(vehicle, warm, road=road, speed_mps=speed_mps, textures=textures)
        _EQUILIBRIA[key] = eq
    _fit_bushings(model, vehicle, key, step_s)
    if vehicle.powertrain is not None:  # its mounts' internal states fit to the step (no weight: at rest as solved)
        bushing_step.add_armature(model, powertrain.fit_step(model, vehicle.powertrain, step_s, vehicle.origin),
                                  np.zeros(model.ntendon))
    return model, eq


def _bushing_step(spec: RunSpec, vehicle: Vehicle) -> RunSpec:
    """``spec`` at a step where bushing modes can be scaled without entering the ride band
    (bushing_step.largest_scalable_step, ~0.95 ms): a coarser one asked for a car with bushings
    is shrunk to it, and said so (ridesim.notes)."""
    largest = bushing_step.largest_scalable_step()
    if spec.timestep_s <= largest or not any(vehicle.axle(a).bushings for a in ("front", "rear")):
        return spec
    notes.add(f"{vehicle.origin}: bushings: the {spec.timestep_s * 1e3:g} ms step would put their modes below "
              f"{bushing_step.BAND_FLOOR_HZ:g} Hz; running at {largest * 1e3:.3g} ms")
    return dataclasses.replace(spec, timestep_s=largest)


def _fit_bushings(model: mujoco.MjModel, vehicle: Vehicle, key: str, step_s: float) -> None:
    """The bushing armature for ``step_s``: bushing_step.fit on a copy of the run's own model
    ``model`` (as built or as the statics solved it, before this run's armature) at its design
    state, once per car and step, added to ``model``; said (ridesim.notes) once per process and
    step. What the fit reads, the mass and the stiffness at rest, is bitwise the same whatever the
    run's road, speed and textures (road features and textures are visual; the speed sets the slip
    dampers, which do nothing at rest), so the fit is the car's whichever run makes it
    (tests/test_bushing_step.py), without a second build and compile (~75 ms of start-up)."""
    if not any(vehicle.axle(a).bushings for a in ("front", "rear")):
        return
    if (key, step_s) not in _BUSHING_FITS:  # ~30 ms: once per car and step
        base = copy.copy(model)
        before = (base.dof_armature.copy(), base.tendon_armature.copy())
        fit = bushing_step.fit(base, step_s)
        _BUSHING_FITS[(key, step_s)] = (base.dof_armature - before[0], base.tendon_armature - before[1])
        if fit is not None and step_s not in _NOTED_STEPS:
            _NOTED_STEPS.add(step_s)
            notes.add(f"{vehicle.origin}: {fit.describe()}")
    bushing_step.add_armature(model, *_BUSHING_FITS[(key, step_s)])


@dataclass
class PreparedRun:
    """A compiled model with its road, the initial state and the step count."""

    spec: RunSpec
    model: mujoco.MjModel
    initial_state: np.ndarray
    control: np.ndarray  # (1, nstep, nu [+ 3 nmocap]): ctrl, then the rigid rings' anchors
    nstep: int
    link_refs: dict[str, float]
    initial_sensors: np.ndarray
    control_spec: int = int(mujoco.mjtState.mjSTATE_CTRL)
    road_input: RoadInput | None = None  # what the inputs were made of
    window: tuple[float, float] | None = None  # the metrics window (s); None: settle_s .. the end


def rolling_radius_m(vehicle: Vehicle, axle_name: str, side: str = "left") -> float:
    """Radius (m) a free wheel rolls at: its tyre model's (the design wheel-centre height, or a rigid
    ring's r_e at that corner's static load)."""
    axle = vehicle.axle(axle_name)
    return axle.tyre.kind.rolling_radius(axle.tyre, float(si(axle.design_radius_mm)),
                                         lambda: builder.static_load(vehicle, axle_name, side))


SPIN_JOINTS = ("wheel_spin", "belt_spin", "patch_spin")
MOCAP_SPEC = int(mujoco.mjtState.mjSTATE_MOCAP_POS) | int(mujoco.mjtState.mjSTATE_MOCAP_QUAT)


def run_controls(model: mujoco.MjModel, ri, speed_mps: float) -> np.ndarray:
    """Controls of a run (len(ri.t) x nu): the speed servo's set point (m/s) and each tyre's
    road input from a RoadInput ``ri``, as its tyre model takes it (tyres.built: height + (k/c) rate
    for the radial tyre, the height along the effective plane's normal with its rate term for the
    rigid ring)."""
    control = np.zeros((len(ri.t), model.nu))
    control[:, model.actuator("speed").id] = speed_mps
    for c, _, _ in builder.CORNERS:
        control[:, model.actuator(f"tyre_{c}").id] = tyres.built(model, c).control(
            model, c, ri.height[c], ri.rate[c], ri.slope[c], speed_mps)
    return control


def run_inputs(model: mujoco.MjModel, ri, speed_mps: float, mocap_pos0: np.ndarray) -> np.ndarray:
    """Every input of a run (len(ri.t) x (nu + 7 nmocap)), as rollout reads it: run_controls, then
    the tyres' road frames (a rigid ring's road anchors) from their rest positions ``mocap_pos0``
    (nmocap x 3, m) along the road travelled, speed x ri.t."""
    control = np.hstack([run_controls(model, ri, speed_mps), np.zeros((len(ri.t), 7 * model.nmocap))])
    for c, _, _ in builder.CORNERS:
        tyres.built(model, c).set_road_frame(model, control, c, mocap_pos0, speed_mps * ri.t, ri.height[c],
                                             ri.slope[c])
    return control


def set_inputs(model: mujoco.MjModel, data: mujoco.MjData, row: np.ndarray) -> None:
    """One row of a run's inputs, as rollout reads it: ctrl, then the mocap positions and quaternions."""
    nu, nm = model.nu, model.nmocap
    data.ctrl[:] = row[:nu]
    if nm:
        data.mocap_pos[:] = row[nu:nu + 3 * nm].reshape(-1, 3)
        data.mocap_quat[:] = row[nu + 3 * nm:nu + 7 * nm].reshape(-1, 4)


def prepare(vehicle: Vehicle, spec: RunSpec = RunSpec(), reference: Vehicle | None = None,
            textures: bool = False) -> PreparedRun:
    """The run's model, state and controls (``textures``: the road's and sky's, for a video).

    On one BLAS thread (blas.single_thread), as a sweep's runs are: the statics' and the bushing
    fit's small least-squares and eigen problems took 10-30x longer on OpenBLAS's threads on 2
    shared cores (the FE car's start-up: 2.0 of its 2.8 s)."""
    with blas.single_thread():
        return _prepare(vehicle, spec, reference, textures)


def _prepare(vehicle: Vehicle, spec: RunSpec, reference: Vehicle | None, textures: bool) -> PreparedRun:
    mjlog.install()  # MuJoCo's warnings to us, in every process (no MUJOCO_LOG.TXT in the user's folder)
    vehicle = spec.vehicle(vehicle)
    spec = _bushing_step(spec.resolved(vehicle), vehicle)
    reference = spec.vehicle(reference) if reference is not None else None
    nstep = int(round(spec.duration_s / spec.timestep_s))
    t_ctrl = np.arange(nstep) * spec.timestep_s
    v = spec.speed_mps
    ri = spec.road_input(vehicle, t_ctrl)
    window = spec.metric_window(vehicle, ri.road, nstep * spec.timestep_s)  # before the model is built
    model, eq = _run_model(vehicle, reference, ri.road, v, textures, spec.timestep_s)
    data = mujoco.MjData(model)
    data.qpos[:] = eq.qpos
    mujoco.mj_forward(model, data)
    statics.check_static(vehicle, model, data)  # at rest there, as the statics left it
    model.opt.timestep = spec.timestep_s
    solver.choose(model, data)  # PGS where the rows are few (the same answer, faster)
    data.qvel[model.jnt_dofadr[model.joint("chassis_free").id]] = -v  # the whole car moves forward (-X); relative DOFs stay at rest
    for c, axle_name, sign in builder.CORNERS:
        r = rolling_radius_m(vehicle, axle_name, "left" if sign < 0 else "right")
        for name in SPIN_JOINTS:
            j = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, f"{name}_{c}")
            if j >= 0:
                data.qvel[model.jnt_dofadr[j]] = -v / r * float(model.jnt_axis[j][1])
    control = run_inputs(model, ri, v, data.mocap_pos)
    set_inputs(model, data, control[0])
    mujoco.mj_forward(model, data)
    state = np.zeros(mujoco.mj_stateSize(model, mujoco.mjtState.mjSTATE_FULLPHYSICS))
    mujoco.mj_getState(model, data, state, mujoco.mjtState.mjSTATE_FULLPHYSICS)
    refs = {}
    for i in range(model.nsensor):
        name = model.sensor(i).name
        if name.startswith("length_"):
            refs[name] = float(data.sensordata[model.sensor_adr[i]])
    cspec = int(mujoco.mjtState.mjSTATE_CTRL) | (MOCAP_SPEC if model.nmocap else 0)
    return PreparedRun(spec, model, state, control[None], nstep, refs, data.sensordata.copy(), cspec, ri, window)


# --- running and post-processing -------------------------------------------------------
def _sensor(model, sensordata: np.ndarray, name: str) -> np.ndarray:
    s = model.sensor(name)
    return sensordata[:, s.adr[0]: s.adr[0] + s.dim[0]]


def _rotations(quat: np.ndarray) -> np.ndarray:
    """Unit quaternions (N, 4) (w, x, y, z) -> rotation matrices (N, 3, 3)."""
    w, x, y, z = quat.T
    return np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], axis=-1),
        np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], axis=-1),
        np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], axis=-1),
    ], axis=1)


def world_velocity(model, sd: np.ndarray, name: str, rot: np.ndarray) -> np.ndarray:
    """(N, 3) world velocity (m/s) of the point of velocity sensor ``name`` at each row of ``sd``
    (chassis rotations ``rot``, (N, 3, 3)): the sensor's, plus R times the elastic velocity
    in body axes where the body adds one (bodies.base.ELASTIC_VELOCITY: an FE body's sensor
    that rides on the core, ridesim.bodies.fe_ritz)."""
    vel = _sensor(model, sd, name)
    names = elastic_velocity_sensors(model, name.removeprefix("vel_"))
    if not names:
        return vel
    elastic = np.column_stack([_sensor(model, sd, n)[:, 0] for n in names])
    return vel + np.einsum("nij,nj->ni", rot, elastic)


def initial_velocity(model, s0: np.ndarray, name: str) -> np.ndarray:
    """world_velocity of sensor ``name`` from one row of sensordata ``s0`` (the run's start)."""
    return world_velocity(model, s0[None], name, _rotations(_sensor(model, s0[None], "chassis_quat")))[0]


def _acceleration(model, sd: np.ndarray, name: str, v0: np.ndarray, dt: float, rot: np.ndarray) -> np.ndarray:
    """Chassis-axes acceleration (gravity excluded) from a velocity sensor: R^T dv/dt of its
    point's world velocity (``world_velocity``).

    dv/dt over each step is the integrator's own acceleration; v0 is the velocity at t = 0.
    """
    vel = world_velocity(model, sd, name, rot)
    acc = np.diff(np.vstack([v0, vel]), axis=0) / dt
    return np.einsum("nji,nj->ni", rot, acc)


def link_violation(prep: PreparedRun, sd: np.ndarray) -> np.ndarray:
    """Worst closure error (m) of the linkage at each step: SS link lengths and ball joints."""
    model = prep.model
    worst = np.zeros(len(sd))
    for name, ref in prep.link_refs.items():
        worst = np.maximum(worst, np.abs(_sensor(model, sd, name)[:, 0] - ref))
    for i in range(model.neq):
        if model.eq_type[i] == mujoco.mjtEq.mjEQ_CONNECT:
            a = _sensor(model, sd, f"pos_{model.site(model.eq_obj1id[i]).name}")
            b = _sensor(model, sd, f"pos_{model.site(model.eq_obj2id[i]).name}")
            worst = np.maximum(worst, np.linalg.norm(a - b, axis=1))
    return worst


def mark_stopped(prep: PreparedRun, state: np.ndarray, sd: np.ndarray) -> np.ndarray:
    """Sensordata (nstep x nsensordata) with the rows after a MuJoCo divergence set to NaN.

    On a NaN, Inf or huge qpos/qvel/qacc MuJoCo resets the data and ``rollout`` stops,
    repeating the last state to the end: the record stays finite and looks like a car at
    rest. The state's time then stops advancing one step per row; from that row on the
    record is marked non-finite, so that ``postprocess`` reports the divergence.
    """
    dt = prep.model.opt.timestep
    expected = prep.initial_state[0] + dt * np.arange(1, len(state) + 1)
    stopped = np.abs(state[:, 0] - expected) > 0.5 * dt
    if not stopped.any():
        return sd
    sd = sd.copy()
    sd[int(np.argmax(stopped)):] = np.nan
    return sd


def apply_control(prep: PreparedRun, data: mujoco.MjData, step: int) -> None:
    """Set step ``step``'s inputs on ``data`` (ctrl, and the rigid rings' road anchors), as rollout does."""
    set_inputs(prep.model, data, prep.control[0, step])


CHUNK_STEPS = 1000  # rollout steps per call (~40 ms of work): Ctrl-C is seen between chunks


def execute(prep: PreparedRun, data: mujoco.MjData | None = None, chunk: int = CHUNK_STEPS,
            keep: np.ndarray | None = None, states: np.ndarray | None = None) -> np.ndarray:
    """Roll the run out; returns sensordata (nstep x nsensordata), NaN after a divergence.
    ``keep`` (sorted step counts in 1..nstep) and ``states`` (len(keep) x full-physics state
    size): the state after each of those steps is copied there (for a video: render.py).

    The rollout goes in chunks of ``chunk`` steps, each starting from the last state and
    solver warm start of the one before, so the record is bitwise that of one rollout
    call, and Ctrl-C stops a run within a chunk.
    """
    model = prep.model
    data = data or mujoco.MjData(model)
    n, dt = prep.nstep, model.opt.timestep
    chunk = max(1, min(chunk, n))
    state = np.empty((1, chunk, prep.initial_state.size))  # one chunk's states; of the rest only the time
    time = np.empty((n, 1))
    sd = np.empty((1, n, model.nsensordata))
    start, warm = prep.initial_state[None], None
    for a in range(0, n, chunk):
        b = min(n, a + chunk)
        rollout.rollout(model, data, start, prep.control[:, a:b], control_spec=prep.control_spec, nstep=b - a,
                        initial_warmstart=warm, state=state[:, : b - a], sensordata=sd[:, a:b])
        interrupts.check()
        time[a:b, 0] = state[0, : b - a, 0]
        if keep is not None:
            sel = np.flatnonzero((keep > a) & (keep <= b))
            states[sel] = state[0, keep[sel] - a - 1]
        if abs(time[b - 1, 0] - (prep.initial_state[0] + b * dt)) > 0.5 * dt:  # MuJoCo reset: it stopped
            time[b:], sd[0, b:] = time[b - 1], sd[0, b - 1]  # as one rollout call repeats it
            break
        start, warm = state[:, b - a - 1].copy(), data.qacc_warmstart[None].copy()
    return mark_stopped(prep, time, sd[0])


def likely_key(model: mujoco.MjModel, dof: int) -> str:
    """The vehicle-file keys most likely behind trouble at ``dof`` (from its joint's name)."""
    name = model.joint(int(model.dof_jntid[dof])).name
    corner = name.rsplit("_", 1)[-1]
    axle = {"f": "front", "r": "rear"}.get(corner[:1]) if corner in ("fl", "fr", "rl", "rr") else None
    if name.startswith("wheel_spin") and axle:
        return f"axles.{axle}.masses.wheel_inertia_kgm2"
    if axle:
        return f"axles.{axle}.masses, axles.{axle}.spring or axles.{axle}.tyre"
    if name.startswith("flex"):
        return "body.flex or body.inertia_kgm2"
    return "body.mass_kg, body.inertia_kgm2 or the masses"


def _unstable_hint(model: mujoco.MjModel) -> str:
    """' (MuJoCo: ... at DOF n, joint 'j'; likely key ...)' from the caught warnings, or ''."""
    found = mjlog.unstable_dof(mjlog.take())
    if found is None or not 0 <= found[1] < model.nv:
        return ""
    what, dof = found
    joint = model.joint(int(model.dof_jntid[dof])).name
    return f" (MuJoCo: NaN, Inf or huge {what} at DOF {dof}, joint {joint!r}; check {likely_key(model, dof)})"


def postprocess(prep: PreparedRun, sd: np.ndarray, vehicle: Vehicle) -> RunResult:
    model, spec = prep.model, prep.spec
    t = (np.arange(prep.nstep) + 1) * spec.timestep_s
    bad = ~np.all(np.isfinite(sd), axis=1)
    viol = link_violation(prep, np.where(bad[:, None], 0.0, sd) if bad.any() else sd)  # (a copy only when needed)
    runaway = bad | (viol > MAX_LINK_VIOLATION_M)
    if runaway.any():
        i = int(np.argmax(runaway))
        cause = ("non-finite state (NaN, Inf or a huge acceleration)" if bad[i]
                 else f"linkage closure error {to_mm(viol[i]):.1f} mm")
        raise RunError(f"run diverged at t = {t[i]:.4f} s: {cause}{_unstable_hint(model)}; try a smaller "
                       "--timestep")
    seats = [model.sensor(i).name.removeprefix("vel_") for i in range(model.nsensor)
             if model.sensor(i).name.startswith("vel_seat_")]  # seat surfaces (ridesim.seats): seat_<position>
    v0 = {n: initial_velocity(model, prep.initial_sensors, n) for n in
          [f"vel_{p}" for p in POSITIONS + tuple(seats)] + [f"vel_wheel_{c}" for c, _, _ in builder.CORNERS]}
    dt = spec.timestep_s
    rot = _rotations(_sensor(model, sd, "chassis_quat"))
    acc = {p: _acceleration(model, sd, f"vel_{p}", v0[f"vel_{p}"], dt, rot) for p in POSITIONS + tuple(seats)}
    wheel = {c: _acceleration(model, sd, f"vel_wheel_{c}", v0[f"vel_wheel_{c}"], dt, rot)
             for c, _, _ in builder.CORNERS}
    loads, strokes, fx, omega = {}, {}, {}, {}
    for c, axle_name, sign in builder.CORNERS:
        spin = model.joint(f"wheel_spin_{c}")
        omega[c] = -_sensor(model, sd, f"omega_{c}")[:, 0] * float(np.sign(model.jnt_axis[spin.id][1]))
        loads[c], fx[c] = tyres.built(model, c).forces(model, sd, c)
        design_z = si(builder.mirror(vehicle.axle(axle_name).hardpoints["wheel_centre"], sign))[2]
        strokes[c] = to_mm(_sensor(model, sd, f"wheel_pos_{c}")[:, 2] - design_z)
    window = prep.window if prep.window is not None else (spec.settle_s, float(t[-1]))
    return RunResult(spec.as_dict(), t, acc, window, wheel, loads, strokes, float(viol.max()), fx, omega)


def simulate(vehicle: Vehicle, spec: RunSpec = RunSpec(), reference: Vehicle | None = None) -> RunResult:
    """Build, run and post-process one ride run (``reference``: see ``equilibrium``)."""
    prep = prepare(vehicle, spec, reference)
    return postprocess(prep, execute(prep), vehicle)
