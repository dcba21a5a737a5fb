"""M5: the roller/pulley mechanism (source Q5) reduced to one DOF, as coded and corrected.

``m_eq eta'' + b eta' + k_e eta = F``, ``m_eq = m1 + m2 + 4 J0/d^2``, ``k_e = k1 + k2``,
``b = c1 + c2``. The source's MATLAB puts ``c1 + c2`` where ``d^2`` belongs and
drops the 1/2 of the damping ratio (``c_damp = 2 zeta``). SI units.
"""

from __future__ import annotations

from dataclasses import dataclass

import control
import numpy as np
import pandas as pd

from vibreport.numerics.lti_modal import tf_step

from .inputs import M5


@dataclass(frozen=True)
class RollerCase:
    name: str
    d: float  # m (nan for the coded variant)
    m_eq: float
    k_e: float
    b: float
    wn: float
    zeta: float  # damping ratio of the simulated system
    c_cr: float
    poles: np.ndarray
    dc_gain: float
    info: dict
    t: np.ndarray
    y: np.ndarray
    normalised: bool  # True: the source's sys_1 (numerator 1, mass-normalised)


def source_as_coded(p: M5) -> RollerCase:
    """The MATLAB: m_eq = mL + J*4/(c1+c2), Wn, c_damp = b/sqrt(k_e m_eq), sys_1."""
    b, ke = p.c1 + p.c2, p.k1 + p.k2
    m_eq = p.m1 + p.m2 + p.J0 * (4.0 / b)
    wn = np.sqrt(ke / m_eq)
    c_damp = b / np.sqrt(ke * m_eq)
    sys = control.tf([1.0], [1.0, 2 * c_damp * wn, wn**2])
    return _case("source_as_coded", float("nan"), m_eq, ke, b, wn, c_damp, sys, p, True)


def corrected(p: M5, d: float, b: float | None = None, name: str | None = None) -> RollerCase:
    """Physical eta/F = 1/(m_eq s^2 + b s + k_e) with the pulley term 4 J0/d^2."""
    b = p.c1 + p.c2 if b is None else b
    ke = p.k1 + p.k2
    m_eq = p.m1 + p.m2 + 4 * p.J0 / d**2
    wn = np.sqrt(ke / m_eq)
    zeta = b / (2 * np.sqrt(ke * m_eq))
    sys = control.tf([1.0], [m_eq, b, ke])
    return _case(name or f"corrected d={d:g} m", d, m_eq, ke, b, wn, zeta, sys, p, False)


def c_damp_source(p: M5) -> float:
    b, ke = p.c1 + p.c2, p.k1 + p.k2
    return float(b / np.sqrt(ke * (p.m1 + p.m2 + p.J0 * 4.0 / b)))


def _case(name, d, m_eq, ke, b, wn, zeta, sys, p: M5, normalised) -> RollerCase:
    t = np.linspace(0.0, p.step_t_end, p.step_n_points)
    y = tf_step(np.asarray(sys.num[0][0], float), np.asarray(sys.den[0][0], float), t)
    info = control.step_info(y, T=t, yfinal=float(control.dcgain(sys)))
    return RollerCase(name=name, d=d, m_eq=float(m_eq), k_e=float(ke), b=float(b),
                      wn=float(wn), zeta=float(zeta), c_cr=float(2 * np.sqrt(ke * m_eq)),
                      poles=np.sort(np.real(sys.poles())), dc_gain=float(control.dcgain(sys)),
                      info={k: float(v) for k, v in info.items()}, t=t, y=y,
                      normalised=normalised)


def sensitivity(p: M5) -> list[RollerCase]:
    return [corrected(p, d) for d in p.d_sensitivity]


def plausible(p: M5) -> list[RollerCase]:
    """The corrected model with c1 + c2 rescaled to plausible damping ratios."""
    ke = p.k1 + p.k2
    m_eq = p.m1 + p.m2 + 4 * p.J0 / p.d**2
    return [corrected(p, p.d, b=2 * z * np.sqrt(ke * m_eq), name=f"corrected, zeta={z:g}")
            for z in p.plausible_zetas]


def case_table(cases: list[RollerCase]) -> pd.DataFrame:
    rows = []
    for c in cases:
        slow = float(c.poles.max())
        rows.append({"variant": c.name, "d_m": c.d, "m_eq_kg": c.m_eq, "k_e_N_m": c.k_e,
                     "b_N_s_m": c.b, "omega_n_rad_s": c.wn, "f_n_Hz": c.wn / (2 * np.pi),
                     "zeta": c.zeta, "c_cr_N_s_m": c.c_cr, "pole_fast": float(c.poles.min()),
                     "pole_slow": slow, "tau_slow_s": -1.0 / slow, "dc_gain": c.dc_gain,
                     "rise_time_s": c.info["RiseTime"], "settling_time_s": c.info["SettlingTime"],
                     "mass_normalised": c.normalised})
    return pd.DataFrame(rows)
