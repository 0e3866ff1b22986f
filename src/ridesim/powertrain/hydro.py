"""``model = "hydro"``: a hydraulic mount, the classic lumped model (no decoupler).

Along the mount's z axis the main rubber (k_r = stiffness_n_per_mm[2], c_r = damping_ns_per_m)
carries the load beside the fluid path: the rubber's piston (area A_p) pumps fluid from the
upper chamber (volumetric stiffness seen at the piston: ``chamber_stiffness_n_per_mm`` k_1 =
A_p^2 / C_1) through the inertia track (fluid mass ``track_mass_kg`` m_f, its damping
``track_damping_ns_per_m`` c_f on the fluid's own velocity) into the lower chamber, whose
bellows give ``bellows_stiffness_n_per_mm`` k_2 = A_p^2 / C_2. With the piston area ratio
r = A_p / A_track (``piston_area_ratio``) the fluid column moves r times the piston; in the
piston's coordinate w it is a mass m_e = r^2 m_f with damping c_e = r^2 c_f between k_1 (to the
rubber's deflection x) and k_2 (to the body):

    m_e w'' + c_e w' + (k_1 + k_2) w = k_1 x,      F = k_r x + c_r x' + k_1 (x - w),

    K*(f) = k_r + i w c_r + k_1 (k_2 - m_e w^2 + i w c_e) / (k_1 + k_2 - m_e w^2 + i w c_e).

Static rate k_r + k_1 k_2 / (k_1 + k_2), high-frequency rate k_r + k_1, the fluid column's
resonance sqrt((k_1 + k_2) / m_e) / 2 pi where the loss angle peaks. The x and y axes are the
rubber's spring and damper alone. In MuJoCo the fluid column is an internal slide with
armature m_e (the fluid's mass is not part of the car's), joint damping c_e and joint
stiffness k_2, tied to the deflection by a fixed tendon (x - w) of stiffness k_1. Neglected: the
fluid's inertial load from the body's own acceleration (m_f r a_body, about 1 % of the
column's r^2 m_f at r = 100) and the decoupler (the notch above the resonance).
At a run's step h the column's armature is m_e - c_e h / 2 (``fit_step``): the step's implicit
damper adds c_e h / 2 of inertia (1.6 kg of the built-in mount's 45 kg at 0.8 ms: |K*| 2 % off
at 12-14 Hz; fit, within 0.05 %).
"""
from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from ridesim import schema
from ridesim.errors import UserError
from ridesim.powertrain.base import Mount, MountModel, internal, kelvin, spring, tag

MAX_RESONANCE_HZ = 200.0  # above this the fluid column is no hydromount's track (and the step's limit)
MAX_STEP_INERTIA = 0.5  # of the column's mass: the most the step's implicit damper may add (c_e h / 2)


@dataclass(frozen=True)
class HydroParams:
    track_mass_kg: float
    piston_area_ratio: float
    track_damping_ns_per_m: float
    chamber_stiffness_n_per_mm: float
    bellows_stiffness_n_per_mm: float

    def to_dict(self) -> dict:
        return dict(self.__dict__)

    @property
    def effective_mass_kg(self) -> float:
        return self.piston_area_ratio ** 2 * self.track_mass_kg

    @property
    def effective_damping_ns_per_m(self) -> float:
        return self.piston_area_ratio ** 2 * self.track_damping_ns_per_m

    @property
    def resonance_hz(self) -> float:
        k = (self.chamber_stiffness_n_per_mm + self.bellows_stiffness_n_per_mm) * 1e3
        return float(np.sqrt(k / self.effective_mass_kg) / (2.0 * np.pi))

    @property
    def damping_ratio(self) -> float:
        k = (self.chamber_stiffness_n_per_mm + self.bellows_stiffness_n_per_mm) * 1e3
        return float(self.effective_damping_ns_per_m / (2.0 * np.sqrt(k * self.effective_mass_kg)))


class Hydro(MountModel):
    name = "hydro"
    title = "hydromount (main rubber and inertia track, lumped)"
    section = schema.Section("powertrain.mounts (hydro)", "A hydromount's fluid path (acts along the mount's z).", (
        schema.Field("track_mass_kg", "number", "fluid mass in the inertia track", "kg", lo=0.0, hi=10.0,
                     strict_lo=True),
        schema.Field("piston_area_ratio", "number", "A_piston / A_track", "-", lo=1.0, hi=1000.0),
        schema.Field("track_damping_ns_per_m", "number", "damping of the fluid's flow, on the track velocity",
                     "N s/m", lo=0.0, hi=1e6,
                     strict_lo=True),
        schema.Field("chamber_stiffness_n_per_mm", "number", "upper chamber's volumetric stiffness at the "
                     "piston (A_p^2 / C_1)", "N/mm", lo=0.0, hi=1e5, strict_lo=True),
        schema.Field("bellows_stiffness_n_per_mm", "number", "lower chamber's (A_p^2 / C_2)", "N/mm", lo=0.0,
                     hi=1e5),
    ))

    def params(self, values, rd, path, mount) -> HydroParams:
        p = HydroParams(**values)
        if p.damping_ratio >= 1.0:
            raise rd.fail(f"{path}.track_damping_ns_per_m", p.track_damping_ns_per_m,
                          f"a track damping that leaves the fluid column a resonance: below "
                          f"{p.track_damping_ns_per_m / p.damping_ratio:.4g} N s/m (damping ratio "
                          f"{p.damping_ratio:.3g} >= 1)")
        if p.resonance_hz > MAX_RESONANCE_HZ:
            raise rd.fail(f"{path}.track_mass_kg", p.track_mass_kg,
                          f"a fluid column resonating below {MAX_RESONANCE_HZ:g} Hz (it does at "
                          f"{p.resonance_hz:.4g} Hz: more track mass or a larger piston_area_ratio)")
        return p

    def stiffness(self, mount: Mount, axis: int, freq_hz) -> np.ndarray:
        k, c = mount.stiffness_n_per_mm[axis] * 1e3, mount.damping_ns_per_m
        out = kelvin(freq_hz, k, c)
        if axis != 2:
            return out
        p = mount.params
        w = 2.0 * np.pi * np.asarray(freq_hz, float)
        k1, k2 = p.chamber_stiffness_n_per_mm * 1e3, p.bellows_stiffness_n_per_mm * 1e3
        z2 = k2 - p.effective_mass_kg * w ** 2 + 1j * w * p.effective_damping_ns_per_m
        return out + k1 * z2 / (k1 + z2)

    def add_axis(self, spec, mount: Mount, axis: int, terms: dict[str, float], static_m: float) -> None:
        name = tag(mount, axis)
        k, c = mount.stiffness_n_per_mm[axis] * 1e3, mount.damping_ns_per_m
        spring(spec, name, terms, k, c, static_m)
        if axis != 2:
            return
        p = mount.params
        k1, k2 = p.chamber_stiffness_n_per_mm * 1e3, p.bellows_stiffness_n_per_mm * 1e3
        w_static = k1 * static_m / (k1 + k2)
        fluid = internal(spec, f"{name}_track", armature=p.effective_mass_kg,
                         damping=p.effective_damping_ns_per_m, stiffness=k2, static_m=w_static)
        spring(spec, f"{name}_chamber", {**terms, fluid: -1.0}, k1, 0.0, static_m - w_static)

    def fit_step(self, model, mount: Mount, step_s: float, origin: str) -> dict[str, float]:
        track = f"{tag(mount, 2)}_track"
        if mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, track) < 0:  # a rig of the x or y axis
            return {}
        p = mount.params
        added = 0.5 * p.effective_damping_ns_per_m * step_s  # kg
        if added >= MAX_STEP_INERTIA * p.effective_mass_kg:
            below_ms = 2e3 * MAX_STEP_INERTIA * p.track_mass_kg / p.track_damping_ns_per_m
            raise UserError(f"{origin}: powertrain.mounts ({mount.name}).track_damping_ns_per_m: the "
                            f"{step_s * 1e3:g} ms step does not resolve the fluid column (its damper adds "
                            f"{added:.3g} kg to its {p.effective_mass_kg:.3g} kg); expected a step below "
                            f"{below_ms:.3g} ms (--timestep)")
        return {track: -added}

    def settle_s(self, mount: Mount) -> float:
        p = mount.params
        return 5.0 / max(p.damping_ratio * 2.0 * np.pi * p.resonance_hz, 1e-3)


MODEL = Hydro()
