"""Static design factors (SDFs) and other kinematic characteristics from carrier poses.

Definitions are those of docs/conventions.md (frames, SDFs), for the right corner (the left is its
mirror, so the values are the same). Angles in degrees, lengths in mm.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ridesim.kinematics.linkage import Linkage, Poses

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
        lower_name, upper_name = lk.template.spring_points
        spring = self._point(upper_name, poses) - self._point(lower_name, poses)
        length = np.linalg.norm(spring, axis=1)
        v_sl = lk.point_velocity(lower_name, poses, twist) - lk.point_velocity(upper_name, poses, twist)
        out["spring_length"] = length
        out["motion_ratio"] = np.einsum("ni,ni->n", spring / length[:, None], v_sl)  # -dL/ds
        v_c = v_p + np.cross(omega, contact - poses.p)
        # Front view: the line through the contact centre normal to its (y, z) path meets
        # the vehicle centreline at the roll centre; height measured above the contact centre.
        with np.errstate(divide="ignore", invalid="ignore"):
            out["roll_centre_height"] = contact[:, 1] * v_c[:, 1] / v_c[:, 2]
        return out

    # --- derivatives with respect to hardpoints (design sensitivities) -------------------
    def factor_tangents(self, poses: Poses, dq: np.ndarray, tangents: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
        """Directional derivatives (N, M) of the five SDFs of :meth:`factors` (extras=False).

        ``dq`` (N, M, 6): carrier variation (dp, dtheta) per unit of each of M directions;
        ``tangents``: {hardpoint: (M, 3)} the hardpoint moves of the same directions (missing
        names do not move). Gives dC/dq dq + dC/dh|q, analytic (chain rule written out).
        NaN for kingpin offset and caster where the template has no steering axis.
        """
        m = dq.shape[1]
        zero = np.zeros((m, 3))
        dp, dth = dq[..., :3], dq[..., 3:]
        a = np.einsum("nij,j->ni", poses.R, self.spin_axis0)  # (N, 3)
        da = np.cross(dth, a[:, None, :])  # (N, M, 3)
        deg = np.degrees(1.0)
        out: dict[str, np.ndarray] = {
            "toe": deg * (-a[:, 1:2] * da[..., 0] + a[:, 0:1] * da[..., 1]) / (a[:, 0:1] ** 2 + a[:, 1:2] ** 2),
            "camber": deg * -da[..., 2] / np.sqrt(1.0 - a[:, 2:3] ** 2),
            "wheelbase_change": -dp[..., 0] if self.axle == "front" else dp[..., 0].copy(),
        }
        steer = self.linkage.template.steering_axis
        if steer is None:
            out["kingpin_offset"] = np.full(dp.shape[:2], np.nan)
            out["caster"] = np.full(dp.shape[:2], np.nan)
            return out
        # contact centre = p + radius * normalise((0, 0, -1) + a_z a)
        g = np.array([0.0, 0.0, -1.0]) + a[:, 2:3] * a
        gn = np.linalg.norm(g, axis=1)[:, None]
        down = g / gn
        dg = da[..., 2:3] * a[:, None, :] + a[:, None, 2:3] * da
        ddown = (dg - np.einsum("nmi,ni->nm", dg, down)[..., None] * down[:, None, :]) / gn[:, None]
        contact = poses.p + self.radius * down
        dcontact = dp + self.radius * ddown

        def point_and_tangent(name):
            x = self._point(name, poses)
            tx = tangents.get(name, zero)
            if self.linkage.template.hardpoint(name).attach == "carrier":
                return x, dp + np.cross(dth, (x - poses.p)[:, None, :]) + np.einsum("nij,mj->nmi", poses.R, tx)
            return x, np.broadcast_to(tx, dp.shape)

        lower, dlower = point_and_tangent(steer[0])
        upper, dupper = point_and_tangent(steer[1])
        kv = upper - lower
        kn = np.linalg.norm(kv, axis=1)[:, None]
        k = kv / kn
        dkv = dupper - dlower
        dk = (dkv - np.einsum("nmi,ni->nm", dkv, k)[..., None] * k[:, None, :]) / kn[:, None]
        height = (contact[:, 2] - lower[:, 2])[:, None]  # (N, 1)
        tpar = height / k[:, 2:3]
        dtpar = ((dcontact[..., 2] - dlower[..., 2]) * k[:, 2:3] - height * dk[..., 2]) / k[:, 2:3] ** 2
        dground_y = dlower[..., 1] + dk[..., 1] * tpar + k[:, 1:2] * dtpar
        out["kingpin_offset"] = dcontact[..., 1] - dground_y
        out["caster"] = deg * (k[:, 2:3] * dk[..., 0] - k[:, 0:1] * dk[..., 2]) / (k[:, 0:1] ** 2 + k[:, 2:3] ** 2)
        return out

    def sensitivities(self, poses: Poses, tangents: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
        """Total derivatives dC/dh (N, M) of the SDF curves at fixed stroke (implicit function).

        ``poses``: converged poses (from :meth:`solve`); ``tangents``: {hardpoint: (M, 3)}.
        dC/dh = dC/dq dq/dh + dC/dh|q with dq/dh = -Phi_q^-1 Phi_h (no re-solve).
        """
        dq = self.linkage.pose_sensitivity(poses, tangents)
        return self.factor_tangents(poses, dq, tangents)

    def _point(self, name: str, poses: Poses) -> np.ndarray:
        return self.linkage.point(name, poses)

    def contact_centre(self, poses: Poses, axis: np.ndarray) -> np.ndarray:
        """Lowest point of the wheel circle (radius ``self.radius``) for spin axes (N, 3)."""
        down = np.array([0.0, 0.0, -1.0]) + axis[:, 2:3] * axis
        down /= np.linalg.norm(down, axis=1)[:, None]
        return poses.p + self.radius * down
