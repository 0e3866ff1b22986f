"""Linear ride model of the settled car at speed, taken from MuJoCo itself.

The operating point is the run's own start (ride.prepare): the car settled on a flat road,
every body moving at the forward speed, the speed servo at its set point, the tyres' road
inputs at their flat-road values. ``mujoco.mjd_transitionFD`` (central differences) gives
the discrete-time system of one step dt of the run's own integrator,

    dx[k+1] = A dx[k] + B du[k] + r,      y[k] = y0 + C dx[k] + D du[k],

dx the state deviation in MuJoCo's tangent space (2 nv), du the deviation of every control
but the speed servo's (the tyres' road inputs, whatever the tyre model makes of the road:
ride.run_controls maps the road to them) and, for rigid rings, the tilt beta of each road frame
(its B, D columns by central differences of one step of the same model: the normal force turns
with the frame, F_x = -F_n0 beta to first order); du is taken to first order in the road
(LinearModel.road_deviation), y all sensors (the run's velocity sensors, tyre
loads, wheel strokes, ...). r is what one step from the operating point does beyond the
steady motion at speed: the car stands at its exact static state (statics.py), but at speed the
chassis servo, which holds the speed along the body's own (statically pitched) x axis, pushes
by a few newtons (5e-3 m/s^2 on the built-in car), in the nonlinear run as here. y[k] is what
``mujoco.rollout`` records for step k, so
a linear run is post-processed exactly as a nonlinear one (ride.postprocess): accelerations
are the velocity sensors' differences over a step, rotated into chassis axes.

Modes: the eigenvalues z of A, s = ln z / dt; natural frequency |s| / 2 pi, damping ratio
-Re s / |s|; only the oscillatory ones (complex pairs) from ``MODE_MIN_HZ`` to
``MODE_MAX_HZ``. Each is named from where its kinetic energy (Re conj(v) M v per DOF, M
from mj_fullM) is: the chassis
free joint (heave, pitch or roll by the largest of its z, pitch and roll shares), the body
lumps (body flexible mode n) or a corner's suspension and wheel (wheel hop, fore-aft or
lateral by the wheel centres' main direction of motion; per corner, or per axle in or out of
phase).

Validity: the model is linear in the tyre forces as long as no tyre leaves the road (the
radial spring can push, not pull); each result reports the largest tyre-load drop relative
to the static load, and a drop of ``LIFT_DROP`` or more (a tyre that lifts) flags it. A rigid
ring's F_x = -F_n beta is bilinear: each result also reports |dF_n beta| / |F_n0 beta| and the
change of the tilt force's r.m.s. that term makes, and a change of ``BILINEAR_MAX`` or more flags
it (Validity, bilinear_terms; measured in docs/linear.md).
"""
from __future__ import annotations

import copy
import re
import sys
from dataclasses import dataclass, field, replace

import mujoco
import numpy as np

from ridesim import blas, tyres
from ridesim.bodies.base import elastic_velocity_sensors
from ridesim.ride import metrics, run as ride
from ridesim import roads
from ridesim.errors import UserError
from ridesim.model import builder, solver
from ridesim.powertrain import assembly as powertrain, layout as powertrain_layout
from ridesim.seats import layout as seat
from ridesim.vehicle.reader import Vehicle

FD_EPS = 1e-6
MODE_MAX_HZ = 100.0
MODE_MIN_HZ = 0.1  # below: the free motions (no stiffness in x, y, yaw or wheel spin), not modes
MAX_GROWTH = 0.05  # 1/s: a mode growing faster than this (e-fold in 20 s) is an instability, not FD noise
MAX_START_ACC = 1.0  # m/s^2 (or rad/s^2) of any DOF at the operating point: beyond it, not a steady state
LSIM_BLOCK = 16  # steps per block of the linear time response (see response)
LIFT_DROP = 1.0  # a tyre-load drop of the whole static load: the tyre lifts, the linear model no longer holds
ROAD_SCALE = 1e-4  # road scale of LinearModel.road_deviation's central difference
BILINEAR_MAX = 0.1  # a rigid ring's tilt-force error (Validity) from which the linear answer does not hold
CORNER_NAMES = tuple(c for c, _, _ in builder.CORNERS)
_CORNER_RE = re.compile(r"_(fl|fr|rl|rr)$")


class LinearError(UserError):
    """The car cannot be linearised: its start is not a steady state, or it is unstable at speed."""


@dataclass
class LinearModel:
    """Discrete-time linearisation of a prepared run's start (see module notes)."""

    prep: ride.PreparedRun
    A: np.ndarray
    B: np.ndarray  # columns: the inputs (controls but the speed servo's)
    C: np.ndarray
    D: np.ndarray
    u0: np.ndarray  # all controls at the operating point
    y0: np.ndarray  # all sensors at the operating point
    inputs: tuple[int, ...]  # actuator ids of B's first columns
    static_load_n: dict[str, float]  # the tyre_load sensors at the operating point (a ring's: F_n0)
    residual: np.ndarray  # one step's state change at the operating point beyond the steady motion
    tilts: tuple[int, ...] = ()  # mocap body ids whose tilt about Y (rad) is an input: B's last columns

    @property
    def model(self) -> mujoco.MjModel:
        return self.prep.model

    @property
    def dt(self) -> float:
        return float(self.prep.model.opt.timestep)

    @property
    def input_names(self) -> tuple[str, ...]:
        return (tuple(self.model.actuator(i).name for i in self.inputs)
                + tuple(f"tilt_{self.model.body(b).name}" for b in self.tilts))

    def road_deviation(self, ri=None) -> np.ndarray:
        """The inputs' deviation (nstep x ninputs) for a RoadInput ``ri`` (default: this run's own), to
        first order in the road: the run's own input map (ride.run_inputs: controls, then the road
        frames, starting where this run's do) at +-ROAD_SCALE x the road's height, rate and slope,
        central difference / (2 ROAD_SCALE). Exact for a map linear in the road (the radial tyre's);
        of a rigid ring's it keeps height + (k/c)(rate - V slope) and the tilt = slope, and drops the
        normal height's r0 (1 - cos beta), as the linearised ring drops its partner, the ring centre's
        distance along a tilted normal (r0 cos beta)."""
        ri = self.prep.road_input if ri is None else ri
        m = self.model
        rest = self.prep.control[0, 0, m.nu:m.nu + 3 * m.nmocap].reshape(-1, 3)

        def scaled(k: float) -> np.ndarray:
            part = {f: {c: k * x for c, x in getattr(ri, f).items()} for f in ("height", "rate", "slope")}
            return self.deviation(ride.run_inputs(m, replace(ri, **part), self.prep.spec.speed_mps, rest))
        return (scaled(ROAD_SCALE) - scaled(-ROAD_SCALE)) / (2 * ROAD_SCALE)

    def tilt_corners(self) -> list[tuple[int, str]]:
        """(column of B, corner) of each tilt input: the rigid rings' road frames."""
        return [(len(self.inputs) + j, _CORNER_RE.search(self.model.body(b).name).group(1))
                for j, b in enumerate(self.tilts)]

    def deviation(self, control: np.ndarray) -> np.ndarray:
        """The inputs' deviation du (nstep x ninputs) from a run's inputs (nstep x (nu + 7 nmocap), as
        rollout reads them): the controls less u0, then each road frame's tilt (level at the operating
        point)."""
        inputs = list(self.inputs)
        du = control[:, inputs] - self.u0[inputs]
        if not self.tilts:
            return du
        m = self.model
        q0 = m.nu + 3 * m.nmocap
        ks = [int(m.body_mocapid[b]) for b in self.tilts]
        quat = np.stack([control[:, q0 + 4 * k:q0 + 4 * k + 4] for k in ks], axis=1)
        return np.hstack([du, tyres.frame_tilt(quat)])

    def sensor_rows(self, name: str) -> slice:
        s = self.model.sensor(name)
        return slice(int(s.adr[0]), int(s.adr[0] + s.dim[0]))

    def chassis_rotation(self) -> np.ndarray:
        """Chassis axes in world at the operating point (3 x 3)."""
        return ride._rotations(self.y0[self.sensor_rows("chassis_quat")][None])[0]


def _inputs(model: mujoco.MjModel, b: np.ndarray) -> tuple[int, ...]:
    """The controls that move the car, but the speed servo's (force elements' actuators have none)."""
    speed = model.actuator("speed").id
    return tuple(i for i in range(model.nu) if i != speed and np.any(b[:, i] != 0.0))


def flat_controls(prep: ride.PreparedRun) -> np.ndarray:
    """The controls of this run on a flat road (ride.run_controls of a road of zero height)."""
    from ridesim.ride.road_input import RoadInput

    zero = {c: np.zeros(1) for c in CORNER_NAMES}
    ri = RoadInput(Flat(), np.zeros(1), zero, zero, zero)
    return ride.run_controls(prep.model, ri, prep.spec.speed_mps)[0]


def linearise(prep: ride.PreparedRun, eps: float = FD_EPS) -> LinearModel:
    """Linearise a prepared run at its start, with the tyres' inputs at their flat-road values (and
    the rigid rings' road frames level, at their start positions: their tilts as inputs). Through
    Newton's solve (model.solver.use_newton), as the statics are, on a copy of the run's model (which
    may step with PGS: it is left as it was); the copy keeps the run's one island (solver.choose:
    A within 1e-14 of islands on, B, C, D bitwise, on the built-in car)."""
    model = copy.copy(prep.model)
    solver.use_newton(model.opt)
    data = mujoco.MjData(model)
    mujoco.mj_setState(model, data, prep.initial_state, mujoco.mjtState.mjSTATE_FULLPHYSICS)
    u0 = flat_controls(prep)
    ride.set_inputs(model, data, prep.control[0, 0])
    data.ctrl[:] = u0
    data.mocap_quat[:] = tyres.tilted(0.0)
    mujoco.mj_forward(model, data)
    nx = 2 * model.nv + model.na
    a = np.zeros((nx, nx))
    b = np.zeros((nx, model.nu))
    c = np.zeros((model.nsensordata, nx))
    d = np.zeros((model.nsensordata, model.nu))
    mujoco.mjd_transitionFD(model, data, eps, True, a, b, c, d)
    inputs = _inputs(model, b)
    tilts = tuple(int(i) for i in np.flatnonzero(model.body_mocapid >= 0))
    b_t, d_t = _tilt_columns(model, data, tilts, eps)
    b, d = np.hstack([b[:, inputs], b_t]), np.hstack([d[:, inputs], d_t])
    if not (np.all(np.isfinite(a)) and np.all(np.isfinite(b))):
        raise LinearError("the linearisation is not finite: the settled car is not a valid operating point")
    y0 = data.sensordata.copy()
    r = _step_change(model, data)[:nx]  # one step beyond the steady motion at speed (module notes)
    r[:model.nv] -= data.qvel * model.opt.timestep
    worst = float(np.max(np.abs(r[model.nv:2 * model.nv]))) / model.opt.timestep
    if worst > MAX_START_ACC:
        raise LinearError(f"the car is not at rest in its own frame at {prep.spec.speed_kph:g} km/h (an acceleration "
                          f"of {worst:.3g} m/s^2 at the start, expected below {MAX_START_ACC:g}): not an operating point")
    loads = {}
    for cn in CORNER_NAMES:
        s = model.sensor(f"tyre_load_{cn}")
        loads[cn] = float(y0[s.adr[0]])
    return LinearModel(prep, a, b, c, d, u0, y0, inputs, loads, r, tilts)


def _step_change(model: mujoco.MjModel, data: mujoco.MjData, tilt: tuple[int, float] | None = None
                 ) -> np.ndarray:
    """One step's state change from ``data`` (tangent space: dq, dv, dact), its inputs as they are but
    mocap body ``tilt[0]``'s frame tilted by ``tilt[1]`` rad about Y; then the step's sensordata."""
    d = mujoco.MjData(model)
    mujoco.mj_copyData(d, model, data)
    if tilt is not None:
        d.mocap_quat[int(model.body_mocapid[tilt[0]])] = tyres.tilted(tilt[1])
    mujoco.mj_step(model, d)
    dq = np.zeros(model.nv)
    mujoco.mj_differentiatePos(model, dq, 1.0, data.qpos, d.qpos)
    return np.concatenate([dq, d.qvel - data.qvel, d.act - data.act, d.sensordata])


def _tilt_columns(model: mujoco.MjModel, data: mujoco.MjData, bodies: tuple[int, ...], eps: float
                  ) -> tuple[np.ndarray, np.ndarray]:
    """B and D columns of the tilts of mocap ``bodies`` about Y (central differences of one step of the
    compiled model, as mjd_transitionFD takes the controls'): a rigid ring's normal force turns with its
    frame, F_x = -F_n0 beta to first order."""
    nx = 2 * model.nv + model.na
    cols = [(_step_change(model, data, (b, eps)) - _step_change(model, data, (b, -eps))) / (2 * eps)
            for b in bodies]
    cols = np.array(cols).reshape(len(bodies), nx + model.nsensordata).T
    return cols[:nx], cols[nx:]


def prepare(vehicle: Vehicle, spec: ride.RunSpec, reference: Vehicle | None = None) -> LinearModel:
    """ride.prepare (settle, road input) and linearise its start."""
    return linearise(ride.prepare(vehicle, spec, reference))


class Flat(roads.Road):
    """A road of zero height everywhere."""

    def _track_height(self, x, track):
        return np.zeros_like(x)

    def describe(self):
        return "flat road"


@dataclass(frozen=True)
class Harmonic(roads.Road):
    """h = amplitude cos(2 pi x / wavelength) (m) on the tracks named in ``tracks``, 0 on the other."""

    amplitude: float
    wavelength: float
    tracks: tuple[str, ...] = roads.TRACKS

    def _track_height(self, x, track):
        if track not in self.tracks:
            return np.zeros_like(x)
        return self.amplitude * np.cos(2 * np.pi * x / self.wavelength)

    def describe(self):
        return f"harmonic road {self.amplitude * 1e3:g} mm, wavelength {self.wavelength:g} m"


# --- time domain -----------------------------------------------------------------------------
def response(lm: LinearModel, du: np.ndarray, rows: np.ndarray | None = None) -> np.ndarray:
    """Sensordata (nstep x nsensordata) of the linear model driven by the inputs' deviation du (nstep x
    ninputs: LinearModel.road_deviation or .deviation); with ``rows`` (sensordata indices) only those
    columns, in that order.

    The recursion x[k+1] = A x[k] + B du[k] + r from x[0] = 0, evaluated ``LSIM_BLOCK`` steps at a
    time (block-lifted): with x_n = x[nL], each step m < L of block n is

        C x[nL+m] = C A^m x_n + sum_{j<m} C A^(m-1-j) (B du[nL+j] + r),
        x_(n+1)   = A^L x_n + sum_{j<L} A^(L-1-j) (B du[nL+j] + r),

    so the Python loop runs over the nstep / L blocks and the rest is matrix products
    (the same numbers as the step-by-step recursion, to rounding)."""
    n, ni = du.shape
    rows = np.arange(lm.C.shape[0]) if rows is None else np.asarray(rows)
    a, b, c, r = lm.A, lm.B, lm.C[rows], lm.residual
    nx, ny, L = a.shape[0], c.shape[0], LSIM_BLOCK
    nb = -(-n // L)
    dub = np.zeros((nb * L, ni))
    dub[:n] = du
    dub = dub.reshape(nb, L, ni)
    obs = np.empty((L, ny, nx))  # C A^m
    obs[0] = c
    for m in range(1, L):
        obs[m] = obs[m - 1] @ a
    markov = obs @ b  # C A^m B, (L, ny, ni)
    free_r = np.concatenate([np.zeros((1, ny)), np.cumsum(obs[:-1] @ r, axis=0)])  # sum_{i<m} C A^i r
    gam = np.empty((L, nx, ni))  # A^(L-1-j) B
    ar = np.zeros(nx)  # sum_{i<L} A^i r
    g, v = b, r
    for j in range(L - 1, -1, -1):
        gam[j], g = g, a @ g
        ar, v = ar + v, a @ v
    drive = dub.reshape(nb, L * ni) @ gam.transpose(0, 2, 1).reshape(L * ni, nx) + ar  # x_(n+1) - A^L x_n
    al = np.linalg.matrix_power(a, L)
    xb = np.zeros((nb, nx))
    for k in range(nb - 1):
        xb[k + 1] = al @ xb[k] + drive[k]
    y = (xb @ obs.transpose(2, 0, 1).reshape(nx, L * ny)).reshape(nb, L, ny) + free_r
    hot = np.flatnonzero(np.any(dub != 0.0, axis=(1, 2)))  # blocks with a road input (a cleat: a few)
    if hot.size:
        toeplitz = np.zeros((L, ni, L, ny))  # [j, :, m, :] = (C A^(m-1-j) B)^T for j < m
        for j in range(L):
            for m in range(j + 1, L):
                toeplitz[j, :, m, :] = markov[m - 1 - j].T
        y[hot] += (dub[hot].reshape(hot.size, L * ni) @ toeplitz.reshape(L * ni, L * ny)).reshape(hot.size, L, ny)
    return lm.y0[rows] + y.reshape(nb * L, ny)[:n] + du @ lm.D[rows].T


@dataclass(frozen=True)
class Validity:
    """Where the linear answer stops holding: the largest tyre-load drop relative to the static load
    (a tyre that lifts), and for rigid rings the bilinear term dF_n beta the linear model leaves out
    of F_x = -F_n beta: ``bilinear``, |dF_n beta| / |F_n0 beta| (largest over largest in a run, r.m.s.
    over r.m.s. for a PSD), and ``tilt_force_error``, by how much that term changes the r.m.s. of the
    tilt force F_n beta (the measure of holding; see bilinear_terms), per corner."""

    drop: dict[str, float]
    threshold: float = LIFT_DROP
    bilinear: dict[str, float] = field(default_factory=dict)
    tilt_force_error: dict[str, float] = field(default_factory=dict)
    bilinear_threshold: float = BILINEAR_MAX

    @property
    def largest(self) -> float:
        return max(self.drop.values())

    @property
    def corner(self) -> str:
        return max(self.drop, key=self.drop.get)

    @property
    def largest_tilt_force_error(self) -> float:
        return max(self.tilt_force_error.values(), default=0.0)

    @property
    def lifts(self) -> bool:
        return self.largest >= self.threshold

    @property
    def bilinear_holds(self) -> bool:
        return self.largest_tilt_force_error < self.bilinear_threshold

    @property
    def holds(self) -> bool:
        return not self.lifts and self.bilinear_holds

    def reasons(self, how: str = "peak") -> list[str]:
        out = []
        if self.lifts:
            out.append(f"tyre {self.corner}: the {how} tyre-load drop is {100 * self.largest:.0f} % of the static load "
                       f"(>= {100 * self.threshold:.0f} %: the tyre lifts)")
        if not self.bilinear_holds:
            c = max(self.tilt_force_error, key=self.tilt_force_error.get)
            out.append(f"rigid ring {c}: the load change times the road slope it leaves out (|dF_n beta| up to "
                       f"{100 * self.bilinear[c]:.0f} % of |F_n0 beta|) changes the r.m.s. tilt force F_n beta by "
                       f"{100 * self.tilt_force_error[c]:.0f} % (>= {100 * self.bilinear_threshold:.0f} %: x ride off "
                       "by about half as much, measured)")
        return out

    def message(self, how: str = "peak") -> str:
        return "; ".join(self.reasons(how)) + ("; the linear result does not hold, run the time-domain model "
                                               "(--method nonlinear)")

    def as_json(self, how: str = "peak") -> dict:
        out = {"max_tyre_load_drop": self.largest, "corner": self.corner, "threshold": self.threshold,
               "tyre_load_drop": dict(self.drop), "holds": self.holds, "measure": how}
        if self.bilinear:
            out.update(max_bilinear_ratio=max(self.bilinear.values()), bilinear_ratio=dict(self.bilinear),
                       max_tilt_force_error=self.largest_tilt_force_error,
                       tilt_force_error=dict(self.tilt_force_error), bilinear_threshold=self.bilinear_threshold)
        if not self.holds:
            out["warning"] = self.message(how)
        return out


def bilinear_terms(lm: LinearModel, sd: np.ndarray, du: np.ndarray) -> tuple[dict[str, float], dict[str, float]]:
    """Per rigid-ring corner of a linear run (sensordata sd, inputs du): the largest |dF_n beta| over the
    largest |F_n0 beta|, and the change of the tilt force's r.m.s. the term leaves out,
    |sqrt(1 + 2 c + r^2) - 1| with c = mean(dF_n beta^2) / (F_n0 mean(beta^2)) (the part in step with
    the kept term: a bump loads the tyre while it climbs) and r = rms(dF_n beta) / rms(F_n0 beta)."""
    peak, err = {}, {}
    for j, c in lm.tilt_corners():
        r = lm.sensor_rows(f"tyre_load_{c}").start
        beta, dfn, f0 = du[:, j], sd[:, r] - lm.y0[r], lm.static_load_n[c]
        b2 = float(np.mean(beta**2))
        if b2 == 0.0:
            peak[c] = err[c] = 0.0
            continue
        peak[c] = float(np.max(np.abs(dfn * beta)) / (abs(f0) * np.max(np.abs(beta))))
        grow = 1 + 2 * np.mean(dfn * beta**2) / (f0 * b2) + np.mean((dfn * beta) ** 2) / (f0**2 * b2)
        err[c] = float(abs(np.sqrt(max(grow, 0.0)) - 1))
    return peak, err


def time_validity(lm: LinearModel, sd: np.ndarray, du: np.ndarray) -> Validity:
    """Validity of a linear run (sensordata sd, inputs du): its tyre-load drops and bilinear terms."""
    drop = {c: float((lm.static_load_n[c] - np.min(ride._sensor(lm.model, sd, f"tyre_load_{c}")[:, 0]))
                     / lm.static_load_n[c]) for c in CORNER_NAMES}
    peak, err = bilinear_terms(lm, sd, du)
    return Validity(drop, bilinear=peak, tilt_force_error=err)


def warn(v: Validity, how: str = "peak") -> None:
    if not v.holds:
        print(f"ridesim: warning: {v.message(how)}", file=sys.stderr)


def simulate(vehicle: Vehicle, spec: ride.RunSpec = ride.RunSpec(),
             reference: Vehicle | None = None) -> tuple[ride.RunResult, Validity]:
    """The run of ride.simulate on the linear model (discrete lsim of the same system)."""
    prep = ride.prepare(vehicle, spec, reference)
    lm = linearise(prep)
    du = lm.road_deviation()
    sd = response(lm, du)
    result = ride.postprocess(prep, sd, vehicle)
    return result, time_validity(lm, sd, du)


# --- modes -------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Mode:
    hz: float  # undamped natural frequency |s| / 2 pi
    damping_ratio: float
    name: str
    energy: dict[str, float]  # share of kinetic energy: heave, pitch, roll, body_flex, corners, other

    def as_json(self) -> dict:
        return {"hz": self.hz, "damping_ratio": self.damping_ratio, "name": self.name,
                "energy": {k: round(v, 4) for k, v in self.energy.items()}}


def _dof_groups(model: mujoco.MjModel) -> dict[str, np.ndarray]:
    """DOF indices: chassis free joint parts, body lumps, each corner's suspension and wheel."""
    groups: dict[str, list[int]] = {"body_flex": [], **{c: [] for c in CORNER_NAMES}, "other": [],
                                    **{f"seat_{p}": [] for p in seat.POSITIONS}}
    chassis = model.body("chassis").id
    for i in range(model.nv):
        b = int(model.dof_bodyid[i])
        name = model.body(b).name
        m = _CORNER_RE.search(name)
        if b == chassis:
            continue
        if seat.position_of(name):  # a seat and its occupant (ridesim.seats)
            groups[f"seat_{seat.position_of(name)}"].append(i)
        elif powertrain.owns(name):  # its joints, its mounts' inner states
            groups.setdefault(f"pt_{model.joint(model.dof_jntid[i]).name}" if name == powertrain.BODY else "pt_mounts",
                              []).append(i)
        elif name.startswith("lump_"):
            groups["body_flex"].append(i)
        elif m:
            groups[m.group(1)].append(i)
        else:
            groups["other"].append(i)
    free = int(model.jnt_dofadr[model.joint("chassis_free").id])
    out = {k: np.array(v, dtype=int) for k, v in groups.items()}
    out.update(heave=np.array([free + 2]), roll=np.array([free + 3]), pitch=np.array([free + 4]),
               chassis_other=np.array([free, free + 1, free + 5]))
    return out


def _wheel_velocity(model, data, vec_v: np.ndarray, c: str) -> np.ndarray:
    """Complex velocity (world x, y, z) of a wheel centre in a mode shape."""
    jac = np.zeros((3, model.nv))
    mujoco.mj_jacSite(model, data, jac, None, model.site(f"wheel_centre_{c}").id)
    return jac @ vec_v


def modes(lm: LinearModel, max_hz: float = MODE_MAX_HZ) -> list[Mode]:
    """Oscillatory modes of the linear model below ``max_hz``, lowest first, named (module notes)."""
    model = lm.model
    data = mujoco.MjData(model)
    mujoco.mj_setState(model, data, lm.prep.initial_state, mujoco.mjtState.mjSTATE_FULLPHYSICS)
    mujoco.mj_forward(model, data)
    m = np.zeros((model.nv, model.nv))
    mujoco.mj_fullM(model, data, m)
    lam, vec = np.linalg.eig(lm.A)
    s = np.log(lam.astype(complex)) / lm.dt
    if np.max(s.real) > MAX_GROWTH:
        i = int(np.argmax(s.real))
        raise LinearError(f"the linearised car is unstable at {lm.prep.spec.speed_kph:g} km/h: a mode at "
                          f"{abs(s[i]) / (2 * np.pi):.3g} Hz grows (time constant {1 / s[i].real:.3g} s)")
    groups = _dof_groups(model)
    nv = model.nv
    found = []
    for i in np.argsort(np.abs(s)):
        wn = abs(s[i])
        if s[i].imag <= 1e-6 * max(wn, 1.0) or not MODE_MIN_HZ <= wn / (2 * np.pi) <= max_hz:
            continue
        v = vec[nv:2 * nv, i]
        e = np.real(np.conj(v) * (m @ v))
        total = float(np.sum(np.abs(e)))
        if total <= 0:
            continue
        share = {k: float(np.sum(e[idx]) / total) if idx.size else 0.0 for k, idx in groups.items()}
        found.append((wn, float(-s[i].real / wn), share, v))
    out, n_flex = [], 0
    for wn, zeta, share, v in found:
        name, n_flex = _name(model, data, share, v, n_flex)
        out.append(Mode(wn / (2 * np.pi), zeta, name, share))
    return out


def _name(model, data, share: dict, v: np.ndarray, n_flex: int) -> tuple[str, int]:
    rigid = {k: share[k] for k in ("heave", "pitch", "roll")}
    corners = {c: share[c] for c in CORNER_NAMES}
    seats = {p: share[f"seat_{p}"] for p in seat.POSITIONS}
    groups = {"rigid": sum(rigid.values()), "body_flex": share["body_flex"], "corners": sum(corners.values()),
              "seats": sum(seats.values()), "powertrain": sum(v for k, v in share.items() if k.startswith("pt_"))}
    where = max(groups, key=groups.get)
    if where == "powertrain":  # by the direction of most of the powertrain's energy
        dofs = {d: share.get(f"pt_{j}", 0.0) for d, j in zip(powertrain_layout.DOF_NAMES, powertrain.JOINTS)}
        return f"powertrain {max(dofs, key=dofs.get)}", n_flex
    if where == "seats":  # named by the seats that hold a third of their energy or more
        return "seat " + "+".join(p for p in seat.POSITIONS if seats[p] >= groups["seats"] / 3), n_flex
    if where == "rigid":
        return max(rigid, key=rigid.get), n_flex
    if where == "body_flex":
        return f"body flexible mode {n_flex + 1}", n_flex + 1
    top = sorted(corners, key=corners.get, reverse=True)
    vel = {c: _wheel_velocity(model, data, v, c) for c in top[:2]}
    axis = int(np.argmax(sum(np.abs(x) ** 2 for x in vel.values())))
    kind = ("wheel fore-aft", "wheel lateral", "wheel hop")[axis]  # by the wheel centres' main motion
    if corners[top[0]] >= 0.7 * groups["corners"]:
        return f"{kind} {top[0]}", n_flex
    a, b = top[0], top[1]
    if a[0] == b[0]:  # the two wheels of one axle
        phase = "in phase" if (vel[a][axis] * np.conj(vel[b][axis])).real > 0 else "anti-phase"
        return f"{kind} {'front' if a[0] == 'f' else 'rear'} ({phase})", n_flex
    return f"{kind} {'+'.join(sorted(top[:2]))}", n_flex


# --- ride design matrix (Eq. 11) on the linear model ---------------------------------------------
def matrix_outputs(lm: LinearModel) -> dict[str, float]:
    """One run of the ride design matrix on the linear model: the mean RMSI per position, the
    largest tyre-load drop and tilt-force error (Validity), from only the sensors they need (the
    velocities at the positions, the chassis attitude, the tyre loads), with ride.postprocess's own
    accelerations and metrics."""
    prep, model = lm.prep, lm.model
    names = [f"vel_{p}" for p in ride.POSITIONS] + ["chassis_quat"] + [f"tyre_load_{c}" for c in CORNER_NAMES]
    names += [n for p in ride.POSITIONS for n in elastic_velocity_sensors(model, p)]
    rows = np.concatenate([np.arange(lm.sensor_rows(n).start, lm.sensor_rows(n).stop) for n in names])
    sd = np.zeros((prep.nstep, model.nsensordata))
    du = lm.road_deviation()
    sd[:, rows] = response(lm, du, rows)
    if not np.all(np.isfinite(sd)):
        raise LinearError("the linear response is not finite (an unstable linearisation)")
    dt = prep.spec.timestep_s
    t = (np.arange(prep.nstep) + 1) * dt
    rot = ride._rotations(ride._sensor(model, sd, "chassis_quat"))
    out = {}
    for p in ride.POSITIONS:
        v0 = ride.initial_velocity(model, lm.y0, f"vel_{p}")
        acc = ride._acceleration(model, sd, f"vel_{p}", v0, dt, rot)
        out[f"rmsi_mean.{p}"] = metrics.rmsi_mean(t, acc[:, 2], window=(prep.spec.settle_s, float(t[-1])))
    val = time_validity(lm, sd, du)
    out["max_tyre_load_drop"] = val.largest
    out["max_tilt_force_error"] = val.largest_tilt_force_error
    return out


def run_task(task) -> dict:
    """sweep.run_task's row for one task, from the linear model (mean RMSI per position, tyre-load drop)."""
    import time

    from ridesim.studies import sweep

    t0 = time.perf_counter()
    try:
        v, ref = sweep._vehicles(task)
        return sweep._ok(task, matrix_outputs(prepare(v, ride.RunSpec(**task.run), ref)), t0)
    except Exception as err:
        return sweep._failed(task, err, t0)


def ride_matrices(vehicle: Vehicle, axles=("front", "rear"), step_mm: float | None = None, spec=None,
                  dps: dict | None = None, workers: int | None = None, progress: bool = True) -> dict:
    """design_ride.ride_matrices on the linear model: the same perturbed cars (each at its exact
    static state, Newton started from the design's) linearised and lsim'd instead of time-stepped."""
    import os

    from ridesim.studies import ride_matrix as rmx
    from ridesim.studies import sweep

    step_mm = rmx.DEFAULT_STEP_MM if step_mm is None else step_mm
    design = ride.RunSpec(**{**rmx.run_dict(spec), "duration_s": 0.5, "settle_s": 0.0})
    ride.prepare(vehicle, design)
    for ax in design.vehicle(vehicle).axles.values():  # a tyre model whose linear matrix is off (measured)
        if ax.tyre.kind.linear_matrix_refusal:
            raise LinearError(ax.tyre.kind.linear_matrix_refusal)
    plans = {a: rmx.ride_design_tasks(vehicle, a, step_mm, spec, dps=(dps or {}).get(a)) for a in axles}
    tasks = list({t.key: t for p in plans.values() for t in p.tasks}.values())
    workers = max(1, min(workers or os.cpu_count() or 1, len(tasks)))
    bar = sweep.Progress(len(tasks), f"linear ride matrix {'+'.join(axles)}", progress)
    results = []
    with blas.single_thread():
        ride.equilibrium(ride.RunSpec(**rmx.run_dict(spec)).vehicle(vehicle))  # the reference's, before any fork
        if workers == 1:
            for t in tasks:
                results.append(run_task(t))
                bar.update(results[-1]["status"] == "ok")
        else:
            import concurrent.futures as cf

            with cf.ProcessPoolExecutor(max_workers=workers, mp_context=sweep._mp_context(),
                                        initializer=blas.one_thread) as pool:
                for res in pool.map(run_task, tasks, chunksize=max(1, len(tasks) // (4 * workers))):
                    results.append(res)
                    bar.update(res["status"] == "ok")
    bar.close()
    out = {}
    for a, p in plans.items():
        dm = p.assemble(results)
        drop = max(r["outputs"]["max_tyre_load_drop"] for r in results if r["status"] == "ok")
        out[a] = replace(dm, method="linear", meta={**dm.meta, "method": "linear", "max_tyre_load_drop": drop})
    return out


def matrix_validity(dm) -> dict:
    """Validity of a linear ride matrix: the largest tyre-load drop of any of its runs."""
    drop = float(dm.meta.get("max_tyre_load_drop", 0.0))
    out = {"max_tyre_load_drop": drop, "threshold": LIFT_DROP, "holds": drop < LIFT_DROP, "measure": "peak"}
    if not out["holds"]:
        out["warning"] = (f"a run of the linear ride matrix drops a tyre load by {100 * drop:.0f} % of its static "
                          "load (the tyre lifts): the linear matrix does not hold; use --method nonlinear")
    return out


def warn_matrix(dm) -> None:
    val = matrix_validity(dm)
    if not val["holds"]:
        print(f"ridesim: warning: {val['warning']}", file=sys.stderr)
