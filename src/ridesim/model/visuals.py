"""Visual-only parts of a run's render model: a car-shaped body, seats and sensor marks, treaded
tyres, the road surface as driven and its obstacle. Nothing here has mass or contact.

The run model that ``simulate`` steps is never touched: ``dress`` adds these parts to a spec
built exactly as the run's (``builder.build``), so the render model has the run's DOFs, state
size and numbers; only what is drawn differs. Every added geom has ``contype = conaffinity =
0`` and sits on a body with an explicit inertial (MuJoCo ignores geom mass there).

The body shell is made from the car's own points (body frame, mm): its length from the
body's points (lumps or FE nodes, hardpoints, sensors) with an overhang of at least 2.2 / 2.6
tyre radii, its width from the wheel centres and tyre width, the beltline from the highest
body-side hardpoint (the strut tops), the roof 0.93 m above the highest seat sensor, the
windscreen and the rear window from the driver's and the VIP (rear) seat, wheel arches around
the wheel centres. Or the user's own mesh: ``[body.visual] mesh = "body.stl"`` (STL, OBJ,
glTF/GLB, PLY, through trimesh) in the vehicle frame, ``units = "mm"`` (default) or ``"m"``.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import mujoco
import numpy as np

from ridesim import powertrain
from ridesim.errors import UserError
from ridesim.seats import layout as seat
from ridesim.vehicle.reader import si

PAINT_RGBA = (0.16, 0.33, 0.62, 0.72)  # see-through paint: the suspension shows through the shell
GLASS_RGBA = (0.35, 0.42, 0.50, 0.5)
TRIM_RGBA = (0.10, 0.10, 0.11, 1.0)
SEAT_RGBA = (0.55, 0.35, 0.22, 1.0)
SENSOR_RGBA = (0.1, 0.95, 0.2, 1.0)
CLEAT_RGBA = (0.95, 0.55, 0.05, 1.0)
GROUND_RGBA = (0.32, 0.40, 0.28, 1.0)
TYRE_RGBA = (0.07, 0.07, 0.075, 1.0)
SHELL_GEOMS = ("shell_body", "shell_glass", "shell_roof")  # drawn deformed by --exaggerate
HIDDEN_GROUP = 2  # the renderer hides this group: the run model's plain shell, plane and lumps
SEATS = seat.POSITIONS  # sensors on a seat (docs/conventions.md: their coordinates are ours)
ROAD_DX_M = 0.005  # road surface sampling before decimation (a 10 mm cleat keeps its edges)
MAX_ROAD_ROWS = 3000
ROAD_HALF_WIDTH_M = 2.2
MESH_SIZE_RATIO = (0.5, 2.0)  # a user mesh's length against the car's (wheelbase + overhangs)


class VisualError(UserError):
    """A body mesh that cannot be read or does not fit the car."""


# --- the car shell from its own points --------------------------------------------------
@dataclass(frozen=True)
class CarShape:
    """Key dimensions of the shell (m, body frame: X rearward, Y right, Z up)."""

    x_front: float
    x_rear: float
    half_width: float
    wheels: tuple  # ((x, z, arch radius), ...) front then rear
    ground: tuple  # (x0, z0, x1, z1): the road line under the car at design
    belt: float
    nose: float
    roof: float
    x_screen: float  # windscreen base
    x_roof_front: float
    x_roof_rear: float
    x_backlight: float  # rear window base

    def ground_z(self, x):
        x0, z0, x1, z1 = self.ground
        return z0 + (np.asarray(x) - x0) * (z1 - z0) / (x1 - x0)


def car_shape(vehicle, body_points_mm: np.ndarray) -> CarShape:
    """The shell's dimensions from the car's points (``body_points_mm``: lumps or FE nodes, N x 3)."""
    f, r = vehicle.axle("front"), vehicle.axle("rear")
    hps = np.array([p for ax in (f, r) for p in ax.hardpoints.values()], float)
    sensors = {k: np.asarray(p, float) for k, p in vehicle.sensors.items()}
    pts = np.vstack([hps, np.asarray(body_points_mm, float).reshape(-1, 3), list(sensors.values())])
    wf, wr = np.asarray(f.hardpoints["wheel_centre"], float), np.asarray(r.hardpoints["wheel_centre"], float)
    rf, rr = f.tyre.free_radius_mm, r.tyre.free_radius_mm
    x_front = min(pts[:, 0].min() - 150.0, wf[0] - 2.2 * rf)
    x_rear = max(pts[:, 0].max() + 150.0, wr[0] + 2.6 * rr)
    half_width = max(wf[1], wr[1]) + 0.5 * max(f.tyre.width_mm, r.tyre.width_mm) + 25.0
    cf, cr = np.asarray(f.design_contact_mm, float), np.asarray(r.design_contact_mm, float)
    body_side = [p for ax in (f, r) for n, p in ax.hardpoints.items() if n.endswith(("_top", "_inner", "_upper"))]
    belt = max(max(p[2] for p in body_side) + 60.0, wf[2] + 1.6 * rf)
    seat_z = max(sensors[s][2] for s in SEATS if s in sensors)
    driver = sensors.get("driver", 0.5 * (wf + wr))
    rear_seat = sensors.get("vip", driver + [900.0, 0.0, 0.0])
    mm = 1e-3
    return CarShape(
        x_front * mm, x_rear * mm, half_width * mm,
        ((wf[0] * mm, wf[2] * mm, (rf + 45.0) * mm), (wr[0] * mm, wr[2] * mm, (rr + 45.0) * mm)),
        (cf[0] * mm, cf[2] * mm, cr[0] * mm, cr[2] * mm),
        belt * mm, (wf[2] + 0.8 * rf) * mm, (seat_z + 930.0) * mm,
        (driver[0] - 1050.0) * mm, (driver[0] - 380.0) * mm, (rear_seat[0] + 200.0) * mm,
        min((rear_seat[0] + 900.0), x_rear - 700.0) * mm)


def _ease(a: float, b: float, s: np.ndarray) -> np.ndarray:
    """Smooth step from a (s <= 0) to b (s >= 1)."""
    s = np.clip(s, 0.0, 1.0)
    return a + (b - a) * (3 * s * s - 2 * s * s * s)


def _tube(xs: np.ndarray, bottom: np.ndarray, top: np.ndarray, w_bottom: np.ndarray, w_top: np.ndarray,
          n_ring: int = 40, power: float = 5.0):
    """A closed tube of superelliptic sections along X: at each station the section spans
    bottom..top (z) and is w_bottom wide at its foot, w_top at its crown (half widths, m)."""
    ang = np.linspace(0.0, 2 * np.pi, n_ring, endpoint=False)
    c, s = np.cos(ang), np.sin(ang)
    ey = np.sign(c) * np.abs(c) ** (2.0 / power)
    ez = np.sign(s) * np.abs(s) ** (2.0 / power)
    zc, h = 0.5 * (bottom + top), 0.5 * (top - bottom)
    frac = 0.5 * (1.0 + ez)  # 0 at the foot, 1 at the crown
    w = w_bottom[:, None] + (w_top - w_bottom)[:, None] * frac[None, :]
    y = w * ey[None, :]
    z = zc[:, None] + h[:, None] * ez[None, :]
    x = np.repeat(xs[:, None], n_ring, axis=1)
    verts = np.stack([x, y, z], axis=-1).reshape(-1, 3)
    faces = []
    n = len(xs)
    for i in range(n - 1):
        a, b = i * n_ring, (i + 1) * n_ring
        for j in range(n_ring):
            k = (j + 1) % n_ring
            faces += [(a + j, b + j, b + k), (a + j, b + k, a + k)]
    centre = len(verts)  # caps: fans to the end stations' centres
    verts = np.vstack([verts, [xs[0], 0.0, zc[0]], [xs[-1], 0.0, zc[-1]]])
    for j in range(n_ring):
        k = (j + 1) % n_ring
        faces += [(centre, k, j), (centre + 1, (n - 1) * n_ring + j, (n - 1) * n_ring + k)]
    return verts, np.array(faces, dtype=np.int32)


def shell_parts(shape: CarShape) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """{"shell_body", "shell_glass", "shell_roof"}: (vertices m, faces) in the body frame."""
    L = shape.x_rear - shape.x_front
    xs = np.linspace(shape.x_front, shape.x_rear, 220)
    u = (xs - shape.x_front) / L
    plan = np.sqrt(np.clip(1.0 - np.abs(2.0 * u - 1.0) ** 7, 0.0, 1.0)) ** 0.5  # rounded nose and tail
    W = shape.half_width * np.maximum(plan, 0.02)
    g = shape.ground_z(xs)
    bottom = g + 0.17 + 0.10 * np.clip(1.0 - np.minimum(u, 1 - u) / 0.08, 0.0, 1.0)
    for xw, zw, ra in shape.wheels:  # the arches
        d = np.abs(xs - xw)
        inside = d < ra
        bottom[inside] = np.maximum(bottom[inside], zw + np.sqrt(ra * ra - d[inside] ** 2))
    hood = _ease(shape.nose, shape.belt - 0.03, ((xs - shape.x_front) / max(shape.x_screen - shape.x_front, 1e-3))
                 ** 0.6)
    deck = _ease(shape.belt, shape.belt - 0.07, (xs - shape.x_backlight) / max(shape.x_rear - shape.x_backlight, 1e-3))
    top = np.where(xs < shape.x_screen, hood, np.where(xs > shape.x_backlight, deck, shape.belt))
    end = np.clip(1.0 - np.minimum(u, 1 - u) / 0.05, 0.0, 1.0)  # bumpers: round the ends in height too
    top = top - 0.12 * end ** 2
    parts = {"shell_body": _tube(xs, bottom, top, W, 0.93 * W)}
    # greenhouse: windscreen, roof, rear window
    xg = np.linspace(shape.x_screen, shape.x_backlight, 120)
    rise = np.where(xg < shape.x_roof_front, (xg - shape.x_screen) / (shape.x_roof_front - shape.x_screen),
                    np.where(xg > shape.x_roof_rear,
                             (shape.x_backlight - xg) / (shape.x_backlight - shape.x_roof_rear), 1.0))
    rise = np.sin(0.5 * np.pi * np.clip(rise, 0.0, 1.0)) ** 1.3
    roof = shape.belt - 0.01 + (shape.roof - shape.belt + 0.01) * np.maximum(rise, 1e-3)
    wg = np.interp(xg, xs, W) * 0.9
    parts["shell_glass"] = _tube(xg, np.full_like(xg, shape.belt - 0.03), roof, wg, 0.74 * wg)
    keep = rise > 0.9
    xr = xg[keep]
    parts["shell_roof"] = _tube(xr, roof[keep] - 0.09, roof[keep] + 0.012, 0.80 * wg[keep], 0.72 * wg[keep])
    return parts


def pillars(shape: CarShape, v: np.ndarray) -> list[tuple[np.ndarray, np.ndarray, float]]:
    """A, B and C pillars of each side: (from, to, radius) in m, on the edge of the greenhouse
    (``v``: shell_parts' glass vertices)."""
    out = []
    for side in (-1.0, 1.0):
        def edge(x, z):  # the greenhouse's side at (x, z)
            near = v[np.abs(v[:, 0] - x) < 0.03]
            near = near[np.sign(near[:, 1]) == side]
            k = np.argmin(np.abs(near[:, 2] - z))
            return np.array([x, near[k, 1], z])

        belt, roof = shape.belt, shape.roof - 0.03
        out.append((edge(shape.x_screen + 0.06, belt), edge(shape.x_roof_front, roof), 0.022))
        xb = 0.5 * (shape.x_roof_front + shape.x_roof_rear) - 0.05
        out.append((edge(xb, belt), edge(xb, roof), 0.028))
        out.append((edge(shape.x_backlight - 0.12, belt), edge(shape.x_roof_rear, roof), 0.05))
    return out


# --- a user's mesh -----------------------------------------------------------------------
MAX_MESH_BYTES = 512 * 2 ** 20


def user_shell(vehicle) -> tuple[np.ndarray, np.ndarray]:
    """The vehicle file's ``[body.visual] mesh`` (vehicle frame, its ``units``): (vertices m, faces),
    after checks (VisualError, naming the key): it is a file that reads as triangles with finite
    vertices, and its length in X is 0.5..2 times the car's (wheelbase and overhangs: the units)."""
    visual = vehicle.body.visual
    path, units = Path(visual.mesh), visual.units
    key = f"{vehicle.origin}: body.visual.mesh"
    if not path.is_file():
        raise VisualError(f"{key}: no file {str(path)!r} (or not a regular file); expected an STL, OBJ, glTF/GLB "
                          "or PLY mesh")
    st = path.stat()
    if st.st_size > MAX_MESH_BYTES:
        raise VisualError(f"{key}: {str(path)!r} is {st.st_size / 2 ** 20:.0f} MiB; expected at most "
                          f"{MAX_MESH_BYTES // 2 ** 20} MiB (a visual mesh: decimate it)")
    verts, faces = _read_mesh(str(path), st.st_mtime_ns, st.st_size, key)
    verts = verts * (1e-3 if units == "mm" else 1.0)
    length = float(np.ptp(verts[:, 0]))
    shape = car_shape(vehicle, np.zeros((0, 3)))
    car = shape.x_rear - shape.x_front
    lo, hi = MESH_SIZE_RATIO
    if not lo * car <= length <= hi * car:
        raise VisualError(f"{key}: {str(path)!r} is {length:.4g} m long in X with units = {units!r}, the car "
                          f"{car:.2f} m; expected {lo:g}..{hi:g} times the car's length (wrong units? set "
                          "[body.visual] units = \"mm\" or \"m\"; the mesh is in the vehicle frame, X rearward)")
    return verts, faces


@lru_cache(maxsize=4)
def _read_mesh(path: str, mtime_ns: int, size: int, key: str) -> tuple[np.ndarray, np.ndarray]:
    """(vertices as in the file, faces) through trimesh, once per file version."""
    import trimesh

    try:
        loaded = trimesh.load(path, force="mesh")
        verts, faces = np.asarray(loaded.vertices, float), np.asarray(loaded.faces, np.int32)
    except Exception as e:  # noqa: BLE001 - any reader failure is a broken file
        why = " ".join(str(e).split())[:120] or type(e).__name__
        raise VisualError(f"{key}: {path!r} cannot be read as a mesh ({why}); expected an STL, OBJ, "
                          "glTF/GLB or PLY mesh") from None
    if faces.ndim != 2 or len(faces) == 0 or len(verts) < 3 or not np.all(np.isfinite(verts)):
        raise VisualError(f"{key}: {path!r} holds no triangles with finite vertices; expected a mesh of the body")
    verts.setflags(write=False)
    return verts, faces


def check(vehicle) -> None:
    """Refuse a vehicle whose visual parts cannot be drawn (its mesh), before any run."""
    if vehicle.body.visual is not None:
        user_shell(vehicle)


# --- wheels -------------------------------------------------------------------------------
@lru_cache(maxsize=8)
def tread_tyre(radius_m: float, width_m: float, blocks: int = 36) -> tuple[np.ndarray, np.ndarray]:
    """A tyre around the Y (spin) axis with ``blocks`` tread blocks and grooves (6 mm deep) on its
    crown, so that spin shows: (vertices m, faces)."""
    tube = 0.5 * width_m
    n_t, n_p = 8 * blocks, 20
    th = np.arange(n_t) * 2 * np.pi / n_t
    ph = np.arange(n_p) * 2 * np.pi / n_p
    groove = ((np.arange(n_t) % 8) < 2)  # a quarter of each pitch is groove
    crown = np.cos(ph) > 0.55  # the tread band
    r_major = radius_m - tube
    depth = np.where(groove[:, None] & crown[None, :], -0.006, 0.0)
    rho = r_major + (tube + depth) * np.cos(ph)[None, :]  # distance from the axle
    x = rho * np.cos(th)[:, None]
    z = rho * np.sin(th)[:, None]
    y = np.broadcast_to(0.8 * tube * np.sin(ph)[None, :] * np.ones((n_t, 1)), x.shape)
    verts = np.stack([x, y, z], axis=-1).reshape(-1, 3)
    i, j = np.meshgrid(np.arange(n_t), np.arange(n_p), indexing="ij")
    a, b = i * n_p + j, ((i + 1) % n_t) * n_p + j
    c, d = ((i + 1) % n_t) * n_p + (j + 1) % n_p, i * n_p + (j + 1) % n_p
    faces = np.concatenate([np.stack([a, b, c], -1).reshape(-1, 3), np.stack([a, c, d], -1).reshape(-1, 3)])
    return verts, faces.astype(np.int32)


# --- road ----------------------------------------------------------------------------------
def road_surface(road, x0: float, u0: float, u1: float, half_width: float = ROAD_HALF_WIDTH_M):
    """The road as driven, u0..u1 m from the start (world x = x0 - u): (vertices, faces, texcoords).

    Each track's profile across its half of the road (an OpenCRG road's lateral profile at
    every lateral position), sampled every 5 mm and thinned where it is straight, so a cleat
    or a pothole keeps its edges; texture coordinates in metres / 2 (one checker pair per 2 m).
    """
    u = np.arange(u0, u1 + ROAD_DX_M, ROAD_DX_M)
    ys = np.array([-half_width, -1.4, -0.95, -0.75, -0.55, -0.1, 0.1, 0.55, 0.75, 0.95, 1.4, half_width])
    h = np.stack([road.height(u, "left" if y < 0 else "right", half_track_m=abs(y)) for y in ys], axis=1)
    curv = np.abs(h[2:] - 2 * h[1:-1] + h[:-2]).max(axis=1)
    keep = np.zeros(len(u), bool)
    keep[[0, -1]] = True
    keep[1:-1] = curv > 1e-7
    if keep.sum() > MAX_ROAD_ROWS:  # a rough road: even spacing
        keep[:] = False
        keep[np.linspace(0, len(u) - 1, MAX_ROAD_ROWS).astype(int)] = True
    u, h = u[keep], h[keep]
    n, m = h.shape
    xg = np.repeat((x0 - u)[:, None], m, axis=1)
    yg = np.repeat(ys[None, :], n, axis=0)
    verts = np.stack([xg, yg, h], -1).reshape(-1, 3)
    i, j = np.meshgrid(np.arange(n - 1), np.arange(m - 1), indexing="ij")
    a, b, c, d = i * m + j, (i + 1) * m + j, (i + 1) * m + j + 1, i * m + j + 1
    faces = np.concatenate([np.stack([a, c, b], -1).reshape(-1, 3), np.stack([a, d, c], -1).reshape(-1, 3)])
    tex = np.stack([xg.ravel() / 2.0, yg.ravel() / 2.0], -1)
    return verts, faces.astype(np.int32), tex


# --- dressing a spec -------------------------------------------------------------------
def _mesh(spec, name: str, verts: np.ndarray, faces: np.ndarray, tex: np.ndarray | None = None):
    m = spec.add_mesh(name=name)
    m.uservert = np.asarray(verts, float).ravel()
    m.userface = np.asarray(faces, np.int32).ravel()
    if tex is not None:
        m.usertexcoord = np.asarray(tex, float).ravel()
        m.userfacetexcoord = np.asarray(faces, np.int32).ravel()
    m.inertia = mujoco.mjtMeshInertia.mjMESH_INERTIA_SHELL  # an open surface has no volume; no mass anyway
    return m


def _geom(body, **kw):
    return body.add_geom(contype=0, conaffinity=0, group=1, **kw)


def body_point_ids(model) -> np.ndarray:
    """Ids of the body's points in a compiled car: the chassis's direct child bodies (its lumps or
    FE nodes) but the powertrain's rigid body (its mounts' internal states hang on the world)."""
    ch = model.body("chassis").id
    return np.array([b for b in range(model.nbody) if b != ch and model.body_parentid[b] == ch
                     and not powertrain.owns(model.body(b).name)], dtype=int)


def _body_points_mm(spec) -> np.ndarray:
    """Positions (mm) of the body's points in a spec (as ``body_point_ids``)."""
    pts = [1e3 * np.asarray(b.pos) for b in spec.body("chassis").bodies if not powertrain.owns(b.name)]
    return np.array(pts) if pts else np.zeros((0, 3))


def dress(spec, vehicle, road=None, u_range: tuple[float, float] = (-6.0, 40.0)) -> None:
    """Add the visual-only parts to a run's spec (builder.build) in place; see the module doc."""
    ch = spec.body("chassis")
    for name in ("body_shell", "road", "road_feature"):  # the run model's plain parts: hidden
        g = spec.geom(name)
        if g is not None:
            g.group = HIDDEN_GROUP
    shape = car_shape(vehicle, _body_points_mm(spec))
    if vehicle.body.visual is not None:
        parts = {"shell_body": user_shell(vehicle)}
    else:
        parts = shell_parts(shape)
    for name, (v, f) in parts.items():
        _mesh(spec, name, v, f)
        rgba = {"shell_glass": GLASS_RGBA}.get(name, PAINT_RGBA)
        _geom(ch, name=name, type=mujoco.mjtGeom.mjGEOM_MESH, meshname=name, rgba=rgba)
    if vehicle.body.visual is None:
        _lamps(ch, shape, parts["shell_glass"][0])
    _seats_and_sensors(spec, vehicle)
    _tyres(spec, vehicle)
    if road is not None:
        _road(spec, vehicle, road, u_range)
    _closer_three_quarter(spec, vehicle)
    grid, sky = spec.texture("grid"), spec.texture("sky")
    if grid is not None:  # the road's 1 m squares, in more contrast than the run model's
        grid.rgb1, grid.rgb2 = [0.46, 0.46, 0.48], [0.28, 0.28, 0.30]
    if sky is not None:  # a gradient needs few texels: 1/64 of the data to send to each renderer
        sky.width, sky.height = 64, 384
    spec.visual.quality.offsamples = 0  # llvmpipe: 4x multisampling costs 2.7x (render.py)


THREE_QUARTER_ZOOM = 0.8  # the three-quarter camera this much nearer its target: the car fills the frame


def _closer_three_quarter(spec, vehicle) -> None:
    """The three-quarter camera moved towards its target along its line of sight (same view direction)."""
    from ridesim.model.builder import THREE_QUARTER_CAMERA

    cam = spec.camera("three_quarter")
    if cam is None:
        return
    eye, target = (np.asarray(p, float) for p in THREE_QUARTER_CAMERA)
    cam.pos = si(vehicle.body.cg_mm) + target + THREE_QUARTER_ZOOM * (eye - target)


def _lamps(ch, shape: CarShape, glass: np.ndarray) -> None:
    """Head and tail lamps, the pillars: cues that read as a car's front, back and cabin."""
    for side in (-1.0, 1.0):
        y = side * 0.7 * shape.half_width
        z_f = shape.nose - 0.05
        _geom(ch, type=mujoco.mjtGeom.mjGEOM_ELLIPSOID, size=[0.03, 0.16, 0.05], pos=[shape.x_front + 0.07, y, z_f],
              rgba=[1.0, 0.97, 0.85, 1.0])
        _geom(ch, type=mujoco.mjtGeom.mjGEOM_ELLIPSOID, size=[0.03, 0.17, 0.045],
              pos=[shape.x_rear - 0.05, y, shape.belt - 0.1], rgba=[0.85, 0.05, 0.05, 1.0])
    for a, b, r in pillars(shape, glass):
        _geom(ch, type=mujoco.mjtGeom.mjGEOM_CAPSULE, fromto=np.concatenate([a, b]), size=[r, 0, 0],
              rgba=PAINT_RGBA[:3] + (0.85,))


def _seats_and_sensors(spec, vehicle) -> None:
    """A seat at each seated sensor, a steering wheel at ``steering``, a green ball at every
    sensor, each on the body that carries the sensor's site (so they move with the body)."""
    for name in vehicle.sensors:
        site = spec.site(f"sensor_{name}")
        body, p = site.parent, np.asarray(site.pos, float)
        _geom(body, type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[0.035, 0, 0], pos=p, rgba=SENSOR_RGBA)
        if name in SEATS:
            _geom(body, type=mujoco.mjtGeom.mjGEOM_BOX, size=[0.24, 0.24, 0.05], pos=p + [0.0, 0.0, 0.02],
                  rgba=SEAT_RGBA)
            back = p + [0.27, 0.0, 0.33]
            _geom(body, type=mujoco.mjtGeom.mjGEOM_BOX, size=[0.05, 0.23, 0.3], pos=back,
                  quat=[np.cos(0.1), 0.0, np.sin(0.1), 0.0], rgba=SEAT_RGBA)
        elif name == "steering":
            tilt = 0.45  # rad from vertical, the wheel's plane facing the driver (+X)
            _geom(body, type=mujoco.mjtGeom.mjGEOM_CYLINDER, size=[0.19, 0.012, 0], pos=p,
                  quat=[np.cos((np.pi / 2 - tilt) / 2), 0.0, -np.sin((np.pi / 2 - tilt) / 2), 0.0], rgba=TRIM_RGBA)


def _tyres(spec, vehicle) -> None:
    """The run model's smooth tyre meshes swapped for treaded ones of the same size."""
    for position in ("front", "rear"):
        t = vehicle.axle(position).tyre
        v, f = tread_tyre(float(si(t.free_radius_mm)), float(si(t.width_mm)))
        _mesh(spec, f"tread_{position}", v, f)
    for g in spec.geoms:
        if g.name.startswith("tyre_shape_"):
            g.meshname = f"tread_{'front' if g.name[-2] == 'f' else 'rear'}"
            g.rgba = TYRE_RGBA


def _road(spec, vehicle, road, u_range) -> None:
    """The road surface (textured: 1 m squares), a ground below it, a cleat as a solid bar."""
    from ridesim.model.builder import chassis_pose

    pos, quat = chassis_pose(vehicle)
    rot = np.zeros(9)
    mujoco.mju_quat2Mat(rot, quat)
    x0 = float((rot.reshape(3, 3) @ si(vehicle.axle("front").design_contact_mm) + pos)[0])
    v, f, tex = road_surface(road, x0, *u_range)
    _mesh(spec, "road_surface", v, f, tex)
    world = spec.worldbody
    _geom(world, name="road_surface", type=mujoco.mjtGeom.mjGEOM_MESH, meshname="road_surface",
          material="asphalt", rgba=[1, 1, 1, 1])
    x_mid, half = x0 - 0.5 * sum(u_range), 0.5 * (u_range[1] - u_range[0]) + 40.0
    for side in (-1.0, 1.0):  # verges beside the road, not under it (no depth fight with it)
        y_in, y_out, z = side * ROAD_HALF_WIDTH_M, side * 60.0, -0.03
        gv = np.array([[x_mid - half, y_in, z], [x_mid + half, y_in, z], [x_mid + half, y_out, z],
                       [x_mid - half, y_out, z]])
        name = f"ground_{'left' if side < 0 else 'right'}"
        _mesh(spec, name, gv, np.array([[0, 2, 1], [0, 3, 2]] if side < 0 else [[0, 1, 2], [0, 2, 3]]))
        _geom(world, name=name, type=mujoco.mjtGeom.mjGEOM_MESH, meshname=name, rgba=GROUND_RGBA)
    for obstacle in getattr(road, "obstacles", lambda: ())():
        (u_a, u_b), rise = obstacle
        _geom(world, name="cleat", type=mujoco.mjtGeom.mjGEOM_BOX, rgba=CLEAT_RGBA,
              size=[0.5 * (u_b - u_a), ROAD_HALF_WIDTH_M - 0.3, 0.5 * rise],
              pos=[x0 - 0.5 * (u_a + u_b), 0.0, 0.5 * rise])
