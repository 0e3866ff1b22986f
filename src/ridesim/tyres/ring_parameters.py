"""Rigid-ring (MF-Swift class) in-plane tyre: parameters in SI, derived from a .tir file's keys.

The belt is a rigid ring (mass m_b, spin inertia I_b) joined to the rim by isotropic in-plane
translational springs c_b = m_b (2 pi FREQ_LONG)^2 and a rotational spring
c_theta = I_b (2 pi FREQ_WINDUP)^2, dampers 2 zeta sqrt(c m); with the rim fixed and the
belt free these give exactly FREQ_LONG and FREQ_WINDUP. Between the ring and the effective
road sits the residual vertical stiffness c_vr, in series with c_b so that the total is
VERTICAL_STIFFNESS: 1/c_vr = 1/c_z - 1/c_b. Effective road inputs come from tandem
elliptical cams (semi-axes ELLIPS_LENGTH r0 and ELLIPS_HEIGHT r0, exponent ELLIPS_ORDER,
spacing ELLIPS_SHIFT x the contact length 2a at the static load, a from Q_RA1, Q_RA2).

The vertical characteristic F_z(rho) (vertical.py: VERTICAL_STIFFNESS with Q_FZ2, Q_FZ1/Q_FZ2,
or a DEFLECTION_LOAD_CURVE): a linear one (Q_FZ2 = 0) is the residual spring above; a nonlinear
one makes the residual (contact) force a cubic in the penetration p, F_c = a p + b p^2 + c p^3,
fitted (relative least squares, F_z 0.05..2.5 FNOMIN) so that in series with the linear c_b it
gives the file's F_z(rho): p(F) = rho(F) - F/c_b (``contact_polynomial``; ring_mjcf.py splits
it into the normal actuator and a pull-only cable to a point far above the road).
Residual damping: DAMP_RESIDUAL x c_vr when the file gives DAMP_RESIDUAL, else VERTICAL_DAMPING.

Longitudinal slip at the contact: slip speed V_sx = V_x - r_e Omega (the belt's bottom point
against the road), first-order lag with the contact relaxation length sigma_c, F_x = K_x kappa';
as elements, the lag is the contact stiffness K_x / sigma_c in series with the slip damper
K_x / V. sigma_c is set so that the locked-rim static longitudinal stiffness, the series of
c_b, c_theta / r_e^2 and K_x / sigma_c, is the file's C_x = LONGITUDINAL_STIFFNESS
(1 + PCFX1 dfz + PCFX2 dfz^2) at the static load; without LONGITUDINAL_STIFFNESS, sigma_c = a
(our choice, an estimate). K_x = F_z (PKX1 + PKX2 dfz) exp(PKX3 dfz),
dfz = (F_z - FNOMIN)/FNOMIN, taken at the corner's static load (not updated with the
dynamic load). Effective rolling radius (Magic Formula 6):
r_e = r0 - (FNOMIN/c_z) (DREFF atan(BREFF rho_d) + FREFF rho_d), rho_d = F_z/FNOMIN.
Not modelled: the effective rolling-radius variation over an obstacle, out-of-plane
(lateral, yaw, camber) belt motion, the dynamic load dependence of K_x, C_x, r_e and of the
cam spacing (all taken at the corner's static load).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from ridesim.errors import UserError
from ridesim.tyres import vertical


@dataclass(frozen=True)
class RingTyre:
    """Rigid-ring parameters (SI) for one tyre; ``tir`` holds the .tir keys by section."""

    tir: dict[str, dict[str, float]]

    def _k(self, sec: str, key: str) -> float:
        return float(self.tir[sec][key])

    # --- the .tir values ---------------------------------------------------------------
    @property
    def r0(self) -> float:
        return self._k("DIMENSION", "UNLOADED_RADIUS")

    @property
    def width(self) -> float:
        return self._k("DIMENSION", "WIDTH")

    @property
    def fz_nominal(self) -> float:
        return self._k("VERTICAL", "FNOMIN")

    @property
    def c_z(self) -> float:
        """Total vertical stiffness (N/m) at FNOMIN (VERTICAL_STIFFNESS, or the characteristic's slope there)."""
        return self._k("VERTICAL", "VERTICAL_STIFFNESS")

    @cached_property
    def vertical(self) -> vertical.Quadratic | vertical.Curve:
        """The file's vertical characteristic F_z(rho)."""
        return vertical.characteristic(self.tir)

    def stiffness(self, fz: float) -> float:
        """Total vertical stiffness (N/m) at load fz (N): the characteristic's slope."""
        return self.vertical.stiffness(fz)

    def deflection(self, fz: float) -> float:
        """Total vertical deflection (m) at load fz (N)."""
        return self.vertical.deflection(fz)

    def k_z(self, fz: float) -> float:
        """Vertical damping (N s/m) at the contact (residual) spring: DAMP_RESIDUAL x c_vr, else VERTICAL_DAMPING."""
        if "DAMP_RESIDUAL" in self.tir.get("STRUCTURAL", {}):
            return self._k("STRUCTURAL", "DAMP_RESIDUAL") * self.c_residual(fz)
        return self._k("VERTICAL", "VERTICAL_DAMPING")

    @property
    def belt_mass(self) -> float:
        return self._k("INERTIA", "BELT_MASS")

    @property
    def belt_iyy(self) -> float:
        return self._k("INERTIA", "BELT_IYY")

    @property
    def freq_long(self) -> float:
        return self._k("STRUCTURAL", "FREQ_LONG")

    @property
    def freq_windup(self) -> float:
        return self._k("STRUCTURAL", "FREQ_WINDUP")

    # --- derived elements ----------------------------------------------------------------
    @property
    def c_belt(self) -> float:
        """Rim-belt translational stiffness (N/m), longitudinal and vertical."""
        return self.belt_mass * (2 * math.pi * self.freq_long) ** 2

    @property
    def k_belt(self) -> float:
        return 2 * self._k("STRUCTURAL", "DAMP_LONG") * math.sqrt(self.c_belt * self.belt_mass)

    @property
    def c_windup(self) -> float:
        """Rim-belt rotational stiffness (N m/rad)."""
        return self.belt_iyy * (2 * math.pi * self.freq_windup) ** 2

    @property
    def k_windup(self) -> float:
        return 2 * self._k("STRUCTURAL", "DAMP_WINDUP") * math.sqrt(self.c_windup * self.belt_iyy)

    def c_residual(self, fz: float) -> float:
        """Residual (contact) vertical stiffness (N/m) at load fz: in series with c_belt it gives C_z(fz)."""
        return 1.0 / (1.0 / self.stiffness(fz) - 1.0 / self.c_belt)

    @property
    def is_linear(self) -> bool:
        """A linear vertical characteristic (VERTICAL_STIFFNESS or Q_FZ1 with Q_FZ2 = 0)."""
        return isinstance(self.vertical, vertical.Quadratic) and self.vertical.q2 == 0.0

    @cached_property
    def contact_polynomial(self) -> tuple[float, float, float]:
        """(a, b, c): the residual force F_c(p) = a p + b p^2 + c p^3 (N, p in m) that in series with
        c_belt gives the file's characteristic; (c_vr, 0, 0) for a linear one."""
        if self.is_linear:
            return self.c_residual(self.fz_nominal), 0.0, 0.0
        f = np.linspace(0.05, 2.5, 120) * self.fz_nominal
        p = np.array([self.deflection(x) for x in f]) - f / self.c_belt
        if np.any(np.diff(p) <= 0):
            raise UserError(f"the vertical characteristic is stiffer than the rim-belt spring {self.c_belt:.4g} N/m "
                            "somewhere below 2.5 FNOMIN ([STRUCTURAL] FREQ_LONG): no contact spring can give it")
        basis = np.column_stack([p, p**2, p**3]) / f[:, None]
        coef = np.linalg.lstsq(basis, np.ones_like(f), rcond=None)[0]
        return tuple(float(x) for x in coef)

    def contact_half_length(self, fz: float) -> float:
        """Contact half-length a (m) at vertical load fz (N) (Magic Formula Q_RA1, Q_RA2)."""
        rho = self.deflection(fz)
        q1, q2 = self._k("CONTACT_PATCH", "Q_RA1"), self._k("CONTACT_PATCH", "Q_RA2")
        return self.r0 * (q2 * rho / self.r0 + q1 * math.sqrt(rho / self.r0))

    def cams(self, fz: float) -> tuple[float, float, float, float]:
        """Tandem cam semi-axes a, b (m), exponent c and spacing l_s (m) at static load fz (N)."""
        cp = self.tir["CONTACT_PATCH"]
        return (cp["ELLIPS_LENGTH"] * self.r0, cp["ELLIPS_HEIGHT"] * self.r0, cp["ELLIPS_ORDER"],
                cp["ELLIPS_SHIFT"] * 2.0 * self.contact_half_length(fz))

    def slip_stiffness(self, fz: float) -> float:
        """Longitudinal slip stiffness K_x (N per unit slip) at load fz (N); inf where exp overflows."""
        lx = self.tir["LONGITUDINAL_COEFFICIENTS"]
        dfz = (fz - self.fz_nominal) / self.fz_nominal
        try:
            return fz * (lx["PKX1"] + lx["PKX2"] * dfz) * math.exp(lx["PKX3"] * dfz)
        except OverflowError:
            return math.inf

    def longitudinal_stiffness(self, fz: float) -> float | None:
        """The file's static longitudinal stiffness C_x (N/m) at load fz (N), None without LONGITUDINAL_STIFFNESS."""
        st = self.tir.get("STRUCTURAL", {})
        if "LONGITUDINAL_STIFFNESS" not in st:
            return None
        dfz = (fz - self.fz_nominal) / self.fz_nominal
        return st["LONGITUDINAL_STIFFNESS"] * (1.0 + st.get("PCFX1", 0.0) * dfz + st.get("PCFX2", 0.0) * dfz**2)

    def belt_compliance_x(self, fz: float) -> float:
        """Locked-rim longitudinal compliance (m/N) of the rim-belt springs at the contact, 1/c_b + r_e^2/c_theta."""
        return 1.0 / self.c_belt + self.rolling_radius(fz) ** 2 / self.c_windup

    def relaxation_length(self, fz: float) -> float:
        """Contact relaxation length sigma_c (m): the one that gives the file's C_x in series with the
        belt, K_x (1/C_x - 1/c_b - r_e^2/c_theta); the contact half-length without C_x (our choice)."""
        cx = self.longitudinal_stiffness(fz)
        if cx is None:
            return self.contact_half_length(fz)
        return self.slip_stiffness(fz) * (1.0 / cx - self.belt_compliance_x(fz))

    def rolling_radius(self, fz: float) -> float:
        """Effective rolling radius r_e (m) at load fz (N) (Magic Formula 6)."""
        v = self.tir["VERTICAL"]
        rho_d = max(fz, 0.0) / self.fz_nominal
        return self.r0 - self.fz_nominal / self.c_z * (v["DREFF"] * math.atan(v["BREFF"] * rho_d) + v["FREFF"] * rho_d)

    @property
    def belt_inertia(self) -> tuple[float, float, float]:
        """The belt's inertia (kg m^2) about the wheel's x, spin (y) and z axes: a thin ring."""
        return (0.5 * self.belt_iyy, self.belt_iyy, 0.5 * self.belt_iyy)

    def rim(self, wheel_kg: float, wheel_inertia) -> tuple[float, tuple[float, float, float]]:
        """Rim (wheel less belt) mass (kg) and inertia (kg m^2, x y z)."""
        return wheel_kg - self.belt_mass, tuple(w - b for w, b in zip(wheel_inertia, self.belt_inertia))

    def check_load(self, fz: float, origin: str, where: str) -> None:
        """What the .tir gives at this corner's static load fz (N) must be a tyre: a positive,
        finite slip stiffness, a rolling radius between the loaded and the free radius, and a
        contact patch shorter than the tyre."""
        kx = self.slip_stiffness(fz)
        if not (math.isfinite(kx) and 1.0 <= kx / fz <= 200.0):
            raise UserError(f"{origin}: {where}.tyre: [LONGITUDINAL_COEFFICIENTS] PKX1, PKX2, PKX3 give a slip "
                            f"stiffness of {kx:.3g} N at the static load {fz:.0f} N (FNOMIN {self.fz_nominal:g} N); "
                            "expected 1 to 200 times the load (passenger tyres: ~15-30)")
        r_e, loaded = self.rolling_radius(fz), self.r0 - self.deflection(fz)
        if not loaded - 0.01 <= r_e <= self.r0:
            raise UserError(f"{origin}: {where}.tyre: [VERTICAL] BREFF, DREFF, FREFF give a rolling radius of "
                            f"{r_e * 1e3:.1f} mm at the static load {fz:.0f} N; expected one between the loaded "
                            f"({loaded * 1e3:.1f} mm) and the free radius ({self.r0 * 1e3:.1f} mm)")
        a = self.contact_half_length(fz)
        if not 0 < a < 0.5 * self.r0:
            raise UserError(f"{origin}: {where}.tyre: [CONTACT_PATCH] Q_RA1, Q_RA2 give a contact half-length of "
                            f"{a * 1e3:.1f} mm at the static load {fz:.0f} N; expected 0 .. {0.5e3 * self.r0:.0f} mm")
        cx = self.longitudinal_stiffness(fz)
        if cx is not None and not 0.02 * a <= self.relaxation_length(fz) <= 20 * a:
            belt = 1.0 / self.belt_compliance_x(fz)
            raise UserError(f"{origin}: {where}.tyre: [STRUCTURAL] LONGITUDINAL_STIFFNESS, PCFX1, PCFX2 give C_x "
                            f"{cx:.4g} N/m at the static load {fz:.0f} N; expected one the belt can give: below its "
                            f"rim-belt springs' {belt:.4g} N/m (FREQ_LONG, FREQ_WINDUP) with a contact relaxation "
                            f"length of 0.02..20 x the contact half-length {a * 1e3:.1f} mm")
        if self.c_residual(fz) <= 0:
            raise UserError(f"{origin}: {where}.tyre: the vertical stiffness {self.stiffness(fz):.4g} N/m at the static "
                            f"load {fz:.0f} N; expected well below the rim-belt stiffness {self.c_belt:.4g} N/m "
                            "([STRUCTURAL] FREQ_LONG)")

    def check(self, origin: str, wheel_kg: float, wheel_inertia, where: str) -> None:
        """The rim must keep a positive, physical mass and inertia; the belt must be stiffer than the tyre."""
        mass, inertia = self.rim(wheel_kg, wheel_inertia)
        if mass <= 0.05 * wheel_kg:
            raise UserError(f"{origin}: {where}.masses.wheel_kg: found {wheel_kg:g} kg, expected more than the belt "
                            f"mass {self.belt_mass:g} kg ([INERTIA] BELT_MASS): the wheel mass includes the tyre")
        a, b, c = inertia
        if min(inertia) <= 0 or a + b < c or b + c < a or a + c < b:
            raise UserError(f"{origin}: {where}.masses.wheel_inertia_kgm2: found {list(wheel_inertia)} kg m^2, expected "
                            f"more than the belt's {[round(x, 4) for x in self.belt_inertia]} ([INERTIA] BELT_IYY) with a "
                            "physical rim inertia left (each at most the sum of the other two)")
        if self.c_belt <= 1.05 * self.c_z:
            raise UserError(f"{origin}: {where}.tyre: [STRUCTURAL] FREQ_LONG {self.freq_long:g} Hz gives a rim-belt "
                            f"stiffness {self.c_belt:.3g} N/m; expected well above VERTICAL_STIFFNESS {self.c_z:.3g} N/m "
                            "(the contact stiffness in series must stay positive)")
