"""Static design factors (SDFs) and other kinematic characteristics from carrier poses.

Definitions are those of DESIGN.md section 1, for the right corner (the left is its
mirror, so the values are the same). Angles in degrees, lengths in mm.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ridesim.kinematics import Linkage, Poses

SDF_NAMES = ("toe", "camber", "wheelbase_change", "kingpin_offset", "caster")
SDF_UNITS = {"toe": "deg", "camber": "deg", "wheelbase_change": "mm", "kingpin_offset": "mm", "caster": "deg"}
EXTRA_NAMES = (
    "kingpin_inclination",
    "mechanical_trail",
    "track_change",
    "spring_length",
    "motion_ratio",
    "roll_centre_height",
)
EXTRA_UNITS = {
    "kingpin_inclination": "deg",
    "mechanical_trail": "mm",
    "track_change": "mm",
    "spring_length": "mm",
    "motion_ratio": "-",
    "roll_centre_height": "mm",
}


def spin_axis_from_alignment(toe_deg: float, camber_deg: float) -> np.ndarray:
    """Outboard unit spin axis of the right wheel for a static toe and camber (deg)."""
    t, c = np.radians(toe_deg), np.radians(camber_deg)
    return np.array([-np.sin(t) * np.cos(c), np.cos(t) * np.cos(c), -np.sin(c)])


@dataclass(frozen=True)
class Corner:
    """A solvable corner with what the SDFs need besides the linkage.

    axle: 'front' or 'rear' (sign of the wheelbase change); spin_axis0: outboard spin axis
    at design; radius: design height of the wheel centre above the tyre contact point, mm.
    """

    linkage: Linkage
    axle: str
    spin_axis0: np.ndarray
    radius: float

    def solve(self, travel) -> Poses:
        return self.linkage.solve(travel)

    def curves(self, travel, extras: bool = True) -> dict[str, np.ndarray]:
        """All SDF (and, with extras, the other) curves at each stroke (mm)."""
        poses = self.solve(travel)
        return self.factors(poses, extras)

    def factors(self, poses: Poses, extras: bool = True) -> dict[str, np.ndarray]:
        lk = self.linkage
        hp = lk.hardpoints
        a = np.einsum("nij,j->ni", poses.R, self.spin_axis0)
        out: dict[str, np.ndarray] = {
            "travel": poses.travel.copy(),
            "toe": np.degrees(np.arctan2(-a[:, 0], a[:, 1])),
            "camber": np.degrees(np.arcsin(np.clip(-a[:, 2], -1.0, 1.0))),
        }
        dx = poses.p[:, 0] - lk.p0[0]
        out["wheelbase_change"] = -dx if self.axle == "front" else dx
        contact = self.contact_centre(poses, a)
        steer = lk.template.steering_axis
        nan = np.full(len(poses.travel), np.nan)
        if steer is not None:
            lower = self._point(steer[0], poses)
            upper = self._point(steer[1], poses)
            k = upper - lower
            k /= np.linalg.norm(k, axis=1)[:, None]
            ground = lower + k * ((contact[:, 2] - lower[:, 2]) / k[:, 2])[:, None]
            out["kingpin_offset"] = contact[:, 1] - ground[:, 1]
            out["caster"] = np.degrees(np.arctan2(k[:, 0], k[:, 2]))
            kpi = np.degrees(np.arctan2(-k[:, 1], k[:, 2]))
            trail = contact[:, 0] - ground[:, 0]
        else:
            out["kingpin_offset"] = nan.copy()
            out["caster"] = nan.copy()
            kpi, trail = nan.copy(), nan.copy()
        if not extras:
            return out
        c0 = self.contact_centre(lk.design_poses(np.zeros(1)), self.spin_axis0[None])[0]
        out["kingpin_inclination"] = kpi
        out["mechanical_trail"] = trail
        out["track_change"] = 2.0 * (contact[:, 1] - c0[1])
        twist = lk.tangent(poses)
        v_p, omega = twist[:, :3], twist[:, 3:]
        sl = self._point(lk.template.spring_points[0], poses)
        su = self._point(lk.template.spring_points[1], poses)
        spring = su - sl
        length = np.linalg.norm(spring, axis=1)
        v_sl = v_p + np.cross(omega, sl - poses.p)
        out["spring_length"] = length
        out["motion_ratio"] = np.einsum("ni,ni->n", spring / length[:, None], v_sl)  # -dL/ds
        v_c = v_p + np.cross(omega, contact - poses.p)
        # Front view: the line through the contact centre normal to its (y, z) path meets
        # the vehicle centreline at the roll centre; height measured above the contact centre.
        with np.errstate(divide="ignore", invalid="ignore"):
            out["roll_centre_height"] = contact[:, 1] * v_c[:, 1] / v_c[:, 2]
        return out

    def _point(self, name: str, poses: Poses) -> np.ndarray:
        lk = self.linkage
        x = lk.hardpoints[name]
        if lk.template.hardpoint(name).attach == "carrier":
            return poses.point(x - lk.p0)
        return np.tile(x, (len(poses.travel), 1))

    def contact_centre(self, poses: Poses, axis: np.ndarray) -> np.ndarray:
        """Lowest point of the wheel circle (radius ``self.radius``) for spin axes (N, 3)."""
        down = np.array([0.0, 0.0, -1.0]) + axis[:, 2:3] * axis
        down /= np.linalg.norm(down, axis=1)[:, None]
        return poses.p + self.radius * down
