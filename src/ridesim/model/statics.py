"""Static equilibrium: spring preloads that put every wheel at zero stroke on a flat road.

First estimate from rigid statics (axle loads from the CG) and the kinematic motion
ratio; then the compiled model's exact static state: Newton's method on MuJoCo's own
accelerations at rest (qacc = 0 at qvel = 0, the road flat) with the preloads that
ridesim sets as unknowns beside the pose and a zero stroke at each of those wheels as the
extra equations (Jacobian by forward differences of mj_forward). It starts from the design
position, or from a nearby design's equilibrium (a DP study), and, if Newton does not
converge from there, from where a damped settle on the flat road comes to rest. The
result is static to ``STATIC_ACC_TOL`` (no settling residue rings the body in a run) and a
smooth function of the design. It becomes the keyframe ``settled``, the start of every run.
"""
from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from ridesim import blas
from ridesim.kinematics.linkage import AssemblyError
from ridesim.model import builder, bushing_step, elements
from ridesim.model.loads import StaticsError, corner_loads, unsprung_kg
from ridesim.design.performance import study_travel
from ridesim.vehicle.reader import Vehicle, si, si_rate, to_mm

STROKE_TOL_MM = 1e-6  # every auto-preloaded wheel this close to zero stroke
STATIC_ACC_TOL = 1e-6  # m/s^2 (rad/s^2): the largest |qacc| of a static state (rounding leaves ~1e-9)
MAX_ITERATIONS = 12  # Newton iterations from one start (the built-in car: 4 from the design position)
LINE_SEARCH_HALVINGS = 8
FD_EPS = 1e-6  # Jacobian step: m or rad in MuJoCo's tangent space, m of spring reference length
RCOND = 1e-9  # singular values below this (relative): the motions nothing resists (the wheel spin angles;
# ~1e-14 from rounding, the softest real one ~5e-5), not moved; the car's position and heading are held (_Statics.held)
SETTLE_S = 1.5  # the damped settle that gives Newton another start, up to SETTLE_ROUNDS times
SETTLE_ROUNDS = 4
SETTLE_DAMPING_FACTOR = 6.0  # extra damping while settling (restored afterwards)


def design_motion_ratio(axle) -> float:
    """Spring motion ratio -dL/ds of an axle at zero stroke (from the kinematics)."""
    return float(axle.corner().curves(np.zeros(1))["motion_ratio"][0])


def first_estimate(vehicle: Vehicle) -> builder.Preloads:
    """Preloads from rigid statics and the motion ratio at design (virtual work)."""
    loads = corner_loads(vehicle)
    out = builder.Preloads()
    for c, axle_name, _ in builder.CORNERS:
        axle = vehicle.axle(axle_name)
        corner = axle.corner()
        try:
            mr = design_motion_ratio(axle)
            corner.solve(study_travel(axle))
        except AssemblyError as e:
            raise StaticsError(f"{vehicle.origin}: axles.{axle_name}.hardpoints: {e}") from None
        if mr <= 0.05:
            raise StaticsError(f"{vehicle.origin}: axles.{axle_name}: the spring barely moves with the wheel (motion ratio {mr:.3f}); "
                               "expected a spring that is compressed in bump")
        f = (loads[c] - builder.GRAVITY * unsprung_kg(vehicle, axle_name)) / mr
        if f <= 0:
            raise StaticsError(f"{vehicle.origin}: axles.{axle_name}.masses: the unsprung mass outweighs the corner load")
        given = axle.spring.preload_n
        if given is not None:
            wheel_rate = axle.spring.rate_n_per_mm * mr**2
            stroke = (f - given) / (axle.spring.rate_n_per_mm * mr)  # spring deficit / k = MR x stroke
            lo, hi = axle.targets.travel_mm[0], axle.targets.travel_mm[-1]
            if not lo <= stroke <= hi:
                raise StaticsError(
                    f"{vehicle.origin}: axles.{axle_name}.spring.preload_n: found {given:g} N, the static load needs about {f:.0f} N; "
                    f"the wheel would sit at {stroke:+.0f} mm (wheel rate {wheel_rate:.1f} N/mm), outside the "
                    f"travel {lo:g}..{hi:g} mm; expected a preload that carries the load within the travel")
            f = given
        else:  # ridesim sets the preload: a coil cannot be compressed by more than its own length
            points = axle.template.spring_points
            installed = float(np.linalg.norm(np.subtract(*(axle.hardpoints[p] for p in points))))
            squeeze = f / axle.spring.rate_n_per_mm
            if squeeze >= installed:
                raise StaticsError(
                    f"{vehicle.origin}: axles.{axle_name}.spring.rate_n_per_mm: found {axle.spring.rate_n_per_mm:g} N/mm; "
                    f"the static load needs a preload of about {f:.0f} N, a spring compressed by {squeeze:.0f} mm, "
                    f"more than its installed length of {installed:.0f} mm; expected a spring stiff enough to carry "
                    "the car")
        out.spring_n[c] = f
    return out


def _spring_slot(model: mujoco.MjModel, corner: str, axle):
    """(kind, index) of the spring element whose reference holds the preload."""
    obj, name = builder.spring_element(axle, corner)
    i = mujoco.mj_name2id(model, obj, name)
    if obj == mujoco.mjtObj.mjOBJ_JOINT:
        return "joint", model.jnt_qposadr[i]
    return "tendon", i


def strokes_mm(model: mujoco.MjModel, data: mujoco.MjData, vehicle: Vehicle) -> dict[str, float]:
    """Wheel strokes (mm, + bump) relative to the chassis from the wheel-position sensors."""
    out = {}
    for c, axle_name, sign in builder.CORNERS:
        design = builder.mirror(vehicle.axle(axle_name).hardpoints["wheel_centre"], sign)
        adr = model.sensor_adr[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SENSOR, f"wheel_pos_{c}")]
        out[c] = float(to_mm(data.sensordata[adr + 2] - si(design)[2]))
    return out


def settle(model: mujoco.MjModel, data: mujoco.MjData, seconds: float = SETTLE_S) -> None:
    """Let the car come to rest on the road with extra damping; velocities zeroed at the end."""
    dof, ten = model.dof_damping.copy(), model.tendon_damping.copy()
    model.dof_damping[:] *= SETTLE_DAMPING_FACTOR
    # not the elastic links' (their tendon damping is explicit in the Euler step, and on a
    # light carrier six times it is unstable)
    model.tendon_damping[:] *= np.where(elements.elastic_links(model), 1.0, SETTLE_DAMPING_FACTOR)
    try:
        for _ in range(int(round(seconds / model.opt.timestep))):
            mujoco.mj_step(model, data)
    finally:
        model.dof_damping[:], model.tendon_damping[:] = dof, ten
    data.qvel[:] = 0.0
    data.qacc_warmstart[:] = 0.0
    mujoco.mj_forward(model, data)


class _Statics:
    """The static residual of a compiled car at rest on a flat road (controls 0) as a function of
    its pose and of the auto-set spring preloads, and Newton's method on it.

    Residual: the generalised forces M qacc (N, N m; zero at rest iff qacc is) and, per corner
    whose preload ridesim sets, k x the wheel stroke (N). Unknowns: the pose in MuJoCo's tangent
    space (m, rad) and each such preload as F / k (m). The spring reference is written from F by
    builder.spring_reference, so a model built with the result's preloads is this one bitwise.
    """

    def __init__(self, vehicle: Vehicle, model: mujoco.MjModel, preloads: builder.Preloads):
        self.v, self.model = vehicle, model
        self.data = mujoco.MjData(model)
        self.corners = [c for c, a, _ in builder.CORNERS if vehicle.axle(a).spring.preload_n is None]
        self.slots = {c: _spring_slot(model, c, vehicle.axle(a)) for c, a, _ in builder.CORNERS}
        self.rate = np.array([si_rate(vehicle.axle(a).spring.rate_n_per_mm) for c, a, _ in builder.CORNERS
                              if c in self.corners])
        self.preloads = dict(preloads.spring_n)
        self.refs = {c: builder.spring_reference(vehicle.axle(a), sign) for c, a, sign in builder.CORNERS}
        self.stroke_adr = {c: int(model.sensor_adr[model.sensor(f"wheel_pos_{c}").id]) + 2 for c in self.corners}
        self.design_z = {c: float(si(builder.mirror(vehicle.axle(a).hardpoints["wheel_centre"], sign))[2])
                         for c, a, sign in builder.CORNERS}

    def set_preloads(self, f: np.ndarray) -> None:
        for c, fc in zip(self.corners, f):
            self.preloads[c] = float(fc)
        for c, _, _ in builder.CORNERS:
            kind, i = self.slots[c]
            ref0, per_n = self.refs[c]
            ref = ref0 + per_n * self.preloads[c]
            if kind == "joint":
                self.model.qpos_spring[i] = ref
            else:
                self.model.tendon_lengthspring[i] = ref

    def residual(self, qpos: np.ndarray, f: np.ndarray) -> np.ndarray:
        model, d = self.model, self.data
        self.set_preloads(f)
        d.qpos[:] = qpos
        d.qvel[:] = 0.0
        d.ctrl[:] = 0.0
        mujoco.mj_forward(model, d)
        force = np.zeros(model.nv)
        mujoco.mj_mulM(model, d, force, d.qacc)
        stroke = [d.sensordata[self.stroke_adr[c]] - self.design_z[c] for c in self.corners]
        return np.concatenate([force, self.rate * np.array(stroke)])

    def jacobian(self, qpos: np.ndarray, f: np.ndarray, r: np.ndarray) -> np.ndarray:
        """Forward differences (FD_EPS in each tangent direction and in each F / k)."""
        nv = self.model.nv
        jac = np.empty((r.size, nv + len(f)))
        for j in range(nv):
            q = qpos.copy()
            dq = np.zeros(nv)
            dq[j] = FD_EPS
            mujoco.mj_integratePos(self.model, q, dq, 1.0)
            jac[:, j] = (self.residual(q, f) - r) / FD_EPS
        for j in range(len(f)):
            fj = f.copy()
            fj[j] += FD_EPS * self.rate[j]
            jac[:, nv + j] = (self.residual(qpos, fj) - r) / FD_EPS
        return jac

    def converged(self) -> bool:
        """At rest with the set preloads' wheels at zero stroke: every |qacc| below STATIC_ACC_TOL,
        where a DOF lighter than 1 kg (kg m^2) is held to the force that leaves a 1 kg DOF (a mount's
        inertia-free internal state: its qacc is its force over next to no inertia)."""
        d = self.data
        strokes = [abs(d.sensordata[self.stroke_adr[c]] - self.design_z[c]) for c in self.corners]
        return bool(np.max(rest_accelerations(self.model, d)) < STATIC_ACC_TOL
                    and max(strokes, default=0.0) < si(STROKE_TOL_MM))

    def newton(self, qpos: np.ndarray) -> tuple[np.ndarray, bool]:
        """Newton's method from ``qpos`` (and the current preloads), a backtracking line search on
        |residual|; the minimum-norm least-squares step leaves the motions that nothing resists (the
        car's position and heading on the flat road, the wheels' spin angles) where they are, to
        the rounding their finite-difference columns hold. Returns
        (qpos, converged)."""
        nv = self.model.nv
        q = qpos.copy()
        f = np.array([self.preloads[c] for c in self.corners])
        r = self.residual(q, f)
        for _ in range(MAX_ITERATIONS):
            if not np.all(np.isfinite(r)):
                return q, False
            if self.converged():
                return q, True
            jac = self.jacobian(q, f, r)
            step = np.linalg.lstsq(jac, -r, rcond=RCOND)[0]
            size, n0 = 1.0, np.linalg.norm(r)
            for _ in range(LINE_SEARCH_HALVINGS):
                qt = q.copy()
                mujoco.mj_integratePos(self.model, qt, size * step[:nv], 1.0)
                ft = f + size * step[nv:] * self.rate
                rt = self.residual(qt, ft)
                if np.linalg.norm(rt) < n0:
                    break
                size *= 0.5
            else:
                self.residual(q, f)
                return q, self.converged()
            q, f, r = qt, ft, rt
        return q, self.converged()


def equilibrate(vehicle: Vehicle, model: mujoco.MjModel, preloads: builder.Preloads,
                start_qpos: np.ndarray | None = None):
    """Solve the compiled model's static state in place (its spring references too); return
    (data, strokes, preloads).

    Newton's method (``_Statics``) from ``start_qpos`` (default: the design position); if it does
    not converge from there, from the states a damped settle on the flat road passes through
    (every ``SETTLE_S``, up to ``SETTLE_ROUNDS`` times).
    """
    st = _Statics(vehicle, model, preloads)
    q, ok = st.newton(model.qpos0 if start_qpos is None else start_qpos)
    if not ok:  # far from rest at the start: force-element kinks on the way, a soft bushing's long creep
        st.set_preloads([preloads.spring_n[c] for c in st.corners])
        d = mujoco.MjData(model)
        if start_qpos is not None:
            d.qpos[:] = start_qpos
        mujoco.mj_forward(model, d)
        for _ in range(SETTLE_ROUNDS):
            settle(model, d)
            if not np.all(np.isfinite(d.qpos)) or d.warning[mujoco.mjtWarning.mjWARN_BADQACC].number:
                break
            q, ok = st.newton(d.qpos.copy())
            if ok:
                break
            st.set_preloads([preloads.spring_n[c] for c in st.corners])
    d = st.data
    if not np.all(np.isfinite(d.qpos)) or not np.all(np.isfinite(d.qacc)):
        raise StaticsError(f"{vehicle.origin}: axles.*.spring, axles.*.tyre, masses: the car does not settle on "
                           "a flat road (the simulation diverged); expected springs, tyres and masses that "
                           "carry the car")
    s = strokes_mm(model, d, vehicle)
    if not ok:
        bad = sorted({a for c, a, _ in builder.CORNERS if c in st.corners and not abs(s[c]) < STROKE_TOL_MM})
        if bad:
            keys = ", ".join(f"axles.{a}.spring" for a in bad)
            raise StaticsError(f"{vehicle.origin}: {keys}: spring preloads did not converge to zero stroke (strokes "
                               f"{ {c: round(float(v), 4) for c, v in s.items()} } mm); expected a spring rate and "
                               "geometry that hold the car near the design position")
        check_static(vehicle, model, d)  # the wheels are at zero stroke but the car is not at rest: raises
    return d, s, builder.Preloads(dict(st.preloads))


def rest_accelerations(model: mujoco.MjModel, data: mujoco.MjData) -> np.ndarray:
    """|qacc| per DOF as a static state is judged: a DOF lighter than 1 kg (kg m^2) by the force
    that leaves it, as on a 1 kg DOF (a mount's inertia-free internal state: its qacc is its force
    over next to no inertia)."""
    full = np.zeros((model.nv, model.nv))
    mujoco.mj_fullM(model, data, full)
    return np.abs(data.qacc) * np.minimum(np.diag(full), 1.0)


def check_static(vehicle: Vehicle, model: mujoco.MjModel, data: mujoco.MjData) -> None:
    """Refuse a state (after mj_forward at rest) that is not static: some |qacc| >= STATIC_ACC_TOL,
    weighted as the statics weigh it (``rest_accelerations``)."""
    acc = rest_accelerations(model, data)
    i = int(np.argmax(acc))
    if acc[i] < STATIC_ACC_TOL:
        return
    joint = model.joint(int(model.dof_jntid[i])).name
    raise StaticsError(f"{vehicle.origin}: axles.*.spring, axles.*.tyre, masses: the car is not at rest on a flat "
                       f"road (an acceleration of {acc[i]:.3g} m/s^2 or rad/s^2 at joint {joint!r}, "
                       f"expected below {STATIC_ACC_TOL:g}); expected springs, tyres and masses that carry the car")


@dataclass
class Equilibrium:
    preloads: builder.Preloads
    strokes_mm: dict[str, float]
    qpos: np.ndarray
    tyre_loads_n: dict[str, float]


def solve(vehicle: Vehicle, model: mujoco.MjModel, preloads: builder.Preloads,
          warm: Equilibrium | None = None) -> Equilibrium:
    """The static state of ``model`` (built with ``preloads``) with every auto-preloaded wheel at
    zero stroke. With ``warm`` (the equilibrium of a nearby design, whose preloads the model was
    built with) Newton starts from its state."""
    data, strokes, preloads = equilibrate(vehicle, model, preloads, None if warm is None else warm.qpos)
    loads = {c: float(data.actuator_force[model.actuator(f"tyre_{c}").id]) for c, _, _ in builder.CORNERS}
    return Equilibrium(preloads, strokes, data.qpos.copy(), loads)


def solved_model(vehicle: Vehicle, warm: Equilibrium | None = None, road=None,
                 speed_mps: float = builder.DESIGN_SPEED_MPS, textures: bool = False):
    """Build the car (first-estimate preloads, or ``warm``'s), compile it and solve its static
    state: (model, equilibrium). ``road``, ``speed_mps``, ``textures``: a run's model (builder.build);
    they do not enter the statics (the road is the tyres' control, flat here, and damping does
    nothing at rest), so the equilibrium is the flat-road one bitwise. The settle runs at the
    model's own step, its bushings fit to it (bushing_step.fit: armature has no weight, so the equilibrium does not depend on it), and the
    model comes back without that armature. On one BLAS thread (blas.single_thread) wherever it is
    called, as in ride.prepare: OpenBLAS's threads sum the fit's and Newton's products (the car with
    its powertrain: ~90 DOFs) in another order, which moved the state by 1e-12."""
    with blas.single_thread():
        return _solved_model(vehicle, warm, road, speed_mps, textures)


def _solved_model(vehicle: Vehicle, warm: Equilibrium | None, road, speed_mps: float, textures: bool):
    preloads = warm.preloads if warm is not None else first_estimate(vehicle)
    spec, _ = builder.build(vehicle, preloads, road=road, speed_mps=speed_mps, textures=textures)
    model = spec.compile()
    armature = model.dof_armature.copy(), model.tendon_armature.copy()
    if bushing_step.fit(model, model.opt.timestep) is not None:
        eq = solve(vehicle, model, preloads, warm)
        bushing_step.add_armature(model, armature[0] - model.dof_armature, armature[1] - model.tendon_armature)
        return model, eq
    return model, solve(vehicle, model, preloads, warm)


def flat_road(vehicle: Vehicle, warm: Equilibrium | None = None) -> Equilibrium:
    """The car's static state on the flat road (solved_model's equilibrium)."""
    return solved_model(vehicle, warm)[1]
