"""A beam-frame FE car body built here with numpy/scipy: an example FE body, and the tests' truth.

3-D Euler-Bernoulli beam elements (Hermite cubic bending in two planes, linear axial and
torsion; 12 DOF: ux uy uz rx ry rz at each end) assembled into a beam frame (side rails,
cross members, pillars, roof rails, strut towers, brackets to the suspension and sensor
nodes) with nodal masses; its free-free modes by a dense generalised eigensolve. Writers
for the NPZ body file and for Nastran BDF + OP2 through pyNastran (installed as docs/fe-body.md
says; the NPZ file needs nothing more), and the built-in car's vehicle file on this body
(:func:`fe_vehicle_text`). The tests check the FE body against it (tests/test_fe_body.py);
tools/fe_convergence.py and tools/bench.py time it. SI inside (m, kg, N, s).

Example of use: docs/fe-body.md, "An example body".
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import scipy.linalg

STEEL = {"E": 210e9, "G": 80.8e9, "rho": 7850.0}


# --- beam element ----------------------------------------------------------------------
def _rotation(xa: np.ndarray, xb: np.ndarray) -> tuple[np.ndarray, float]:
    e1 = xb - xa
    length = float(np.linalg.norm(e1))
    e1 = e1 / length
    ref = np.array([0.0, 0.0, 1.0]) if abs(e1[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    e2 = np.cross(ref, e1)
    e2 /= np.linalg.norm(e2)
    return np.stack([e1, e2, np.cross(e1, e2)]), length


def _to_global(k_local: np.ndarray, rot: np.ndarray) -> np.ndarray:
    t = np.kron(np.eye(4), rot)
    return t.T @ k_local @ t


def beam_stiffness(xa, xb, E, G, A, Iy, Iz, J) -> np.ndarray:
    """12 x 12 stiffness of a 3-D beam in global axes (DOFs ux uy uz rx ry rz per node)."""
    rot, L = _rotation(np.asarray(xa, float), np.asarray(xb, float))
    k = np.zeros((12, 12))
    k[np.ix_([0, 6], [0, 6])] = E * A / L * np.array([[1, -1], [-1, 1]])
    k[np.ix_([3, 9], [3, 9])] = G * J / L * np.array([[1, -1], [-1, 1]])
    bz = np.array([[12, 6 * L, -12, 6 * L], [6 * L, 4 * L**2, -6 * L, 2 * L**2],
                   [-12, -6 * L, 12, -6 * L], [6 * L, 2 * L**2, -6 * L, 4 * L**2]])
    k[np.ix_([1, 5, 7, 11], [1, 5, 7, 11])] = E * Iz / L**3 * bz  # v, theta_z
    s = np.diag([1, -1, 1, -1])
    k[np.ix_([2, 4, 8, 10], [2, 4, 8, 10])] = E * Iy / L**3 * (s @ bz @ s)  # w, theta_y
    return _to_global(k, rot)


def beam_consistent_mass(xa, xb, rho, A, Ip) -> np.ndarray:
    """12 x 12 consistent mass (axial, torsion, Hermite bending without rotary inertia)."""
    rot, L = _rotation(np.asarray(xa, float), np.asarray(xb, float))
    m = np.zeros((12, 12))
    m[np.ix_([0, 6], [0, 6])] = rho * A * L / 6 * np.array([[2, 1], [1, 2]])
    m[np.ix_([3, 9], [3, 9])] = rho * Ip * L / 6 * np.array([[2, 1], [1, 2]])
    mz = rho * A * L / 420 * np.array([[156, 22 * L, 54, -13 * L], [22 * L, 4 * L**2, 13 * L, -3 * L**2],
                                       [54, 13 * L, 156, -22 * L], [-13 * L, -3 * L**2, -22 * L, 4 * L**2]])
    m[np.ix_([1, 5, 7, 11], [1, 5, 7, 11])] = mz
    s = np.diag([1, -1, 1, -1])
    m[np.ix_([2, 4, 8, 10], [2, 4, 8, 10])] = s @ mz @ s
    return _to_global(m, rot)


def assemble(n_nodes: int, elements, element_matrix) -> np.ndarray:
    """Global 6N x 6N matrix from elements (a, b, props) and element_matrix(a, b, props)."""
    out = np.zeros((6 * n_nodes, 6 * n_nodes))
    for a, b, props in elements:
        idx = np.r_[6 * a: 6 * a + 6, 6 * b: 6 * b + 6]
        out[np.ix_(idx, idx)] += element_matrix(a, b, props)
    return out


def free_free(k: np.ndarray, m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Frequencies (Hz, ascending, rigid modes ~0) and mass-normalised shapes (columns)."""
    w2, v = scipy.linalg.eigh(k, m)
    return np.sqrt(np.clip(w2, 0.0, None)) / (2 * np.pi), v


def straight_beam_beta_l(n_el: int = 40, length: float = 2.0, r_out: float = 0.02, r_in: float = 0.017):
    """beta_n L of the lowest elastic modes of a free-free steel tube on a skew axis."""
    d = np.array([1.0, 2.0, 3.0]) / np.sqrt(14.0)
    x = np.outer(np.linspace(0.0, length, n_el + 1), d) + np.array([0.3, -0.2, 0.5])
    A = np.pi * (r_out**2 - r_in**2)
    I = np.pi / 4 * (r_out**4 - r_in**4)
    els = [(i, i + 1, None) for i in range(n_el)]
    E, G, rho = STEEL["E"], STEEL["G"], STEEL["rho"]
    k = assemble(n_el + 1, els, lambda a, b, _: beam_stiffness(x[a], x[b], E, G, A, I, I, 2 * I))
    m = assemble(n_el + 1, els, lambda a, b, _: beam_consistent_mass(x[a], x[b], rho, A, 2 * I))
    f, _ = free_free(k, m)
    w = 2 * np.pi * f
    return length * (rho * A * w**2 / (E * I)) ** 0.25, f


# --- the car body frame ----------------------------------------------------------------
# sections (A m^2, I m^4, J m^4): closed steel sections of a light body-in-white
RAIL = (2.4e-3, 1.5e-6, 2.0e-6)
ROOF = (1.2e-3, 0.3e-6, 0.4e-6)
CROSS = (1.6e-3, 0.6e-6, 0.9e-6)
BRACKET = (3.0e-3, 4.0e-6, 5.0e-6)
NODE_ROT_INERTIA_KGM2 = 0.02  # every node: a small rotary inertia (the mass matrix is then definite)

# the built-in car's body-side hardpoints (right corner, mm) and sensors; the frame puts a
# node at each (a few deliberately 8-20 mm off, inside the 50 mm default tolerance)
FRONT_POINTS = {"strut_top": (1756.0, 582.0, 787.0), "lower_arm_front": (1765.0, 375.0, 143.0),
                "lower_arm_rear": (2079.0, 358.0, 152.0), "tie_rod_inner": (1915.0, 330.0, 264.0)}
REAR_POINTS = {"tie_rod_inner": (4505.0, 323.0, 162.0), "lower_lateral_inner": (4316.0, 379.0, 198.0),
               "lower_trailing_inner": (4155.0, 195.0, 186.0), "upper_lateral_inner": (4624.0, 542.0, 635.0),
               "upper_trailing_inner": (4350.0, 561.0, 620.0), "spring_upper": (4420.0, 600.0, 560.0)}
SENSORS = {"driver": (2800.0, -370.0, 430.0), "floor": (2300.0, -370.0, 100.0), "steering": (2350.0, -370.0, 850.0),
           "vip": (3700.0, 370.0, 450.0), "passenger": (2800.0, 370.0, 430.0)}
OFFSETS_MM = {"fr.strut_top": (0.0, 0.0, 12.0), "rl.spring_upper": (8.0, 0.0, -15.0), "sensors.floor": (20.0, 0.0, 0.0)}
RAIL_X = (1000.0, 1400.0, 1800.0, 2200.0, 2600.0, 3000.0, 3400.0, 3800.0, 4200.0, 4600.0, 5000.0)
ROOF_X = (2200.0, 2600.0, 3000.0, 3400.0, 3800.0, 4200.0)


class Frame:
    """The beam-frame body: nodes (id, xyz mm), masses, elements, and its modes."""

    def __init__(self):
        self.ids: list[int] = []
        self.xyz: list[tuple[float, float, float]] = []
        self.mass: list[float] = []
        self.names: dict[str, int] = {}  # named node -> index
        self.elements: list[tuple[int, int, tuple]] = []
        self._build()
        self._solve()

    def _node(self, nid: int, xyz, mass: float, name: str | None = None) -> int:
        self.ids.append(nid)
        self.xyz.append(tuple(float(c) for c in xyz))
        self.mass.append(mass)
        if name:
            self.names[name] = len(self.ids) - 1
        return len(self.ids) - 1

    def _beam(self, a: int, b: int, section) -> None:
        self.elements.append((a, b, section))

    def _bracket(self, node: int, *targets: int) -> None:
        for t in targets:
            self._beam(node, t, BRACKET)

    def _build(self):
        rail, roof = {}, {}
        for side, y in (("l", -450.0), ("r", 450.0)):
            for i, x in enumerate(RAIL_X):
                rail[side, x] = self._node(100 + (0 if side == "l" else 50) + i, (x, y, 200.0), 25.0)
            for i, x in enumerate(ROOF_X):
                roof[side, x] = self._node(200 + (0 if side == "l" else 50) + i, (x, 1.2 * y, 1300.0), 15.0)
            for xa, xb in zip(RAIL_X, RAIL_X[1:]):
                self._beam(rail[side, xa], rail[side, xb], RAIL)
            for xa, xb in zip(ROOF_X, ROOF_X[1:]):
                self._beam(roof[side, xa], roof[side, xb], ROOF)
            for x in (2200.0, 3000.0, 4200.0):  # A, B, C pillars
                self._beam(rail[side, x], roof[side, x], ROOF)
        for x in (1000.0, 1800.0, 2600.0, 3400.0, 4200.0, 5000.0):
            self._beam(rail["l", x], rail["r", x], CROSS)
        for x in (2200.0, 3000.0, 4200.0):
            self._beam(roof["l", x], roof["r", x], ROOF)
        engine = self._node(300, (1574.0, 0.0, 350.0), 140.0, "engine")
        self._bracket(engine, rail["l", 1400.0], rail["r", 1400.0], rail["l", 1800.0], rail["r", 1800.0])
        nid = 400
        for side, sign in (("l", -1.0), ("r", 1.0)):
            c = "f" + side
            for name, p in FRONT_POINTS.items():
                k = self._attachment(nid, f"{c}.{name}", p, sign, 2.0)
                nid += 1
                targets = {"strut_top": (rail[side, 1400.0], rail[side, 1800.0], roof[side, 2200.0]),
                           "lower_arm_front": (rail[side, 1400.0], rail[side, 1800.0]),
                           "lower_arm_rear": (rail[side, 1800.0], rail[side, 2200.0]),
                           "tie_rod_inner": (rail[side, 1800.0], rail[side, 2200.0])}[name]
                self._bracket(k, *targets)
            c = "r" + side
            for name, p in REAR_POINTS.items():
                k = self._attachment(nid, f"{c}.{name}", p, sign, 2.0)
                nid += 1
                targets = {"tie_rod_inner": (rail[side, 4200.0], rail[side, 4600.0]),
                           "lower_lateral_inner": (rail[side, 4200.0], rail[side, 4600.0]),
                           "lower_trailing_inner": (rail[side, 3800.0], rail[side, 4200.0]),
                           "upper_lateral_inner": (rail[side, 4600.0], roof[side, 4200.0]),
                           "upper_trailing_inner": (rail[side, 4200.0], roof[side, 4200.0]),
                           "spring_upper": (rail[side, 4200.0], rail[side, 4600.0])}[name]
                self._bracket(k, *targets)
        seats = {"driver": (25.0, ("l", 2600.0), ("l", 3000.0)), "floor": (30.0, ("l", 2200.0), ("l", 2600.0)),
                 "steering": (12.0, ("l", 2200.0), None), "vip": (25.0, ("r", 3400.0), ("r", 3800.0)),
                 "passenger": (25.0, ("r", 2600.0), ("r", 3000.0))}
        for name, (m, a, b) in seats.items():
            k = self._attachment(nid, f"sensors.{name}", SENSORS[name], 1.0, m)
            nid += 1
            if name == "steering":
                self._bracket(k, rail[a], roof[a])
            else:
                self._bracket(k, rail[a], rail[b])

    def _attachment(self, nid: int, key: str, p, sign: float, mass: float) -> int:
        xyz = np.array(p) * np.array([1.0, sign, 1.0]) + np.array(OFFSETS_MM.get(key, (0.0, 0.0, 0.0)))
        return self._node(nid, xyz, mass, key)

    def _solve(self):
        x = np.array(self.xyz) * 1e-3
        E, G = STEEL["E"], STEEL["G"]
        n = len(self.ids)
        self.k = assemble(n, self.elements, lambda a, b, s: beam_stiffness(x[a], x[b], E, G, s[0], s[1], s[1], s[2]))
        diag = np.repeat(np.array(self.mass), 6).reshape(n, 6)
        diag[:, 3:] = NODE_ROT_INERTIA_KGM2
        self.m = np.diag(diag.ravel())
        self.freq_hz, v = free_free(self.k, self.m)
        self.phi = v.T.reshape(-1, n, 6)  # (modes, nodes, 6), mass-normalised in SI

    # --- what the files hold -------------------------------------------------------------
    def arrays(self, n_modes: int) -> dict[str, np.ndarray]:
        """The NPZ body file's arrays with the first ``n_modes`` modes (6 rigid included)."""
        n = len(self.ids)
        return {"node_id": np.array(self.ids, dtype=np.int64), "xyz_mm": np.array(self.xyz),
                "mass_kg": np.array(self.mass), "inertia_kgm2": np.full((n, 3), NODE_ROT_INERTIA_KGM2),
                "freq_hz": self.freq_hz[:n_modes].copy(), "phi": self.phi[:n_modes].copy()}

    def rigid(self) -> tuple[float, np.ndarray, np.ndarray]:
        """Mass (kg), CG (m), inertia about the CG (kg m^2) from the nodal masses, computed here."""
        m = np.array(self.mass)
        x = np.array(self.xyz) * 1e-3
        cg = m @ x / m.sum()
        d = x - cg
        inertia = np.eye(3) * NODE_ROT_INERTIA_KGM2 * len(m)
        for mi, di in zip(m, d):
            inertia += mi * (di @ di * np.eye(3) - np.outer(di, di))
        return float(m.sum()), cg, inertia

    def write_npz(self, path: Path, n_modes: int, **override) -> Path:
        arrays = self.arrays(n_modes)
        arrays.update(override)
        np.savez(path, **arrays)
        return path

    def write_nastran(self, bdf_path: Path, op2_path: Path, n_modes: int) -> None:
        """BDF (mm-t-s: GRID, CORD2R, CONM2, CBAR, PBAR, MAT1, EIGRL) and its SOL 103 OP2
        (eigenvectors, mass-normalised in the BDF's units) written by pyNastran.

        The rear attachment grids are given in a local system (CP = CD = 10: rotated 30 deg
        about Z and shifted), so a reader must take positions and shapes to the basic frame.
        """
        from pyNastran.bdf.bdf import BDF, CaseControlDeck
        from pyNastran.op2.op2 import OP2
        from pyNastran.op2.tables.oug.oug_eigenvectors import RealEigenvectorArray

        ang = np.deg2rad(30.0)
        o = np.array([4000.0, 0.0, 100.0])
        rot = np.array([[np.cos(ang), np.sin(ang), 0.0], [-np.sin(ang), np.cos(ang), 0.0], [0.0, 0.0, 1.0]])
        model = BDF(debug=None)
        model.sol = 103
        model.add_cord2r(10, o, o + rot[2], o + rot[0])
        local = {k for key, k in self.names.items() if key[:2] in ("rl", "rr")}
        for k, (nid, p) in enumerate(zip(self.ids, self.xyz)):
            if k in local:
                model.add_grid(nid, list(rot @ (np.array(p) - o)), cp=10, cd=10)
            else:
                model.add_grid(nid, list(p), cp=0, cd=0)
        i_tmm2 = NODE_ROT_INERTIA_KGM2 / 1e-3  # kg m^2 -> t mm^2
        for k, (nid, m) in enumerate(zip(self.ids, self.mass)):
            model.add_conm2(10000 + k, nid, m * 1e-3, I=[i_tmm2, 0.0, i_tmm2, 0.0, 0.0, i_tmm2])
        model.add_mat1(1, STEEL["E"] * 1e-6, STEEL["G"] * 1e-6, None, rho=0.0)  # MPa; massless beams
        pids = {}
        for a, b, s in self.elements:
            if s not in pids:
                pid = len(pids) + 1
                model.add_pbar(pid, 1, A=s[0] * 1e6, i1=s[1] * 1e12, i2=s[1] * 1e12, j=s[2] * 1e12)
                pids[s] = pid
            xa, xb = np.array(self.xyz[a]), np.array(self.xyz[b])
            e1 = (xb - xa) / np.linalg.norm(xb - xa)
            ref = [0.0, 0.0, 1.0] if abs(e1[2]) < 0.9 else [1.0, 0.0, 0.0]
            model.add_cbar(len(model.elements) + 1, pids[s], [self.ids[a], self.ids[b]], ref, None)
        model.add_eigrl(1, nd=n_modes, norm="MASS")
        model.case_control_deck = CaseControlDeck(["SUBCASE 1", "  METHOD = 1", "  DISP(PLOT) = ALL"])
        model.write_bdf(str(bdf_path))

        # eigenvectors in the BDF's units (mm, t): T * 1e3 * sqrt(1e3), R * sqrt(1e3), in each grid's CD system
        phi = self.phi[:n_modes].copy()
        phi[:, :, :3] *= 1e3 * np.sqrt(1e3)
        phi[:, :, 3:] *= np.sqrt(1e3)
        for k in local:
            phi[:, k, :3] = phi[:, k, :3] @ rot.T
            phi[:, k, 3:] = phi[:, k, 3:] @ rot.T
        ngt = np.column_stack([np.array(self.ids), np.ones(len(self.ids))]).astype(np.int32)
        w2 = (2 * np.pi * self.freq_hz[:n_modes]) ** 2
        vec = RealEigenvectorArray.add_modal_case("OUGV1", ngt, phi.astype(np.float32), 1,
                                                  np.arange(1, n_modes + 1), w2, self.freq_hz[:n_modes])
        # add_modal_case marks the table as displacements (table code 1); eigenvectors are 7
        vec.table_code = 7
        vec.data_code["table_code"] = 7
        op2 = OP2(debug=None)
        op2.set_as_msc()
        op2.eigenvectors[1] = vec
        op2.write_op2(str(op2_path), post=-1, endian=b"<")


def fe_vehicle_text(frame: Frame, modes_file: str, **flex) -> str:
    """The built-in vehicle file with its body replaced by the frame's FE body."""
    import tomllib
    from importlib import resources

    import tomli_w

    doc = tomllib.loads(resources.files("ridesim").joinpath("data/paper_sedan.toml").read_text())
    m, cg, inertia = frame.rigid()
    doc["name"] = "beam-frame-sedan"
    doc.pop("seats", None)  # a seat stands on a body lump (ridesim.seats): the FE body has none
    for axle in doc["axles"].values():  # the built-in car's rigid ring, its .tir files by path
        axle["tyre"]["property_file"] = str(resources.files("ridesim").joinpath("data", axle["tyre"]["property_file"]))
    doc["body"] = {"mass_kg": round(m, 3), "cg_mm": [round(float(c) * 1e3, 2) for c in cg],
                   "inertia_kgm2": [round(float(v), 2) for v in np.diag(inertia)],
                   "flex": {"source": "fe", "modes_file": modes_file, "damping_ratio": 0.02, **flex}}
    return tomli_w.dumps(doc)


def lumped_fe_flex(doc: dict, lumps: list, modes_file: str = "lumps.npz") -> dict:
    """The ``[body.flex]`` table that brings back a lumped body exported by ``body export-npz``
    (``lumps``: its lumps, with ``name`` and ``pos_mm``, in the export's order, node 1 the core):
    every body-side hardpoint of a corner on its mount lump's node, each sensor on its own
    lump's node, each powertrain mount on the node of the lump nearest to it (as the lumped car
    fixes it)."""
    import numpy as np

    from ridesim.vehicle import reader as vehicle

    node = {lump.name: i + 2 for i, lump in enumerate(lumps)}
    nodes = {}
    for c, axle_name, side in (("fl", "front", "left"), ("fr", "front", "right"), ("rl", "rear", "left"),
                               ("rr", "rear", "right")):
        tpl = vehicle.TEMPLATES[doc["axles"][axle_name]["suspension"]]
        nodes[c] = {h.name: node[f"{axle_name}_{side}_mount"] for h in tpl.hardpoints if h.attach == "body"}
    nodes["sensors"] = {s: node[s] for s in vehicle.SENSOR_NAMES}
    if "powertrain" in doc:
        pos = np.array([lump.pos_mm for lump in lumps], float)
        nodes["powertrain"] = {m["name"]: int(np.argmin(np.linalg.norm(pos - m["position_mm"], axis=1))) + 2
                               for m in doc["powertrain"]["mounts"]}
    return {"source": "fe", "modes_file": modes_file, "nodes": nodes}
