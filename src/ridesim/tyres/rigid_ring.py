"""``model = "rigid_ring"``: the MF-Swift-class belt on the rim from the .tir keys (ring_parameters.py),
built in MuJoCo by ring_mjcf.py, on the road's effective height and slope from the file's elliptical
tandem cams at the corner's static load, with the longitudinal force of its slip.

Its slip damper acts on a near-massless contact patch, so its car runs on implicitfast (which
treats actuator damping implicitly, ring_mjcf.py) at 0.8 ms: implicitfast costs ~12 us a step
more than Euler here (48 against 31 us at nv 63 against 47), so at 0.5 ms a rigid-ring run is
slower than 12x real time; its stiff part is implicit, so the step is set by accuracy: at 0.8 ms
the paper test's RMSI is 1.2-1.4 % (z) and 0.1-0.4 % (x) below a 0.5 ms run, 25 steps fill half
an RMSI interval (docs/tyres.md, "Rigid ring against envelope on the paper's test").
"""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ridesim.errors import UserError
from ridesim.tyres import tir as tirfile
from ridesim.tyres.base import Tyre, TyreModel, k_over_c
from ridesim.tyres.cams import TandemCamParams

LINEAR_MATRIX_REFUSAL = (
    "--method linear: the linear ride matrix of rigid-ring tyres is off against the nonlinear one by up to 20 % "
    "(front, DP12) and 36 % (rear, DP18) of each row's largest element on the paper's 10 mm bar (measured, all "
    "DPs; the envelope tyre's: 1.4 % and 8.1 %): the ring's DP derivatives are small (1-3e-5 m/s^2 per mm) and "
    "the bilinear term the linear model leaves out is of their size; use --method nonlinear, or --tyre envelope")


@dataclass(frozen=True)
class RigidRing(TyreModel):
    def require(self, tyre: Tyre, where: str, error: type[UserError]) -> None:
        if tyre.tir is None:
            raise error(f"{where}: the {self.name} model needs property_file (an MF-Tyre/MF-Swift .tir file) or "
                        "a [tyre.tir] table")

    def estimates(self, tyre: Tyre) -> dict[str, float]:
        """The estimated keys a rigid ring runs on (the envelope tyre needs none of them)."""
        return {k: v for k, v in tyre.estimated.items() if k in tirfile.RING_ONLY}

    def notes(self, tyre: Tyre, origin: str) -> list[str]:
        est = self.estimates(tyre)
        return [tirfile.estimate_note(origin, est)] if est else []

    def build(self, ctx, car, wheel, c: str, axle, sign: float, a: np.ndarray) -> None:
        """The rim keeps the wheel mass less the belt; ring, belt and patch (ring_mjcf.py)."""
        from ridesim.tyres import ring_mjcf

        rt = axle.tyre.ring()
        mass, inertia = rt.rim(axle.masses.wheel_kg, axle.masses.wheel_inertia_kgm2)
        wheel.mass, wheel.inertia = mass, list(inertia)
        fz = ctx.static_load(axle, sign)
        rt.check_load(fz, ctx.v.origin, f"axles.{axle.position}")
        ring_mjcf.add(ctx.spec, car, f"wheel_spin_{c}", c, rt, fz, a, ctx.contact_world(axle, sign), ctx.speed_mps)

    def add_sensors(self, spec, c: str) -> None:
        from ridesim.tyres import ring_mjcf

        ring_mjcf.add_sensors(spec, c)

    def built_on(self, model, c: str) -> bool:
        """Its normal force acts in a road-anchor frame."""
        import mujoco

        return mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, f"road_anchor_{c}") >= 0

    def rolling_radius(self, tyre: Tyre, design_radius_m: float, load: Callable[[], float]) -> float:
        """r_e at the corner's static load."""
        return tyre.ring().rolling_radius(load())

    def enveloping(self, tyre: Tyre, load: Callable[[], float]) -> TandemCamParams:
        """The .tir file's ellipses at the corner's static load."""
        a, b, c_exp, l_s = tyre.ring().cams(load())
        return TandemCamParams(radius=tyre.free_radius_m, a=a, b=b, c_exp=c_exp, l_s=l_s)

    def control(self, model, c: str, height: np.ndarray, rate: np.ndarray, slope: np.ndarray,
                speed_mps: float) -> np.ndarray:
        """The height along the effective plane's normal with its rate term (ring_mjcf.normal_control)."""
        from ridesim.tyres import ring_mjcf

        return ring_mjcf.normal_control(height, rate, slope, speed_mps, ring_mjcf.free_radius(model, c),
                                        k_over_c(model, c))

    def set_road_frame(self, model, control: np.ndarray, c: str, mocap_pos0: np.ndarray, distance: np.ndarray,
                       height: np.ndarray, slope: np.ndarray) -> None:
        """The road anchor (and contact cable top) along the road travelled, from its rest position."""
        from ridesim.tyres import ring_mjcf

        x0 = np.array(mocap_pos0[int(model.body(f"road_anchor_{c}").mocapid[0])], dtype=float)
        ring_mjcf.set_anchors(model, control, c, x0, distance, height, slope)

    def forces(self, model, sd: np.ndarray, c: str) -> tuple[np.ndarray, np.ndarray]:
        """The normal force along the anchor frame's z axis, plus the slip force (ring_mjcf.forces)."""
        from ridesim.tyres import ring_mjcf

        return ring_mjcf.forces(model, sd, c)


TYRE = RigidRing("rigid_ring", "MF-Swift-class belt from the .tir file", integrator="implicitfast",
                 timestep_s=0.0008, linear_matrix_refusal=LINEAR_MATRIX_REFUSAL)
