"""Suspension kinematics: Newton-Raphson on the composite-joint constraints (paper Eqs. 1-2).

The wheel carrier of one right-hand corner is a rigid body; its pose is the wheel-centre
position p (mm) and the rotation R from the design position (R = I, p = p0 at design).
The template's joints give 5 constraint equations (paper Table 2); the wheel stroke s
(wheel-centre Z relative to the body, mm, + = bump) is the independent coordinate, so the
remaining 5 coordinates are dependent. Newton-Raphson uses the analytic Jacobian with
respect to the carrier's variation (dp, dtheta): a carrier point r moves by
dr = dp + dtheta x (r - p), and R is updated as R <- exp(dtheta) R.

Residuals are in mm: an SS/SR length constraint is (d.d - l^2) / (2 l), which equals
|d| - l to first order. The solve stops when every residual is below ``TOL_MM``.

Sweeps run the Newton iterations for all strokes at once from a tangent predictor
taken at the design position; any stroke that does not converge is reached by
step-halving continuation out from the nearest converged stroke.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ridesim.errors import UserError
from ridesim.templates import Joint, Template

TOL_MM = 1e-10  # residual tolerance of every constraint, mm
MAX_ITER = 25
MIN_CONTINUATION_STEP_MM = 1e-3


class AssemblyError(UserError):
    """The linkage cannot be assembled at the requested stroke."""


def skew(v: np.ndarray) -> np.ndarray:
    """Cross-product matrices of vectors (..., 3) -> (..., 3, 3)."""
    out = np.zeros(v.shape[:-1] + (3, 3))
    out[..., 0, 1], out[..., 0, 2] = -v[..., 2], v[..., 1]
    out[..., 1, 0], out[..., 1, 2] = v[..., 2], -v[..., 0]
    out[..., 2, 0], out[..., 2, 1] = -v[..., 1], v[..., 0]
    return out


def rotation_from_vector(theta: np.ndarray) -> np.ndarray:
    """Rodrigues: rotation vectors (..., 3) rad -> rotation matrices (..., 3, 3)."""
    angle = np.linalg.norm(theta, axis=-1)[..., None, None]
    k = skew(theta)
    small = angle < 1e-8
    safe = np.where(small, 1.0, angle)
    a = np.where(small, 1.0 - angle**2 / 6.0, np.sin(safe) / safe)
    b = np.where(small, 0.5 - angle**2 / 24.0, (1.0 - np.cos(safe)) / safe**2)
    return np.eye(3) + a * k + b * (k @ k)


@dataclass(frozen=True)
class _JointGeometry:
    """Design-derived constants of one joint, in carrier-local (relative to p0) or body coordinates."""

    joint: Joint
    carrier_local: np.ndarray  # (3,) carrier point minus p0 at design
    body_point: np.ndarray  # (3,) SS: inner point; SR: foot point on bush axis; SC: top mount
    length: float  # SS/SR: link length, mm
    axis: np.ndarray | None = None  # SR: bush axis (body); SC: (2, 3) carrier-local normals


@dataclass(frozen=True)
class Poses:
    """Carrier poses for a set of strokes: travel (N,) mm, p (N, 3) mm, R (N, 3, 3)."""

    travel: np.ndarray
    p: np.ndarray
    R: np.ndarray

    def point(self, local: np.ndarray) -> np.ndarray:
        """World position (N, 3) mm of a carrier point given relative to p0 at design."""
        return self.p + np.einsum("nij,j->ni", self.R, local)


@dataclass
class Linkage:
    """One right-hand corner, ready to solve: a template with its hardpoints (mm)."""

    template: Template
    hardpoints: dict[str, np.ndarray]
    joints: list[_JointGeometry] = field(init=False)
    p0: np.ndarray = field(init=False)

    def __post_init__(self) -> None:
        hp = {k: np.asarray(v, dtype=float) for k, v in self.hardpoints.items()}
        self.hardpoints = hp
        self.p0 = hp["wheel_centre"].copy()
        self.joints = [self._geometry(j, hp) for j in self.template.joints]

    def _geometry(self, j: Joint, hp: dict[str, np.ndarray]) -> _JointGeometry:
        c = hp[j.points[0]]
        local = c - self.p0
        if j.kind == "SS":
            b = hp[j.points[1]]
            return _JointGeometry(j, local, b, float(np.linalg.norm(c - b)))
        if j.kind == "SR":
            a, b = hp[j.points[1]], hp[j.points[2]]
            h = (b - a) / np.linalg.norm(b - a)
            foot = a + h * np.dot(c - a, h)
            return _JointGeometry(j, local, foot, float(np.linalg.norm(c - foot)), h)
        top = hp[j.points[1]]
        u = (top - c) / np.linalg.norm(top - c)
        helper = np.array([1.0, 0.0, 0.0]) if abs(u[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
        e1 = np.cross(u, helper)
        e1 /= np.linalg.norm(e1)
        e2 = np.cross(u, e1)
        return _JointGeometry(j, local, top, 0.0, np.stack([e1, e2]))

    # --- constraints -------------------------------------------------------------------
    def residuals(self, poses: Poses, with_jacobian: bool = True):
        """Constraint residuals (N, 6) mm (5 joint rows + the stroke row) and Jacobian (N, 6, 6).

        Jacobian columns: the carrier variation (dp_x, dp_y, dp_z, dtheta_x, dtheta_y, dtheta_z).
        """
        n = len(poses.travel)
        res = np.empty((n, 6))
        jac = np.zeros((n, 6, 6)) if with_jacobian else None
        row = 0
        for g in self.joints:
            r = poses.point(g.carrier_local)
            w = r - poses.p
            if g.joint.kind in ("SS", "SR"):
                d = r - g.body_point
                res[:, row] = (np.einsum("ni,ni->n", d, d) - g.length**2) / (2.0 * g.length)
                if with_jacobian:
                    jac[:, row, :3] = d / g.length
                    jac[:, row, 3:] = np.cross(w, d) / g.length
                row += 1
                if g.joint.kind == "SR":
                    res[:, row] = d @ g.axis
                    if with_jacobian:
                        jac[:, row, :3] = g.axis
                        jac[:, row, 3:] = np.cross(w, g.axis)
                    row += 1
            else:  # SC: top mount on the carrier's strut axis
                dtop = g.body_point - r
                to_top = g.body_point - poses.p
                for k in range(2):
                    e = np.einsum("nij,j->ni", poses.R, g.axis[k])
                    res[:, row] = np.einsum("ni,ni->n", e, dtop)
                    if with_jacobian:
                        jac[:, row, :3] = -e
                        jac[:, row, 3:] = np.cross(e, to_top)
                    row += 1
        res[:, 5] = poses.p[:, 2] - (self.p0[2] + poses.travel)
        if with_jacobian:
            jac[:, 5, 2] = 1.0
        return res, jac

    def joint_rows(self) -> list[tuple[Joint, slice]]:
        """Which residual rows belong to which joint."""
        out, row = [], 0
        for g in self.joints:
            out.append((g.joint, slice(row, row + g.joint.equations)))
            row += g.joint.equations
        return out

    def design_poses(self, travel: np.ndarray) -> Poses:
        travel = np.atleast_1d(np.asarray(travel, dtype=float))
        n = len(travel)
        return Poses(travel, np.tile(self.p0, (n, 1)), np.tile(np.eye(3), (n, 1, 1)))

    def tangent(self, poses: Poses) -> np.ndarray:
        """d(dp, dtheta)/ds at each pose (N, 6): carrier velocity per mm of stroke."""
        _, jac = self.residuals(poses)
        rhs = np.zeros((len(poses.travel), 6, 1))
        rhs[:, 5, 0] = 1.0
        return np.linalg.solve(jac, rhs)[..., 0]

    # --- Newton-Raphson ----------------------------------------------------------------
    def _newton(self, poses: Poses, max_iter: int = MAX_ITER):
        """Batched Newton-Raphson (Eq. 2). Returns poses, converged mask, residual max."""
        p, R = poses.p.copy(), poses.R.copy()
        active = np.ones(len(poses.travel), dtype=bool)
        err = np.full(len(poses.travel), np.inf)
        for _ in range(max_iter):
            idx = np.flatnonzero(active)
            if idx.size == 0:
                break
            sub = Poses(poses.travel[idx], p[idx], R[idx])
            res, jac = self.residuals(sub)
            err[idx] = np.max(np.abs(res), axis=1)
            done = err[idx] < TOL_MM
            bad = ~np.isfinite(err[idx]) | (err[idx] > 1e3)
            active[idx[done | bad]] = False
            go = ~(done | bad)
            if not go.any():
                break
            gi = idx[go]
            try:
                step = -np.linalg.solve(jac[go], res[go][..., None])[..., 0]
            except np.linalg.LinAlgError:
                step = -np.einsum("nij,nj->ni", np.linalg.pinv(jac[go]), res[go])
            p[gi] += step[:, :3]
            R[gi] = rotation_from_vector(step[:, 3:]) @ R[gi]
        else:
            idx = np.flatnonzero(active)
            if idx.size:
                res, _ = self.residuals(Poses(poses.travel[idx], p[idx], R[idx]), with_jacobian=False)
                err[idx] = np.max(np.abs(res), axis=1)
        return Poses(poses.travel, p, R), err < TOL_MM, err

    def solve(self, travel) -> Poses:
        """Carrier poses at each stroke (mm). Raises AssemblyError where none exists."""
        travel = np.atleast_1d(np.asarray(travel, dtype=float))
        if not np.all(np.isfinite(travel)):
            raise ValueError("wheel travel must be finite")
        design = self.design_poses(np.zeros(1))
        t0 = self.tangent(design)[0]
        guess = Poses(
            travel,
            self.p0 + travel[:, None] * t0[:3],
            rotation_from_vector(travel[:, None] * t0[3:]),
        )
        poses, ok, _ = self._newton(guess)
        ok &= self._same_branch(poses, guess)
        if not ok.all():
            poses = self._continue(poses, ok)
        return poses

    @staticmethod
    def _same_branch(poses: Poses, guess: Poses) -> np.ndarray:
        """Reject Newton results far from the predictor (a different assembly branch)."""
        dp = np.linalg.norm(poses.p - guess.p, axis=1)
        rel = np.einsum("nji,njk->nik", guess.R, poses.R)
        cos = np.clip((np.trace(rel, axis1=1, axis2=2) - 1.0) / 2.0, -1.0, 1.0)
        return (dp < 0.25 * np.abs(poses.travel) + 5.0) & (np.arccos(cos) < 0.2)

    def _continue(self, poses: Poses, ok: np.ndarray) -> Poses:
        """Step-halving continuation out from the design to each stroke that failed."""
        p, R = poses.p.copy(), poses.R.copy()
        order = np.argsort(np.abs(poses.travel))
        known_s, known_p, known_R = [0.0], [self.p0.copy()], [np.eye(3)]
        for i in order:
            if ok[i]:
                known_s.append(poses.travel[i]), known_p.append(p[i]), known_R.append(R[i])
                continue
            target = poses.travel[i]
            same_side = [k for k, s in enumerate(known_s) if s * target >= 0 and abs(s) <= abs(target)]
            k = max(same_side, key=lambda k: abs(known_s[k]))
            s, pk, Rk = known_s[k], known_p[k], known_R[k]
            step = target - s
            while s != target:
                h = np.clip(step, -abs(target - s), abs(target - s))
                cur = Poses(np.array([s]), pk[None], Rk[None])
                t = self.tangent(cur)[0]
                guess = Poses(np.array([s + h]), (pk + h * t[:3])[None], (rotation_from_vector(h * t[3:]) @ Rk)[None])
                new, conv, _ = self._newton(guess, max_iter=12)
                if conv[0] and self._same_branch(new, guess)[0]:
                    s, pk, Rk = s + h, new.p[0], new.R[0]
                    step = 2.0 * h if abs(2.0 * h) <= abs(target - s) else target - s
                    continue
                step = 0.5 * h
                if abs(step) < MIN_CONTINUATION_STEP_MM:
                    raise self._assembly_error(target, s, pk, Rk)
            p[i], R[i] = pk, Rk
            known_s.append(target), known_p.append(pk), known_R.append(Rk)
        return Poses(poses.travel, p, R)

    def _assembly_error(self, target: float, reached: float, p: np.ndarray, R: np.ndarray) -> AssemblyError:
        """Least-squares closest configuration at the target stroke; name the worst joint."""
        cur = Poses(np.array([target]), p[None].copy(), R[None].copy())
        for _ in range(50):
            res, jac = self.residuals(cur)
            w = np.ones(6)
            w[5] = 1e3  # hold the stroke, spread the misfit over the joints
            step = np.linalg.lstsq(jac[0] * w[:, None], -res[0] * w, rcond=None)[0]
            cur = Poses(cur.travel, cur.p + step[:3], rotation_from_vector(step[3:]) @ cur.R)
            if np.linalg.norm(step) < 1e-12:
                break
        res, _ = self.residuals(cur, with_jacobian=False)
        worst_joint, worst = None, -1.0
        for joint, rows in self.joint_rows():
            r = float(np.max(np.abs(res[0, rows])))
            if r > worst:
                worst_joint, worst = joint, r
        return AssemblyError(
            f"no assembly at {target:+.1f} mm: {worst_joint.label} {worst_joint.kind} constraint residual "
            f"{worst:.3g} mm (the linkage reaches {reached:+.1f} mm)"
        )
