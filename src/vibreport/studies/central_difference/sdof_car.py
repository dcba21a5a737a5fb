"""central_difference SDOF part: free vibration with the car spring (the mass is assumed)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from vibreport.numerics import integrators as itg
from vibreport.numerics import sdof

from .inputs import SdofCar
from .model import max_error


@dataclass(frozen=True)
class FreeCase:
    """One damping ratio and initial condition: the closed form and the dt errors."""

    zeta: float
    x0: float  #: m
    v0: float  #: m/s
    c: float  #: N s/m
    t_fine: np.ndarray  #: s
    x_exact: np.ndarray  #: m, closed form on ``t_fine``
    errors: list[float]  #: m, max central-difference error per ``dt``

    @property
    def label(self) -> str:
        return f"zeta = {self.zeta:g}, x0 = {self.x0:g} m, v0 = {self.v0:g} m/s"

    @property
    def cid(self) -> str:
        return f"zeta_{self.zeta:g}_x0_{self.x0:g}_v0_{self.v0:g}"


@dataclass(frozen=True)
class SdofResult:
    m: float  #: kg
    k: float  #: N/m, the spring
    dt: tuple[float, ...]  #: s
    t_end: float  #: s
    wn: float  #: rad/s
    properties: list[tuple[str, float, str]]  #: (quantity, value, unit)
    free: pd.DataFrame  #: closed-form and central-difference free responses
    convergence: pd.DataFrame  #: max error per dt
    cases: list[FreeCase]


def analyse(car: SdofCar) -> SdofResult:
    """Properties, closed-form free responses and central-difference errors of the SDOF car."""
    m, k = car.m, car.k_spring
    wn = sdof.natural_frequency(m, k)
    cc = sdof.critical_damping(m, k)
    kt = car.k_tyre
    k_eq = 1.0 / (1.0 / k + 1.0 / kt)
    props = [
        ("omega_n", wn, "rad/s"), ("f_n", wn / (2 * np.pi), "Hz"), ("T_n", 2 * np.pi / wn, "s"),
        ("c_critical", cc, "N s/m"), ("static_deflection_g9.81", m * 9.81 / k, "m"),
        ("dt_crit_central_difference", 2.0 / wn, "s"),
        # no "tyre alone" row: the tyre acts on the unsprung wheel mass, not on this body mass
        ("k_spring_tyre_in_series", k_eq, "N/m"), ("omega_spring_tyre_in_series",
                                                   np.sqrt(k_eq / m), "rad/s"),
    ]
    for zeta in car.zeta:
        c = zeta * cc
        props.append((f"c_zeta_{zeta:g}", c, "N s/m"))
        if 0 < zeta < 1:
            wd = sdof.damped_natural_frequency(m, c, k)
            delta = 2 * np.pi * zeta / np.sqrt(1 - zeta**2)
            props += [(f"omega_d_zeta_{zeta:g}", wd, "rad/s"),
                      (f"log_decrement_zeta_{zeta:g}", delta, "-"),
                      (f"amplitude_ratio_per_cycle_zeta_{zeta:g}", np.exp(-delta), "-")]

    t_end = car.t_end
    t_fine = np.linspace(0.0, t_end, 401)
    free_rows, conv_rows, cases = [], [], []
    for zeta in car.zeta:
        c = zeta * cc
        M, C, K = np.array([[m]]), np.array([[c]]), np.array([[k]])
        for ic in car.initial_conditions:
            x0, v0 = ic.x0, ic.v0
            tag = {"zeta": float(zeta), "x0_m": x0, "v0_m_s": v0}
            xe = sdof.free_response(m, c, k, x0, v0, t_fine)
            free_rows.append(pd.DataFrame({**tag, "method": "exact", "dt_s": 0.0,
                                           "t_s": t_fine, "x_m": xe}))
            errs = []
            for dt in car.dt:
                n = itg.n_steps_for(dt, t_end)
                h = itg.central_difference(M, C, K, np.zeros((n + 1, 1)), [x0], [v0], dt, n)
                err = max_error(h.x[:, 0], sdof.free_response(m, c, k, x0, v0, h.t))
                errs.append(err)
                conv_rows.append({**tag, "dt_s": float(dt), "max_abs_error_m": err})
                free_rows.append(pd.DataFrame({**tag, "method": "central_difference",
                                               "dt_s": float(dt), "t_s": h.t, "x_m": h.x[:, 0]}))
            cases.append(FreeCase(zeta, x0, v0, c, t_fine, xe, errs))
    return SdofResult(m, k, car.dt, car.t_end, wn, props, pd.concat(free_rows, ignore_index=True),
                      pd.DataFrame(conv_rows), cases)
