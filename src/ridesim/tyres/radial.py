"""The radial tyre: a push-only spring-damper at the wheel's contact point, fed the road height.

Actuator ``tyre_<c>`` at the contact site ``contact_<c>`` (the design contact point, on the
carrier), along world Z from the site ``road_origin``: ctrl = road height + (c/k) road rate, so
the force is k (z_road - z + r_free - r_design) + c (dz_road - dz), z the contact point's height;
it pushes but cannot pull (lift-off). No contact, no Python in the step loop; the car runs on
MuJoCo's Euler integrator (implicit in joint damping). What road height the spring sees is the
model's ``enveloping`` (envelope.py: tandem cams; point.py: the raw road).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ridesim.tyres.base import Tyre, TyreModel, k_over_c


@dataclass(frozen=True)
class RadialSpring(TyreModel):
    """A radial spring-damper of the tyre's stiffness and damping (VERTICAL_STIFFNESS, the slope at
    FNOMIN, with a .tir file)."""

    def notes(self, tyre: Tyre, origin: str) -> list[str]:
        if tyre.tir is None or tyre.ring().is_linear:
            return []
        return [f"ridesim: warning: {origin}: the {self.name} tyre is a linear spring of VERTICAL_STIFFNESS "
                f"{tyre.tir['VERTICAL']['VERTICAL_STIFFNESS']:.6g} N/m (the slope at FNOMIN); the file's "
                "nonlinear vertical characteristic is used by the rigid ring"]

    def build(self, ctx, car, wheel, c: str, axle, sign: float, a: np.ndarray) -> None:
        import mujoco

        t = axle.tyre
        car.add_site(name=f"contact_{c}", pos=ctx.contact_offset(axle, sign), size=[0.01] * 3,
                     rgba=[0.9, 0.2, 0.2, 1])
        k, damp = ctx.si_rate(t.stiffness_n_per_mm), t.damping_ns_per_m
        free_minus_design = ctx.si(t.free_radius_mm - axle.design_radius_mm)
        act = ctx.spec.add_actuator(name=f"tyre_{c}", trntype=mujoco.mjtTrn.mjTRN_SITE, target=f"contact_{c}",
                                    refsite="road_origin", gear=[0, 0, 1, 0, 0, 0])
        act.gaintype, act.biastype = mujoco.mjtGain.mjGAIN_FIXED, mujoco.mjtBias.mjBIAS_AFFINE
        act.gainprm[0] = k
        act.biasprm[:3] = [k * free_minus_design, -k, -damp]
        act.forcelimited = True
        act.forcerange = [0.0, 1e6]

    def add_sensors(self, spec, c: str) -> None:
        import mujoco

        spec.add_sensor(name=f"tyre_load_{c}", type=mujoco.mjtSensor.mjSENS_ACTUATORFRC,
                        objtype=mujoco.mjtObj.mjOBJ_ACTUATOR, objname=f"tyre_{c}")

    def built_on(self, model, c: str) -> bool:
        """A tyre actuator that acts from the road origin (the models built so take the same inputs)."""
        import mujoco

        i = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_ACTUATOR, f"tyre_{c}")
        return i >= 0 and int(model.actuator_trnid[i, 1]) == model.site("road_origin").id

    def control(self, model, c: str, height: np.ndarray, rate: np.ndarray, slope: np.ndarray,
                speed_mps: float) -> np.ndarray:
        """Height + (k/c) rate (m)."""
        return height + k_over_c(model, c) * rate

    def forces(self, model, sd: np.ndarray, c: str) -> tuple[np.ndarray, np.ndarray]:
        """The spring's load; no longitudinal force."""
        load = sd[:, model.sensor(f"tyre_load_{c}").adr[0]].copy()
        return load, np.zeros_like(load)
