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
_COS_BRANCH = float(np.cos(0.2))  # a Newton result over 0.2 rad from its predictor: another branch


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
    theta = np.asarray(theta, dtype=float)
    a2 = np.einsum("...i,...i->...", theta, theta)
    angle = np.sqrt(a2)
    small = angle < 1e-8
    safe = np.where(small, 1.0, angle)
    a = np.where(small, 1.0 - a2 / 6.0, np.sin(safe) / safe)
    b = np.where(small, 0.5 - a2 / 24.0, (1.0 - np.cos(safe)) / safe**2)
    # I + a K + b K^2 with K = skew(theta), K^2 = theta theta^T - |theta|^2 I
    out = (b[..., None] * theta)[..., :, None] * theta[..., None, :]
    diag = 1.0 - b * a2
    x, y, z = a * theta[..., 0], a * theta[..., 1], a * theta[..., 2]
    out[..., 0, 0] += diag
    out[..., 1, 1] += diag
    out[..., 2, 2] += diag
    out[..., 0, 1] -= z
    out[..., 1, 0] += z
    out[..., 0, 2] += y
    out[..., 2, 0] -= y
    out[..., 1, 2] -= x
    out[..., 2, 1] += x
    return out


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
        self._stack_rows()

    def _stack_rows(self) -> None:
        """All joint rows as stacked arrays, so one set of vector operations gives them all.

        Every joint row is g . (r - b) (times 1/2, minus l/2, for a length row) with r the
        row's carrier point, b its body point and g: (r - b)/l for a length row (SS, first
        SR row), the fixed bush axis (second SR row), minus the carrier's strut-axis normal
        (SC rows). Its Jacobian row is [g, a x g] with a = r - p (a = b - p for SC rows).
        """
        local, body, normal, length = [], [], [], []
        kind = []  # 0: length row, 1: fixed world normal, 2: normal fixed in the carrier
        for g in self.joints:
            k = g.joint.kind
            if k in ("SS", "SR"):
                local.append(g.carrier_local), body.append(g.body_point), normal.append(np.zeros(3))
                length.append(g.length), kind.append(0)
                if k == "SR":
                    local.append(g.carrier_local), body.append(g.body_point), normal.append(g.axis)
                    length.append(0.0), kind.append(1)
            else:
                for e in g.axis:
                    local.append(g.carrier_local), body.append(g.body_point), normal.append(e)
                    length.append(0.0), kind.append(2)
        kind_a = np.array(kind)
        normal_a = np.array(normal)
        self._row_local_t = np.array(local).T.copy()  # (3, 5) carrier points relative to p0 at design
        self._row_body = np.array(body)  # (5, 3)
        self._inv_len = np.where(kind_a == 0, 1.0 / np.where(kind_a == 0, length, 1.0), 0.0)[:, None]  # (5, 1)
        self._fixed_normal = np.where((kind_a == 1)[:, None], normal_a, 0.0) if (kind_a == 1).any() else None
        moving = kind_a == 2
        self._moving_normal_t = np.where(moving[:, None], normal_a, 0.0).T.copy() if moving.any() else None
        self._moving_mask = moving.astype(float)[:, None]  # (5, 1)
        self._row_scale = np.where(kind_a == 0, 0.5, 1.0)
        self._row_offset = np.where(kind_a == 0, 0.5 * np.array(length), 0.0)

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
        p, R = poses.p, poses.R
        n = len(poses.travel)
        w = np.matmul(R, self._row_local_t).transpose(0, 2, 1)  # (N, 5, 3): r - p
        d = w + (p[:, None, :] - self._row_body)  # r - b
        g = d * self._inv_len
        if self._fixed_normal is not None:
            g += self._fixed_normal
        if self._moving_normal_t is not None:
            g -= np.matmul(R, self._moving_normal_t).transpose(0, 2, 1)
        res = np.empty((n, 6))
        np.einsum("nki,nki->nk", g, d, out=res[:, :5])
        res[:, :5] *= self._row_scale
        res[:, :5] -= self._row_offset
        res[:, 5] = p[:, 2] - (self.p0[2] + poses.travel)
        if not with_jacobian:
            return res, None
        if self._moving_normal_t is not None:
            w = w - d * self._moving_mask  # SC rows: lever b - p = (r - p) - (r - b)
        jac = np.zeros((n, 6, 6))
        jac[:, :5, :3] = g
        ax, ay, az = w[..., 0], w[..., 1], w[..., 2]
        gx, gy, gz = g[..., 0], g[..., 1], g[..., 2]
        jac[:, :5, 3] = ay * gz - az * gy
        jac[:, :5, 4] = az * gx - ax * gz
        jac[:, :5, 5] = ax * gy - ay * gx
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

    # --- points on the carrier, the body or an arm ----------------------------------------
    def _arm(self, joint_name: str) -> _JointGeometry:
        return next(g for g in self.joints if g.joint.name == joint_name and g.joint.kind == "SR")

    def point(self, name: str, poses: Poses) -> np.ndarray:
        """World position (N, 3) mm of a hardpoint, following whatever carries it."""
        return self.carried(self.template.hardpoint(name).attach, self.hardpoints[name], poses)

    def point_velocity(self, name: str, poses: Poses, twist: np.ndarray) -> np.ndarray:
        """Velocity (N, 3) of a hardpoint per unit of the carrier ``twist`` (N, 6) (dp, dtheta)."""
        return self.carried_velocity(self.template.hardpoint(name).attach, self.hardpoints[name], poses, twist)

    def carried(self, attach: str, x: np.ndarray, poses: Poses) -> np.ndarray:
        """World position (N, 3) of design point ``x`` carried by ``attach`` ('carrier',
        'body' or an SR joint's arm).

        An SR arm turns about its bush axis (unit h through the foot f of its ball) by the
        angle that takes the design ball c0 to where the carrier has put it, c:
        theta = atan2(h . (u0 x u), u0 . u) with u0 = c0 - f, u = c - f.
        """
        x = np.asarray(x, dtype=float)
        if attach == "carrier":
            return poses.point(x - self.p0)
        if attach == "body":
            return np.tile(x, (len(poses.travel), 1))
        g = self._arm(attach)
        u0 = g.carrier_local + self.p0 - g.body_point
        u = poses.point(g.carrier_local) - g.body_point
        theta = np.arctan2(np.cross(u0, u) @ g.axis, u @ u0)
        return g.body_point + np.einsum("nij,j->ni", rotation_from_vector(theta[:, None] * g.axis),
                                        x - g.body_point)

    def carried_velocity(self, attach: str, x: np.ndarray, poses: Poses, twist: np.ndarray) -> np.ndarray:
        """Velocity (N, 3) of design point ``x`` on ``attach`` per unit of the carrier ``twist``.

        An arm point turns with omega_arm = h (v_c . (h x u)) / |u|^2, u = ball - foot.
        """
        if attach == "body":
            return np.zeros((len(poses.travel), 3))
        xw = self.carried(attach, x, poses)
        if attach == "carrier":
            return twist[:, :3] + np.cross(twist[:, 3:], xw - poses.p)
        g = self._arm(attach)
        c = poses.point(g.carrier_local)
        v_c = twist[:, :3] + np.cross(twist[:, 3:], c - poses.p)
        u = c - g.body_point
        rate = np.einsum("ni,ni->n", v_c, np.cross(g.axis, u)) / np.einsum("ni,ni->n", u, u)
        return np.cross(rate[:, None] * g.axis, xw - g.body_point)

    def tangent(self, poses: Poses) -> np.ndarray:
        """d(dp, dtheta)/ds at each pose (N, 6): carrier velocity per mm of stroke."""
        _, jac = self.residuals(poses)
        rhs = np.zeros((len(poses.travel), 6, 1))
        rhs[:, 5, 0] = 1.0
        return np.linalg.solve(jac, rhs)[..., 0]

    # --- derivatives with respect to hardpoints (design sensitivities) ---------------
    def hardpoint_jacobian(self, poses: Poses, tangents: dict[str, np.ndarray]) -> np.ndarray:
        """Phi_h: derivative (N, 6, M) of :meth:`residuals` along M hardpoint directions at fixed pose.

        ``tangents`` maps hardpoint names to (M, 3) direction arrays in mm per unit (missing
        names do not move). Analytic (forward-mode, written out): the derived design
        quantities (link lengths, SR foot points and bush axes, the strut axis basis) move
        with the hardpoints. The wheel centre (p0, the pose origin) must not move: it is not
        a design parameter.
        """
        m = next(iter(tangents.values())).shape[0] if tangents else 0
        if "wheel_centre" in tangents and np.any(tangents["wheel_centre"]):
            raise ValueError("the wheel centre is the pose origin, not a design parameter")
        zero = np.zeros((m, 3))
        hp = self.hardpoints
        R = poses.R
        out = np.zeros((len(poses.travel), 6, m))

        def t(name):
            return tangents.get(name, zero)

        row = 0
        for g in self.joints:
            j = g.joint
            r = poses.point(g.carrier_local)  # (N, 3)
            tc = t(j.points[0])
            dr = np.einsum("nij,mj->nmi", R, tc)  # carrier point moves with the carrier
            if j.kind == "SS":
                c, b = hp[j.points[0]], hp[j.points[1]]
                tb = t(j.points[1])
                length = g.length
                d = r - b
                f = (np.einsum("ni,ni->n", d, d) - length**2) / (2.0 * length)
                dl = (tc - tb) @ (c - b) / length  # (M,)
                dd = dr - tb[None]
                out[:, row] = np.einsum("ni,nmi->nm", d, dd) / length - dl[None] - f[:, None] * dl[None] / length
                row += 1
            elif j.kind == "SR":
                c, a, e = hp[j.points[0]], hp[j.points[1]], hp[j.points[2]]
                ta, te = t(j.points[1]), t(j.points[2])
                u = e - a
                big_l = np.linalg.norm(u)
                h = u / big_l
                v = c - a
                hv = h @ v
                length = g.length
                tu = te - ta
                th = (tu - np.outer(tu @ h, h)) / big_l  # (M, 3)
                tv = tc - ta
                thv = th @ v + tv @ h  # (M,)
                tfoot = ta + th * hv + np.outer(thv, h)
                tl = (tv @ v - hv * thv) / length
                d = r - g.body_point
                f1 = (np.einsum("ni,ni->n", d, d) - length**2) / (2.0 * length)
                dd = dr - tfoot[None]
                out[:, row] = np.einsum("ni,nmi->nm", d, dd) / length - tl[None] - f1[:, None] * tl[None] / length
                out[:, row + 1] = dd @ h + d @ th.T
                row += 2
            else:  # SC
                c, top = hp[j.points[0]], hp[j.points[1]]
                ttop = t(j.points[1])
                w0 = top - c
                big_w = np.linalg.norm(w0)
                u = w0 / big_w
                helper = np.array([1.0, 0.0, 0.0]) if abs(u[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
                n1 = np.cross(u, helper)
                nn1 = np.linalg.norm(n1)
                e1 = n1 / nn1
                tw = ttop - tc
                tu = (tw - np.outer(tw @ u, u)) / big_w
                tn1 = np.cross(tu, helper)
                te1 = (tn1 - np.outer(tn1 @ e1, e1)) / nn1
                te2 = np.cross(tu, e1) + np.cross(u, te1)
                dtop = top - r  # (N, 3)
                dtop_t = ttop[None] - dr  # (N, M, 3)
                for k, te_k in enumerate((te1, te2)):
                    ek_w = np.einsum("nij,j->ni", R, g.axis[k])
                    tek_w = np.einsum("nij,mj->nmi", R, te_k)
                    out[:, row] = np.einsum("nmi,ni->nm", tek_w, dtop) + np.einsum("ni,nmi->nm", ek_w, dtop_t)
                    row += 1
        # row 5 (stroke) does not depend on the hardpoints: p0 is fixed
        return out

    def pose_sensitivity(self, poses: Poses, tangents: dict[str, np.ndarray]) -> np.ndarray:
        """Implicit-function theorem: d(dp, dtheta)/dh (N, M, 6) of solved poses at fixed stroke.

        dq/dh = -Phi_q^-1 Phi_h with one factorisation of the (6 x 6) Newton Jacobian per stroke
        point for all M directions; no re-solve. ``poses`` must be converged (from :meth:`solve`).
        """
        _, jac = self.residuals(poses)
        phi_h = self.hardpoint_jacobian(poses, tangents)
        return np.swapaxes(-np.linalg.solve(jac, phi_h), 1, 2)

    # --- Newton-Raphson ----------------------------------------------------------------
    def _newton(self, poses: Poses, max_iter: int = MAX_ITER):
        """Batched Newton-Raphson (Eq. 2). Returns poses, converged mask, residual max."""
        travel = poses.travel
        p, R = poses.p.copy(), poses.R.copy()
        n = len(travel)
        err = np.full(n, np.inf)
        idx = None  # active points; None: all of them (no gather/scatter)
        for _ in range(max_iter):
            sub = Poses(travel, p, R) if idx is None else Poses(travel[idx], p[idx], R[idx])
            res, jac = self.residuals(sub)
            e = np.max(np.abs(res), axis=1)
            if idx is None:
                err[:] = e
            else:
                err[idx] = e
            go = (e >= TOL_MM) & (e <= 1e3)  # converged, diverged or NaN: stop
            if not go.any():
                break
            if not go.all():
                res, jac = res[go], jac[go]
                idx = np.flatnonzero(go) if idx is None else idx[go]
            try:
                step = -np.linalg.solve(jac, res[..., None])[..., 0]
            except np.linalg.LinAlgError:
                step = -np.einsum("nij,nj->ni", np.linalg.pinv(jac), res)
            rot = rotation_from_vector(step[:, 3:])
            if idx is None:
                p += step[:, :3]
                R = np.matmul(rot, R)
            else:
                p[idx] += step[:, :3]
                R[idx] = np.matmul(rot, R[idx])
        else:
            active = np.arange(n) if idx is None else idx
            res, _ = self.residuals(Poses(travel[active], p[active], R[active]), with_jacobian=False)
            err[active] = np.max(np.abs(res), axis=1)
        return Poses(travel, p, R), err < TOL_MM, err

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
        cos = (np.einsum("nij,nij->n", guess.R, poses.R) - 1.0) / 2.0  # trace(Rg^T R) = 1 + 2 cos(angle)
        return (dp < 0.25 * np.abs(poses.travel) + 5.0) & (cos > _COS_BRANCH)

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
        """Name the joint that cannot close at the target stroke, and by how much.

        The closest configuration at the target stroke (stroke held exactly, least squares
        over the other 5 coordinates, a descent method started where the linkage stopped)
        gives each joint's residual; length rows are reported as |d| - l (mm). If that
        finds an exact assembly, it lies on another branch that continuous motion from the
        design cannot reach: the message then gives the misfit of moving on from the last
        reached pose.
        """
        from scipy.optimize import least_squares

        z = self.p0[2] + target

        def pose(x: np.ndarray) -> Poses:
            return Poses(np.array([target]), np.array([[p[0] + x[0], p[1] + x[1], z]]),
                         (rotation_from_vector(x[2:]) @ R)[None])

        def fun(x: np.ndarray) -> np.ndarray:
            return self.residuals(pose(x), with_jacobian=False)[0][0, :5]

        x0 = np.zeros(5)
        with np.errstate(all="ignore"):
            sol = least_squares(fun, x0, method="lm", x_scale="jac", xtol=1e-14, ftol=1e-14, gtol=1e-14,
                                max_nfev=4000)
        x = sol.x if np.all(np.isfinite(sol.fun)) else x0
        joint, worst = self._worst_joint(fun(x))
        if worst < 1e-6:
            joint0, worst0 = self._worst_joint(fun(x0))
            return AssemblyError(
                f"no assembly at {target:+.1f} mm on the design position's branch: {joint0.label} {joint0.kind} "
                f"constraint residual {worst0:.3g} mm when moved on from {reached:+.1f} mm, where the linkage "
                f"locks up (an assembly exists there only on another branch)"
            )
        return AssemblyError(
            f"no assembly at {target:+.1f} mm: {joint.label} {joint.kind} constraint residual "
            f"{worst:.3g} mm (the linkage reaches {reached:+.1f} mm)"
        )

    def _worst_joint(self, res: np.ndarray) -> tuple[Joint, float]:
        """The joint with the largest residual (mm; length rows as |d| - l) of 5 joint rows."""
        worst_joint, worst = None, -1.0
        for g, (joint, rows) in zip(self.joints, self.joint_rows()):
            r = np.abs(res[rows])
            if joint.kind in ("SS", "SR"):  # (d.d - l^2) / (2 l) -> |d| - l
                l = g.length
                r[0] = abs(np.sqrt(max(l * l + 2.0 * l * res[rows.start], 0.0)) - l)
            r = float(np.max(r))
            if r > worst:
                worst_joint, worst = joint, r
        return worst_joint, worst
