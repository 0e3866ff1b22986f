"""The FE body in MuJoCo: modal coordinates as DOFs (a Ritz basis), the attachment nodes tied to them.

Design (``[body.flex] source = "fe"``; docs/fe-body.md):
- the ``chassis`` core on the free joint carries the FE body's rigid mass, CG and inertia
  (from the FE masses), less 0.01 kg per node body;
- each FE node that carries a body-side hardpoint (or a powertrain mount) is a body
  ``fe_node_<id>`` under the core on up to three slides and three hinges (``FEPart.axes``: x, y, z where a
  part hangs on it or a sensor sits on it too, and the rotations about x, y, z where a part
  hangs on it and the file's shapes turn it; along the tendons that end on it otherwise),
  each with its FE node mass or inertia (at least ``NODE_ELASTIC_MIN_KG`` /
  ``NODE_ELASTIC_MIN_KGM2``) as armature (elastic motion only), held by a tendon equality at
  u = sum_j phi_j(node) q_j along that DOF. Suspension parts hang from these node
  bodies (or end on sites on them), so their forces load the modes through the
  constraints, and the node moves with the body's rigid motion plus its modal one;
- the modal DOFs ``fe_coord_<i>`` (world-hung 1 kg slides along world X; gravity does
  no work on them, as uniform gravity does none on a momentum-free elastic mode) carry
  the rest of the modal mass in Ritz coordinates p, q = T p (``elastic_split``);
- each kept mode j is the fixed tendon ``fe_mode_<id>`` = q_j (mass-weighted over the
  node slides and the modal DOFs, equal to q_j where the equalities hold), stiffness
  w_j^2, damping 2 zeta_j w_j. Kinetic energy q'^T q', stiffness diag(w^2): the
  model's free-free modes are the FE modes;
- a sensor whose node carries nothing else sits on the core; its node's elastic velocity is
  read off the modal DOFs (``FEPart.elastic_tendons``).

Limits: linear, small deflections in the core frame (no geometric stiffening, no
rigid/elastic inertia coupling beyond the linear one); a sensor's node passes its
translation only, a node that only ends links moves only along them (their length
changes to first order), and a part on a joint to the body rides on one node (a McPherson
lower arm's hinge on its nearer bush's node, see ``Mount``); truncated modes are infinitely stiff (modal truncation);
the highest kept mode needs about 20 steps per period for accuracy (100 Hz at 0.5 ms) and
w dt < 2 for stability (``MAX_MODE_HZ_TIMES_DT``).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import mujoco
import numpy as np

from ridesim.bodies import fe_modes
from ridesim.bodies.base import ELASTIC_VELOCITY, MM, Build, Models, Part, body_key, cache_key, core_less
from ridesim.bodies.fe_modes import FEError

if TYPE_CHECKING:
    from ridesim.vehicle.reader import Vehicle

NODE_MASS_KG = 0.01  # each node body (its share is taken from the core; ~1e-5 of a modal mass)
MODE_BODY_KG = 1.0  # each modal DOF p_i (T^T M_r T = I: unit mass in its own coordinate)
# the least elastic mass a node body carries: with less, the implicit step of a damper on it
# errs (docs/fe-body.md: 2 kg gave +3 % RMSI at 0.8 ms against 0.25 ms, 10 kg +0.5 %)
NODE_ELASTIC_MIN_KG = 10.0
# the least elastic inertia of a node's hinge: with 0.05 kg m^2 the built-in car's round trip
# diverged at 0.8 ms (its strut-top and lower-arm bushings turn the node); 0.5 and 5 ran,
# within 0.2 % of the lumped car's RMSI (docs/fe-body.md)
NODE_ELASTIC_MIN_KGM2 = 0.5
MODAL_MASS_FLOOR = 0.2  # the modal DOFs keep at least this share of any kept mode's modal mass
MAX_MODE_HZ_TIMES_DT = 0.25  # a kept mode above 0.25 / dt (500 Hz at 0.5 ms, 312 Hz at 0.8 ms) is refused
AXES = ("x", "y", "z", "rx", "ry", "rz")
ROTATION_SHARE = 1e-9  # a node whose shapes turn it by less than this share of the largest turn gets no hinges
JOINT_DOFS = {mujoco.mjtJoint.mjJNT_SLIDE: 1, mujoco.mjtJoint.mjJNT_HINGE: 1, mujoco.mjtJoint.mjJNT_BALL: 3,
              mujoco.mjtJoint.mjJNT_FREE: 6}


@dataclass(frozen=True)
class Plan:
    """What the builder needs for an FE body (all SI)."""

    fe: fe_modes.FEModes
    kept: fe_modes.KeptModes
    point_node: dict[str, int]  # "fl.strut_top" / "sensors.driver" -> FE node index
    nodes: tuple[int, ...]  # FE node indices that become bodies (file order): those a part or mount uses
    sensor_nodes: tuple[int, ...]  # the nodes that carry only sensors (no body: ``elastic_tendons``)
    mass_kg: float
    cg_m: np.ndarray
    inertia_kgm2: np.ndarray  # about the CG

    def node_name(self, k: int) -> str:
        return f"fe_node_{int(self.fe.node_id[k])}"


def plan(vehicle: Vehicle, models: Models) -> Plan:
    """Read, select and map the FE body of a vehicle (cached per process on what it depends on),
    its modes checked against the model's own time step (``models.timestep``)."""
    timestep_s = models.timestep(vehicle)
    pt = getattr(vehicle, "powertrain", None)
    key = cache_key(body_key(vehicle), {a: vehicle.axle(a).hardpoints for a in ("front", "rear")},
                    vehicle.sensors, vehicle.origin, timestep_s, pt and pt.to_dict())
    if key not in _PLANS:
        points = dict(models.body_points(vehicle))
        for i, m in enumerate(pt.mounts if pt is not None else ()):  # a mount rides on the node near it
            points[f"powertrain.{m.name}"] = (f"powertrain.mounts[{i}].position_mm ({m.name})",
                                              np.asarray(m.position_mm, float) * MM)
        _PLANS[key] = _make_plan(vehicle, points, timestep_s)
    return _PLANS[key]


_PLANS: dict[str, Plan] = {}


def _make_plan(vehicle: Vehicle, points: dict[str, tuple[str, np.ndarray]], timestep_s: float) -> Plan:
    flex, origin = vehicle.body.flex, vehicle.origin
    fe = fe_modes.read(flex)
    kept = fe_modes.select(fe, flex, origin)
    fe_modes.check_normalisation(fe, kept)
    top = MAX_MODE_HZ_TIMES_DT / timestep_s
    if kept.freq_hz.max() > top:
        j = int(np.argmax(kept.freq_hz))
        raise FEError(f"{origin}: body.flex: mode {kept.mode_id[j]} at {kept.freq_hz[j]:.0f} Hz is above {top:.0f} Hz, "
                      f"more than the {timestep_s * 1e3:g} ms time step can integrate; keep fewer modes (modes or "
                      "max_hz)")
    m, cg, inertia = fe_modes.body_of(fe, vehicle.body, getattr(vehicle, "powertrain", None), origin)
    by_id = {f"{g}.{k}": nid for g, table in flex.nodes.items() for k, nid in table.items()}
    unknown = sorted(set(by_id) - set(points))
    if unknown:
        group, name = unknown[0].split(".", 1)
        allowed = sorted(k.split(".", 1)[1] for k in points if k.startswith(group + "."))
        raise FEError(f"{origin}: body.flex.nodes.{unknown[0]}: not a body-side point of that group; expected one of "
                      f"{', '.join(allowed)}")
    point_node = fe_modes.map_points(fe, points, by_id, flex.node_tolerance_mm, origin, optional=("powertrain.",))
    used = {k for key, k in point_node.items() if not key.startswith("sensors.")}
    sensor_nodes = tuple(sorted(set(point_node.values()) - used))
    return Plan(fe, kept, point_node, tuple(sorted(used)), sensor_nodes, m, cg, inertia)


def node_shapes(kept: fe_modes.KeptModes, axes: dict[int, np.ndarray]) -> np.ndarray:
    """Phi_a (n_dofs x k): the kept modes' motion along every node DOF (m on a slide, rad on a
    hinge), in the order of ``axes`` (node index -> DOF rows [axis, 0] for a slide, [0, axis]
    for a hinge, body frame)."""
    return np.vstack([a @ kept.phi[:, k, :].T for k, a in axes.items()])


def elastic_split(p: Plan, axes: dict[int, np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """Share the kept modes' kinetic energy between the node bodies and the modal DOFs.

    Each node body carries its FE node mass m_a (at least ``NODE_ELASTIC_MIN_KG``) in its
    elastic motion along its slides, and its FE inertia about each hinge axis (at least
    ``NODE_ELASTIC_MIN_KGM2``) on its hinges (as armature, so none of it moves with the rigid body: the core keeps the rigid mass),
    scaled by s <= 1 where that would leave a modal DOF less than ``MODAL_MASS_FLOOR`` of
    a modal mass. The modal DOFs carry the rest, M_r = I - s Phi_a^T diag(m_a) Phi_a, in
    coordinates p with q = T p and T^T M_r T = I (a Ritz step in the kept basis), so the
    model's kinetic energy is q'^T q' and its free-free modes are the FE modes exactly.
    A node body with real mass is what lets a damper on it act implicitly (implicitfast,
    the rigid ring) without the growing mode that 0.01 kg nodes under 2.4 kN s/m gave.
    Returns (armature per DOF in kg or kg m^2, T)."""
    m_a = np.concatenate([_dof_inertia(p, k, a) for k, a in axes.items()])
    phi_a = node_shapes(p.kept, axes)
    carried = phi_a.T @ (m_a[:, None] * phi_a)
    top = float(np.linalg.eigvalsh(carried).max())
    scale = min(1.0, (1.0 - MODAL_MASS_FLOOR) / top) if top > 0 else 1.0
    lam, vec = np.linalg.eigh(np.eye(len(p.kept.mode_id)) - scale * carried)
    return scale * m_a, vec / np.sqrt(lam)


def _dof_inertia(p: Plan, k: int, rows: np.ndarray) -> np.ndarray:
    """Node k's elastic inertia along each DOF row: its FE mass on a slide (kg, at least
    NODE_ELASTIC_MIN_KG), its FE inertia about the axis on a hinge (kg m^2, at least
    NODE_ELASTIC_MIN_KGM2)."""
    return np.array([max(p.fe.mass_kg[k], NODE_ELASTIC_MIN_KG) if np.any(r[:3]) else
                     max(float(r[3:] @ p.fe.inertia_kgm2[k] @ r[3:]), NODE_ELASTIC_MIN_KGM2) for r in rows])


# --- the builder's part ----------------------------------------------------------------
def point_masses(p: Plan) -> tuple[np.ndarray, np.ndarray]:
    """Masses (kg) and positions (m) of the node bodies (taken out of the core)."""
    return np.full(len(p.nodes), NODE_MASS_KG), p.fe.xyz_m[list(p.nodes)]


@dataclass(eq=False)
class FEPart(Part):
    """The FE body in one spec: the modal DOFs before the chassis, the node bodies under it,
    their slides, modes and equalities once the car hangs on them."""

    b: Build
    plan: Plan | None = None  # set by world()
    node_bodies: dict[int, mujoco.MjsBody] = field(default_factory=dict)
    node_axes: dict[int, np.ndarray] = field(default_factory=dict)  # FE node -> its slide axes (rows), by finish()
    coords: np.ndarray | None = None  # q = coords @ p (elastic_split), by finish()
    chassis: Any = None  # the core body, by add()

    def world(self) -> None:
        """The modal DOFs ``fe_coord_<i>``: world-hung 1 kg slides along world X (added before
        the chassis: their DOFs come first; measured, the step costs the same either way)."""
        self.plan = plan(self.b.v, self.b.models)
        for i in range(len(self.plan.kept.mode_id)):
            body = self.b.spec.worldbody.add_body(name=f"fe_coord_{i + 1}")
            body.add_joint(name=f"fe_coord_{i + 1}", type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[1, 0, 0])
            body.explicitinertial = True
            body.mass, body.ipos, body.inertia = MODE_BODY_KG, [0.0, 0.0, 0.0], [1e-3] * 3

    def core(self):
        p = self.plan
        return core_less(self.b.v, p.mass_kg, p.cg_m, p.inertia_kgm2, *point_masses(p))

    def host(self, key: str, pos_m: np.ndarray):
        """The point's FE node body; the core where no FE node lies within node_tolerance_mm."""
        k = self.plan.point_node.get(key)
        return self.chassis if k is None else self.node_bodies[k]

    def add(self, ch) -> None:
        """Node bodies under the core (their slides come in ``finish``); sensor sites on theirs, or
        on the core where the sensor's node carries nothing else (``elastic_tendons``)."""
        p = self.plan
        self.chassis = ch
        for k in p.nodes:
            body = ch.add_body(name=p.node_name(k), pos=p.fe.xyz_m[k])
            body.explicitinertial = True
            body.mass, body.ipos, body.inertia = NODE_MASS_KG, [0.0, 0.0, 0.0], [1e-6] * 3
            body.add_geom(type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[0.02, 0, 0], rgba=[0.2, 0.8, 0.9, 1],
                          contype=0, conaffinity=0, group=2)
            self.node_bodies[k] = body
        for s, pos_mm in self.b.v.sensors.items():
            k = p.point_node[f"sensors.{s}"]
            on = self.node_bodies.get(k, ch)
            on.add_site(name=f"sensor_{s}", pos=np.asarray(pos_mm, float) * MM - (0.0 if on is ch else p.fe.xyz_m[k]),
                        size=[0.02] * 3, rgba=[0.1, 0.9, 0.1, 1])

    def mount(self, axle_name: str, side: str, corner: str):
        return Mount(self, self.b.spec.body("chassis"), corner), np.zeros(3)  # positions in the core frame

    def finish(self) -> None:
        """The node slides (``axes``; the body alone takes the full car's), the kept modal
        coordinates as fixed tendons ``fe_mode_<id>`` = q_j = sum_i T_ji p_i over the modal
        DOFs (stiffness w_j^2, damping 2 zeta_j w_j), and the node equalities u = Phi_a T p."""
        b, p = self.b, self.plan
        s, kept = b.spec, p.kept
        axes = self.axes() if b.with_suspension else b.models.build(b.v, textures=False)[1].body.node_axes
        armature, coords = elastic_split(p, axes)
        self.node_axes, self.coords = axes, coords
        phi_a = node_shapes(kept, axes)
        # q = Phi_a^T A u + M_r T p where the node equalities hold (Phi_a^T A Phi_a + M_r = I):
        # the mass-weighted modal coordinate, whose unconstrained inverse inertia is 1 as the
        # constrained one is, so implicit modal damping sees the modal mass, not M_r alone
        m_r = np.linalg.inv(coords @ coords.T)
        on_nodes, on_coords = (armature[:, None] * phi_a).T, m_r @ coords
        slides = [n for k, rows in axes.items() for n in slide_names(p, k, rows)]
        for j, mid in enumerate(kept.mode_id):
            w = 2 * np.pi * kept.freq_hz[j]
            t = s.add_tendon(name=f"fe_mode_{mid}")
            t.stiffness, t.damping, t.springlength = [w**2, 0.0, 0.0], [2 * kept.damping_ratio[j] * w, 0.0, 0.0], [0, 0]
            for i, coef in enumerate(on_coords[j]):
                t.wrap_joint(f"fe_coord_{i + 1}", float(coef))
            for name, coef in zip(slides, on_nodes[j]):
                if coef != 0.0:
                    t.wrap_joint(name, float(coef))
        shapes = phi_a @ coords
        row = 0
        for k, rows in axes.items():
            for name, axis in zip(slide_names(p, k, rows), rows):
                hinge = not np.any(axis[:3])
                self.node_bodies[k].add_joint(name=name, axis=axis[3:] if hinge else axis[:3],
                                              type=mujoco.mjtJoint.mjJNT_HINGE if hinge else mujoco.mjtJoint.mjJNT_SLIDE,
                                              armature=float(armature[row]))
                t = s.add_tendon(name=name)
                t.wrap_joint(name, 1.0)
                for i, coef in enumerate(shapes[row]):
                    if coef != 0.0:
                        t.wrap_joint(f"fe_coord_{i + 1}", -float(coef))
                eq = s.add_equality(name=name, type=mujoco.mjtEq.mjEQ_TENDON, objtype=mujoco.mjtObj.mjOBJ_TENDON,
                                    name1=name)
                eq.solref, eq.solimp = b.models.EQ_SOLREF, b.models.EQ_SOLIMP
                row += 1
        self.elastic_tendons()

    def elastic_tendons(self) -> None:
        """A sensor whose node carries nothing else rides on the core, its node's elastic
        translation (body axes) read off the modal DOFs: fixed tendons
        ``elastic_<sensor>_x|y|z`` = sum_i (Phi_node T)_i p_i and their rates as sensors
        ``elastic_vel_<sensor>_x|y|z`` (ride.run adds them to the site's velocity). No node
        body, slides or equalities: on the beam-frame car 15 DOFs and 15 constraint rows fewer,
        the step 11 % cheaper."""
        p, s = self.plan, self.b.spec
        for name in self.b.v.sensors:
            k = p.point_node[f"sensors.{name}"]
            if k not in p.sensor_nodes:
                continue
            shapes = p.kept.phi[:, k, :3].T @ self.coords  # node translation (3) per modal DOF
            for axis, row in zip("xyz", shapes):
                t = s.add_tendon(name=f"elastic_{name}_{axis}")
                for i, coef in enumerate(row):
                    if coef != 0.0:
                        t.wrap_joint(f"fe_coord_{i + 1}", float(coef))
                s.add_sensor(name=ELASTIC_VELOCITY.format(point=name, axis=axis), type=mujoco.mjtSensor.mjSENS_TENDONVEL,
                             objtype=mujoco.mjtObj.mjOBJ_TENDON, objname=t.name)

    def axes(self) -> dict[int, np.ndarray]:
        """The DOFs of each node body as rows (6 columns: [axis, 0] a slide, [0, axis] a hinge;
        body frame), from what the built car hangs on it.

        x, y, z slides for a node that carries a sensor, a powertrain mount, or a part on fewer
        than six joint DOFs or on bushing springs (strut rod, arm, bar lever: they ride on its motion; a five-link
        carrier on three free slides and a ball does not, ``_rides_free``), and x, y, z hinges
        too where such a part hangs on it and the file's shapes turn the node: the part turns
        with it (a bushing at an offset from its node strains with the node's rotation); for a
        node that only ends spatial tendons (SS links, coil-overs), slides along the span of
        their design directions: a tendon's length changes, to first order, only with the
        node's motion along it (one slide for one link). A node nothing uses gets none (it
        rides on the core). Fewer DOFs, fewer node equalities: the constraint solve is what an
        FE car's step costs."""
        b, p = self.b, self.plan
        names = {body.name: k for k, body in self.node_bodies.items()}
        dirs: dict[int, list[np.ndarray]] = {k: [] for k in self.node_bodies}
        for t in b.spec.tendons:
            sites = [w.target for w in t.path if w.type == mujoco.mjtWrap.mjWRAP_SITE]
            if len(sites) != 2:
                continue
            pos = [np.array(st.pos) + np.array(st.parent.pos) + b._body_origin(st.parent) for st in sites]
            for i, st in enumerate(sites):
                if st.parent.name in names:
                    d = pos[1 - i] - pos[i]
                    dirs[names[st.parent.name]].append(d / np.linalg.norm(d))
        sensors = {p.point_node[f"sensors.{s}"] for s in b.v.sensors}
        rot = np.abs(p.kept.phi[:, :, 3:]).max(axis=(0, 2))
        turns = rot > ROTATION_SHARE * max(float(rot.max()), 1e-300)
        out = {}
        mounts = {k for key, k in p.point_node.items() if key.startswith("powertrain.")}
        for k in p.nodes:
            carries = k in mounts or not all(_rides_free(c) for c in self.node_bodies[k].bodies)
            if carries and turns[k]:
                out[k] = np.eye(6)
            elif carries or k in sensors:
                out[k] = np.eye(6)[:3]
            elif dirs[k]:
                _, sv, vt = np.linalg.svd(np.array(dirs[k]))
                along = vt[: int(np.sum(sv > 1e-3 * sv[0]))]
                out[k] = np.hstack([along, np.zeros_like(along)])
        return out


def _rides_free(body) -> bool:
    """A child whose joints free it fully (six DOFs) and pass no force (no stiffness, damping,
    friction or armature on them: a five-link carrier, not a strut rod on bushing slides):
    its parent's motion is only its coordinates' origin, no load on the parent."""
    joints = list(body.joints)
    return sum(JOINT_DOFS[j.type] for j in joints) >= 6 and not any(
        np.any(j.stiffness) or np.any(j.damping) or j.frictionloss or j.armature for j in joints)


class Mount:
    """Stands in for a corner's mount lump on an FE body, so a corner builder needs no FE code.

    What the builder puts on the mount (positions in the core frame) goes to a node body:
    a site or a part (strut rod, lower arm, five-link carrier, ...) to the node of the
    corner's body-side hardpoint nearest to it, so a site at a hardpoint lands on that
    hardpoint's own node and a hinged arm on the node of its nearer bush. Anything else
    (``add_geom``, ...) goes to the core.
    """

    def __init__(self, part: FEPart, core, corner: str):
        self.name = f"fe_mount_{corner}"
        self._core = core
        p = part.plan
        keys = [k for k in p.point_node if k.startswith(corner + ".")]
        self._nodes = [p.point_node[k] for k in keys]
        points = part.b.models.body_points(part.b.v)
        self._points = np.array([points[k][1] for k in keys])
        self._bodies, self._xyz = part.node_bodies, p.fe.xyz_m

    def _node(self, pos):
        k = self._nodes[int(np.argmin(np.linalg.norm(self._points - np.asarray(pos), axis=1)))]
        return k, self._bodies[k], self._xyz[k]

    def add_body(self, *, pos, **kw):
        _, body, origin = self._node(pos)
        return body.add_body(pos=np.asarray(pos) - origin, **kw)

    def add_site(self, *, pos, **kw):
        _, body, origin = self._node(pos)
        return body.add_site(pos=np.asarray(pos) - origin, **kw)

    def __getattr__(self, name):
        return getattr(self._core, name)


def slide_names(p: Plan, k: int, rows: np.ndarray) -> list[str]:
    """``fe_node_<id>_x|y|z`` (slides) and ``_rx|ry|rz`` (hinges) on the body axes, else
    ``fe_node_<id>_1|2|3`` (slides along tendons)."""
    tags = AXES if len(rows) in (3, 6) and np.allclose(rows, np.eye(6)[: len(rows)]) else "123"
    return [f"{p.node_name(k)}_{tags[i]}" for i in range(len(rows))]
