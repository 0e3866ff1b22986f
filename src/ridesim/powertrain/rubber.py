"""``model = "rubber"``: an elastomer mount, a spring with a two-element Maxwell chain beside it.

Along each axis a (static rate k0 = stiffness_n_per_mm[a], damping c = damping_ns_per_m):

    K*(f) = k0 + i w c + sum_{j=1,2} k_j i w tau_j / (1 + i w tau_j),   w = 2 pi f,

the Maxwell elements (spring k_j in series with a damper k_j tau_j) fitted so that
|K*| / k0 and the loss angle atan(Im K* / Re K*) are ``dynamic_ratio`` and ``loss_angle_deg``
at the two frequencies ``fit_hz`` (four equations, four unknowns k_j, tau_j > 0; the same
ratio and angle on every axis). In MuJoCo each Maxwell element is an internal node: a
fixed tendon (deflection - node) of stiffness k_j and the node's joint damping k_j tau_j.
The node is massless and its damper implicit in the step, its spring explicit: a step h
relaxes it by r = h / tau_j (forward Euler) where the element relaxes by 1 - exp(-r); at a
run's step the tendon's rate is k_j (1 - exp(-r)) / r (``fit_step``), the damper unchanged,
which relaxes it exactly (the rig: |K*| within 0.07 % at 0.8 ms, 0.4 % at 30 Hz unfit).
"""
from __future__ import annotations

import functools
from dataclasses import dataclass

import mujoco
import numpy as np

from ridesim import schema
from ridesim.powertrain.base import Mount, MountModel, internal, kelvin, spring, tag

FIT_TOLERANCE = 1e-6  # relative misfit of |K*| and of tan(loss angle) accepted from the solver


@dataclass(frozen=True)
class RubberParams:
    fit_hz: tuple[float, float]
    dynamic_ratio: tuple[float, float]
    loss_angle_deg: tuple[float, float]
    chains: tuple[tuple[tuple[float, float], ...], ...]  # per axis: ((k_j N/m, tau_j s), ...)

    def to_dict(self) -> dict:
        """The vehicle-file keys (the chains follow from them)."""
        return {"fit_hz": self.fit_hz, "dynamic_ratio": self.dynamic_ratio, "loss_angle_deg": self.loss_angle_deg}


def _k(chain, k0: float, c: float, f) -> np.ndarray:
    w = 2.0 * np.pi * np.asarray(f, float)
    return kelvin(f, k0, c) + sum(k * 1j * w * tau / (1.0 + 1j * w * tau) for k, tau in chain)


@functools.lru_cache(maxsize=256)
def fit_chain(k0: float, c: float, fit_hz, ratio, loss_deg) -> tuple[tuple[float, float], ...] | None:
    """The two Maxwell elements ((k_j, tau_j), ...) that give ratio and loss angle at fit_hz, or None
    (cached per process: a sweep reads the same mounts again and again)."""
    f = np.asarray(fit_hz, float)
    target = k0 * np.asarray(ratio) * np.exp(1j * np.radians(loss_deg))

    def misfit(p):
        chain = ((np.exp(p[0]) * k0, np.exp(p[1])), (np.exp(p[2]) * k0, np.exp(p[3])))
        r = (_k(chain, k0, c, f) - target) / abs(target)
        return np.concatenate([r.real, r.imag])

    best = None
    for spread in (1.0, 0.3, 3.0, 0.1, 10.0):  # relaxation times about the two fit frequencies
        p0 = [np.log(0.2), np.log(spread / (2 * np.pi * f[0])), np.log(0.2), np.log(spread / (2 * np.pi * f[1]))]
        sol = _levenberg_marquardt(misfit, np.array(p0))
        if best is None or sol[1] @ sol[1] < best[1] @ best[1]:
            best = sol
        if np.max(np.abs(sol[1])) < FIT_TOLERANCE:
            break
    if np.max(np.abs(best[1])) >= FIT_TOLERANCE:
        return None
    p = best[0]
    return tuple(sorted(((float(np.exp(p[0]) * k0), float(np.exp(p[1]))),
                        (float(np.exp(p[2]) * k0), float(np.exp(p[3])))), key=lambda e: e[1]))


def _levenberg_marquardt(fun, p: np.ndarray, iterations: int = 200) -> tuple[np.ndarray, np.ndarray]:
    """A least-squares root of ``fun`` from ``p`` (Levenberg-Marquardt, central-difference
    Jacobian): (p, fun(p)). numpy only, so reading a vehicle file does not import scipy."""
    r, lam = fun(p), 1e-3
    for _ in range(iterations):
        if np.max(np.abs(r)) < 1e-14:
            break
        jac = np.column_stack([(fun(p + h) - fun(p - h)) / 2e-7 for h in 1e-7 * np.eye(p.size)])
        a, g = jac.T @ jac, jac.T @ r
        while lam < 1e12:
            step = np.linalg.solve(a + lam * np.diag(np.diag(a) + 1e-30), -g)
            trial = fun(p + step)
            if trial @ trial < r @ r:
                p, r, lam = p + step, trial, max(lam / 10.0, 1e-15)
                break
            lam *= 10.0
        else:
            break
    return p, r


class Rubber(MountModel):
    name = "rubber"
    title = "rubber mount (spring and a two-element Maxwell chain)"
    section = schema.Section("powertrain.mounts (rubber)", "An elastomer mount's frequency dependence.", (
        schema.Field("fit_hz", "vector", "the two frequencies the Maxwell chain is fitted at (increasing)", "Hz",
                     lo=0.1, hi=500.0, n=2),
        schema.Field("dynamic_ratio", "vector", "|K*| / static rate at fit_hz", "-", lo=1.0, hi=5.0, n=2),
        schema.Field("loss_angle_deg", "vector", "loss angle at fit_hz", "deg", lo=0.0, hi=45.0, n=2),
    ))

    def params(self, values, rd, path, mount) -> RubberParams:
        f = values["fit_hz"]
        if not f[0] < f[1]:
            raise rd.fail(f"{path}.fit_hz", list(f), "two increasing frequencies")
        chains = []
        for a, k0_mm in enumerate(mount["stiffness_n_per_mm"]):
            k0 = k0_mm * 1e3
            chain = fit_chain(k0, mount["damping_ns_per_m"], f, values["dynamic_ratio"],
                              values["loss_angle_deg"]) if k0 > 0 else ()
            if chain is None:
                raise rd.fail(f"{path}.loss_angle_deg", list(values["loss_angle_deg"]),
                              f"loss angles that a spring with two Maxwell elements reaches with dynamic_ratio "
                              f"{list(values['dynamic_ratio'])} at fit_hz {list(f)} (axis {'xyz'[a]}, "
                              f"damping_ns_per_m {mount['damping_ns_per_m']:g}; try a smaller angle or a larger ratio)")
            chains.append(chain)
        return RubberParams(f, values["dynamic_ratio"], values["loss_angle_deg"], tuple(chains))

    def stiffness(self, mount: Mount, axis: int, freq_hz) -> np.ndarray:
        return _k(mount.params.chains[axis], mount.stiffness_n_per_mm[axis] * 1e3, mount.damping_ns_per_m, freq_hz)

    def add_axis(self, spec, mount: Mount, axis: int, terms: dict[str, float], static_m: float) -> None:
        name = tag(mount, axis)
        spring(spec, name, terms, mount.stiffness_n_per_mm[axis] * 1e3, mount.damping_ns_per_m, static_m)
        for j, (k, tau) in enumerate(mount.params.chains[axis]):
            # the node is the damper's deflection; it follows the static deflection (no static force)
            node = internal(spec, f"{name}_maxwell_{j + 1}", damping=k * tau, static_m=0.0)
            spring(spec, f"{name}_maxwell_{j + 1}", {**terms, node: -1.0}, k, 0.0, 0.0)

    def settle_s(self, mount: Mount) -> float:
        return 5.0 * max((tau for chain in mount.params.chains for _, tau in chain), default=0.0)

    def fit_step(self, model, mount: Mount, step_s: float, origin: str) -> dict[str, float]:
        for a, chain in enumerate(mount.params.chains):
            for j, (k, tau) in enumerate(chain):
                i = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_TENDON, f"{tag(mount, a)}_maxwell_{j + 1}")
                if i >= 0:  # (a rig holds one axis)
                    r = step_s / tau
                    model.tendon_stiffness[i] = k * -np.expm1(-r) / r
        return {}


MODEL = Rubber()
