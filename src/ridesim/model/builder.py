"""MjSpec builder: the full vehicle (or the body alone) from a Vehicle, in SI units.

Layout of the generated model (names fixed by the output contract of docs/conventions.md):
- ``chassis``: rigid core of the body on a free joint, pitched so the four design
  contact points touch the road plane z = 0. The body frame is the hardpoint frame
  (X rearward, Y right, Z up), so sites sit at the tables' coordinates / 1000.
- ``lump_<name>``: lumped masses on vertical slides ``flex_<name>`` coupled by the
  fixed tendons ``body_mode_<j>`` (see flexbody.py). Body-side hardpoints and the
  sensor sites ``sensor_<position>`` are on lumps.
- McPherson corner: ``strut_rod_<c>`` (ball joint at the top mount) -> ``carrier_<c>``
  (slide along the strut axis, carrying the coil spring and damper); ``lower_arm_<c>``
  (hinge on the bush axis) joined to the carrier by a ball (connect equality at
  sites); tie rod = spatial tendon held at its length by a tendon equality.
- Five-link corner: ``carrier_<c>`` with 3 slides and a ball joint; five spatial-tendon
  links with tendon equalities; spring/damper = a spatial tendon.
- Double-wishbone corner: ``lower_arm_<c>`` (hinge on its bush axis) -> ``carrier_<c>``
  (ball joint at the lower ball joint); ``upper_arm_<c>`` (hinge on its bush axis) joined
  to the carrier by a ball (connect equality); tie rod / toe link a tendon equality; the
  spring/damper a spatial tendon from the lower arm to the body.
- Anti-roll bar (any axle that has one): ``arb_lever_<c>`` on a hinge along Y at the
  pivot on each side's mount, the drop link a tendon equality to the arm or carrier, and
  the bar's torsion the fixed tendon ``arb_<axle>`` = lever angle right - left, with the
  bar's rate as its stiffness (no Python callback).
- ``wheel_<c>``: spin hinge on the carrier. Tyre: actuator ``tyre_<c>`` at the contact
  site ``contact_<c>``, a radial spring-damper to the road height under that wheel,
  fed as control (see ride.py): no contact, no Python callback, push-only.
"""
from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field

import mujoco
import numpy as np

from ridesim.errors import UserError
from ridesim.model import elements, fe_modal, flexbody, meshes, ring
from ridesim.seats import layout as seat
from ridesim.vehicle import bounds
from ridesim.vehicle.reader import Axle, Vehicle, si, si_rate, to_mm

CORNERS = (("fl", "front", -1.0), ("fr", "front", 1.0), ("rl", "rear", -1.0), ("rr", "rear", 1.0))
TIMESTEP_S = 0.0005
RING_TIMESTEP_S = 0.0008  # a car with a rigid-ring tyre (implicitfast): see timestep()
GRAVITY = 9.81
STRUT_ROD_FRACTION = 0.1  # of the front carrier mass, carried by the strut rod (needs real mass)
EQ_SOLREF = (0.001, 1.0)  # 1 ms time constant: MuJoCo's floor of 2 steps at 0.5 ms
EQ_SOLIMP = (0.9999, 0.9999, 0.001, 0.5, 2.0)
SPEED_GAIN_N_PER_MPS = 20000.0
SERVO_RANGE_MPS = bounds.RUN["speed_kph"][1] / 3.6 + 1.0  # the servo holds every speed a run accepts
DESIGN_SPEED_MPS = 40.0 / 3.6  # the rigid ring's slip damper in a generated model (a run sets its own)
SENSOR_POSITIONS = ("driver", "floor", "steering", "vip", "passenger")
# visual only (render.py): camera eye/target offsets from the body CG in the body frame (m)
SIDE_CAMERA = ((0.0, -4.7, 0.6), (0.0, 0.0, -0.15))
THREE_QUARTER_CAMERA = ((-4.5, -4.5, 2.2), (0.0, 0.0, 0.0))
LINK_RGBA = [0.2, 0.45, 0.85, 1]
SPRING_RGBA = [0.9, 0.6, 0.1, 1]
STRUT_SEAT_FRACTION = 0.3  # McPherson: the coil's lower seat, this far from the strut's lower point to its top
ARB_LEVER_KG = 0.8  # each anti-roll bar lever with its half of the bar (needs real mass)  # suspension links and arms: stand out against road and shell


def mirror(p, sign: float) -> np.ndarray:
    """Right-corner vector -> this corner's (sign -1: left, y -> -y)."""
    q = np.array(p, dtype=float)
    q[1] *= sign
    return q


@dataclass
class Preloads:
    """Spring preloads per corner (N, compression)."""

    spring_n: dict[str, float] = field(default_factory=dict)


def chassis_pose(vehicle: Vehicle) -> tuple[np.ndarray, np.ndarray]:
    """World position and quaternion of the body frame so the contact points touch z = 0."""
    cf = si(vehicle.axle("front").design_contact_mm)
    cr = si(vehicle.axle("rear").design_contact_mm)
    alpha = np.arctan((cf[2] - cr[2]) / (cf[0] - cr[0]))  # small rotation about +Y
    quat = np.array([np.cos(alpha / 2), 0.0, np.sin(alpha / 2), 0.0])
    rot = np.zeros(9)
    mujoco.mju_quat2Mat(rot, quat)
    z = -(rot.reshape(3, 3) @ cf)[2]
    return np.array([0.0, 0.0, z]), quat


def body_rigid(vehicle: Vehicle) -> tuple[float, np.ndarray, np.ndarray]:
    """The body's mass (kg), CG (mm) and inertia about the CG (kg m^2, 3 x 3): the vehicle
    file's [body] for the lumped body, the FE masses' for an FE body."""
    if fe_modal.is_fe(vehicle):
        p = fe_modal.plan(vehicle)
        return p.mass_kg, to_mm(p.cg_m), p.inertia_kgm2
    b = vehicle.body
    return b.mass_kg, np.asarray(b.cg_mm, float), np.diag(b.inertia_kgm2)


def _core_inertial(vehicle: Vehicle, lumps: list[flexbody.Lump]):
    """Mass, CG (m) and full inertia (about its CG) of the core so the body totals hold with the
    lumps and the seats' occupants (ridesim.seats: the body-only model of the modal tuning is the
    structure without them, as a body is tested; the full car carries them on their seats)."""
    b = vehicle.body
    m_s, p_s = seat.point_masses(vehicle)
    m_l = np.concatenate([[l.mass_kg for l in lumps], m_s])
    p_l = np.vstack([[si(l.pos_mm) for l in lumps], p_s])
    return _core_less(vehicle, b.mass_kg, si(b.cg_mm), np.diag(b.inertia_kgm2), m_l, p_l)


def _core_less(vehicle: Vehicle, m_tot: float, cg: np.ndarray, i_tot: np.ndarray, m_l: np.ndarray,
               p_l: np.ndarray):
    """The core: the body (m_tot, cg, i_tot about cg) less the point masses m_l at p_l (m)."""
    b = vehicle.body
    m0 = m_tot - m_l.sum()
    if m0 <= 0.1 * m_tot:
        raise UserError(f"{vehicle.origin}: body.mass_kg: found {m_tot:g} kg, expected more than "
                        f"{m_l.sum() / 0.9:.0f} kg (the body's lumped masses alone are {m_l.sum():.0f} kg)")
    c0 = (m_tot * cg - m_l @ p_l) / m0
    i0 = i_tot.copy()
    for m, p in zip(np.append(m_l, m0), np.vstack([p_l, c0])):
        d = p - cg
        i0 -= m * (d @ d * np.eye(3) - np.outer(d, d))
    i0 = 0.5 * (i0 + i0.T)
    e = np.linalg.eigvalsh(i0)  # ascending; MuJoCo needs positive inertias with A + B >= C
    if e[0] <= 1e-6 * e[2] or e[0] + e[1] < e[2]:
        raise UserError(f"{vehicle.origin}: body.inertia_kgm2: found {list(b['inertia_kgm2'])}, expected more than "
                        "the lumped masses (mounts, seats, sensors) give about the CG; check it and sensors.*_mm")
    return m0, c0, i0


class _Builder:
    def __init__(self, vehicle: Vehicle, with_suspension: bool, coupling, preloads: Preloads | None,
                 road=None, speed_mps: float = DESIGN_SPEED_MPS, textures: bool = True, video: bool = False):
        self.v = vehicle
        self.textures = textures
        self.video = video  # render.py's model: parts drawn only (coil springs)
        self.spec = mujoco.MjSpec()
        self.with_suspension = with_suspension
        self.coupling = coupling
        self.preloads = preloads or Preloads()
        self.road = road
        self.speed_mps = speed_mps
        self.lumps = flexbody.layout(vehicle)
        self.lump_bodies: dict[str, mujoco.MjsBody] = {}
        self.fe: fe_modal.Plan | None = None  # set by build() for an FE body
        self.node_bodies: dict[int, mujoco.MjsBody] = {}
        self.node_axes: dict[int, np.ndarray] = {}  # FE node -> its slide axes (rows), set by fe_modal.add_modes
        self.fe_coords: np.ndarray | None = None  # FE body: q = fe_coords @ p (fe_modal.elastic_split)
        self.assets: dict[str, bytes] = {}

    # --- top level ---------------------------------------------------------------------
    def build(self):
        s = self.spec
        s.modelname = self.v.name.replace(" ", "_")
        s.compiler.degree = False
        s.compiler.inertiafromgeom = mujoco.mjtInertiaFromGeom.mjINERTIAFROMGEOM_FALSE
        s.meshdir = "assets"
        opt = s.option
        opt.timestep = timestep(self.v) if self.with_suspension else TIMESTEP_S
        opt.integrator = integrator(self.v) if self.with_suspension else mujoco.mjtIntegrator.mjINT_EULER
        opt.solver = mujoco.mjtSolver.mjSOL_NEWTON
        opt.iterations = 50
        opt.tolerance = 1e-10
        opt.gravity = [0.0, 0.0, -GRAVITY]
        # nothing collides (the tyres are actuators on the road profile): skip collision
        opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_CONTACT
        s.visual.global_.offwidth = 1920
        s.visual.global_.offheight = 1080
        s.stat.extent = 4.0
        s.stat.center = [3.0, 0.0, 0.5]
        pos, quat = chassis_pose(self.v)
        self._road()
        if fe_modal.is_fe(self.v):
            self.fe = fe_modal.plan(self.v)
            fe_modal.add_coords(s, self.fe)
        ch = s.worldbody.add_body(name="chassis", pos=pos, quat=quat)
        ch.add_freejoint(name="chassis_free")
        if self.fe is not None:
            m0, c0, i0 = _core_less(self.v, self.fe.mass_kg, self.fe.cg_m, self.fe.inertia_kgm2,
                                    *fe_modal.point_masses(self.fe))
        else:
            m0, c0, i0 = _core_inertial(self.v, self.lumps)
        ch.explicitinertial = True
        ch.mass, ch.ipos = m0, c0
        ch.fullinertia = [i0[0, 0], i0[1, 1], i0[2, 2], i0[0, 1], i0[0, 2], i0[1, 2]]
        ch.add_site(name="chassis_cg", pos=si(self.v.body.cg_mm), size=[0.02] * 3)
        self._body_shell(ch)
        self._cameras(ch)
        if self.fe is None:
            for lump in self.lumps:
                self._lump(ch, lump)
        else:
            fe_modal.add_nodes(self, ch)
        if self.coupling is not None:
            self._modal_tendons()
        if self.with_suspension:
            for corner, axle_name, sign in CORNERS:
                axle = self.v.axle(axle_name)
                mount = self._mount(axle_name, "left" if sign < 0 else "right", corner)
                self.corner(mount, corner, axle, sign)
            for axle_name in ("front", "rear"):
                if self.v.axle(axle_name).anti_roll_bar is not None:
                    self._anti_roll_bar(axle_name)
            self._speed_actuator()
        if self.fe is not None:
            fe_modal.add_modes(self, EQ_SOLREF, EQ_SOLIMP)
        self._sensors()
        s.assets = dict(self.assets)
        return s

    def _road(self):
        s = self.spec
        if self.textures:  # visual only; MuJoCo's compile of these builtin textures is ~13 ms of ~15
            s.add_texture(name="grid", type=mujoco.mjtTexture.mjTEXTURE_2D, builtin=mujoco.mjtBuiltin.mjBUILTIN_CHECKER,
                          width=512, height=512, rgb1=[0.36, 0.36, 0.38], rgb2=[0.27, 0.27, 0.29])
            s.add_texture(name="sky", type=mujoco.mjtTexture.mjTEXTURE_SKYBOX,
                          builtin=mujoco.mjtBuiltin.mjBUILTIN_GRADIENT, width=512, height=3072,
                          rgb1=[0.45, 0.62, 0.85], rgb2=[0.92, 0.95, 1.0])
            # 1 m squares (texuniform: repeats per metre), so the road shows the car's speed on video
            mat = s.add_material(name="asphalt", texrepeat=[0.5, 0.5], texuniform=True)
            mat.textures[mujoco.mjtTextureRole.mjTEXROLE_RGB] = "grid"
        s.worldbody.add_light(name="sun", pos=[0, 0, 20], dir=[0.3, 0.2, -1],
                              type=mujoco.mjtLightType.mjLIGHT_DIRECTIONAL, castshadow=False)
        s.worldbody.add_site(name="road_origin", size=[0.01] * 3)
        s.worldbody.add_geom(name="road", type=mujoco.mjtGeom.mjGEOM_PLANE, size=[200, 10, 0.1],
                             material="asphalt" if self.textures else "", contype=0, conaffinity=0)
        if self.road is not None:
            self._road_features()

    def _road_features(self):
        """Visual blocks for discrete road features (the physics reads the profile, not these)."""
        from ridesim.roads import profiles as roads

        r = self.road
        pos, quat = chassis_pose(self.v)
        rot = np.zeros(9)
        mujoco.mju_quat2Mat(rot, quat)
        x0 = (rot.reshape(3, 3) @ si(self.v.axle("front").design_contact_mm) + pos)[0]
        if isinstance(r, (roads.BarCleat, roads.HaversineBump)):
            size, z = [0.5 * r.length, 1.2, 0.5 * r.rise], 0.5 * r.rise
            self.spec.worldbody.add_geom(name="road_feature", type=mujoco.mjtGeom.mjGEOM_BOX, size=size,
                                         pos=[x0 - r.position - 0.5 * r.length, 0.0, z], rgba=[0.9, 0.75, 0.1, 1],
                                         contype=0, conaffinity=0)

    def _body_shell(self, ch):
        name, data = meshes.body_shell(self.v)
        self.assets[name] = data
        self.spec.add_mesh(name="body_shell", file=name)
        ch.add_geom(name="body_shell", type=mujoco.mjtGeom.mjGEOM_MESH, meshname="body_shell",
                    rgba=[0.75, 0.12, 0.10, 0.2], contype=0, conaffinity=0, group=1)

    def _cameras(self, ch):
        cg = si(self.v.body.cg_mm)
        for name, (eye, target) in (("side", SIDE_CAMERA), ("three_quarter", THREE_QUARTER_CAMERA)):
            eye, target = cg + np.array(eye), cg + np.array(target)
            fwd = (target - eye) / np.linalg.norm(target - eye)
            x = np.cross(fwd, [0.0, 0.0, 1.0])
            x /= np.linalg.norm(x)
            ch.add_camera(name=name, pos=eye, xyaxes=np.concatenate([x, np.cross(x, fwd)]),
                          mode=mujoco.mjtCamLight.mjCAMLIGHT_TRACKCOM)

    def _lump(self, ch, lump: flexbody.Lump):
        b = ch.add_body(name=f"lump_{lump.name}", pos=si(lump.pos_mm))
        b.add_joint(name=f"flex_{lump.name}", type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[0, 0, 1])
        b.explicitinertial = True
        b.mass, b.ipos, b.inertia = lump.mass_kg, [0.0, 0.0, 0.0], [1e-3, 1e-3, 1e-3]
        b.add_geom(type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[0.03, 0, 0], rgba=[0.9, 0.8, 0.2, 1],
                   contype=0, conaffinity=0, group=2)
        if lump.name in SENSOR_POSITIONS:
            b.add_site(name=f"sensor_{lump.name}", size=[0.02] * 3, rgba=[0.1, 0.9, 0.1, 1])
        if self.with_suspension:
            seat.add(self.spec, self.v, lump.name, b)  # the seat and occupant standing on this lump, if any
        self.lump_bodies[lump.name] = b

    def _modal_tendons(self):
        c = self.coupling
        for j in range(len(c.stiffness)):
            t = self.spec.add_tendon(name=f"body_mode_{j + 1}")
            t.stiffness = [c.stiffness[j], 0.0, 0.0]
            t.damping = [c.damping[j], 0.0, 0.0]
            t.springlength = [0.0, 0.0]
            for lump, coef in zip(self.lumps, c.coefficients[j]):
                t.wrap_joint(f"flex_{lump.name}", coef)

    # --- corners -----------------------------------------------------------------------
    def _site(self, body, name: str, world_m: np.ndarray, body_origin_m: np.ndarray):
        body.add_site(name=name, pos=world_m - body_origin_m, size=[0.008] * 3)

    def _hp(self, axle: Axle, name: str, sign: float) -> np.ndarray:
        return si(mirror(axle.hardpoints[name], sign))

    def corner(self, mount, c: str, axle: Axle, sign: float) -> None:
        """One corner under its mount body, by the axle's suspension template."""
        builders = {"mcpherson": self._mcpherson, "five_link": self._five_link,
                    "double_wishbone": self._double_wishbone}
        if axle.template.name not in builders:
            raise ValueError(f"no MJCF builder for suspension {axle.template.name!r}")
        builders[axle.template.name](mount, c, axle, sign)

    def _mcpherson(self, mount, c: str, axle: Axle, sign: float):
        m = axle.masses
        mount_o = si(self._lump_pos(mount))
        top, low = self._hp(axle, "strut_top", sign), self._hp(axle, "strut_lower", sign)
        wc = self._hp(axle, "wheel_centre", sign)
        axis = (top - low) / np.linalg.norm(top - low)
        rod = mount.add_body(name=f"strut_rod_{c}", pos=top - mount_o)
        if "strut_top" in axle.bushings:
            elements.bushing_slides(rod, "strut_top", c, axle.bushings["strut_top"])
        rod.add_joint(name=f"strut_top_{c}", type=mujoco.mjtJoint.mjJNT_BALL)
        rod_mass = STRUT_ROD_FRACTION * m["carrier_kg"]
        rod.explicitinertial = True
        rod.mass, rod.ipos, rod.inertia = rod_mass, -0.15 * axis, [0.01, 0.01, 0.002]
        rod.add_geom(type=mujoco.mjtGeom.mjGEOM_CAPSULE, fromto=np.concatenate([[0, 0, 0], -0.25 * axis]),
                     size=[0.012, 0, 0], rgba=[0.8, 0.8, 0.85, 1], contype=0, conaffinity=0, group=1)
        car = rod.add_body(name=f"carrier_{c}", pos=wc - top)
        slide = car.add_joint(name=f"strut_{c}", type=mujoco.mjtJoint.mjJNT_SLIDE, axis=axis, pos=low - wc)
        spring = axle.spring
        slide.stiffness = [si_rate(spring.rate_n_per_mm), 0.0, 0.0]
        slide.damping = [spring.damping_ns_per_m, 0.0, 0.0]
        ref0, per_n = spring_reference(axle, sign)
        slide.springref = ref0 + per_n * self.preloads.spring_n.get(c, 0.0)
        elements.line_elements(self.spec, c, axle, (mujoco.mjtTrn.mjTRN_JOINT, f"strut_{c}", -1.0),
                               float(np.linalg.norm(top - low)))
        self._carrier_inertial(car, (1.0 - STRUT_ROD_FRACTION) * m["carrier_kg"], m["carrier_inertia_kgm2"])
        car.add_geom(type=mujoco.mjtGeom.mjGEOM_CAPSULE, fromto=np.concatenate([low - wc, low - wc + 0.3 * axis]),
                     size=[0.025, 0, 0], rgba=[0.3, 0.3, 0.35, 1], contype=0, conaffinity=0, group=1)
        if self.video:  # a video's model: the coil spring, seat to top mount (no stiffness: drawn only)
            self._site(car, f"coil_seat_{c}", low + STRUT_SEAT_FRACTION * (top - low), wc)
            self._site(rod, f"coil_top_{c}", top, top)
            coil = self.spec.add_tendon(name=f"coil_{c}", width=0.04, rgba=SPRING_RGBA)
            coil.wrap_site(f"coil_seat_{c}")
            coil.wrap_site(f"coil_top_{c}")
        # lower arm: hinge on the bush axis, ball joint to the carrier
        a, b = self._hp(axle, "lower_arm_front", sign), self._hp(axle, "lower_arm_rear", sign)
        ball = self._hp(axle, "lower_ball_joint", sign)
        h = (b - a) / np.linalg.norm(b - a)
        foot = a + h * np.dot(ball - a, h)
        arm = mount.add_body(name=f"lower_arm_{c}", pos=foot - mount_o)
        bush = axle.bushings.get("lower_arm")
        if bush is not None:
            elements.bushing_slides(arm, "lower_arm", c, bush)
        arm.add_joint(name=f"lower_arm_{c}", type=mujoco.mjtJoint.mjJNT_HINGE, axis=h)
        if bush is not None:
            elements.bushing_cone(arm, "lower_arm", c, bush, h, ball - foot)
        arm.explicitinertial = True
        arm.mass, arm.ipos, arm.inertia = m["lower_arm_kg"], 0.5 * (ball - foot), m["lower_arm_inertia_kgm2"]
        for p in (a, b):
            arm.add_geom(type=mujoco.mjtGeom.mjGEOM_CAPSULE, fromto=np.concatenate([p - foot, ball - foot]),
                         size=[0.012, 0, 0], rgba=LINK_RGBA, contype=0, conaffinity=0, group=1)
        self._ball_joint(arm, car, "lower_ball_joint", c, ball, foot, wc)
        self._link(mount, car, c, "tie_rod", axle, sign, mount_o, wc)
        self._wheel_and_tyre(car, c, axle, sign, wc)

    def _five_link(self, mount, c: str, axle: Axle, sign: float):
        m = axle.masses
        mount_o = si(self._lump_pos(mount))
        wc = self._hp(axle, "wheel_centre", sign)
        car = mount.add_body(name=f"carrier_{c}", pos=wc - mount_o)
        for k, ax in enumerate(np.eye(3)):
            car.add_joint(name=f"carrier_{'xyz'[k]}_{c}", type=mujoco.mjtJoint.mjJNT_SLIDE, axis=ax)
        car.add_joint(name=f"carrier_rot_{c}", type=mujoco.mjtJoint.mjJNT_BALL)
        self._carrier_inertial(car, m["carrier_kg"], m["carrier_inertia_kgm2"])
        for j in axle.template.joints:
            self._link(mount, car, c, j.name, axle, sign, mount_o, wc)
        self._spring_tendon(car, wc, mount, mount_o, c, axle, sign)
        self._wheel_and_tyre(car, c, axle, sign, wc)

    def _spring_tendon(self, body, body_o, mount, mount_o, c: str, axle: Axle, sign: float):
        """Coil-over as a spatial tendon ``spring_<c>`` from ``body`` (origin ``body_o``, m) to the
        mount between the template's spring points, preloaded, with the axle's force elements."""
        lo, up = self._hp(axle, "spring_lower", sign), self._hp(axle, "spring_upper", sign)
        self._site(body, f"spring_lower_{c}", lo, body_o)
        self._site(mount, f"spring_upper_{c}", up, mount_o)
        t = self.spec.add_tendon(name=f"spring_{c}", width=0.02, rgba=SPRING_RGBA)
        t.wrap_site(f"spring_lower_{c}")
        t.wrap_site(f"spring_upper_{c}")
        k = si_rate(axle.spring.rate_n_per_mm)
        ref0, per_n = spring_reference(axle, sign)
        free = ref0 + per_n * self.preloads.spring_n.get(c, 0.0)
        t.stiffness = [k, 0.0, 0.0]
        t.damping = [axle.spring.damping_ns_per_m, 0.0, 0.0]
        t.springlength = [free, free]
        elements.line_elements(self.spec, c, axle, (mujoco.mjtTrn.mjTRN_TENDON, f"spring_{c}", 1.0), 0.0)

    def _arm(self, mount, c: str, axle: Axle, sign: float, name: str, mount_o: np.ndarray):
        """SR arm as a body on a hinge along its bush axis (origin: the ball's foot on the axis)."""
        m = axle.masses
        a, b = self._hp(axle, f"{name}_front", sign), self._hp(axle, f"{name}_rear", sign)
        ball = self._hp(axle, f"{name.removesuffix('_arm')}_ball_joint", sign)
        h = (b - a) / np.linalg.norm(b - a)
        foot = a + h * np.dot(ball - a, h)
        arm = mount.add_body(name=f"{name}_{c}", pos=foot - mount_o)
        bush = axle.bushings.get(name)
        if bush is not None:
            elements.bushing_slides(arm, name, c, bush)
        arm.add_joint(name=f"{name}_{c}", type=mujoco.mjtJoint.mjJNT_HINGE, axis=h)
        if bush is not None:
            elements.bushing_cone(arm, name, c, bush, h, ball - foot)
        arm.explicitinertial = True
        arm.mass, arm.ipos, arm.inertia = m[f"{name}_kg"], 0.5 * (ball - foot), m[f"{name}_inertia_kgm2"]
        for p in (a, b):
            arm.add_geom(type=mujoco.mjtGeom.mjGEOM_CAPSULE, fromto=np.concatenate([p - foot, ball - foot]),
                         size=[0.012, 0, 0], rgba=LINK_RGBA, contype=0, conaffinity=0, group=1)
        return arm, foot, ball

    def _double_wishbone(self, mount, c: str, axle: Axle, sign: float):
        m = axle.masses
        mount_o = si(self._lump_pos(mount))
        wc = self._hp(axle, "wheel_centre", sign)
        lower, lower_foot, lbj = self._arm(mount, c, axle, sign, "lower_arm", mount_o)
        upper, upper_foot, ubj = self._arm(mount, c, axle, sign, "upper_arm", mount_o)
        car = lower.add_body(name=f"carrier_{c}", pos=wc - lower_foot)
        car.add_joint(name=f"lower_ball_joint_{c}", type=mujoco.mjtJoint.mjJNT_BALL, pos=lbj - wc)
        self._carrier_inertial(car, m["carrier_kg"], m["carrier_inertia_kgm2"])
        car.add_geom(type=mujoco.mjtGeom.mjGEOM_CAPSULE, fromto=np.concatenate([lbj - wc, ubj - wc]),
                     size=[0.02, 0, 0], rgba=[0.3, 0.3, 0.35, 1], contype=0, conaffinity=0, group=1)
        self._ball_joint(upper, car, "upper_ball_joint", c, ubj, upper_foot, wc)
        self._link(mount, car, c, "tie_rod", axle, sign, mount_o, wc)
        self._spring_tendon(lower, lower_foot, mount, mount_o, c, axle, sign)
        self._wheel_and_tyre(car, c, axle, sign, wc)

    def _anti_roll_bar(self, axle_name: str):
        """Both levers of an axle's bar, their drop links and the torsion tendon."""
        bar = self.v.axle(axle_name).anti_roll_bar
        lever_kg = ARB_LEVER_KG
        torsion = self.spec.add_tendon(name=f"arb_{axle_name}")
        torsion.stiffness = [bar.rate_nm_per_deg * 180.0 / np.pi, 0.0, 0.0]
        torsion.springlength = [0.0, 0.0]
        for side, sign in (("left", -1.0), ("right", 1.0)):
            c = f"{axle_name[0]}{side[0]}"
            mount = self._mount(axle_name, side, c)
            mount_o = si(self._lump_pos(mount))
            pivot, upper = si(mirror(bar.pivot_mm, sign)), si(mirror(bar.link_upper_mm, sign))
            lower = si(mirror(bar.link_lower_mm, sign))
            lever = mount.add_body(name=f"arb_lever_{c}", pos=pivot - mount_o)
            lever.add_joint(name=f"arb_{c}", type=mujoco.mjtJoint.mjJNT_HINGE, axis=[0.0, 1.0, 0.0])
            r = upper - pivot
            lever.explicitinertial = True
            i_lever = lever_kg * float(r @ r) / 12.0 + 1e-4  # a rod about its middle
            lever.mass, lever.ipos, lever.inertia = lever_kg, 0.5 * r, [i_lever] * 3
            for end in (np.array([0.0, -pivot[1], 0.0]), r):  # half bar to the centreline, lever
                lever.add_geom(type=mujoco.mjtGeom.mjGEOM_CAPSULE, fromto=np.concatenate([[0.0, 0.0, 0.0], end]),
                               size=[0.01, 0, 0], rgba=[0.15, 0.15, 0.15, 1], contype=0, conaffinity=0, group=1)
            self._site(lever, f"arb_link_upper_{c}", upper, pivot)
            body = self.spec.body(f"{bar.attach}_{c}")
            self._site(body, f"arb_link_lower_{c}", lower, np.array(body.pos) + self._body_origin(body))
            t = self.spec.add_tendon(name=f"arb_link_{c}", width=0.006, rgba=LINK_RGBA)
            t.wrap_site(f"arb_link_upper_{c}")
            t.wrap_site(f"arb_link_lower_{c}")
            eq = self.spec.add_equality(name=f"arb_link_{c}", type=mujoco.mjtEq.mjEQ_TENDON,
                                        objtype=mujoco.mjtObj.mjOBJ_TENDON, name1=f"arb_link_{c}")
            eq.solref, eq.solimp = EQ_SOLREF, EQ_SOLIMP
            torsion.wrap_joint(f"arb_{c}", sign)

    def _body_origin(self, body) -> np.ndarray:
        """Design world position (m) of a body's parent frame (the bodies here are not rotated)."""
        parent = body.parent
        if parent is None or parent.name in ("world", "chassis"):
            return np.zeros(3)
        return np.array(parent.pos) + self._body_origin(parent)

    def _ball_joint(self, arm, car, joint: str, c: str, point_m, arm_origin_m, wc):
        """Ball joint between an arm and the carrier: sites ``<joint>_arm_<c>`` and ``<joint>_<c>``
        at the hardpoint, joined by the connect equality ``<joint>_<c>``."""
        self._site(arm, f"{joint}_arm_{c}", point_m, arm_origin_m)
        self._site(car, f"{joint}_{c}", point_m, wc)
        eq = self.spec.add_equality(name=f"{joint}_{c}", type=mujoco.mjtEq.mjEQ_CONNECT,
                                    objtype=mujoco.mjtObj.mjOBJ_SITE, name1=f"{joint}_arm_{c}", name2=f"{joint}_{c}")
        eq.solref, eq.solimp = EQ_SOLREF, EQ_SOLIMP

    def _link(self, mount, car, c: str, name: str, axle: Axle, sign: float, mount_o, wc):
        """SS link: spatial tendon between body and carrier sites, held at its length."""
        inner, outer = self._hp(axle, f"{name}_inner", sign), self._hp(axle, f"{name}_outer", sign)
        self._site(mount, f"{name}_inner_{c}", inner, mount_o)
        self._site(car, f"{name}_outer_{c}", outer, wc)
        t = self.spec.add_tendon(name=f"{name}_{c}", width=0.008, rgba=LINK_RGBA)
        t.wrap_site(f"{name}_inner_{c}")
        t.wrap_site(f"{name}_outer_{c}")
        if name in axle.bushings:  # elastic along the link instead of held at its length
            elements.elastic_link(t, axle.bushings[name], inner, outer)
            return
        eq = self.spec.add_equality(name=f"{name}_{c}", type=mujoco.mjtEq.mjEQ_TENDON,
                                    objtype=mujoco.mjtObj.mjOBJ_TENDON, name1=f"{name}_{c}")
        eq.solref, eq.solimp = EQ_SOLREF, EQ_SOLIMP

    def _carrier_inertial(self, car, mass: float, inertia):
        car.explicitinertial = True
        car.mass, car.ipos, car.inertia = mass, [0.0, 0.0, 0.0], inertia

    def _wheel_and_tyre(self, car, c: str, axle: Axle, sign: float, wc):
        corner = axle.corner()
        a = mirror(corner.spin_axis0, sign)
        wheel = car.add_body(name=f"wheel_{c}")
        wheel.add_joint(name=f"wheel_spin_{c}", type=mujoco.mjtJoint.mjJNT_HINGE, axis=a)
        wheel.explicitinertial = True
        wheel.mass, wheel.ipos = axle.masses["wheel_kg"], [0.0, 0.0, 0.0]
        wheel.inertia = axle.masses["wheel_inertia_kgm2"]
        mesh_name = f"tyre_{axle.position}"
        if mesh_name not in [m.name for m in self.spec.meshes]:
            fname, data = meshes.tyre(si(axle.tyre.free_radius_mm), si(axle.tyre.width_mm))
            self.assets[fname] = data
            self.spec.add_mesh(name=mesh_name, file=fname)
        spin = np.array([0.0, 1.0, 0.0])
        q_spin = _quat_between(spin, a)
        wheel.add_geom(name=f"tyre_shape_{c}", type=mujoco.mjtGeom.mjGEOM_MESH, meshname=mesh_name,
                       quat=q_spin, rgba=[0.08, 0.08, 0.08, 1], contype=0, conaffinity=0, group=1)
        self._rim(wheel, c, axle, a, q_spin)
        wheel.add_site(name=f"wheel_centre_{c}", size=[0.01] * 3)
        if axle.tyre.model == "rigid_ring":
            self._rigid_ring(car, wheel, c, axle, sign, a)
        else:
            self._radial_tyre(car, c, axle, sign)

    def _radial_tyre(self, car, c: str, axle: Axle, sign: float):
        """envelope / point: a radial spring-damper at the contact site, fed the road height."""
        corner = axle.corner()
        contact = mirror(axle.design_contact_mm, sign) - mirror(axle.hardpoints["wheel_centre"], sign)
        car.add_site(name=f"contact_{c}", pos=si(contact), size=[0.01] * 3, rgba=[0.9, 0.2, 0.2, 1])
        # tyre: radial spring-damper from the contact point to the road under it (world Z);
        # ctrl = road height + (c/k) road velocity, so force = k (z_road - z + r_free - r_design)
        # + c (dz_road - dz), z = the design contact point; it can push but not pull (lift-off).
        k, damp = si_rate(axle.tyre.stiffness_n_per_mm), axle.tyre.damping_ns_per_m
        free_minus_design = si(axle.tyre.free_radius_mm - corner.radius)
        act = self.spec.add_actuator(name=f"tyre_{c}", trntype=mujoco.mjtTrn.mjTRN_SITE, target=f"contact_{c}",
                                     refsite="road_origin", gear=[0, 0, 1, 0, 0, 0])
        act.gaintype, act.biastype = mujoco.mjtGain.mjGAIN_FIXED, mujoco.mjtBias.mjBIAS_AFFINE
        act.gainprm[0] = k
        act.biasprm[:3] = [k * free_minus_design, -k, -damp]
        act.forcelimited = True
        act.forcerange = [0.0, 1e6]

    def _rigid_ring(self, car, wheel, c: str, axle: Axle, sign: float, a: np.ndarray):
        """rigid_ring: the rim keeps the wheel mass less the belt; ring, belt and patch (ring.py)."""
        rt = axle.tyre.ring()
        mass, inertia = rt.rim(axle.masses["wheel_kg"], axle.masses["wheel_inertia_kgm2"])
        wheel.mass, wheel.inertia = mass, list(inertia)
        pos, quat = chassis_pose(self.v)
        rot = np.zeros(9)
        mujoco.mju_quat2Mat(rot, quat)
        contact_world = rot.reshape(3, 3) @ si(mirror(axle.design_contact_mm, sign)) + pos
        fz = static_load(self.v, axle.position, "left" if sign < 0 else "right")
        rt.check_load(fz, self.v.origin, f"axles.{axle.position}")
        ring.add(self.spec, car, f"wheel_spin_{c}", c, rt, fz, a, contact_world, self.speed_mps)

    def _rim(self, wheel, c: str, axle: Axle, a: np.ndarray, q_spin: np.ndarray):
        """Visual only (no mass: explicit inertial, no contact): rim disc and a spoke cross, so spin shows."""
        r_tyre, w = si(axle.tyre.free_radius_mm), si(axle.tyre.width_mm)
        r = r_tyre - w + 0.01  # fills the tyre torus's hole
        wheel.add_geom(name=f"rim_{c}", type=mujoco.mjtGeom.mjGEOM_CYLINDER, size=[r, 0.3 * w, 0],
                       quat=_quat_between(np.array([0.0, 0.0, 1.0]), a),
                       rgba=[0.72, 0.74, 0.78, 1], contype=0, conaffinity=0, group=1)
        for k, size in enumerate(([0.95 * r, 0.32 * w, 0.018], [0.018, 0.32 * w, 0.95 * r])):
            wheel.add_geom(name=f"spoke_{c}_{k}", type=mujoco.mjtGeom.mjGEOM_BOX, size=size, quat=q_spin,
                           rgba=[0.25, 0.26, 0.3, 1], contype=0, conaffinity=0, group=1)

    def _mount(self, axle_name: str, side: str, corner: str):
        """What a corner's parts hang on: its mount lump, or an FE body's node stand-in."""
        if self.fe is None:
            return self.lump_bodies[f"{axle_name}_{side}_mount"]
        return fe_modal.Mount(self, self.spec.body("chassis"), corner)

    def _lump_pos(self, body) -> np.ndarray:
        if isinstance(body, fe_modal.Mount):
            return np.zeros(3)  # an FE body's mount takes positions in the core frame
        name = body.name.removeprefix("lump_")
        return next(np.array(l.pos_mm) for l in self.lumps if l.name == name)

    def _speed_actuator(self):
        # refsite: the speed is held along the road's X (where the rigid rings' road frames move at
        # exactly the run's speed), not along the pitching, yawing body's x, along which the car
        # drifted ahead of its road frames (17 cm in a 60 s class B run)
        act = self.spec.add_actuator(name="speed", trntype=mujoco.mjtTrn.mjTRN_SITE, target="chassis_cg",
                                     refsite="road_origin", gear=[-1, 0, 0, 0, 0, 0])
        act.gaintype = mujoco.mjtGain.mjGAIN_FIXED
        act.biastype = mujoco.mjtBias.mjBIAS_AFFINE
        act.gainprm[0] = SPEED_GAIN_N_PER_MPS
        act.biasprm[:3] = [0.0, 0.0, -SPEED_GAIN_N_PER_MPS]
        act.ctrlrange = [-SERVO_RANGE_MPS, SERVO_RANGE_MPS]

    def _sensors(self):
        s = self.spec
        # world-frame velocities; ride.py differentiates them (cheaper than accelerometers,
        # which make MuJoCo run its post-constraint RNE pass every step)
        for p in SENSOR_POSITIONS:
            s.add_sensor(name=f"vel_{p}", type=mujoco.mjtSensor.mjSENS_FRAMELINVEL,
                         objtype=mujoco.mjtObj.mjOBJ_SITE, objname=f"sensor_{p}")
        s.add_sensor(name="chassis_quat", type=mujoco.mjtSensor.mjSENS_FRAMEQUAT,
                     objtype=mujoco.mjtObj.mjOBJ_XBODY, objname="chassis")
        if not self.with_suspension:
            return
        for c, _, _ in CORNERS:
            s.add_sensor(name=f"vel_wheel_{c}", type=mujoco.mjtSensor.mjSENS_FRAMELINVEL,
                         objtype=mujoco.mjtObj.mjOBJ_SITE, objname=f"wheel_centre_{c}")
            s.add_sensor(name=f"wheel_pos_{c}", type=mujoco.mjtSensor.mjSENS_FRAMEPOS,
                         objtype=mujoco.mjtObj.mjOBJ_SITE, objname=f"wheel_centre_{c}",
                         reftype=mujoco.mjtObj.mjOBJ_XBODY, refname="chassis")
            if any(a.name == f"slip_{c}" for a in s.actuators):
                ring.add_sensors(s, c)
            else:
                s.add_sensor(name=f"tyre_load_{c}", type=mujoco.mjtSensor.mjSENS_ACTUATORFRC,
                             objtype=mujoco.mjtObj.mjOBJ_ACTUATOR, objname=f"tyre_{c}")
            s.add_sensor(name=f"omega_{c}", type=mujoco.mjtSensor.mjSENS_JOINTVEL,
                         objtype=mujoco.mjtObj.mjOBJ_JOINT, objname=f"wheel_spin_{c}")
        for eq in self.spec.equalities:
            if eq.type == mujoco.mjtEq.mjEQ_TENDON:
                s.add_sensor(name=f"length_{eq.name}", type=mujoco.mjtSensor.mjSENS_TENDONPOS,
                             objtype=mujoco.mjtObj.mjOBJ_TENDON, objname=eq.name1)
            else:  # ball joint: both anchor sites, world frame
                for site in (eq.name1, eq.name2):
                    s.add_sensor(name=f"pos_{site}", type=mujoco.mjtSensor.mjSENS_FRAMEPOS,
                                 objtype=mujoco.mjtObj.mjOBJ_SITE, objname=site)


def _has_ring(vehicle: Vehicle) -> bool:
    return any(ax.tyre.model == "rigid_ring" for ax in vehicle.axles.values())


def integrator(vehicle: Vehicle):
    """Euler (implicit in joint damping), or implicitfast where a rigid-ring tyre's slip damper
    acts on its near-massless contact patch (see ring.py)."""
    return mujoco.mjtIntegrator.mjINT_IMPLICITFAST if _has_ring(vehicle) else mujoco.mjtIntegrator.mjINT_EULER


def timestep(vehicle: Vehicle) -> float:
    """The model's own time step (s): 0.5 ms; 0.8 ms with a rigid-ring tyre.

    implicitfast costs ~12 us a step more than Euler here (48 against 31 us at nv 63 against
    47), so at 0.5 ms a rigid-ring run is slower than 12x real time; its stiff part (the slip
    damper) is implicit, so the step is set by accuracy: at 0.8 ms the paper test's RMSI is
    1.2-1.4 % (z) and 0.1-0.4 % (x) below a 0.5 ms run, 25 steps fill half an RMSI interval
    (README, "Rigid ring against envelope on the paper's test").
    """
    return RING_TIMESTEP_S if _has_ring(vehicle) else TIMESTEP_S


def spring_reference(axle: Axle, sign: float) -> tuple[float, float]:
    """(ref0, per_n): the linear spring's reference (m) is ref0 + per_n x the preload (N,
    compression) at design; the McPherson strut slide's springref, else the spring tendon's free
    length. The builder and the statics both set it so (bitwise the same model)."""
    k = si_rate(axle.spring.rate_n_per_mm)
    if axle.template.name == "mcpherson":
        return 0.0, -1.0 / k
    lo, up = (si(mirror(axle.hardpoints[p], sign)) for p in ("spring_lower", "spring_upper"))
    return float(np.linalg.norm(up - lo)), 1.0 / k


def static_load(vehicle: Vehicle, axle_name: str, side: str = "left") -> float:
    """Static tyre load (N) of the ``side`` ("left" | "right") wheel of an axle, from rigid
    statics (as statics.corner_loads)."""
    from ridesim.model import statics

    return statics.corner_loads(vehicle)[axle_name[0] + side[0]]


def _quat_between(u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Unit quaternion rotating unit vector u onto v."""
    if u @ v < -1.0 + 1e-12:
        return np.array([0.0, 1.0, 0.0, 0.0])  # half turn about X
    w = np.cross(u, v)
    q = np.array([1.0 + float(u @ v), *w])
    return q / np.linalg.norm(q)


def build_body_only(vehicle: Vehicle, coupling=None):
    """Body alone (core + lumps): for the free-free modal design and check."""
    b = _Builder(vehicle, with_suspension=False, coupling=coupling, preloads=None)
    return b.build(), b


def build(vehicle: Vehicle, preloads: Preloads | None = None, road=None, speed_mps: float = DESIGN_SPEED_MPS,
          textures: bool = True, video: bool = False):
    """Full vehicle spec, builder state (lumps, assets). Preloads None: unloaded springs.
    ``textures``: the road's and the sky's (for rendering only; the physics is the same without).
    ``video``: render.py's model, with parts that are drawn only (model/visuals.py adds the rest)."""
    coupling = None if fe_modal.is_fe(vehicle) else modal_coupling(vehicle)
    b = _Builder(vehicle, with_suspension=True, coupling=coupling, preloads=preloads, road=road, speed_mps=speed_mps,
                 textures=textures, video=video)
    return b.build(), b


_COUPLINGS: dict[str, flexbody.ModalCoupling] = {}


def modal_coupling(vehicle: Vehicle) -> flexbody.ModalCoupling:
    """Tune the lump couplings on the body-only model's mass matrix (from MuJoCo).

    Cached per process on what the body model depends on (body data, sensors, wheel
    centres, the seats' masses its core gives up), so DP perturbations of a study share one coupling.
    """
    key = json.dumps([asdict(vehicle.body), vehicle.sensors,
                      [vehicle.axle(a).hardpoints["wheel_centre"] for a in ("front", "rear")],
                      {p: s.mass_kg for p, s in vehicle.seats.items()}], sort_keys=True)
    if key not in _COUPLINGS:
        _COUPLINGS[key] = _tune_coupling(vehicle)
    return _COUPLINGS[key]


def _tune_coupling(vehicle: Vehicle) -> flexbody.ModalCoupling:
    spec, b = build_body_only(vehicle)
    model = spec.compile()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    m_full = np.zeros((model.nv, model.nv))
    mujoco.mj_fullM(model, data, m_full)
    col = 0 if vehicle.body.flex["target"] == "test" else 1
    target = np.array([row[2 + col] for row in flexbody.TABLE14])
    front, rear = vehicle.axle("front"), vehicle.axle("rear")
    shapes = flexbody.intended_shapes(b.lumps, front.hardpoints["wheel_centre"][0], rear.hardpoints["wheel_centre"][0])
    return flexbody.design(m_full, shapes, target, vehicle.body.flex["damping_ratio"])
