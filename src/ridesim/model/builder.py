"""MjSpec builder: the full vehicle (or the body alone) from a Vehicle, in SI units.

Layout of the generated model (names fixed by the output contract of docs/conventions.md):
- ``chassis``: rigid core of the body on a free joint, pitched so the four design
  contact points touch the road plane z = 0. The body frame is the hardpoint frame
  (X rearward, Y right, Z up), so sites sit at the tables' coordinates / 1000.
- the body's elastic part, by its source (ridesim.bodies: the builder asks it, passing
  itself): lumps ``lump_<name>`` on vertical slides coupled by fixed tendons, or FE node
  bodies tied to modal DOFs. Body-side hardpoints and the sensor sites
  ``sensor_<position>`` are on what its ``mount`` gives each corner and on its sensor points.
- A corner, read off its template's joints (no code per suspension type): a strut (SC)
  is ``<strut>_rod_<c>`` (ball joint at the top mount) -> ``carrier_<c>`` (slide
  ``<strut>_<c>`` along the strut axis, with the coil spring and damper when the spring
  acts along the strut); each arm (SR) is ``<arm>_<c>`` on a hinge along its bush axis,
  joined to the carrier by a ball (connect equality at sites), except that without a
  strut the carrier hangs on the first arm's ball (a ball joint); with neither, the
  carrier has 3 slides and a ball joint; each link (SS) is a spatial tendon held at its
  length by a tendon equality; a spring not on a strut is the spatial tendon
  ``spring_<c>`` from the carrier or an arm to the body.
- Anti-roll bar (any axle that has one): ``arb_lever_<c>`` on a hinge along Y at the
  pivot on each side's mount, the drop link a tendon equality to the arm or carrier, and
  the bar's torsion the fixed tendon ``arb_<axle>`` = lever angle right - left, with the
  bar's rate as its stiffness (no Python callback).
- ``wheel_<c>``: spin hinge on the carrier. Tyre: the axle's tyre model builds it
  (ridesim.tyres: actuator ``tyre_<c>``, fed the road as control by the run): no contact,
  no Python callback, push-only.
"""
from __future__ import annotations

import sys
from dataclasses import dataclass, field

import mujoco
import numpy as np

from ridesim import bodies, powertrain, tyres
from ridesim.model import elements, meshes, solver
from ridesim.model.loads import GRAVITY, static_load
from ridesim.vehicle import bounds
from ridesim.vehicle.reader import Axle, Vehicle, si, si_rate

CORNERS = (("fl", "front", -1.0), ("fr", "front", 1.0), ("rl", "rear", -1.0), ("rr", "rear", 1.0))
TIMESTEP_S = 0.0005  # the body alone (a car: its tyres', timestep())
STRUT_ROD_FRACTION = 0.1  # of the front carrier mass, carried by the strut rod (needs real mass)
EQ_SOLREF = (0.001, 1.0)  # 1 ms time constant: MuJoCo's floor of 2 steps at 0.5 ms
EQ_SOLIMP = (0.9999, 0.9999, 0.001, 0.5, 2.0)
SPEED_GAIN_N_PER_MPS = 20000.0
SERVO_RANGE_MPS = bounds.RUN["speed_kph"][1] / 3.6 + 1.0  # the servo holds every speed a run accepts
DESIGN_SPEED_MPS = 40.0 / 3.6  # what a tyre takes for speed in a generated model (a run sets its own)
SENSOR_POSITIONS = ("driver", "floor", "steering", "vip", "passenger")
# visual only (render.py): camera eye/target offsets from the body CG in the body frame (m)
SIDE_CAMERA = ((0.0, -4.7, 0.6), (0.0, 0.0, -0.15))
THREE_QUARTER_CAMERA = ((-4.5, -4.5, 2.2), (0.0, 0.0, 0.0))
LINK_RGBA = [0.2, 0.45, 0.85, 1]
SPRING_RGBA = [0.9, 0.6, 0.1, 1]
STRUT_SEAT_FRACTION = 0.3  # a spring on the strut: the coil's lower seat, this far from the strut's lower point to its top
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


class _Builder:
    """One MjSpec. ``tuning``: the body alone as its source's tuning measures it (bodies.base.Build)."""

    def __init__(self, vehicle: Vehicle, with_suspension: bool, preloads: Preloads | None, road=None,
                 speed_mps: float = DESIGN_SPEED_MPS, textures: bool = True, video: bool = False, tuning: bool = False):
        self.v = vehicle
        self.textures = textures
        self.video = video  # render.py's model: parts drawn only (coil springs)
        self.spec = mujoco.MjSpec()
        self.with_suspension = with_suspension
        self.tuning = tuning
        self.preloads = preloads or Preloads()
        self.road = road
        self.speed_mps = speed_mps
        self.models = sys.modules[__name__]  # what the body source may call back (bodies.base.Models)
        self.body = bodies.of(vehicle).part(self)
        self.mount_origins_mm: dict[str, np.ndarray] = {}  # mount name -> its origin (mm, body frame)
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
        solver.use_newton(opt)  # a run may step with PGS (solver.choose)
        opt.gravity = [0.0, 0.0, -GRAVITY]
        # nothing collides (the tyres are actuators on the road profile): skip collision
        opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_CONTACT
        s.visual.global_.offwidth = 1920
        s.visual.global_.offheight = 1080
        s.stat.extent = 4.0
        s.stat.center = [3.0, 0.0, 0.5]
        pos, quat = chassis_pose(self.v)
        self._road()
        self.body.world()
        ch = s.worldbody.add_body(name="chassis", pos=pos, quat=quat)
        ch.add_freejoint(name="chassis_free")
        m0, c0, i0 = self.body.core()
        ch.explicitinertial = True
        ch.mass, ch.ipos = m0, c0
        ch.fullinertia = [i0[0, 0], i0[1, 1], i0[2, 2], i0[0, 1], i0[0, 2], i0[1, 2]]
        ch.add_site(name="chassis_cg", pos=si(self.v.body.cg_mm), size=[0.02] * 3)
        self._body_shell(ch)
        self._cameras(ch)
        self.body.add(ch)
        if self.with_suspension:
            for corner, axle_name, sign in CORNERS:
                axle = self.v.axle(axle_name)
                mount = self._mount(axle_name, "left" if sign < 0 else "right", corner)
                self.corner(mount, corner, axle, sign)
            for axle_name in ("front", "rear"):
                if self.v.axle(axle_name).anti_roll_bar is not None:
                    self._anti_roll_bar(axle_name)
            self._speed_actuator()
        self.body.finish()
        powertrain.build(self, ch)  # the powertrain out of the core; in the car, on its mounts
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
        from ridesim import roads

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

    # --- corners -----------------------------------------------------------------------
    def _site(self, body, name: str, world_m: np.ndarray, body_origin_m: np.ndarray):
        body.add_site(name=name, pos=world_m - body_origin_m, size=[0.008] * 3)

    def _hp(self, axle: Axle, name: str, sign: float) -> np.ndarray:
        return si(mirror(axle.hardpoints[name], sign))

    def corner(self, mount, c: str, axle: Axle, sign: float) -> None:
        """One corner under its mount body, from the axle's template joints: the strut (SC) and
        its carrier, else the carrier on the first arm's ball joint or free; each SR arm a body on
        a hinge, joined to the carrier by a ball unless it carries it; each SS link a tendon held
        at its length; the spring/damper on the strut's slide or as a tendon; the wheel."""
        tpl = axle.template
        mount_o = si(self._lump_pos(mount))
        wc = self._hp(axle, "wheel_centre", sign)
        car = self._strut(mount, c, axle, sign, mount_o, wc) if tpl.strut is not None else None
        arms = {j.name: self._arm(mount, c, axle, sign, j, mount_o) for j in tpl.arms}
        on_arm = car is None and bool(arms)  # the carrier hangs on the first arm's ball
        if car is None:
            car = self._carrier_on_arm(c, axle, wc, arms) if on_arm else self._free_carrier(mount, c, axle, mount_o, wc)
        for j in tpl.arms[1:] if on_arm else tpl.arms:
            arm, foot, ball = arms[j.name]
            self._ball_joint(arm, car, j.points[0], c, ball, foot, wc)
        for j in tpl.links:
            self._link(mount, car, c, j, axle, sign, mount_o, wc)
        if not tpl.spring_on_strut:
            on = tpl.hardpoint(tpl.spring_points[0]).attach
            body, origin = (car, wc) if on == "carrier" else arms[on][:2]
            self._spring_tendon(body, origin, mount, mount_o, c, axle, sign)
        self._wheel_and_tyre(car, c, axle, sign, wc)

    def _strut(self, mount, c: str, axle: Axle, sign: float, mount_o: np.ndarray, wc: np.ndarray):
        """SC strut: ``<strut>_rod_<c>`` on a ball joint at the top mount (its bushing slides in front)
        carrying ``carrier_<c>`` on a slide ``<strut>_<c>`` along the strut axis (with the spring and
        damper when the template's spring acts along the strut). Returns the carrier."""
        j, m = axle.template.strut, axle.masses
        low, top = self._hp(axle, j.points[0], sign), self._hp(axle, j.points[1], sign)
        axis = (top - low) / np.linalg.norm(top - low)
        rod = mount.add_body(name=f"{j.name}_rod_{c}", pos=top - mount_o)
        if j.points[1] in axle.bushings:
            elements.bushing_slides(rod, j.points[1], c, axle.bushings[j.points[1]])
        rod.add_joint(name=f"{j.points[1]}_{c}", type=mujoco.mjtJoint.mjJNT_BALL)
        rod_mass = STRUT_ROD_FRACTION * m.carrier_kg
        rod.explicitinertial = True
        rod.mass, rod.ipos, rod.inertia = rod_mass, -0.15 * axis, [0.01, 0.01, 0.002]
        rod.add_geom(type=mujoco.mjtGeom.mjGEOM_CAPSULE, fromto=np.concatenate([[0, 0, 0], -0.25 * axis]),
                     size=[0.012, 0, 0], rgba=[0.8, 0.8, 0.85, 1], contype=0, conaffinity=0, group=1)
        car = rod.add_body(name=f"carrier_{c}", pos=wc - top)
        slide = car.add_joint(name=f"{j.name}_{c}", type=mujoco.mjtJoint.mjJNT_SLIDE, axis=axis, pos=low - wc)
        if axle.template.spring_on_strut:
            slide.stiffness = [si_rate(axle.spring.rate_n_per_mm), 0.0, 0.0]
            slide.damping = [axle.spring.damping_ns_per_m, 0.0, 0.0]
            ref0, per_n = spring_reference(axle, sign)
            slide.springref = ref0 + per_n * self.preloads.spring_n.get(c, 0.0)
            elements.line_elements(self.spec, c, axle, (mujoco.mjtTrn.mjTRN_JOINT, f"{j.name}_{c}", -1.0),
                                   float(np.linalg.norm(top - low)))
        self._carrier_inertial(car, (1.0 - STRUT_ROD_FRACTION) * m.carrier_kg, m.carrier_inertia_kgm2)
        car.add_geom(type=mujoco.mjtGeom.mjGEOM_CAPSULE, fromto=np.concatenate([low - wc, low - wc + 0.3 * axis]),
                     size=[0.025, 0, 0], rgba=[0.3, 0.3, 0.35, 1], contype=0, conaffinity=0, group=1)
        if self.video and axle.template.spring_on_strut:  # the coil spring, seat to top mount (drawn only)
            self._site(car, f"coil_seat_{c}", low + STRUT_SEAT_FRACTION * (top - low), wc)
            self._site(rod, f"coil_top_{c}", top, top)
            coil = self.spec.add_tendon(name=f"coil_{c}", width=0.04, rgba=SPRING_RGBA)
            coil.wrap_site(f"coil_seat_{c}")
            coil.wrap_site(f"coil_top_{c}")
        return car

    def _carrier_on_arm(self, c: str, axle: Axle, wc: np.ndarray, arms: dict):
        """``carrier_<c>`` on the first arm, on a ball joint at that arm's ball; drawn from that
        ball to the other arms' balls. Returns the carrier."""
        j = axle.template.arms[0]
        arm, foot, ball = arms[j.name]
        car = arm.add_body(name=f"carrier_{c}", pos=wc - foot)
        car.add_joint(name=f"{j.points[0]}_{c}", type=mujoco.mjtJoint.mjJNT_BALL, pos=ball - wc)
        self._carrier_inertial(car, axle.masses.carrier_kg, axle.masses.carrier_inertia_kgm2)
        for _, _, other in list(arms.values())[1:]:
            car.add_geom(type=mujoco.mjtGeom.mjGEOM_CAPSULE, fromto=np.concatenate([ball - wc, other - wc]),
                         size=[0.02, 0, 0], rgba=[0.3, 0.3, 0.35, 1], contype=0, conaffinity=0, group=1)
        return car

    def _free_carrier(self, mount, c: str, axle: Axle, mount_o: np.ndarray, wc: np.ndarray):
        """``carrier_<c>`` on three slides and a ball (the links alone hold it). Returns it."""
        car = mount.add_body(name=f"carrier_{c}", pos=wc - mount_o)
        for k, ax in enumerate(np.eye(3)):
            car.add_joint(name=f"carrier_{'xyz'[k]}_{c}", type=mujoco.mjtJoint.mjJNT_SLIDE, axis=ax)
        car.add_joint(name=f"carrier_rot_{c}", type=mujoco.mjtJoint.mjJNT_BALL)
        self._carrier_inertial(car, axle.masses.carrier_kg, axle.masses.carrier_inertia_kgm2)
        return car

    def _spring_tendon(self, body, body_o, mount, mount_o, c: str, axle: Axle, sign: float):
        """Coil-over as a spatial tendon ``spring_<c>`` from ``body`` (origin ``body_o``, m) to the
        mount between the template's spring points, preloaded, with the axle's force elements."""
        lo, up = (self._hp(axle, p, sign) for p in axle.template.spring_points)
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

    def _arm(self, mount, c: str, axle: Axle, sign: float, joint, mount_o: np.ndarray):
        """SR arm ``<joint>_<c>`` on a hinge along its bush axis (origin: the ball's foot on the axis,
        its bushing's slides and cone around the hinge). Returns (body, foot, ball), m."""
        name, part = joint.name, axle.masses.arms[joint.name]
        ball, a, b = (self._hp(axle, p, sign) for p in joint.points)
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
        arm.mass, arm.ipos, arm.inertia = part.kg, 0.5 * (ball - foot), part.inertia_kgm2
        for p in (a, b):
            arm.add_geom(type=mujoco.mjtGeom.mjGEOM_CAPSULE, fromto=np.concatenate([p - foot, ball - foot]),
                         size=[0.012, 0, 0], rgba=LINK_RGBA, contype=0, conaffinity=0, group=1)
        return arm, foot, ball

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

    def _link(self, mount, car, c: str, joint, axle: Axle, sign: float, mount_o, wc):
        """SS link ``<joint>_<c>``: spatial tendon between body and carrier sites, held at its length."""
        name, (p_out, p_in) = joint.name, joint.points
        inner, outer = self._hp(axle, p_in, sign), self._hp(axle, p_out, sign)
        self._site(mount, f"{p_in}_{c}", inner, mount_o)
        self._site(car, f"{p_out}_{c}", outer, wc)
        t = self.spec.add_tendon(name=f"{name}_{c}", width=0.008, rgba=LINK_RGBA)
        t.wrap_site(f"{p_in}_{c}")
        t.wrap_site(f"{p_out}_{c}")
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
        wheel.mass, wheel.ipos = axle.masses.wheel_kg, [0.0, 0.0, 0.0]
        wheel.inertia = axle.masses.wheel_inertia_kgm2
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
        axle.tyre.kind.build(self, car, wheel, c, axle, sign, a)

    # --- what a tyre model asks of the car (ridesim.tyres.base) -----------------------------
    @staticmethod
    def si(mm):
        return si(mm)

    @staticmethod
    def si_rate(n_per_mm: float) -> float:
        return si_rate(n_per_mm)

    def contact_offset(self, axle: Axle, sign: float) -> np.ndarray:
        """The design contact point in the carrier frame (m; origin the wheel centre)."""
        return si(mirror(axle.design_contact_mm, sign) - mirror(axle.hardpoints["wheel_centre"], sign))

    def contact_world(self, axle: Axle, sign: float) -> np.ndarray:
        """The design contact point in world (m), the car at its design pose."""
        pos, quat = chassis_pose(self.v)
        rot = np.zeros(9)
        mujoco.mju_quat2Mat(rot, quat)
        return rot.reshape(3, 3) @ si(mirror(axle.design_contact_mm, sign)) + pos

    def static_load(self, axle: Axle, sign: float) -> float:
        """The corner's static tyre load (N)."""
        return static_load(self.v, axle.position, "left" if sign < 0 else "right")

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
        """What a corner's parts hang on, as the body gives it (a mount lump, an FE body's node stand-in)."""
        mount, origin_mm = self.body.mount(axle_name, side, corner)
        self.mount_origins_mm[mount.name] = origin_mm
        return mount

    def _lump_pos(self, mount) -> np.ndarray:
        """A mount's origin (mm, body frame): the positions of what hangs on it are taken from it."""
        return self.mount_origins_mm[mount.name]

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
        for c, axle_name, _ in CORNERS:
            s.add_sensor(name=f"vel_wheel_{c}", type=mujoco.mjtSensor.mjSENS_FRAMELINVEL,
                         objtype=mujoco.mjtObj.mjOBJ_SITE, objname=f"wheel_centre_{c}")
            s.add_sensor(name=f"wheel_pos_{c}", type=mujoco.mjtSensor.mjSENS_FRAMEPOS,
                         objtype=mujoco.mjtObj.mjOBJ_SITE, objname=f"wheel_centre_{c}",
                         reftype=mujoco.mjtObj.mjOBJ_XBODY, refname="chassis")
            self.v.axle(axle_name).tyre.kind.add_sensors(s, c)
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


def integrator(vehicle: Vehicle):
    """The integrator the car's tyre models need (tyres.stepping: Euler, implicit in joint damping,
    unless a tyre needs more)."""
    name, _ = tyres.stepping(ax.tyre.kind for ax in vehicle.axles.values())
    return getattr(mujoco.mjtIntegrator, f"mjINT_{name.upper()}")


def timestep(vehicle: Vehicle) -> float:
    """The model's own time step (s): its tyre models' (tyres.stepping; 0.5 ms, 0.8 ms with a rigid ring)."""
    return tyres.stepping(ax.tyre.kind for ax in vehicle.axles.values())[1]


def spring_reference(axle: Axle, sign: float) -> tuple[float, float]:
    """(ref0, per_n): the linear spring's reference (m) is ref0 + per_n x the preload (N,
    compression) at design; the strut slide's springref (a spring along the strut), else the
    spring tendon's free length. The builder and the statics both set it so (bitwise the same model)."""
    k = si_rate(axle.spring.rate_n_per_mm)
    if axle.template.spring_on_strut:
        return 0.0, -1.0 / k
    lo, up = (si(mirror(axle.hardpoints[p], sign)) for p in axle.template.spring_points)
    return float(np.linalg.norm(up - lo)), 1.0 / k


def spring_element(axle: Axle, c: str) -> tuple[mujoco.mjtObj, str]:
    """The joint or tendon of corner ``c`` whose spring reference holds the preload: the strut's
    slide (a spring along the strut) or the spring tendon."""
    if axle.template.spring_on_strut:
        return mujoco.mjtObj.mjOBJ_JOINT, f"{axle.template.strut.name}_{c}"
    return mujoco.mjtObj.mjOBJ_TENDON, f"spring_{c}"


def body_points(vehicle: Vehicle) -> dict[str, tuple[str, np.ndarray]]:
    """Body-side hardpoints of every corner and the sensors: key ("fl.strut_top", "sensors.driver")
    -> (label for messages, position in m, body frame)."""
    pts = {}
    for c, axle_name, sign in CORNERS:
        ax = vehicle.axle(axle_name)
        for h in ax.template.hardpoints:
            if h.attach == "body":
                pts[f"{c}.{h.name}"] = (f"axles.{axle_name}.hardpoints.{h.name} ({c} corner)",
                                        si(mirror(ax.hardpoints[h.name], sign)))
    for s in SENSOR_POSITIONS:
        pts[f"sensors.{s}"] = (f"sensors.{s}_mm", si(vehicle.sensors[s]))
    return pts


def _quat_between(u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Unit quaternion rotating unit vector u onto v."""
    if u @ v < -1.0 + 1e-12:
        return np.array([0.0, 1.0, 0.0, 0.0])  # half turn about X
    w = np.cross(u, v)
    q = np.array([1.0 + float(u @ v), *w])
    return q / np.linalg.norm(q)


def build_body_only(vehicle: Vehicle, tuning: bool = False):
    """Body alone (core + its elastic part): for the free-free modal design and check.
    ``tuning``: as the body source's tuning measures it (the lumped body without its couplings)."""
    b = _Builder(vehicle, with_suspension=False, preloads=None, tuning=tuning)
    return b.build(), b


def build(vehicle: Vehicle, preloads: Preloads | None = None, road=None, speed_mps: float = DESIGN_SPEED_MPS,
          textures: bool = True, video: bool = False):
    """Full vehicle spec, builder state (lumps, assets). Preloads None: unloaded springs.
    ``textures``: the road's and the sky's (for rendering only; the physics is the same without).
    ``video``: render.py's model, with parts that are drawn only (model/visuals.py adds the rest)."""
    b = _Builder(vehicle, with_suspension=True, preloads=preloads, road=road, speed_mps=speed_mps,
                 textures=textures, video=video)
    return b.build(), b
