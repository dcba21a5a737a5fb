"""Closed forms of the linear single-degree-of-freedom oscillator.

The oscillator is ``m x'' + c x' + k x = F(t)`` with mass ``m`` (kg), viscous
damping ``c`` (N s/m) and stiffness ``k`` (N/m). All functions take and return
SI values; angular frequencies are in rad/s, phases in rad.

Other studies import from this module and may append functions at the end.
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "critical_damping",
    "damped_natural_frequency",
    "damping_ratio",
    "free_response",
    "harmonic_steady_state",
    "natural_frequency",
]


def natural_frequency(m: float, k: float) -> float:
    """Undamped natural circular frequency ``omega_n = sqrt(k/m)``.

    Parameters
    ----------
    m : float
        Mass, kg (> 0).
    k : float
        Stiffness, N/m (> 0).

    Returns
    -------
    float
        ``omega_n`` in rad/s.
    """
    if m <= 0 or k <= 0:
        raise ValueError(f"m and k must be positive, got m={m}, k={k}")
    return float(np.sqrt(k / m))


def critical_damping(m: float, k: float) -> float:
    """Critical damping coefficient ``c_c = 2 sqrt(k m)`` in N s/m."""
    return 2.0 * m * natural_frequency(m, k)


def damping_ratio(m: float, c: float, k: float) -> float:
    """Damping ratio ``zeta = c / (2 sqrt(k m))`` (dimensionless).

    Parameters
    ----------
    m : float
        Mass, kg.
    c : float
        Viscous damping, N s/m (>= 0).
    k : float
        Stiffness, N/m.
    """
    return float(c) / critical_damping(m, k)


def damped_natural_frequency(m: float, c: float, k: float) -> float:
    """Damped natural frequency ``omega_d = omega_n sqrt(1 - zeta^2)`` in rad/s.

    Raises
    ------
    ValueError
        If the oscillator is not under-damped (``zeta >= 1``).
    """
    zeta = damping_ratio(m, c, k)
    if zeta >= 1.0:
        raise ValueError(f"no damped frequency: zeta = {zeta:g} >= 1")
    return natural_frequency(m, k) * float(np.sqrt(1.0 - zeta * zeta))


def free_response(m: float, c: float, k: float, x0: float, v0: float, t) -> np.ndarray:
    """Free vibration ``x(t)`` from ``x(0) = x0``, ``x'(0) = v0`` for every damping regime.

    Parameters
    ----------
    m, c, k : float
        Mass (kg), viscous damping (N s/m, >= 0), stiffness (N/m).
    x0 : float
        Initial displacement, m.
    v0 : float
        Initial velocity, m/s.
    t : array_like
        Times, s.

    Returns
    -------
    numpy.ndarray
        Displacement in m, same shape as ``t``.

    Notes
    -----
    With ``wn = sqrt(k/m)`` and ``zeta = c/(2 m wn)``:

    * ``zeta = 0``: ``x0 cos(wn t) + v0/wn sin(wn t)``;
    * ``zeta < 1``: ``exp(-zeta wn t) [x0 cos(wd t) + (v0 + zeta wn x0)/wd sin(wd t)]``;
    * ``zeta = 1``: ``exp(-wn t) [x0 + (v0 + wn x0) t]``;
    * ``zeta > 1``: ``exp(-zeta wn t) [A exp(s t) + B exp(-s t)]``,
      ``s = wn sqrt(zeta^2 - 1)``, ``A = (v0 + zeta wn x0 + s x0)/(2 s)``, ``B = x0 - A``.

    ``zeta`` within 1e-12 of 1 is treated as critical damping (the other two
    forms lose accuracy there).
    """
    t = np.asarray(t, dtype=float)
    wn = natural_frequency(m, k)
    zeta = damping_ratio(m, c, k)
    if zeta < 0:
        raise ValueError(f"damping must be >= 0, got c={c}")
    if abs(zeta - 1.0) <= 1e-12:
        return np.exp(-wn * t) * (x0 + (v0 + wn * x0) * t)
    if zeta < 1.0:
        wd = wn * np.sqrt(1.0 - zeta * zeta)
        return np.exp(-zeta * wn * t) * (x0 * np.cos(wd * t) + (v0 + zeta * wn * x0) / wd * np.sin(wd * t))
    s = wn * np.sqrt(zeta * zeta - 1.0)
    a = (v0 + zeta * wn * x0 + s * x0) / (2.0 * s)
    b = x0 - a
    # exp(-zeta wn t) * A exp(s t) written as one exponent avoids overflow for large t
    return a * np.exp((s - zeta * wn) * t) + b * np.exp(-(s + zeta * wn) * t)


def harmonic_steady_state(m: float, c: float, k: float, F0: float,
                          omega: float) -> tuple[float, float]:
    """Steady-state response to ``F0 sin(omega t)``: ``x = X sin(omega t + phi)``.

    Parameters
    ----------
    m, c, k : float
        Mass (kg), viscous damping (N s/m), stiffness (N/m).
    F0 : float
        Force amplitude, N.
    omega : float
        Forcing circular frequency, rad/s.

    Returns
    -------
    amplitude : float
        ``X = F0 / sqrt((k - m omega^2)^2 + (c omega)^2)`` in m (>= 0 for F0 >= 0).
    phase : float
        ``phi = -atan2(c omega, k - m omega^2)`` in rad, in ``(-pi, 0]`` for
        ``c, omega >= 0``: the displacement lags the force.
    """
    re = k - m * omega * omega
    im = c * omega
    amplitude = float(F0 / np.hypot(re, im))
    phase = float(-np.arctan2(im, re))
    return amplitude, phase


# --- appended for the feeder_bowl study -----------------------------------------------


def receptance(m: float, c: float, k: float, omega):
    """Complex receptance ``H(omega) = 1 / (k - m omega^2 + i c omega)``, m/N.

    Parameters
    ----------
    m, c, k : float
        Mass (kg), viscous damping (N s/m), stiffness (N/m).
    omega : float or array_like
        Circular frequency, rad/s.

    Returns
    -------
    complex or numpy.ndarray
        ``X = F0 |H|`` is the steady amplitude and ``-angle(H)`` the phase lag.
        Undamped resonance gives ``inf``.
    """
    omega = np.asarray(omega, dtype=float)
    den = k - m * omega * omega + 1j * c * omega
    with np.errstate(divide="ignore", invalid="ignore"):
        h = np.where(den == 0, np.inf + 0j, 1.0 / np.where(den == 0, 1.0, den))
    return h if h.ndim else complex(h)


def harmonic_response_from_rest(m: float, c: float, k: float, F0: float, omega: float, t,
                                waveform: str = "cos") -> np.ndarray:
    """Complete response to ``F0 cos(omega t)`` or ``F0 sin(omega t)`` from rest.

    Parameters
    ----------
    m, c, k : float
        Mass (kg), viscous damping (N s/m, >= 0), stiffness (N/m).
    F0 : float
        Force amplitude, N.
    omega : float
        Forcing circular frequency, rad/s (not an undamped resonance).
    t : array_like
        Times, s.
    waveform : {"cos", "sin"}
        Shape of the forcing.

    Returns
    -------
    numpy.ndarray
        ``x(t)`` in m with ``x(0) = x'(0) = 0``: the particular solution
        ``X cos(omega t - phi)`` (or ``X sin(omega t - phi)``), ``X`` and
        ``phi = atan2(c omega, k - m omega^2)`` as in :func:`harmonic_steady_state`,
        plus the free response (:func:`free_response`) that cancels its initial
        displacement and velocity. Undamped, from rest under cos forcing this is
        ``X (cos omega t - cos omega_n t)``.
    """
    if waveform not in ("cos", "sin"):
        raise ValueError(f"waveform must be 'cos' or 'sin', got {waveform!r}")
    t = np.asarray(t, dtype=float)
    re = k - m * omega * omega
    im = c * omega
    if re == 0.0 and im == 0.0:
        raise ValueError("undamped resonance: the response from rest grows without bound")
    amp = F0 / np.hypot(re, im)
    phi = np.arctan2(im, re)
    if waveform == "cos":
        xp = amp * np.cos(omega * t - phi)
        x0, v0 = amp * np.cos(phi), amp * omega * np.sin(phi)
    else:
        xp = amp * np.sin(omega * t - phi)
        x0, v0 = -amp * np.sin(phi), amp * omega * np.cos(phi)
    return xp + free_response(m, c, k, -x0, -v0, t)


__all__ += ["harmonic_response_from_rest", "receptance"]
