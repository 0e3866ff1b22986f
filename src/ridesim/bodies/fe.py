"""The body from the user's own FE modes (``[body.flex] source = "fe"``; docs/fe-body.md).

The modes come from an NPZ file or Nastran OP2 + BDF (fe_modes.py); in MuJoCo they are
modal DOFs with the attachment nodes tied to them (fe_ritz.py). Here: the
``[body.flex]`` keys, the body's rigid properties (from the FE masses), and its modes
compared with the FE file's.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import mujoco
import numpy as np

from ridesim import schema
from ridesim.bodies import fe_modes, fe_ritz, lumped
from ridesim.bodies.base import MM, BodySource, Build, Models, ModesTable, core_less
from ridesim.errors import UserError

if TYPE_CHECKING:
    from ridesim.bodies.free_modes import PointShapes
    from ridesim.vehicle.reader import Vehicle

NAME = "fe"
LENGTH_UNITS = tuple(fe_modes.LENGTH_UNITS)
NODE_GROUPS = ("fl", "fr", "rl", "rr", "sensors", "powertrain")  # the corners' body-side hardpoints, the sensors,
# the powertrain's mounts
NODE_TOLERANCE_MM = 50.0

NODES = schema.Section("body.flex.nodes.<group>", "FE node ids by point name: a corner's body-side hardpoint "
                       "(fl, fr, rl, rr) or a sensor (sensors).", (
    schema.Field("<point>", "integer", "the FE node that carries the point"),), open_keys=True)
NODE_TABLES = schema.Section("body.flex.nodes", "FE nodes named for points (the others: the nearest node).", tuple(
    schema.Field(g, "table", f"the {g} points' nodes", default=schema.OPTIONAL, section=NODES) for g in NODE_GROUPS))
SECTION = schema.Section("body.flex", "The body from the user's FE modes (an NPZ file, or Nastran OP2 + BDF).", (
    schema.Field("source", "choice", "the body source", choices=(NAME,)),
    schema.Field("modes_file", "path", "the modes: an NPZ file (docs/conventions.md) or a Nastran SOL 103 OP2"),
    schema.Field("grid_file", "path", "the BDF of the OP2's run (grids and masses)", default=schema.OPTIONAL),
    schema.Field("length_unit", "choice", "the Nastran model's length unit (mm: mm-t-s-N, m: m-kg-s-N)",
                 choices=LENGTH_UNITS, default="mm"),
    schema.Field("modes", "integers", "the mode numbers to keep (else max_hz, else all elastic modes)", lo=1,
                 default=schema.OPTIONAL),
    schema.Field("max_hz", "number", "keep the elastic modes up to this frequency", unit="Hz", lo=0.0, hi=1e4,
                 strict_lo=True, default=schema.OPTIONAL),
    schema.Field("damping_ratio", "any", "a modal damping ratio in 0..0.5, or a list of one per kept mode "
                 "(none: the file's)", default=schema.OPTIONAL),
    schema.Field("node_tolerance_mm", "number", "how far a point may be from its nearest FE node", unit="mm",
                 lo=0.0, hi=1e4, strict_lo=True, default=NODE_TOLERANCE_MM),
    schema.Field("nodes", "table", "FE node ids named for points", default={}, section=NODE_TABLES),
))
RATIOS = schema.Field("damping_ratio", "numbers", "one modal damping ratio per kept mode", lo=0.0, hi=0.5)
RATIO = schema.Field("damping_ratio", "number", "a modal damping ratio", lo=0.0, hi=0.5)


@dataclass(frozen=True)
class FEFlex:
    """``[body.flex]`` of an FE body: its files (absolute paths), which modes it keeps, their
    damping and which FE node carries which point."""

    modes_file: str
    grid_file: str | None = None
    length_unit: str = "mm"
    modes: tuple[int, ...] | None = None
    max_hz: float | None = None
    damping_ratio: float | tuple[float, ...] | None = None
    node_tolerance_mm: float = NODE_TOLERANCE_MM
    nodes: dict[str, dict[str, int]] = field(default_factory=dict)
    source: str = NAME

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {"source": self.source, "modes_file": self.modes_file}
        for key in ("grid_file", "length_unit", "modes", "max_hz", "damping_ratio", "node_tolerance_mm"):
            v = getattr(self, key)
            if v is not None:
                out[key] = list(v) if isinstance(v, tuple) else v
        out["nodes"] = {g: dict(t) for g, t in self.nodes.items()}
        return out


@dataclass(frozen=True)
class FEMode:
    mode: int  # the FE file's mode number
    fe_hz: float
    model_hz: float  # from the compiled body model (constrained eigenproblem)
    mac: float  # model shape vs FE shape: translations at the attachment nodes (and the sensors on them) along their slides
    damping_ratio: float

    def row(self) -> dict:
        """The mode as ``ridesim modal --json`` gives it."""
        return {"mode": self.mode, "name": f"FE mode {self.mode}", "fe_hz": self.fe_hz, "model_hz": self.model_hz,
                "mac": self.mac, "damping_ratio": self.damping_ratio}


class FESource(BodySource):
    name = NAME
    title = "the user's FE modes (NPZ, or Nastran OP2 + BDF)"
    section = SECTION
    carries_seats = False

    def read(self, rd: schema.Reader, d: dict, path: str, sensors: tuple[str, ...]) -> FEFlex:
        out = SECTION.read(rd, d, path)
        if "modes" in out and "max_hz" in out:
            raise rd.error(f"{rd.origin}: {path}: both modes and max_hz given; expected at most one")
        for key in ("modes_file", "grid_file"):
            if key in out:
                out[key] = rd.file(out[key])
        if "damping_ratio" in out:
            out["damping_ratio"] = rd.value(RATIOS if isinstance(out["damping_ratio"], list) else RATIO, d,
                                            "damping_ratio", path)
        return FEFlex(**out)

    def rigid(self, vehicle: Vehicle):
        m, cg, inertia = fe_modes.body_of(fe_modes.read(vehicle.body.flex), vehicle.body,
                                          getattr(vehicle, "powertrain", None), vehicle.origin)
        return m, np.asarray(cg, float) / MM, inertia

    def prepare(self, vehicle: Vehicle, models: Models) -> None:
        fe_ritz.plan(vehicle, models)

    def check(self, vehicle: Vehicle, models: Models) -> None:
        p = fe_ritz.plan(vehicle, models)  # reads, selects and maps the FE body
        core_less(vehicle, p.mass_kg, p.cg_m, p.inertia_kgm2, *fe_ritz.point_masses(p))

    def part(self, b: Build) -> fe_ritz.FEPart:
        return fe_ritz.FEPart(b)

    def mount_mm(self, vehicle: Vehicle, axle_name: str, side: str) -> np.ndarray:
        return np.asarray(lumped.default_mount_mm(vehicle, axle_name, side), float)  # where a lumped body's mount is

    def modes(self, vehicle: Vehicle, models: Models) -> list[FEMode]:
        """Each kept FE mode against the generated body's own (compiled) free-free modes."""
        from ridesim.bodies.free_modes import mac  # (scipy: imported when modes are asked for)

        model, b, w2, shapes, elastic = _model_modes(vehicle, models)
        part = b.body
        plan = part.plan
        data = mujoco.MjData(model)
        mujoco.mj_forward(model, data)
        rot = data.body("chassis").xmat.reshape(3, 3)
        jac = []
        for k, axes in part.node_axes.items():
            jp, jr = np.zeros((3, model.nv)), np.zeros((3, model.nv))
            mujoco.mj_jacBody(model, data, jp, jr, model.body(plan.node_name(k)).id)
            jac.append(axes @ np.vstack([rot.T @ jp, rot.T @ jr]))  # node motion along its DOFs (body axes) per qvel
        jac = np.vstack(jac)
        kept = plan.kept
        fe_shapes = fe_ritz.node_shapes(kept, part.node_axes)
        out = []
        for j in range(len(kept.mode_id)):
            i = elastic[j]
            model_shape = jac @ shapes[:, i]
            fe_shape = fe_shapes[:, j]
            out.append(FEMode(int(kept.mode_id[j]), float(kept.freq_hz[j]), float(np.sqrt(w2[i]) / (2 * np.pi)),
                              mac(model_shape, fe_shape), float(kept.damping_ratio[j])))
        return out

    def point_shapes(self, vehicle: Vehicle, models: Models) -> PointShapes:
        """The kept modes at the body points: the FE file's mass-normalised translations at each
        point's node, in the sign of the compiled model's modes (each point moving with its node body)."""
        from ridesim.bodies.free_modes import point_shapes, shapes_at

        model, b, w2, vecs, elastic = _model_modes(vehicle, models)
        plan = b.body.plan
        elastic = elastic[: len(plan.kept.mode_id)]
        points = models.body_points(vehicle)
        on_node = {key: plan.point_node[key] in plan.nodes for key in points}  # else a sensor on the core
        carriers = {key: plan.node_name(plan.point_node[key]) if on_node[key] else "chassis" for key in points}
        shapes = shapes_at(model, points, carriers, vecs[:, elastic])
        # the FE file's own shapes at the mapped nodes, in the sign of the model's (read at the node
        # bodies): the model's modes are these (modes(), MAC 1.000) but it moves a node only along
        # the slides its parts need
        fe = np.stack([[plan.kept.phi[j][plan.point_node[k], :3] for k in points] for j in range(len(elastic))])
        mask = np.array([on_node[k] for k in points], float)[None, :, None]
        sign = np.sign(np.einsum("mpi,mpi->m", fe * mask, shapes))
        shapes = fe * np.where(sign == 0, 1.0, sign)[:, None, None]  # (a mode the node bodies do not see: as filed)
        return point_shapes(points, np.sqrt(w2[elastic]) / (2 * np.pi), shapes)

    def modes_text(self, modes: list[FEMode]) -> str:
        lines = ["Free-free body modes: the FE file's against the generated model's (MAC at the attachment "
                 "nodes)", f"{'mode':>4} {'FE Hz':>9} {'model Hz':>9} {'diff':>8} {'MAC':>6} {'damping':>8}"]
        for m in modes:
            lines.append(f"{m.mode:4d} {m.fe_hz:9.3f} {m.model_hz:9.3f} {100 * (m.model_hz / m.fe_hz - 1):+7.3f}% "
                         f"{m.mac:6.4f} {m.damping_ratio:8.3f}")
        return "\n".join(lines)

    def modes_table(self, modes: list[FEMode]) -> ModesTable:
        rows = [[m.mode, f"{m.fe_hz:.3f}", f"{m.model_hz:.3f}", f"{100 * (m.model_hz / m.fe_hz - 1):+.3f} %",
                 f"{m.mac:.4f}", f"{m.damping_ratio:.3f}"] for m in modes]
        return ModesTable(["FE mode", "FE Hz", "ridesim Hz", "ridesim vs FE", "MAC at the attachment nodes",
                           "damping ratio"], rows,
                          "Table 14: the kept free-free modes of the FE body (vehicle file 'body.flex') against the "
                          "generated model's (MuJoCo mass matrix, stiffness and node constraints)", 1)

    def export_arrays(self, vehicle: Vehicle, models: Models) -> dict[str, np.ndarray]:
        raise UserError(f"{vehicle.origin}: body.flex.source: found {self.name!r}, expected a lumped body to export "
                        f"(this body already is a file: {vehicle.body.flex.modes_file})")


def _model_modes(vehicle: Vehicle, models: Models):
    """Model, builder, w^2 and shapes (qvel space) of the FE body's compiled model, and the
    indices of its elastic modes."""
    from ridesim.bodies.free_modes import constrained_modes

    spec, b = models.build_body_only(vehicle)
    model = spec.compile()
    eq_tendons = [model.eq_obj1id[i] for i in range(model.neq) if model.eq_type[i] == mujoco.mjtEq.mjEQ_TENDON]
    w2, shapes = constrained_modes(model, eq_tendons)
    elastic = np.flatnonzero(w2 > (2 * np.pi * fe_modes.RIGID_MODE_HZ) ** 2)
    return model, b, w2, shapes, elastic


SOURCE = FESource()
