"""Linear tuned-mass-damper design: closed-form optima, simple rules, exact optimum.

All damping ratios ``zeta2`` are in the **primary normalisation**
``c/(2 m Omega_O)`` (Vickery et al. 2001); the own-frequency value
``c/(2 m omega_O)`` is ``zeta2 / f``. Force on the primary, flat (white)
force spectrum; ``zeta_e`` is the added damping of the primary
(:mod:`vibreport.numerics.random_vibration`).

References: Den Hartog, *Mechanical Vibrations* (1956); Warburton, EESD 10
(1982) 381-401; Asami, Nishihara & Baz, J. Vib. Acoust. 124 (2002) 284-295.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import optimize

from vibreport.numerics.random_vibration import tmd_h2_closed_form

__all__ = [
    "TmdDesign",
    "den_hartog",
    "h2_optimum",
    "h2_optimum_numerical",
    "max_zeta_e_at_f",
    "rule_design",
    "rule_formulas",
    "tmd_performance",
]


@dataclass(frozen=True)
class TmdDesign:
    """A linear TMD design and its flat-spectrum performance (zeta1 = 0).

    Attributes
    ----------
    mu, f : float
        Mass ratio and tuning ratio ``omega_O/Omega_O``.
    zeta2 : float
        TMD damping ratio, primary normalisation.
    zeta_e : float
        Added damping of the primary.
    R : float
        rms ratio ``sigma_r/sigma_1``.
    """

    mu: float
    f: float
    zeta2: float
    zeta_e: float
    R: float

    @property
    def zeta2_own(self) -> float:
        """Damping ratio in the TMD's own normalisation ``c/(2 m omega_O)``."""
        return self.zeta2 / self.f


def tmd_performance(mu: float, f: float, zeta2: float, zeta1: float = 0.0) -> TmdDesign:
    """``zeta_e`` and ``R`` of a given design from the exact closed forms."""
    h = tmd_h2_closed_form(mu, f, zeta2, zeta1)
    return TmdDesign(mu, f, zeta2, h.zeta_e, h.R)


def h2_optimum(mu: float) -> TmdDesign:
    """Closed-form H2 optimum, force on an undamped primary (Warburton; Asami).

    ``f = sqrt(1 + mu/2)/(1 + mu)``,
    ``zeta2 = sqrt(mu (4 + 3 mu) / (16 (1 + mu)^3))`` (primary normalisation),
    ``zeta_e = sqrt(mu (1 + mu)/(1 + 3 mu/4))/4``,
    ``R = (1 + mu) sqrt(2/(mu (4 + 3 mu)))``.
    """
    f = np.sqrt(1 + mu / 2) / (1 + mu)
    zeta2 = np.sqrt(mu * (4 + 3 * mu) / (16 * (1 + mu) ** 3))
    zeta_e = 0.25 * np.sqrt(mu * (1 + mu) / (1 + 0.75 * mu))
    R = (1 + mu) * np.sqrt(2 / (mu * (4 + 3 * mu)))
    return TmdDesign(float(mu), float(f), float(zeta2), float(zeta_e), float(R))


def h2_optimum_numerical(mu: float, zeta1: float = 0.0, *, xatol: float = 1e-11) -> TmdDesign:
    """Maximise ``zeta_e(f, zeta2)`` numerically (Nelder-Mead on the closed form).

    ``zeta1`` enters the exact closed form; the returned ``zeta_e`` and ``R`` are
    those with this ``zeta1``.
    """
    def neg(p):
        f, z = np.exp(p)
        return -float(tmd_h2_closed_form(mu, f, z, zeta1).zeta_e)

    x0 = np.log([1 / (1 + mu), np.sqrt(mu) / 2])
    res = optimize.minimize(neg, x0, method="Nelder-Mead",
                            options={"xatol": xatol, "fatol": 1e-16, "maxiter": 20000})
    f, z = np.exp(res.x)
    h = tmd_h2_closed_form(mu, f, z, zeta1)
    return TmdDesign(float(mu), float(f), float(z), float(h.zeta_e), float(h.R))


def max_zeta_e_at_f(mu: float, f: float) -> TmdDesign:
    """Best ``zeta2`` at a fixed tuning (zeta1 = 0), closed form.

    ``zeta_e = mu zeta2/(A + b zeta2^2)`` with ``A = ((1+mu) f^2 - 1)^2 + mu f^2``
    and ``b = 4 (1 + mu)`` peaks at ``zeta2 = sqrt(A/b)``; at ``f = 1/(1+mu)``
    this is ``sqrt(mu)/(2 (1+mu))`` with ``zeta_e = sqrt(mu)/4`` exactly.
    """
    A = ((1 + mu) * f**2 - 1) ** 2 + mu * f**2
    b = 4 * (1 + mu)
    z = np.sqrt(A / b)
    return tmd_performance(mu, f, float(z))


def rule_design(mu: float) -> tuple[float, float]:
    """The source's simple rule (Section 3, case i): ``f = 1/(1+mu)``, ``zeta2 = sqrt(mu)/2``."""
    return 1.0 / (1.0 + mu), float(np.sqrt(mu) / 2)


def rule_formulas(mu: float) -> dict[str, float]:
    """The source's simple relations for small ``mu`` (Section 3, cases i-iii).

    Returns the predicted ``zeta_e = sqrt(mu)/4`` and ``R = 1/sqrt(2 mu)`` at the
    optimum, the ``zeta2 -> 0`` limits ``zeta_e/zeta2 -> 1 + mu`` and
    ``R -> sqrt((1+mu)/mu)``, and the ``zeta2 -> inf`` coefficients
    ``zeta_e zeta2 -> mu/(4 (1+mu))``, ``R zeta2 -> 1/(2 sqrt(1+mu))``.
    """
    return {
        "zeta_e_opt": float(np.sqrt(mu) / 4),
        "R_opt": float(1 / np.sqrt(2 * mu)),
        "zeta_e_over_zeta2_small": 1 + mu,
        "R_small": float(np.sqrt((1 + mu) / mu)),
        "zeta_e_times_zeta2_large": mu / (4 * (1 + mu)),
        "R_times_zeta2_large": float(1 / (2 * np.sqrt(1 + mu))),
    }


def den_hartog(mu: float) -> TmdDesign:
    """Den Hartog's harmonic optimum, evaluated under flat-spectrum random force.

    ``f = 1/(1+mu)`` and ``(c/c_c)^2 = 3 mu/(8 (1+mu)^3)`` with Den Hartog's
    ``c_c = 2 m Omega_O`` (primary frequency), i.e. the primary-normalised
    ``zeta2 = sqrt(3 mu/(8 (1+mu)^3))``; own-normalised this is Brock's
    ``sqrt(3 mu/(8 (1+mu)))`` (oracle 4.1: 0.060933 for mu = 0.01).
    """
    f = 1.0 / (1.0 + mu)
    return tmd_performance(mu, f, float(np.sqrt(3 * mu / (8 * (1 + mu) ** 3))))
