"""The generated vehicle: build, settle to static equilibrium, write MJCF, summarise."""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np

from ridesim import bodies
from ridesim.model import builder, loads, statics
from ridesim.vehicle.reader import Vehicle, to_mm

KEY_SETTLED = "settled"


@dataclass
class VehicleModel:
    """A compiled full-vehicle model at static equilibrium (keyframe ``settled``)."""

    vehicle: Vehicle
    spec: mujoco.MjSpec
    model: mujoco.MjModel
    equilibrium: statics.Equilibrium
    assets: dict[str, bytes]

    @property
    def file_stem(self) -> str:
        from ridesim.outputs import safe_name

        return safe_name(self.vehicle.name.replace("-", "_"), "name")

    def settled_data(self) -> mujoco.MjData:
        data = mujoco.MjData(self.model)
        mujoco.mj_resetDataKeyframe(self.model, data, self.model.key(KEY_SETTLED).id)
        mujoco.mj_forward(self.model, data)
        return data

    def summary(self) -> dict:
        m = self.model
        data = self.settled_data()
        chassis = m.body("chassis").id
        wc_z = {c: float(data.site(f"wheel_centre_{c}").xpos[2]) for c, _, _ in builder.CORNERS}
        return {
            "name": self.vehicle.name,
            "bodies": int(m.nbody - 1),
            "dof": int(m.nv),
            "equality_rows": int(sum(3 if t == mujoco.mjtEq.mjEQ_CONNECT else 1 for t in m.eq_type)),
            "equalities": int(m.neq),
            "total_mass_kg": float(m.body_subtreemass[chassis]),
            "corner_loads_n": self.equilibrium.tyre_loads_n,
            "static_strokes_mm": {k: float(v) for k, v in self.equilibrium.strokes_mm.items()},
            "spring_preloads_n": {k: float(v) for k, v in self.equilibrium.preloads.spring_n.items()},
            "wheel_centre_height_mm": {k: float(to_mm(v)) for k, v in wc_z.items()},
            "cg_height_mm": float(to_mm(data.subtree_com[chassis][2])),
            "timestep_s": float(m.opt.timestep),
        }


def check(vehicle: Vehicle) -> None:
    """What a vehicle file must allow before any model is built: a body that the lumps fit
    in (or an FE body that reads, maps and matches [body]), a car that stands on four
    wheels, springs that carry it within the travel (bushings of any stiffness: a run fits them to
    its step, bushing_step)."""
    bodies.of(vehicle).check(vehicle, builder)
    statics.first_estimate(vehicle)
    for pos, ax in vehicle.axles.items():  # a .tir must give a tyre at the corner's static load
        if ax.tyre.tir is not None:
            for side in ("left", "right"):
                ax.tyre.ring().check_load(loads.static_load(vehicle, pos, side), vehicle.origin, f"axles.{pos}")


def build_vehicle_model(vehicle: Vehicle, equilibrium: statics.Equilibrium | None = None) -> VehicleModel:
    """Build and settle (or reuse a flat-road ``equilibrium``) the full vehicle, as written to MJCF
    (a run builds its own model: ride.prepare)."""
    from ridesim import mjlog

    mjlog.install()
    if equilibrium is None:
        equilibrium = statics.flat_road(vehicle)
    spec, b = builder.build(vehicle, equilibrium.preloads)
    spec.add_key(name=KEY_SETTLED, qpos=equilibrium.qpos, ctrl=np.zeros(len(spec.actuators)))
    model = spec.compile()
    return VehicleModel(vehicle, spec, model, equilibrium, b.assets)


def write(vm: VehicleModel, out_dir: str | Path) -> Path:
    """Write <name>.xml and assets/ into ``out_dir``, all or nothing (:class:`ridesim.outputs.OutputPlan`;
    other files there stay); a file that cannot be written is a WriteError naming it."""
    from ridesim import files
    from ridesim.outputs import OutputPlan

    xml = vm.spec.to_xml()
    with OutputPlan() as plan:
        tmp = plan.folder(out_dir, "output folder")
        for name, data in sorted(vm.assets.items()):
            files.write_bytes(tmp / "assets" / name, data)
        files.write_text(tmp / f"{vm.file_stem}.xml", xml)
        mujoco.MjModel.from_xml_path(str(tmp / f"{vm.file_stem}.xml"))  # what we write must load
    return Path(out_dir) / f"{vm.file_stem}.xml"
