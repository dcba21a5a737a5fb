"""Random road profiles of ISO 8608:2016 and their effect on linear vehicle models.

The displacement PSD of a road class is ``G_d(n) = G_d(n0) (n/n0)^-w`` with
``n0 = 0.1 cycle/m`` and waviness ``w = 2``; classes A..H have geometric mean
``G_d(n0) = 16e-6 * 4^i`` m^3 (A = 16e-6, B = 64e-6, C = 256e-6, D = 1024e-6 ...).
At speed ``v`` (m/s) the temporal one-sided PSD is ``G(f) = G_d(f/v)/v`` (m^2/Hz).

* :func:`response_variance` integrates ``|H(j 2 pi f)|^2 G(f)`` over a band by
  panel Gauss-Legendre quadrature in ``log f`` (vectorised, many outputs at once);
  :func:`response_variance_adaptive` does the same by adaptive Gauss-Kronrod quadrature;
* :func:`realisation` draws a seeded sum of random-phase sinusoids on the FFT
  grid of a record, the usual time-domain counterpart (one period of a periodic
  signal whose mean square equals the band-limited PSD integral on that grid).

SI units: m, s, Hz. No source inputs.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

__all__ = ["CLASSES", "N0", "class_gd0", "realisation", "response_variance",
           "response_variance_adaptive", "temporal_psd"]

N0 = 0.1  #: reference spatial frequency, cycle/m
CLASSES = tuple("ABCDEFGH")


def class_gd0(road_class: str) -> float:
    """Geometric-mean ``G_d(n0)`` (m^3) of an ISO 8608 class ``A``..``H``."""
    if road_class not in CLASSES:
        raise ValueError(f"unknown ISO 8608 road class {road_class!r}; known: {CLASSES}")
    return 16e-6 * 4.0 ** CLASSES.index(road_class)


def temporal_psd(f, v: float, gd0: float, waviness: float = 2.0) -> np.ndarray:
    """One-sided temporal displacement PSD ``G(f) = G_d(f/v)/v`` in m^2/Hz at speed ``v`` m/s."""
    f = np.asarray(f, dtype=float)
    return gd0 * (f / (v * N0)) ** (-waviness) / v


def response_variance(h: Callable[[np.ndarray], np.ndarray], v: float, gd0: float,
                      f_lo: float, f_hi: float, *, n_panels: int = 400, order: int = 10
                      ) -> np.ndarray:
    """Variances ``integral |H_i(j 2 pi f)|^2 G(f) df`` over ``[f_lo, f_hi]`` Hz.

    Gauss-Legendre quadrature of ``order`` points on each of ``n_panels`` panels of
    equal width in ``log f`` (vectorised: one call of ``h``). With the defaults a
    resonance of damping ratio 0.05 spans about 8 panels, and the result agrees
    with adaptive quadrature (:func:`response_variance_adaptive`) to about 1e-10.

    Parameters
    ----------
    h : callable
        ``h(f) -> array (n_f, n_outputs)``: complex FRFs per metre of road at
        frequencies ``f`` (Hz).
    v, gd0 : float
        Speed (m/s) and class level ``G_d(n0)`` (m^3).
    """
    x, wq = np.polynomial.legendre.leggauss(order)
    edges = np.linspace(np.log(f_lo), np.log(f_hi), n_panels + 1)
    half = np.diff(edges) / 2
    mid = (edges[:-1] + edges[1:]) / 2
    lnf = (mid[:, None] + half[:, None] * x[None, :]).ravel()
    weight = (half[:, None] * wq[None, :]).ravel()
    f = np.exp(lnf)
    integrand = np.abs(np.asarray(h(f))) ** 2 * (temporal_psd(f, v, gd0) * f)[:, None]
    return weight @ integrand


def response_variance_adaptive(h: Callable[[np.ndarray], np.ndarray], v: float, gd0: float,
                               f_lo: float, f_hi: float, *, points=(),
                               epsrel: float = 1e-8) -> np.ndarray:
    """The same integral by adaptive quadrature, for checks.

    Adaptive 21-point Gauss-Kronrod in ``f`` (:func:`vibreport.numerics.quadrature.adaptive_gk21`:
    QUADPACK's rule and error estimate, bisection until every output's error estimate is
    below ``epsrel`` of its variance), with ``points`` (e.g. the natural frequencies) as
    initial break points: a method independent of the fixed log-spaced panels of
    :func:`response_variance`. ``h`` is called with arrays (one call per refinement round).
    """
    from .quadrature import adaptive_gk21

    def integrand(f: np.ndarray) -> np.ndarray:
        return np.abs(np.asarray(h(f))) ** 2 * temporal_psd(f, v, gd0)[:, None]

    # an undamped resonance never converges: warn and return the estimate (as quad_vec at
    # its limit), the comparison with the panel rule then fails visibly
    total, _ = adaptive_gk21(integrand, f_lo, f_hi, points=points, epsrel=epsrel,
                             max_intervals=2000, strict=False)
    return np.asarray(total, dtype=float)


def realisation(v: float, gd0: float, f_lo: float, f_hi: float, duration: float, fs: float,
                rng: np.random.Generator, delays=(0.0,), shape=None) -> tuple[np.ndarray, ...]:
    """A random-phase sum of sinusoids of the road at the wheels.

    Components at ``f_k = k/duration`` inside ``[f_lo, f_hi]`` with amplitude
    ``sqrt(2 G(f_k) df w_k)`` (trapezoid weights ``w_k``: 1/2 at the two band edges)
    and independent uniform phases; a wheel ``delay`` later
    sees the same profile shifted in time. Built by one inverse FFT per wheel.
    ``shape(f)``, if given, multiplies the amplitudes (an effective road: another
    waviness, a tyre envelopment filter).

    Returns
    -------
    t : (n,) s
    f_k : (m,) Hz, the component frequencies
    w_k : (m,) their trapezoid weights
    y : (n_delays, n) road displacement, m
    ydot : (n_delays, n) road velocity, m/s
    """
    n = round(duration * fs)
    df = 1.0 / duration
    k = np.arange(n // 2 + 1)
    f = k * df
    inside = (f >= f_lo) & (f <= f_hi)
    amp = np.zeros_like(f)
    edge = np.zeros_like(f)
    edge[inside] = 1.0
    idx = np.flatnonzero(inside)
    if idx.size:
        edge[idx[[0, -1]]] = 0.5  # trapezoid weights: the band edges carry half a bin
    amp[inside] = np.sqrt(2.0 * temporal_psd(f[inside], v, gd0) * df * edge[inside])
    if shape is not None:
        amp[inside] *= np.asarray(shape(f[inside]), dtype=float)
    phase = rng.uniform(0.0, 2.0 * np.pi, size=f.size)
    t = np.arange(n) / fs
    ys, yds = [], []
    for tau in delays:
        c = amp * np.exp(1j * (phase - 2.0 * np.pi * f * tau))  # y = sum amp cos(w t + phase)
        ys.append(np.fft.irfft(c, n) * n / 2.0)
        yds.append(np.fft.irfft(1j * 2 * np.pi * f * c, n) * n / 2.0)
    return t, f[inside], edge[inside], np.array(ys), np.array(yds)
