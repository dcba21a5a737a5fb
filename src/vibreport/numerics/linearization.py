"""Equivalent linear damping of V^2 (``c v|v|``) and Coulomb friction (``F_r sgn v``) dampers.

Three versions, all returning a dashpot ``c_eq`` in N s/m:

* **harmonic** (energy per cycle of ``x = a sin(w t)``):
  linear ``E = pi c w a^2``; V^2 ``E = (8/3) c w^2 a^3``; friction ``E = 4 F_r a``,
  so ``c_eq = 8 c w a/(3 pi)`` (V^2) and ``4 F_r/(pi w a)`` (friction);
* **Rayleigh** (Vickery et al. 2001): the mean energy per cycle over a Rayleigh
  amplitude with parameter ``sigma`` (the rms displacement),
  ``E_bar = 2 pi c w sigma^2`` (linear), ``4 sqrt(2 pi) c w^2 sigma^3`` (V^2),
  ``2 sqrt(2 pi) F_r sigma`` (friction), equated to the linear value:
  ``c_eq = 2 sqrt(2/pi) c w sigma`` (V^2) and ``sqrt(2/pi) F_r/(w sigma)`` (friction);
* **Gaussian** statistical linearisation ``c_eq = E[d f_D/dv]`` for a Gaussian
  velocity of rms ``sigma_v``: ``2 sqrt(2/pi) c sigma_v`` (V^2) and
  ``sqrt(2/pi) F_r/sigma_v`` (friction); identical to Rayleigh when
  ``sigma_v = w sigma``.

Kinds: ``"linear"`` (parameter ``c`` in N s/m), ``"v2"`` (``c`` in N/(m/s)^2),
``"friction"`` (``F_r`` in N).
"""

from __future__ import annotations

import numpy as np
from scipy import integrate

__all__ = [
    "KINDS",
    "c_eq_gaussian",
    "c_eq_harmonic",
    "c_eq_rayleigh",
    "cycle_energy",
    "cycle_energy_quadrature",
    "damper_force",
    "parameter_for_zeta2",
    "rayleigh_mean_energy",
    "rayleigh_mean_energy_quadrature",
    "zeta2_equivalent",
]

KINDS = ("linear", "v2", "friction")
SQRT_2_PI = np.sqrt(2.0 / np.pi)


def _kind(kind: str) -> str:
    if kind not in KINDS:
        raise ValueError(f"unknown damper kind {kind!r}; one of {KINDS}")
    return kind


def damper_force(kind: str, p: float, v):
    """Damper force for relative velocity ``v`` (m/s), N."""
    v = np.asarray(v, dtype=float)
    if _kind(kind) == "linear":
        return p * v
    if kind == "v2":
        return p * v * np.abs(v)
    return p * np.sign(v)


def cycle_energy(kind: str, p: float, a, w: float):
    """Energy dissipated in one cycle ``x = a sin(w t)``, J (closed form)."""
    a = np.asarray(a, dtype=float)
    if _kind(kind) == "linear":
        return np.pi * p * w * a**2
    if kind == "v2":
        return 8.0 / 3.0 * p * w**2 * a**3
    return 4.0 * p * a


def cycle_energy_quadrature(kind: str, p: float, a: float, w: float) -> float:
    """:func:`cycle_energy` by quadrature of ``f_D(v) v`` over one period (test oracle)."""
    T = 2 * np.pi / w

    def power(t):
        v = a * w * np.cos(w * t)
        return float(damper_force(kind, p, v) * v)

    pts = [T / 4, 3 * T / 4]
    return integrate.quad(power, 0.0, T, points=pts, epsabs=0.0, epsrel=1e-13, limit=200)[0]


def rayleigh_mean_energy(kind: str, p: float, sigma, w: float):
    """Mean energy per cycle over a Rayleigh amplitude of parameter ``sigma`` (m), J."""
    sigma = np.asarray(sigma, dtype=float)
    if _kind(kind) == "linear":
        return 2 * np.pi * p * w * sigma**2
    if kind == "v2":
        return 4 * np.sqrt(2 * np.pi) * p * w**2 * sigma**3
    return 2 * np.sqrt(2 * np.pi) * p * sigma


def rayleigh_mean_energy_quadrature(kind: str, p: float, sigma: float, w: float) -> float:
    """:func:`rayleigh_mean_energy` by quadrature over ``p(a) = a/s^2 exp(-a^2/(2 s^2))``."""
    def integrand(a):
        return float(cycle_energy(kind, p, a, w)) * a / sigma**2 * np.exp(-(a**2) / (2 * sigma**2))

    return integrate.quad(integrand, 0.0, np.inf, epsabs=0.0, epsrel=1e-13, limit=200)[0]


def c_eq_harmonic(kind: str, p: float, a, w: float):
    """Energy-equivalent dashpot for harmonic motion of amplitude ``a`` (m) at ``w`` (rad/s)."""
    return cycle_energy(kind, p, a, w) / (np.pi * w * np.asarray(a, dtype=float) ** 2)


def c_eq_rayleigh(kind: str, p: float, sigma, w: float):
    """Energy-equivalent dashpot for a Rayleigh amplitude (source method), N s/m."""
    return rayleigh_mean_energy(kind, p, sigma, w) / (2 * np.pi * w * np.asarray(sigma) ** 2)


def c_eq_gaussian(kind: str, p: float, sigma_v):
    """Gaussian statistical linearisation ``E[d f_D/dv]`` (rms velocity ``sigma_v``), N s/m."""
    sigma_v = np.asarray(sigma_v, dtype=float)
    if _kind(kind) == "linear":
        return p + 0.0 * sigma_v
    if kind == "v2":
        return 2 * SQRT_2_PI * p * sigma_v
    return SQRT_2_PI * p / sigma_v


def zeta2_equivalent(kind: str, p: float, sigma_r, m: float, Omega_O: float, f: float):
    """Equivalent ``zeta2 = c_eq/(2 m Omega_O)`` (primary normalisation).

    The cycle frequency is the TMD frequency ``omega_O = f Omega_O`` and
    ``sigma = sigma_r`` (rms relative displacement, m); e.g. V^2:
    ``zeta2 = sqrt(2/pi) c sigma_r f/m``; friction: ``F_r f/(sqrt(2 pi) k sigma_r)``.
    """
    return c_eq_rayleigh(kind, p, sigma_r, f * Omega_O) / (2 * m * Omega_O)


def parameter_for_zeta2(kind: str, zeta2: float, sigma_r: float, m: float, Omega_O: float,
                        f: float) -> float:
    """Design inversion of :func:`zeta2_equivalent`: the ``c`` or ``F_r`` giving ``zeta2``.

    V^2: ``C = zeta2 m/(sqrt(2/pi) sigma_r f)``; friction:
    ``F_r = sqrt(2 pi) zeta2 k sigma_r/f`` with ``k = m (f Omega_O)^2``.
    """
    unit = float(zeta2_equivalent(kind, 1.0, sigma_r, m, Omega_O, f))
    return zeta2 / unit
