"""Tyre test rig: one rigid-ring wheel of an axle on a fixed axle height, alone in MuJoCo.

The axle (the "carrier") slides along X only, held at the rig speed by a velocity servo;
its height is the loaded radius at the corner's static load, r0 - rho(F_z). The wheel is
built by the same code as in the car (tyres/ring_mjcf.py), so what the rig measures is what the
car has: the rim-fixed belt modes, the static vertical stiffness, and the forces over a
road (F_z normal load, F_x longitudinal force positive forward, rim spin).
"""
from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np
from mujoco import rollout

from ridesim.errors import UserError
from ridesim.files import atomic_path
from ridesim.model import builder, statics
from ridesim.ride.run import MOCAP_SPEC, set_inputs
from ridesim import roads
from ridesim.vehicle import bounds
from ridesim.tyres import rigid_ring, ring_mjcf
from ridesim.tyres.cams import TandemCamParams, effective_profile
from ridesim.tyres.ring_parameters import RingTyre
from ridesim.vehicle.reader import Vehicle

TIMESTEP_S = builder.TIMESTEP_S
SERVO_N_PER_MPS = 2e5
AXLE_KG = 400.0  # a quarter of the car moving with the axle (the servo holds the speed)
LEAD_IN_S = 0.3  # flat road before the run's own road starts, to settle at speed
MODE_NAMES = {"ring_x": "longitudinal", "ring_z": "vertical", "belt_spin": "windup", "patch_spin": "contact patch"}


@dataclass
class Rig:
    """The compiled rig of one axle's tyre."""

    ring: RingTyre
    fz_static: float
    model: mujoco.MjModel
    axle_height: float
    rolling_radius: float


def build(vehicle: Vehicle, axle_name: str, speed_mps: float = builder.DESIGN_SPEED_MPS,
          fz_static: float | None = None) -> Rig:
    """The rig of ``axle_name``'s tyre (its .tir values and the vehicle's wheel masses) at the
    static load of the axle's left corner, or at ``fz_static`` (N)."""
    axle = vehicle.axle(axle_name)
    if axle.tyre.tir is None:
        raise UserError(f"{vehicle.origin}: axles.{axle_name}.tyre: the tyre rig needs a rigid-ring tyre: "
                        "property_file (an MF-Tyre/MF-Swift .tir file) or a [tyre.tir] table")
    rt = axle.tyre.ring()
    fz = builder.static_load(vehicle, axle_name) if fz_static is None else float(fz_static)
    rt.check_load(fz, vehicle.origin, f"axles.{axle_name}")
    h = rt.r0 - rt.deflection(fz)
    s = mujoco.MjSpec()
    s.option.timestep = TIMESTEP_S
    s.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST  # as the car with rigid rings (ring_mjcf.py)
    s.option.disableflags |= mujoco.mjtDisableBit.mjDSBL_CONTACT
    s.option.gravity = [0.0, 0.0, -builder.GRAVITY]
    s.worldbody.add_site(name="road_origin", size=[0.01] * 3)
    carrier = s.worldbody.add_body(name="axle", pos=[0.0, 0.0, h])
    carrier.add_joint(name="axle_x", type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[1.0, 0.0, 0.0])
    carrier.explicitinertial = True
    carrier.mass, carrier.inertia = AXLE_KG, [1.0, 1.0, 1.0]
    carrier.add_site(name="axle_centre", size=[0.01] * 3)
    mass, inertia = rt.rim(axle.masses.wheel_kg, axle.masses.wheel_inertia_kgm2)
    wheel = carrier.add_body(name="wheel")
    a = np.array([0.0, 1.0, 0.0])
    wheel.add_joint(name="wheel_spin_rig", type=mujoco.mjtJoint.mjJNT_HINGE, axis=a)
    wheel.explicitinertial = True
    wheel.mass, wheel.inertia = mass, list(inertia)
    ring_mjcf.add(s, carrier, "wheel_spin_rig", "rig", rt, fz, a, np.array([0.0, 0.0, 0.0]), speed_mps)
    act = s.add_actuator(name="speed", trntype=mujoco.mjtTrn.mjTRN_SITE, target="axle_centre",
                         gear=[-1, 0, 0, 0, 0, 0])
    act.gaintype, act.biastype = mujoco.mjtGain.mjGAIN_FIXED, mujoco.mjtBias.mjBIAS_AFFINE
    act.gainprm[0] = SERVO_N_PER_MPS
    act.biasprm[:3] = [0.0, 0.0, -SERVO_N_PER_MPS]
    ring_mjcf.add_sensors(s, "rig")  # as in the car: what ring_mjcf.forces reads
    s.add_sensor(name="omega", type=mujoco.mjtSensor.mjSENS_JOINTVEL, objtype=mujoco.mjtObj.mjOBJ_JOINT,
                 objname="wheel_spin_rig")
    return Rig(rt, fz, s.compile(), h, rt.rolling_radius(fz))


def estimated(tyre) -> dict[str, float]:
    """The estimated .tir keys (the file lacked them) the rig's rigid ring of ``tyre`` runs on."""
    return rigid_ring.TYRE.estimates(tyre)


# --- modes -----------------------------------------------------------------------------
def _belt_matrices(rig: Rig, in_contact: bool):
    """Mass, stiffness and damping (4 x 4) over the belt DOFs (ring_x, ring_z, belt_spin, patch_spin)
    with the rim and axle held: mj_fullM, and central differences of MuJoCo's passive and actuator
    forces (actuators off when not ``in_contact``). Also the model's data at rest."""
    m = rig.model
    d = mujoco.MjData(m)
    if not in_contact:
        m.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_ACTUATION
    try:
        mujoco.mj_forward(m, d)
        dofs = [m.jnt_dofadr[m.joint(f"{n}_rig").id] for n in ("ring_x", "ring_z", "belt_spin", "patch_spin")]
        full = np.zeros((m.nv, m.nv))
        mujoco.mj_fullM(m, d, full)
        mass = full[np.ix_(dofs, dofs)]
        stiff, damp = np.zeros((4, 4)), np.zeros((4, 4))
        q0, v0 = d.qpos.copy(), d.qvel.copy()
        for k, dof in enumerate(dofs):
            for sign in (1.0, -1.0):
                d.qpos[:], d.qvel[:] = q0, v0
                qadr = m.jnt_qposadr[m.dof_jntid[dof]]
                d.qpos[qadr] += sign * 1e-6
                mujoco.mj_forward(m, d)
                stiff[:, k] -= sign * (d.qfrc_passive + d.qfrc_actuator)[dofs] / 2e-6
                d.qpos[:], d.qvel[:] = q0, v0
                d.qvel[dof] += sign * 1e-6
                mujoco.mj_forward(m, d)
                damp[:, k] -= sign * (d.qfrc_passive + d.qfrc_actuator)[dofs] / 2e-6
        d.qpos[:], d.qvel[:] = q0, v0
        mujoco.mj_forward(m, d)
    finally:
        m.opt.disableflags &= ~int(mujoco.mjtDisableBit.mjDSBL_ACTUATION)
    return mass, stiff, damp, dofs, d


def longitudinal_stiffness(rig: Rig) -> float:
    """Locked-rim static longitudinal stiffness (N/m) of the compiled tyre: a force F pushed along X
    at the contact patch's bottom point (the slip actuator's line: X at the patch centre, moment
    -r_e F about Y) moves it by J K^-1 J^T F over the belt DOFs (K from MuJoCo's passive forces)."""
    m = rig.model
    _, stiff, _, dofs, d = _belt_matrices(rig, in_contact=False)
    jacp, jacr = np.zeros((3, m.nv)), np.zeros((3, m.nv))
    mujoco.mj_jacSite(m, d, jacp, jacr, m.site("patch_centre_rig").id)
    gear = m.actuator("slip_rig").gear
    j = (gear[0] * jacp[0] + gear[4] * jacr[1])[dofs]
    return float(1.0 / (j @ np.linalg.solve(stiff, j)))


def belt_modes(rig: Rig, in_contact: bool = False) -> list[dict]:
    """Modes of the belt with the rim fixed (frequency Hz, damping ratio, name by its DOF).

    Mass matrix from mj_fullM, stiffness and damping by central differences of MuJoCo's
    passive and actuator forces over the belt's DOFs; the rim and axle DOFs are held.
    Off the road (``in_contact`` False: actuators off) these are the .tir's FREQ_LONG (the
    ring's rim-belt springs are isotropic: longitudinal and vertical) and FREQ_WINDUP
    definitions; on the road the contact stiffness joins the vertical mode.
    The near-massless contact patch DOF is condensed out (it only follows the belt).
    """
    mass, stiff, damp, _, _ = _belt_matrices(rig, in_contact)
    # condense the patch (index 3): it follows the belt statically (Guyan reduction)
    keep = [0, 1, 2]
    t = np.vstack([np.eye(3), -np.linalg.solve(stiff[3:, 3:], stiff[3:, keep])])
    mass_r, stiff_r, damp_r = t.T @ mass @ t, t.T @ stiff @ t, t.T @ damp @ t
    n = 3
    a = np.block([[np.zeros((n, n)), np.eye(n)], [-np.linalg.solve(mass_r, stiff_r), -np.linalg.solve(mass_r, damp_r)]])
    lam, vec = np.linalg.eig(a)
    out = []
    for i in np.argsort(np.abs(lam)):
        if lam[i].imag <= 0:
            continue
        wn = abs(lam[i])
        energy = np.abs(vec[:n, i]) ** 2 * np.diag(mass_r)
        name = MODE_NAMES[("ring_x", "ring_z", "belt_spin")[int(np.argmax(energy))]]
        out.append({"name": name + (" (in contact)" if in_contact else ""), "model_hz": float(wn / (2 * np.pi)),
                    "damping_ratio": float(-lam[i].real / wn)})
    return out


def modes_table(rig: Rig) -> list[dict]:
    """Rim-fixed belt modes off the road (with the .tir's frequency) and on it."""
    tir_hz = {"longitudinal": rig.ring.freq_long, "vertical": rig.ring.freq_long, "windup": rig.ring.freq_windup}
    rows = [dict(r, tir_hz=tir_hz.get(r["name"])) for r in belt_modes(rig, in_contact=False)]
    rows += [dict(r, tir_hz=None) for r in belt_modes(rig, in_contact=True)]
    return rows


# --- static stiffness ------------------------------------------------------------------
def settle(rig: Rig, axle_height: float | None = None, seconds: float = 0.6) -> mujoco.MjData:
    """The rig at rest on a flat road with the axle at ``axle_height`` (m), settled."""
    m = rig.model
    d = mujoco.MjData(m)
    d.qpos[m.jnt_qposadr[m.joint("axle_x").id]] = 0.0
    m.body("axle").pos[2] = rig.axle_height if axle_height is None else axle_height
    try:
        statics.settle(m, d, seconds)
    finally:
        m.body("axle").pos[2] = rig.axle_height
    return d


def vertical_stiffness(rig: Rig, step_m: float = 1e-3) -> float:
    """Total static vertical stiffness (N/m) of the compiled tyre at its static load: load change per axle drop."""
    f = []
    for dz in (step_m, -step_m):
        f.append(static_load_at(rig, rig.axle_height + dz))
    return (f[1] - f[0]) / (2 * step_m)


def static_load_at(rig: Rig, axle_height: float) -> float:
    """The settled vertical load (N) of the compiled tyre with the axle at ``axle_height`` (m)."""
    d = settle(rig, axle_height)
    return float(ring_mjcf.forces(rig.model, d.sensordata[None], "rig")[0][0])


# --- a run over a road -------------------------------------------------------------------
@dataclass
class RigRun:
    """Time histories of a rig run (s, N, rad/s): F_x positive forward, F_z vertical (up on the tyre)."""

    t: np.ndarray
    fx: np.ndarray
    fz: np.ndarray
    omega: np.ndarray
    height: np.ndarray
    slope: np.ndarray
    speed_mps: float

    def save(self, path) -> None:
        with atomic_path(path, suffix=".npz") as tmp:
            with open(tmp, "wb") as fh:
                np.savez(fh, t=self.t, fx=self.fx, fz=self.fz, omega=self.omega, height=self.height,
                         slope=self.slope, speed_mps=np.array(self.speed_mps))


def run(vehicle: Vehicle, axle_name: str, road_spec, speed_kph: float, duration_s: float | None = None,
        timestep_s: float = TIMESTEP_S, fz_static: float | None = None) -> RigRun:
    """Roll the axle's tyre over ``road_spec`` at ``speed_kph`` (default duration: past the road's
    features), at the axle's static load or ``fz_static`` (N)."""
    for flag, x, key, unit in (("--speed", speed_kph, "speed_kph", "km/h"), ("--timestep", timestep_s, "timestep_s", "s"),
                               ("--duration", duration_s, "duration_s", "s")):
        lo, hi = bounds.RUN[key]  # a run's own bounds
        if x is not None and not (np.isfinite(x) and lo <= x <= hi):
            raise UserError(f"{flag}: found {x!r}, expected a number in {lo:g}..{hi:g} {unit}")
    v = speed_kph / 3.6
    road = roads.road_from_spec(road_spec)
    if duration_s is None:
        end = getattr(road, "position", 5.0) + getattr(road, "length", 0.0) + 1.0
        duration_s = LEAD_IN_S + end / v
    nstep = int(round(duration_s / timestep_s))
    if nstep > bounds.MAX_RUN_STEPS:
        raise UserError(f"the rig run is {duration_s:g} s at a {timestep_s:g} s step, {nstep} steps; expected at most "
                        f"{bounds.MAX_RUN_STEPS} (a shorter --duration or a longer --timestep)")
    rig = build(vehicle, axle_name, v, fz_static)
    m = rig.model
    m.opt.timestep = timestep_s
    t = np.arange(nstep) * timestep_s
    a, b, c_exp, l_s = rig.ring.cams(rig.fz_static)  # as the ring's enveloping in a run, at the rig's load
    cams = TandemCamParams(radius=rig.ring.r0, a=a, b=b, c_exp=c_exp, l_s=l_s)
    dist = v * t - v * LEAD_IN_S
    grid = np.arange(min(dist[0], 0.0) - 1.0, dist[-1] + 1.0, 0.0005)
    h_eff, s_eff = effective_profile(grid, road.height(grid, "left"), cams)
    height, slope = np.interp(dist, grid, h_eff), np.interp(dist, grid, s_eff)
    rate = np.interp(dist, grid, np.gradient(h_eff, grid)) * v
    d = settle(rig)
    for name in ("wheel_spin", "belt_spin", "patch_spin"):
        d.qvel[m.jnt_dofadr[m.joint(f"{name}_rig").id]] = -v / rig.rolling_radius
    d.qvel[m.jnt_dofadr[m.joint("axle_x").id]] = -v
    control = np.zeros((nstep, m.nu + 7 * m.nmocap))
    k_over_c = rig.ring.k_z(rig.fz_static) / rig.ring.c_residual(rig.fz_static)
    control[:, m.actuator("tyre_rig").id] = ring_mjcf.normal_control(height, rate, slope, v,
                                                                     ring_mjcf.free_radius(m, "rig"), k_over_c)
    control[:, m.actuator("speed").id] = v
    ring_mjcf.set_anchors(m, control, "rig", d.mocap_pos[m.body("road_anchor_rig").mocapid[0]].copy(), v * t,
                          height, slope)
    set_inputs(m, d, control[0])
    mujoco.mj_forward(m, d)
    state = np.zeros(mujoco.mj_stateSize(m, mujoco.mjtState.mjSTATE_FULLPHYSICS))
    mujoco.mj_getState(m, d, state, mujoco.mjtState.mjSTATE_FULLPHYSICS)
    spec = int(mujoco.mjtState.mjSTATE_CTRL) | MOCAP_SPEC
    _, sd = rollout.rollout(m, mujoco.MjData(m), state[None], control[None], control_spec=spec, nstep=nstep)
    sd = sd[0]
    if not np.isfinite(sd).all():
        raise UserError(f"the tyre rig diverged at {speed_kph:g} km/h; try a smaller time step")
    fz, fx = ring_mjcf.forces(m, sd, "rig")
    omega = -sd[:, m.sensor("omega").adr[0]]
    keep = t >= LEAD_IN_S
    return RigRun(t[keep] - LEAD_IN_S, fx[keep], fz[keep], omega[keep], height[keep], slope[keep], v)


def event_summary(r: RigRun, window_s: float = 0.2) -> dict:
    """Peak changes of F_z and F_x from their pre-event values while the tyre is on the
    obstacle, their ratio (peak-to-peak), and the dominant frequency of the free ringing in
    ``window_s`` after the effective input has ended (zero-padded FFT peak)."""
    on = np.flatnonzero(np.abs(r.height) > 1e-6)
    if on.size == 0:
        raise UserError("the road has no obstacle under the tyre in this run")
    start, end = int(on[0]), int(on[-1]) + 1
    base = slice(max(0, start - 40), max(1, start - 5))
    fz0, fx0 = float(np.mean(r.fz[base])), float(np.mean(r.fx[base]))
    dt = r.t[1] - r.t[0]
    event = slice(start, end + int(0.01 / dt))
    dfz, dfx = r.fz[event] - fz0, r.fx[event] - fx0
    out = {"fz_static_n": fz0, "dfz_max_n": float(dfz.max()), "dfz_min_n": float(dfz.min()),
           "dfx_max_n": float(dfx.max()), "dfx_min_n": float(dfx.min()),
           "fx_fz_ratio": float(np.ptp(dfx) / np.ptp(dfz)) if np.ptp(dfz) > 0 else None}
    after = slice(end, end + int(window_s / dt))
    for name, sig in (("fz", r.fz[after]), ("fx", r.fx[after])):
        n = 16 * sig.size
        spec = np.abs(np.fft.rfft((sig - sig.mean()) * np.hanning(sig.size), n))
        f = np.fft.rfftfreq(n, dt)
        band = f >= 10.0
        out[f"{name}_ringing_hz"] = float(f[band][np.argmax(spec[band])])
    return out


def plot_run(path, r: RigRun, title: str) -> None:
    """F_z, F_x and the rim's spin against time, with the effective road input (written atomically)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from ridesim import files

    fig, axes = plt.subplots(4, 1, figsize=(9, 9), sharex=True)
    axes[0].plot(r.t, r.height * 1e3, color="0.3", label="effective height (mm)")
    axes[0].plot(r.t, np.degrees(np.arctan(r.slope)), color="tab:orange", label="effective slope (deg)")
    axes[0].legend(fontsize=8)
    axes[1].plot(r.t, r.fz / 1e3, color="tab:red")
    axes[1].set_ylabel("F_z (kN)")
    axes[2].plot(r.t, r.fx / 1e3, color="tab:blue", label="F_x (+ forward)")
    axes[2].plot(r.t, -r.fz * r.slope / 1e3, color="0.5", lw=0.8, ls="--", label="-F_z tan(beta): geometric part")
    axes[2].set_ylabel("F_x (kN)")
    axes[2].legend(fontsize=8)
    axes[3].plot(r.t, r.omega, color="tab:green")
    axes[3].set_ylabel("rim spin (rad/s)")
    axes[3].set_xlabel("time from the start of the road (s)")
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.suptitle(title)
    fig.tight_layout()
    files.save_figure(fig, path, dpi=110)
