"""The body from the user's own FE modes: an NPZ file or Nastran OP2 + BDF (pyNastran).

``read`` gives the FE modes in SI (node positions in m, masses in kg, mode shapes
mass-normalised in SI: phi^T M phi = I with M in kg and kg m^2). ``select`` keeps the
modes the vehicle file asks for (rigid-body modes, below ``RIGID_MODE_HZ``, are always
dropped), ``rigid_properties`` gives the body's mass, CG and inertia from the FE masses,
and ``map_points`` finds the FE node that carries each body-side hardpoint and sensor.
``write_npz`` writes arrays in the same layout (``ridesim body export-npz``).

NPZ keys (the output contract of docs/conventions.md): ``node_id`` (N), ``xyz_mm`` (N x 3, vehicle frame),
``mass_kg`` (N), optional ``inertia_kgm2`` (N x 3, about the node, vehicle axes) and, our
extension, optional ``inertia_products_kgm2`` (N x 3: Ixy, Ixz, Iyz as tensor entries
-int xy dm ...), ``freq_hz`` (M), ``phi`` (M x N x 6: T1 T2 T3 in m, R1 R2 R3 in rad per
unit modal coordinate), optional ``damping_ratio`` (M).
"""
from __future__ import annotations

import functools
import warnings
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from ridesim import inputs
from ridesim.errors import UserError
from ridesim.files import atomic_path

if TYPE_CHECKING:
    from ridesim.bodies.fe import FEFlex

RIGID_MODE_HZ = 1.0  # modes below this are rigid-body modes of the free-free FE body
MODAL_MASS_BAND = (0.5, 2.0)  # phi^T M_nodes phi outside this: not mass-normalised in SI
# Nastran consistent units: a model in mm uses tonnes (N, s), one in m uses kg
LENGTH_UNITS = {"mm": (1e-3, 1e3), "m": (1.0, 1.0)}  # unit -> (to m, mass unit in kg)
# [body] against the FE body's rigid properties: beyond these the vehicle file is refused
MASS_TOL, CG_TOL_MM, INERTIA_TOL = 0.02, 20.0, 0.10


class FEError(UserError):
    """An FE body file (or its settings) that cannot be used."""


@dataclass(frozen=True)
class FEModes:
    """FE modes in SI, all of the file's modes (rigid ones included) in file order."""

    source: str  # the file, for messages
    mode_id: np.ndarray  # (M,) mode numbers (NPZ: 1..M; OP2: Nastran's mode numbers)
    node_id: np.ndarray  # (N,)
    xyz_m: np.ndarray  # (N, 3)
    mass_kg: np.ndarray  # (N,)
    inertia_kgm2: np.ndarray  # (N, 3, 3) about each node
    freq_hz: np.ndarray  # (M,)
    phi: np.ndarray  # (M, N, 6) SI, mass-normalised
    damping_ratio: np.ndarray | None  # (M,) or None
    rigid: tuple[float, np.ndarray, np.ndarray] | None = None  # (mass, CG m, inertia 3x3) if the file gives it

    def node_index(self, nid: int) -> int:
        hits = np.flatnonzero(self.node_id == nid)
        if len(hits) == 0:
            raise KeyError(nid)
        return int(hits[0])


# --- reading ---------------------------------------------------------------------------
def read(flex: FEFlex) -> FEModes:
    """The FE modes named by a vehicle's ``body.flex`` settings (cached per file and mtime)."""
    path = inputs.check_input_file(flex.modes_file, "FE body file (body.flex.modes_file)")
    grid = flex.grid_file
    if grid:
        grid = str(inputs.check_input_file(grid, "FE grid file (body.flex.grid_file)"))
    stamp = (path.stat().st_mtime_ns, Path(grid).stat().st_mtime_ns if grid else 0)
    return _read_cached(str(path), grid, flex.length_unit, stamp)


@functools.lru_cache(maxsize=8)
def _read_cached(path: str, grid: str | None, length_unit: str, _stamp) -> FEModes:
    if path.lower().endswith(".npz"):
        return read_npz(path)
    if path.lower().endswith(".op2"):
        if not grid:
            raise FEError(f"{path}: an OP2 file needs the grid and mass model beside it: set body.flex.grid_file "
                          "to the .bdf of the same run")
        return read_nastran(path, grid, length_unit)
    raise FEError(f"{path}: found a {Path(path).suffix or 'file without an extension'}, expected .npz or .op2 "
                  "(body.flex.modes_file)")


def read_npz(path: str | Path) -> FEModes:
    """Read and check an FE body NPZ (layout in the module docstring)."""
    src = str(path)
    try:
        with np.load(src, allow_pickle=False) as z:
            arrays = {k: z[k] for k in z.files}
    except Exception as e:  # np.load raises many kinds on a corrupt file (zip, zlib, pickle, format)
        raise FEError(f"{src}: cannot read it as an NPZ file ({e}); expected np.savez output with node_id, "
                      "xyz_mm, mass_kg, freq_hz, phi") from None
    for key in ("node_id", "xyz_mm", "mass_kg", "freq_hz", "phi"):
        if key not in arrays:
            raise FEError(f"{src}: {key}: missing; expected the FE body NPZ keys node_id, xyz_mm, mass_kg, "
                          "freq_hz, phi (optional inertia_kgm2, damping_ratio)")
    known = {"node_id", "xyz_mm", "mass_kg", "freq_hz", "phi", "inertia_kgm2", "inertia_products_kgm2",
             "damping_ratio"}
    extra = sorted(set(arrays) - known)
    if extra:
        raise FEError(f"{src}: {extra[0]}: unknown key; expected only {', '.join(sorted(known))}")
    nid = arrays["node_id"]
    n = nid.shape[0] if nid.ndim == 1 else -1
    m = arrays["freq_hz"].shape[0] if arrays["freq_hz"].ndim == 1 else -1
    shapes = {"node_id": (n,), "xyz_mm": (n, 3), "mass_kg": (n,), "freq_hz": (m,), "phi": (m, n, 6),
              "inertia_kgm2": (n, 3), "inertia_products_kgm2": (n, 3), "damping_ratio": (m,)}
    for key, want in shapes.items():
        if key not in arrays:
            continue
        a = arrays[key]
        if n < 1 or m < 1 or a.shape != want:
            raise FEError(f"{src}: {key}: found shape {a.shape}, expected {want} (N = {n} nodes from node_id, "
                          f"M = {m} modes from freq_hz)")
        if not np.issubdtype(a.dtype, np.number):
            raise FEError(f"{src}: {key}: found dtype {a.dtype}, expected numbers")
        if not np.all(np.isfinite(a)):
            raise FEError(f"{src}: {key}: found a non-finite value (NaN or Inf), expected finite numbers")
    if not np.issubdtype(nid.dtype, np.integer) or len(np.unique(nid)) != n:
        raise FEError(f"{src}: node_id: expected N distinct integers")
    inertia = np.zeros((n, 3, 3))
    if "inertia_kgm2" in arrays:
        inertia[:, [0, 1, 2], [0, 1, 2]] = arrays["inertia_kgm2"]
    if "inertia_products_kgm2" in arrays:
        p = arrays["inertia_products_kgm2"]
        for k, (i, j) in enumerate(((0, 1), (0, 2), (1, 2))):
            inertia[:, i, j] = inertia[:, j, i] = p[:, k]
    fe = FEModes(src, np.arange(1, m + 1), nid.astype(np.int64), arrays["xyz_mm"].astype(float) * 1e-3,
                 arrays["mass_kg"].astype(float), inertia, arrays["freq_hz"].astype(float),
                 arrays["phi"].astype(float), arrays.get("damping_ratio"))
    _check(fe)
    return fe


def _pynastran():
    try:
        from pyNastran.bdf.bdf import BDF  # noqa: F401
        from pyNastran.op2.op2 import OP2  # noqa: F401
    except ImportError:
        raise FEError("reading Nastran OP2/BDF files needs pyNastran: pip install 'ridesim[fe]', then "
                      "pip install --no-deps 'pyNastran>=1.4.1,<1.5' (or use an NPZ body file)") from None


def read_nastran(op2_path: str | Path, bdf_path: str | Path, length_unit: str = "mm") -> FEModes:
    """SOL 103 eigenvectors (OP2) with the grids and masses of the BDF, in SI.

    Grids are taken to the basic frame (their CP systems); eigenvector components from
    their CD systems (rectangular only). Nodal masses: CONM2 at its grid plus each
    element's mass shared equally by its grids (for the mass-normalisation check); the
    body's rigid mass, CG and inertia come from pyNastran's mass_properties (offsets and
    element masses included). Units: ``length_unit`` mm means mm-t-s-N, m means m-kg-s-N.
    """
    _pynastran()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # pyNastran's own deprecation notices are not the user's business
        return _read_nastran(op2_path, bdf_path, length_unit)


def _read_nastran(op2_path, bdf_path, length_unit: str) -> FEModes:
    import logging

    from pyNastran.bdf.bdf import read_bdf
    from pyNastran.bdf.mesh_utils.mass_properties import mass_properties
    from pyNastran.op2.op2 import read_op2

    to_m, to_kg = LENGTH_UNITS[length_unit]
    quiet = logging.getLogger("ridesim.pyNastran")
    quiet.setLevel(logging.ERROR)
    try:
        try:
            bdf = read_bdf(str(bdf_path), xref=True, log=quiet, debug=None)
        except Exception as e:
            if type(e).__name__ != "MissingDeckSections":
                raise
            bdf = read_bdf(str(bdf_path), xref=True, punch=True, log=quiet, debug=None)  # bulk data only
    except Exception as e:  # pyNastran raises many kinds on a bad deck
        raise FEError(f"{bdf_path}: cannot read it as a Nastran bulk data file ({type(e).__name__}: "
                      f"{str(e).splitlines()[0] if str(e) else ''}); expected the BDF of the SOL 103 run") from None
    try:
        op2 = read_op2(str(op2_path), log=quiet, debug=None, mode="msc")
    except Exception as e:
        raise FEError(f"{op2_path}: cannot read it as a Nastran OP2 file ({type(e).__name__}); expected the "
                      "OP2 of a SOL 103 run with eigenvectors (PARAM,POST,-1)") from None
    if not op2.eigenvectors:
        raise FEError(f"{op2_path}: no eigenvectors in it; expected a SOL 103 OP2 with DISP(PLOT)=ALL")
    vec = op2.eigenvectors[sorted(op2.eigenvectors)[0]]
    if vec.data.ndim != 3 or vec.data.shape[2] != 6:
        raise FEError(f"{op2_path}: eigenvectors: found shape {vec.data.shape}, expected (modes, grids, 6)")
    grid_ids = vec.node_gridtype[:, 0].astype(np.int64)
    keep = vec.node_gridtype[:, 1] == 1  # grid points only (no scalar or extra points)
    grid_ids = grid_ids[keep]
    missing = [int(g) for g in grid_ids if g not in bdf.nodes]
    if missing:
        raise FEError(f"{bdf_path}: grid {missing[0]}: in the OP2 eigenvectors but not in the BDF; expected the "
                      "BDF of the same run")
    xyz = np.array([bdf.nodes[int(g)].get_position() for g in grid_ids]) * to_m
    phi = np.array(vec.data[:, keep, :], dtype=float)
    for k, g in enumerate(grid_ids):
        node = bdf.nodes[int(g)]
        cd = node.Cd()
        if cd:
            coord = bdf.coords[cd]
            if coord.Type != "R":
                raise FEError(f"{bdf_path}: grid {g}: displacement system CD = {cd} is not rectangular; "
                              "expected CD = 0 or a rectangular (CORD1R/CORD2R) system")
            beta = coord.beta()  # rows: local axes in the basic frame
            phi[:, k, :3] = phi[:, k, :3] @ beta
            phi[:, k, 3:] = phi[:, k, 3:] @ beta
    eig = np.asarray(vec.eigns, dtype=float)
    freq = np.sqrt(np.abs(eig)) / (2 * np.pi)
    # mass-normalised in the file's units -> SI: T scales by to_m / sqrt(to_kg), R by 1 / sqrt(to_kg)
    phi[:, :, :3] *= to_m / np.sqrt(to_kg)
    phi[:, :, 3:] /= np.sqrt(to_kg)
    index = {int(g): k for k, g in enumerate(grid_ids)}
    mass = np.zeros(len(grid_ids))
    inertia = np.zeros((len(grid_ids), 3, 3))
    for m in bdf.masses.values():
        if m.type == "CONM2" and m.Nid() in index:
            k = index[m.Nid()]
            mass[k] += m.mass
            i11, i21, i22, i31, i32, i33 = m.I
            inertia[k] += np.array([[i11, -i21, -i31], [-i21, i22, -i32], [-i31, -i32, i33]])
    for e in bdf.elements.values():
        try:
            em, nids = e.Mass(), [n for n in e.node_ids if n in index]
        except Exception:  # elements without a mass definition carry none
            continue
        for n in nids:
            mass[index[n]] += em / len(nids)
    mass *= to_kg
    inertia *= to_kg * to_m**2
    try:
        m_tot, cg, ivec = mass_properties(bdf, inertia_reference="cg")
    except Exception as e:
        raise FEError(f"{bdf_path}: pyNastran cannot compute its mass properties ({type(e).__name__})") from None
    ixx, iyy, izz, ixy, ixz, iyz = np.asarray(ivec, float) * to_kg * to_m**2
    i_cg = np.array([[ixx, -ixy, -ixz], [-ixy, iyy, -iyz], [-ixz, -iyz, izz]])
    fe = FEModes(str(op2_path), np.asarray(vec.modes, dtype=np.int64), grid_ids, xyz, mass, inertia, freq, phi,
                 None, (float(m_tot) * to_kg, np.asarray(cg, float) * to_m, i_cg))
    _check(fe)
    return fe


def _check(fe: FEModes) -> None:
    src = fe.source
    if np.any(fe.mass_kg < 0) or fe.mass_kg.sum() <= 0:
        raise FEError(f"{src}: mass_kg: expected non-negative nodal masses with a positive total")
    if np.any(fe.freq_hz < 0):
        raise FEError(f"{src}: freq_hz: found a negative frequency, expected >= 0 Hz")
    if fe.damping_ratio is not None and (np.any(fe.damping_ratio < 0) or np.any(fe.damping_ratio > 0.5)):
        raise FEError(f"{src}: damping_ratio: expected values in 0..0.5")
    if not np.any(fe.freq_hz >= RIGID_MODE_HZ):
        raise FEError(f"{src}: freq_hz: no elastic mode (all below {RIGID_MODE_HZ:g} Hz)")


# --- selection, damping, mapping, rigid properties -------------------------------------
@dataclass(frozen=True)
class KeptModes:
    mode_id: np.ndarray  # (k,)
    freq_hz: np.ndarray  # (k,)
    phi: np.ndarray  # (k, N, 6)
    damping_ratio: np.ndarray  # (k,)


def select(fe: FEModes, flex: FEFlex, origin: str) -> KeptModes:
    """The kept elastic modes: ``modes`` (mode ids), ``max_hz`` or all; rigid modes dropped."""
    elastic = fe.freq_hz >= RIGID_MODE_HZ
    if flex.modes is not None:
        idx = []
        for mid in flex.modes:
            hit = np.flatnonzero(fe.mode_id == mid)
            if len(hit) == 0:
                raise FEError(f"{origin}: body.flex.modes: mode {mid} is not in {fe.source} (its modes are "
                              f"{fe.mode_id.min()}..{fe.mode_id.max()})")
            if not elastic[hit[0]]:
                raise FEError(f"{origin}: body.flex.modes: mode {mid} of {fe.source} is a rigid-body mode "
                              f"({fe.freq_hz[hit[0]]:.3g} Hz < {RIGID_MODE_HZ:g} Hz); expected elastic modes")
            if int(hit[0]) in idx:
                raise FEError(f"{origin}: body.flex.modes: mode {mid} is listed twice")
            idx.append(int(hit[0]))
        idx = np.array(idx)
    else:
        top = np.inf if flex.max_hz is None else flex.max_hz
        idx = np.flatnonzero(elastic & (fe.freq_hz <= top))
        if len(idx) == 0:
            raise FEError(f"{origin}: body.flex.max_hz: found {top:g} Hz, but the first elastic mode of {fe.source} "
                          f"is at {fe.freq_hz[elastic].min():.2f} Hz; expected a cut-off above it")
    zeta = flex.damping_ratio
    if isinstance(zeta, (list, tuple)):
        if len(zeta) != len(idx):
            raise FEError(f"{origin}: body.flex.damping_ratio: found {len(zeta)} ratios, expected one per kept mode "
                          f"({len(idx)}) or a single number")
        ratios = np.array(zeta, float)
    elif zeta is not None:
        ratios = np.full(len(idx), float(zeta))
    elif fe.damping_ratio is not None:
        ratios = np.asarray(fe.damping_ratio, float)[idx]
    else:
        raise FEError(f"{origin}: body.flex.damping_ratio: missing, and {fe.source} has no damping_ratio; expected "
                      "a modal damping ratio (e.g. 0.02) or one per kept mode")
    order = np.argsort(fe.freq_hz[idx], kind="stable")  # kept modes by frequency (ratios follow their modes)
    idx, ratios = idx[order], ratios[order]
    return KeptModes(fe.mode_id[idx], fe.freq_hz[idx], fe.phi[idx], ratios)


def check_normalisation(fe: FEModes, kept: KeptModes) -> None:
    """Refuse mode shapes that are not mass-normalised in SI (e.g. a unit mix-up)."""
    m6 = np.zeros((len(fe.mass_kg), 6, 6))
    m6[:, [0, 1, 2], [0, 1, 2]] = fe.mass_kg[:, None]
    m6[:, 3:, 3:] = fe.inertia_kgm2
    modal = np.einsum("jna,nab,jnb->j", kept.phi, m6, kept.phi)
    lo, hi = MODAL_MASS_BAND
    bad = np.flatnonzero((modal < lo) | (modal > hi))
    if len(bad):
        j = bad[0]
        raise FEError(f"{fe.source}: phi: mode {kept.mode_id[j]} has a modal mass of {modal[j]:.3g} with the file's "
                      f"nodal masses, expected 1 (mass-normalised shapes in SI; check length_unit / NORM=MASS)")


def rigid_properties(fe: FEModes) -> tuple[float, np.ndarray, np.ndarray]:
    """Mass (kg), CG (m) and inertia tensor about the CG (kg m^2) of the FE body."""
    if fe.rigid is not None:
        return fe.rigid
    m = fe.mass_kg
    total = float(m.sum())
    cg = m @ fe.xyz_m / total
    d = fe.xyz_m - cg
    inertia = fe.inertia_kgm2.sum(axis=0) + np.einsum("n,nij->ij", m, np.einsum("nk,nk->n", d, d)[:, None, None]
                                                       * np.eye(3) - np.einsum("ni,nj->nij", d, d))
    return total, cg, inertia


def body_of(fe: FEModes, body, powertrain, origin: str) -> tuple[float, np.ndarray, np.ndarray]:
    """The whole body (kg, CG m, inertia kg m^2 about it) that an FE file stands for, checked
    against the vehicle file's [body]. Without a powertrain: the FE masses. With one, the FE file
    may hold the structure alone (its masses and the powertrain's are [body]'s) or the whole
    body (its masses are [body]'s, the powertrain's among them, e.g. as CONM2s); the one that
    agrees with [body] is taken (the powertrain then comes out of the core as on any body)."""
    alone = rigid_properties(fe)
    if powertrain is None:
        check_against_body(*alone, fe.source, body, origin)
        return alone
    both = with_powertrain(*alone, powertrain)
    if abs(alone[0] / body.mass_kg - 1) <= MASS_TOL:
        check_against_body(*alone, fe.source, body, origin)
        return alone
    check_against_body(*both, fe.source, body, origin, "the FE masses and the powertrain")
    return both


def with_powertrain(m: float, cg_m: np.ndarray, inertia: np.ndarray, powertrain) -> tuple[float, np.ndarray,
                                                                                        np.ndarray]:
    """The rigid body (kg, m, kg m^2 about its CG) of an FE structure and the powertrain that hangs
    on it (``powertrain``: its mass_kg, cg_mm and 3 x 3 inertia)."""
    mp, cp = powertrain.mass_kg, np.asarray(powertrain.cg_mm, float) * 1e-3
    total = m + mp
    cg = (m * cg_m + mp * cp) / total

    def shift(d):
        return d @ d * np.eye(3) - np.outer(d, d)

    return total, cg, inertia + m * shift(cg_m - cg) + powertrain.inertia + mp * shift(cp - cg)


def check_against_body(m: float, cg: np.ndarray, inertia: np.ndarray, source: str, body, origin: str,
                       what: str = "the FE masses") -> None:
    """The vehicle file's [body] must describe the same body as the FE masses (``m``, ``cg`` m,
    ``inertia`` about it; with the powertrain where the car has one), within stated tolerances."""
    cg_mm = cg * 1e3
    if abs(m / body.mass_kg - 1) > MASS_TOL:
        raise FEError(f"{origin}: body.mass_kg: found {body.mass_kg:g} kg, but {what} of {source} "
                      f"total {m:.1f} kg; expected them to agree within {100 * MASS_TOL:g} %")
    dist = float(np.linalg.norm(cg_mm - np.array(body.cg_mm)))
    if dist > CG_TOL_MM:
        raise FEError(f"{origin}: body.cg_mm: found {list(body.cg_mm)}, but the FE body's CG is "
                      f"{[round(float(c), 1) for c in cg_mm]} mm ({dist:.0f} mm away); expected within {CG_TOL_MM:g} mm")
    diag = np.diag(inertia)
    rel = np.abs(diag / np.array(body.inertia_kgm2) - 1)
    if rel.max() > INERTIA_TOL:
        raise FEError(f"{origin}: body.inertia_kgm2: found {list(body.inertia_kgm2)}, but the FE body gives "
                      f"{[round(float(v), 1) for v in diag]} kg m^2 about its CG; expected within "
                      f"{100 * INERTIA_TOL:g} %")


def map_points(fe: FEModes, points: dict[str, tuple[str, np.ndarray]], by_id: dict[str, int],
               tolerance_mm: float, origin: str, optional: tuple[str, ...] = ()) -> dict[str, int]:
    """FE node index for each point (key -> (label for messages, position in m)): the node
    named in ``by_id`` (same keys), else the nearest node within ``tolerance_mm``; a point
    whose key starts with one of ``optional`` and has no node that near is left out."""
    out = {}
    for name, (label, p) in points.items():
        if name in by_id:
            try:
                out[name] = fe.node_index(by_id[name])
            except KeyError:
                raise FEError(f"{origin}: body.flex.nodes.{name}: node {by_id[name]} is not in {fe.source}") from None
            continue
        d = np.linalg.norm(fe.xyz_m - p, axis=1)
        k = int(np.argmin(d))
        if d[k] * 1e3 > tolerance_mm:
            if name.startswith(optional):
                continue
            raise FEError(f"{origin}: {label} at {[round(float(c), 1) for c in p * 1e3]} mm: the nearest FE node "
                          f"({int(fe.node_id[k])}) is {d[k] * 1e3:.1f} mm away, more than node_tolerance_mm = "
                          f"{tolerance_mm:g}; expected a node near it, or name one in [body.flex.nodes]")
        out[name] = k
    return out


def write_npz(path, arrays: dict[str, np.ndarray]) -> None:
    """Write FE body arrays (the layout of the module docstring) as an NPZ file, atomically."""
    with atomic_path(path, suffix=".npz") as tmp:
        with open(tmp, "wb") as fh:
            np.savez(fh, **arrays)
