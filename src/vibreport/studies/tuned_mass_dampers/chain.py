"""tuned_mass_dampers chain: dampers, the linearised response, the Section 3/4 chains.

Everything here is SI; accelerations are converted from milli-g with ``g_n``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd
from scipy import optimize

from vibreport.config import StudyStop
from vibreport.numerics.linearization import parameter_for_zeta2, zeta2_equivalent
from vibreport.numerics.monte_carlo import Primary, TmdSpec
from vibreport.numerics.random_vibration import tmd_h2_closed_form, zeta2_to_primary

from .inputs import MG, DamperInput, Inputs, System, system_of


def primary(sys: System) -> Primary:
    """The simulator's :class:`Primary` (M, K, C) of a system."""
    return Primary(sys.M, sys.K, sys.C)


def zeta2_primary(sys: System, zeta2_cfg: float, f: float) -> float:
    """A config ``zeta2`` in the primary normalisation."""
    return zeta2_to_primary(zeta2_cfg, f, sys.normalisation)


def performance(sys: System, f: float, zeta2_p: float) -> tuple[float, float]:
    """``(zeta_e, R)`` of a linear TMD (primary-normalised ``zeta2_p``)."""
    h = tmd_h2_closed_form(sys.mu, f, zeta2_p, sys.zeta1 if sys.zeta1_in_zeta_e else 0.0)
    return float(h.zeta_e), float(h.R)


@dataclass(frozen=True)
class Damper:
    """One configured damper: ``kind`` linear/v2/friction, tuning ``f``, parameter ``p``.

    ``p`` is the primary-normalised ``zeta2`` (linear), ``C`` in N/(m/s)^2 (V^2)
    or ``F_r`` in N (friction).
    """

    kind: str
    f: float
    p: float

    @property
    def label(self) -> str:
        if self.kind == "linear":
            return f"linear, zeta2 = {self.p:.4g}"
        if self.kind == "v2":
            return f"V², C = {self.p:,.0f} N/(m/s)²"
        return f"friction, F_r = {self.p:,.0f} N"

    def tmd_spec(self, sys: System) -> TmdSpec:
        """The simulator's :class:`TmdSpec` (linear: ``c = 2 m Omega_O zeta2``)."""
        p = 2 * sys.m * sys.Omega * self.p if self.kind == "linear" else self.p
        return TmdSpec(self.kind, sys.m, sys.k_tmd(self.f), p)


def damper_of(sys: System, d: DamperInput) -> Damper:
    """A configured damper ``{type, f, zeta2 | C | Fr}`` as :class:`Damper`."""
    kind = {"linear": "linear", "V2": "v2", "friction": "friction"}[d.type]
    f = d.f
    if kind == "linear":
        return Damper(kind, f, zeta2_primary(sys, d.zeta2, f))
    return Damper(kind, f, d.C if kind == "v2" else d.Fr)


# --------------------------------------------------------------------------- linearised


@dataclass(frozen=True)
class Linearised:
    """Linearised (Rayleigh-energy) response at one reference level.

    Attributes
    ----------
    aref_mg : float
        Peak acceleration without TMD, milli-g.
    zeta2_eq, zeta_e, R : float
        Equivalent TMD damping (primary normalisation), added damping, rms ratio.
    sigma_r : float
        rms relative displacement, m.
    a_hat_mg, xr_hat_m : float
        Peak acceleration with TMD (milli-g) and peak relative motion ``g_p sigma_r`` (m).
    slipping : bool
        False for a friction TMD locked to the primary (no slipping solution).
    """

    aref_mg: float
    zeta2_eq: float
    zeta_e: float
    R: float
    sigma_r: float
    a_hat_mg: float
    xr_hat_m: float
    slipping: bool


def linearised_response(sys: System, damper: Damper, aref_mg: float) -> Linearised:
    """Solve ``R(zeta2_eq(s)) sigma1_ref rho(zeta2_eq(s)) = s`` for ``s = sigma_r``.

    Bracketing on a log grid ``s in [1e-7, 1e2]`` m (400 points), Brent refinement,
    largest root. Linear dampers need no iteration. A friction damper without a
    root is locked: ``a_hat = a_ref``, ``x_hat_r = 0``.
    """
    s1ref = float(sys.sigma1_ref(aref_mg))

    def at(z2: float) -> tuple[float, float, float]:
        ze, R = performance(sys, damper.f, z2)
        return ze, R, sys.response_ratio(ze)

    if damper.kind == "linear":
        ze, R, rho = at(damper.p)
        s = R * s1ref * rho
        return Linearised(aref_mg, damper.p, ze, R, s, aref_mg * rho, sys.g_p * s, True)

    def z2_of(s: float) -> float:
        return float(zeta2_equivalent(damper.kind, damper.p, s, sys.m, sys.Omega, damper.f))

    def h(s: float) -> float:
        _, R, rho = at(z2_of(s))
        return R * s1ref * rho - s

    grid = np.logspace(-7, 2, 400)
    hv = np.array([h(s) for s in grid])
    idx = np.nonzero(np.sign(hv[:-1]) * np.sign(hv[1:]) < 0)[0]
    if idx.size == 0:
        if damper.kind == "friction":
            return Linearised(aref_mg, np.inf, 0.0, 0.0, 0.0, aref_mg, 0.0, False)
        raise StudyStop(f"tuned_mass_dampers.{sys.name}.aref_levels_mg", aref_mg,
                        f"the linearised {damper.label} TMD has no solution sigma_r in "
                        f"[1e-7, 1e2] m at this level; use levels between 0.1 and 1000 milli-g")
    i = idx[-1]
    s = optimize.brentq(h, grid[i], grid[i + 1], xtol=1e-15, rtol=1e-13, maxiter=200)
    z2 = z2_of(s)
    ze, R, rho = at(z2)
    return Linearised(aref_mg, z2, ze, R, s, aref_mg * rho, sys.g_p * s, True)


# --------------------------------------------------------------------------- chains


def davenport_peak_factor(nu: float, T: float) -> float:
    """Davenport's expected peak factor ``sqrt(2 ln nu T) + 0.5772/sqrt(2 ln nu T)``."""
    r = np.sqrt(2 * np.log(nu * T))
    return float(r + 0.5772 / r)


def section3_chain(inp: Inputs) -> dict[str, float]:
    """Source Section 3 (250 t V^2 TMD, 0.16 Hz): rule design, a_hat, x_hat, C."""
    sys = system_of(inp, "example_v2_250t")
    sec = inp.example_v2_250t
    f = sec.f
    z2 = zeta2_primary(sys, sec.zeta2_design, f)
    ze, R = performance(sys, f, z2)
    ze_exact = float(tmd_h2_closed_form(sys.mu, f, z2, sys.zeta1).zeta_e)
    ze0 = float(tmd_h2_closed_form(sys.mu, f, z2, 0.0).zeta_e)
    a_hat = sec.aref_design_mg * sys.response_ratio(ze)
    x_hat = a_hat * MG * sys.g_n / sys.Omega**2
    x_hat_zeta1 = (sec.aref_design_mg * sys.response_ratio(ze_exact) * MG * sys.g_n
                   / sys.Omega**2)
    xr_hat = R * x_hat
    sigma_r = xr_hat / sys.g_p
    printed_sigma_r = 0.503 / sys.g_p  # the source's own intermediate (s3.xr_hat)
    return {
        "M_kg": sys.M, "Omega_rad_s": sys.Omega, "f": f, "zeta2": z2, "zeta_e": ze,
        "zeta_e_zeta1_0": ze0, "zeta_e_exact_zeta1": ze_exact, "R": R,
        "a_hat_mg": a_hat, "response_ratio": a_hat / sec.aref_design_mg,
        "reduction": 1 - a_hat / sec.aref_design_mg,
        "response_ratio_exact_zeta1": sys.response_ratio(ze_exact),
        "reduction_exact_zeta1": 1 - sys.response_ratio(ze_exact),
        "x_hat_m": x_hat, "x_hat_exact_zeta1_m": x_hat_zeta1, "xr_hat_m": xr_hat,
        "sigma_r_m": sigma_r, "sigma_r_printed_m": printed_sigma_r,
        "C_chain": parameter_for_zeta2("v2", z2, sigma_r, sys.m, sys.Omega, f),
        "C_printed_sigma_r": parameter_for_zeta2("v2", z2, printed_sigma_r, sys.m, sys.Omega, f),
        "mu_from_printed_f": 1 / 0.99 - 1,
        "peak_factor_davenport": davenport_peak_factor(sys.fO, inp.simulation.record_s),
    }


def section4_chain(inp: Inputs) -> dict[str, float]:
    """Source Section 4 (0.20 Hz building, U-tube V^2 TMD): design and U-tube summary."""
    sys = system_of(inp, "building_utube")
    sec = inp.building_utube
    u = sec.utube
    f = sec.f
    M_total = sec.height_m * float(np.prod(sec.plan_m)) * sec.bulk_density_kg_m3
    z2 = zeta2_primary(sys, float(np.sqrt(sys.mu) / 2), f)
    ze, R = performance(sys, f, z2)
    rho = sys.response_ratio(ze)
    ze_exact = float(tmd_h2_closed_form(sys.mu, f, z2, sys.zeta1).zeta_e)
    a_hat = sec.aref_10yr_mg * rho
    sigma_1 = a_hat * MG * sys.g_n / sys.g_p / sys.Omega**2
    sigma_R = R * sigma_1
    C = parameter_for_zeta2("v2", z2, sigma_R, sys.m, sys.Omega, f)
    Fr = parameter_for_zeta2("friction", z2, sigma_R, sys.m, sys.Omega, f)
    # U-tube, one-dimensional model
    A_o = u.B_m * u.D_m
    A_R = u.B_m * u.W_m
    LLe = u.L_over_Le
    n_s = u.sealed_reservoirs
    air = n_s * u.K_a_Pa / (2 * u.H_m)
    geo = 2 * (A_o**2 / A_R) * LLe
    k_utube = geo * (u.gamma_w + air)
    k_req = sys.k_tmd(f)
    H_t = n_s * u.K_a_Pa / (2 * (k_req / geo - u.gamma_w))
    C_L = 2 * C / (u.rho_w * A_o * LLe**2)
    beta_p = np.pi * u.hole_d_m ** 2 / (4 * u.hole_pitch_m ** 2)
    C_L_plate = (1 / (u.contraction_coeff * beta_p) - 1) ** 2
    return {
        "M_total_kg": M_total, "M_kg": sys.M, "M_over_total": sys.M / M_total,
        "mode_exponent_implied": (M_total / sys.M - 1) / 2,
        "M_from_mode_exponent_kg": M_total / (2 * sec.mode_exponent + 1),
        "f": f, "f_rule": 1 / (1 + sys.mu), "zeta2": z2, "zeta_e": ze,
        "zeta_e_exact_zeta1": ze_exact, "R": R, "response_ratio": rho, "reduction": 1 - rho,
        "response_ratio_exact_zeta1": sys.response_ratio(ze_exact),
        "reduction_exact_zeta1": 1 - sys.response_ratio(ze_exact), "a_hat_mg": a_hat,
        "a_hat_exact_zeta1_mg": sec.aref_10yr_mg * sys.response_ratio(ze_exact),
        "sigma_1_m": sigma_1, "sigma_R_m": sigma_R, "C": C, "Fr_N": Fr,
        "k_required_N_m": k_req, "tmd_frequency_Hz": f * sys.fO,
        "m_water_kg": u.rho_w * u.B_m * u.D_m * u.L_m,
        "A_o_m2": A_o, "A_R_m2": A_R, "C_L": C_L, "k_utube_N_m": k_utube,
        "f_utube_Hz": float(np.sqrt(k_utube / sys.m) / (2 * np.pi)),
        "air_share": air / (u.gamma_w + air), "H_tuned_m": H_t,
        "porosity": beta_p, "C_L_plate": C_L_plate,
        "a_2sigma_m": 2 * sigma_R, "a_over_d": 2 * sigma_R / u.hole_d_m,
        "margin": sec.a_max_mg / sec.a_design_target_mg,
    }


def utube_1000yr(inp: Inputs, lin: Linearised) -> dict[str, float]:
    """U-tube motions and pressures at the 1000-year level from the linearised V^2 response."""
    sys = system_of(inp, "building_utube")
    u = inp.building_utube.utube
    LLe = u.L_over_Le
    A_o, A_R = u.B_m * u.D_m, u.B_m * u.W_m
    rise = LLe * (A_o / A_R) * lin.xr_hat_m
    v_max = LLe * sys.g_p * sys.Omega * lin.sigma_r
    C_L = 2 * section4_chain(inp)["C"] / (u.rho_w * A_o * LLe**2)
    return {
        "sigma_R_1000yr_m": lin.sigma_r, "xr_hat_1000yr_m": lin.xr_hat_m,
        "zeta2_eq_1000yr": lin.zeta2_eq, "zeta_e_1000yr": lin.zeta_e,
        "rise_m": rise, "tube_stroke_m": LLe * lin.xr_hat_m, "v_max_m_s": v_max,
        "p_max_kPa": u.K_a_Pa * rise / u.H_m / 1e3,
        "orifice_dp_kPa": C_L * u.rho_w * v_max**2 / 2 / 1e3,
        "free_space_ok": float(max(rise, LLe * lin.xr_hat_m) < u.free_space_m),
    }


# --------------------------------------------------------------------------- linearised curves


@dataclass(frozen=True)
class FrictionLock:
    """A friction damper's lock-up level and the linearised solver just below and above it."""

    case: str
    damper: Damper
    a_lock_mg: float
    below: Linearised  #: at 0.99 a_lock
    above: Linearised  #: at 1.01 a_lock


def linearised_curves(inp: Inputs) -> tuple[dict, pd.DataFrame, list[FrictionLock]]:
    """Linearised (source method) responses of every simulated damper over the levels.

    Returns ``{(case, kind, aref_mg): Linearised}``, its table and the friction lock-ups.
    """
    from .inputs import CASES, case_levels, friction_lock_mg

    rows, lock = [], []
    lin: dict = {}
    for case in CASES:
        c = inp.simulation.cases[case]
        sys = system_of(inp, c.system)
        levels = sorted(set(case_levels(inp, case)) | set(
            inp.building_utube.linearized_points_mg if case == "fig6" else []))
        for d in (damper_of(sys, dd) for dd in c.dampers):
            for a in levels:
                r = linearised_response(sys, d, a)
                lin[(case, d.kind, a)] = r
                rows.append({"case": case, "damper": d.kind, "param": d.p, "aref_mg": a,
                             "zeta2_eq": r.zeta2_eq if r.slipping else np.nan,
                             "zeta_e": r.zeta_e, "R": r.R, "sigma_r_m": r.sigma_r,
                             "a_hat_mg": r.a_hat_mg, "xr_hat_m": r.xr_hat_m,
                             "state": "slipping" if r.slipping else "no slip"})
            if d.kind == "friction":
                lock.append((case, d, friction_lock_mg(sys, d.f, d.p)))
    locks = []
    for case, d, a_lock in lock:
        sys = system_of(inp, inp.simulation.cases[case].system)
        locks.append(FrictionLock(case, d, a_lock, linearised_response(sys, d, 0.99 * a_lock),
                                  linearised_response(sys, d, 1.01 * a_lock)))
    return lin, pd.DataFrame(rows), locks


def section4_with_utube(inp: Inputs) -> dict[str, float]:
    """The Section 4 chain plus the U-tube at the 1000-year level (linearised V^2 damper)."""
    s4 = section4_chain(inp)
    v2 = [d for d in inp.simulation.cases["fig6"].dampers if d.type == "V2"]
    sys = system_of(inp, "building_utube")
    d = damper_of(sys, v2[0]) if v2 else Damper("v2", s4["f"], s4["C"])
    r1000 = linearised_response(sys, d, inp.building_utube.aref_1000yr_mg)
    s4.update(utube_1000yr(inp, r1000))
    return s4


def design_sensitivity(inp: Inputs, detuning: tuple[float, ...] = (-0.05, 0.0, 0.05),
                       zeta1_factors: tuple[float, ...] = (0.5, 1.0, 2.0)) -> pd.DataFrame:
    """Section 4 design (linear theory at the design point) under building-frequency errors
    and other building damping ratios.

    A building frequency ``(1 + delta) Omega_O`` with the TMD unchanged gives the tuning
    ``f/(1 + delta)`` and the primary-normalised ``zeta2/(1 + delta)``. A damping ratio
    ``zeta1'`` with the same wind gives ``a_hat = a_ref sqrt(zeta1/(zeta1' + zeta_e))``
    (a_ref is the no-TMD peak at the nominal ``zeta1``). ``zeta_e`` is exact with ``zeta1'``.
    """
    sys = system_of(inp, "building_utube")
    sec = inp.building_utube
    z2 = zeta2_primary(sys, float(np.sqrt(sys.mu) / 2), sec.f)
    rows = []
    for kind, values in (("building frequency error", detuning),
                         ("building damping", zeta1_factors)):
        for v in values:
            d = v if kind == "building frequency error" else 0.0
            z1 = sys.zeta1 * (v if kind == "building damping" else 1.0)
            f, zeta2 = sec.f / (1 + d), z2 / (1 + d)
            ze = float(tmd_h2_closed_form(sys.mu, f, zeta2, z1).zeta_e)
            a = sec.aref_10yr_mg * float(np.sqrt(sys.zeta1 / (z1 + ze)))
            rows.append({"case": kind, "building_frequency_factor": 1 + d, "zeta1": z1,
                         "f": f, "zeta2": zeta2, "zeta_e": ze, "a_hat_mg": a,
                         "a_hat_no_tmd_mg": sec.aref_10yr_mg * float(np.sqrt(sys.zeta1 / z1))})
    df = pd.DataFrame(rows)
    nominal = float(df.loc[(df.case == "building damping") & np.isclose(df.zeta1, sys.zeta1),
                           "a_hat_mg"].iloc[0])
    df["a_hat_rel"] = df["a_hat_mg"] / nominal - 1
    return df
