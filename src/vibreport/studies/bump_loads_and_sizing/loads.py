"""Loads of the chain: static wheel load, the two bump cases, the strut and the rod (spec 2.1-2.6).

Pure functions, SI units (N, m, s, kg, Pa). Each source error is a separate, named
function (``*_source``) next to the textbook one, so that the as-source variant is
reproduced on purpose and never by accident.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

# ----------------------------------------------------------------------------- 2.1 static


def rear_mass(m_vehicle: float, m_rider: float, m_pillion: float, share_vr: float,
              share_p: float) -> float:
    """m_rear = f_v (m_vehicle + m_rider) + f_p m_pillion, kg."""
    return share_vr * (m_vehicle + m_rider) + share_p * m_pillion


# ----------------------------------------------------------------------------- 2.2 sudden edge


@dataclass(frozen=True)
class EdgeGeometry:
    """Rigid wheel of radius r pivoting about a square edge of height Y at speed v."""

    r: float
    Y: float
    v: float

    @property
    def y0(self) -> float:
        return self.r - self.Y

    @property
    def x0(self) -> float:
        return math.sqrt(self.r**2 - self.y0**2)

    @property
    def t_climb(self) -> float:
        return self.x0 / self.v

    def x(self, t):
        return self.x0 - self.v * np.asarray(t, dtype=float)

    def y(self, t):
        return np.sqrt(self.r**2 - self.x(t) ** 2)

    def rise(self, t):
        """Hub rise z(t) = y(t) - y0 (0 -> Y)."""
        return self.y(t) - self.y0

    def u(self, t):
        """Vertical hub velocity dy/dt = v x/y (upward positive), m/s."""
        with np.errstate(divide="ignore"):
            return self.v * self.x(t) / self.y(t)

    def du_dt(self, t):
        """Vertical hub acceleration -v^2 r^2 / y^3, m/s^2."""
        return -(self.v**2) * self.r**2 / self.y(t) ** 3

    def u_source_sign(self, t):
        """The source's printed u = (v t - x0) v / sqrt(r^2 - (x0 - v t)^2) (downward positive)."""
        t = np.asarray(t, dtype=float)
        return (self.v * t - self.x0) * self.v / np.sqrt(self.r**2 - (self.x0 - self.v * t) ** 2)

    def time_of_speed(self, u: float) -> float:
        """t at which |u(t)| = u (u between 0 and u(0+)), closed form."""
        # v x / sqrt(r^2 - x^2) = u  ->  x = u r / sqrt(u^2 + v^2)
        x = u * self.r / math.sqrt(u**2 + self.v**2)
        return (self.x0 - x) / self.v


def edge_hub_speed(r: float, Y, v, t_c: float):
    """|u(t_c)| over arrays of Y and v (broadcast); 0 where the climb ended before t_c."""
    Y, v = np.broadcast_arrays(np.asarray(Y, float), np.asarray(v, float))
    y0 = r - Y
    x0 = np.sqrt(r**2 - y0**2)
    x = x0 - v * t_c
    with np.errstate(invalid="ignore"):
        return np.where(x > 0, v * x / np.sqrt(np.maximum(r**2 - x**2, 1e-300)), 0.0)


def sudden_accel_textbook(u_c, t_c: float):
    """The hub gains u_c from rest within t_c: a = u_c / t_c."""
    return np.asarray(u_c) / t_c


def sudden_accel_source(v, u_c, t_c: float):
    """The source's "v = u + a t": a = (v - u_c)/t_c, horizontal speed minus vertical speed."""
    return (np.asarray(v) - np.asarray(u_c)) / t_c


# ----------------------------------------------------------------------------- 2.3 gradual


def shm_accel_textbook(h, L: float, v):
    """Raised-cosine bump z = h/2 (1 - cos(2 pi x/L)) at speed v: max z'' = (h/2)(2 pi v/L)^2."""
    return 0.5 * np.asarray(h) * (2 * math.pi * np.asarray(v) / L) ** 2


def cam_accel(h, omega, theta):
    """The printed cam formula a_max = (h/2)(pi omega/theta)^2, m/s^2."""
    return 0.5 * np.asarray(h) * (math.pi * np.asarray(omega) / theta) ** 2


def shm_alpha_source(h, omega, theta, height_factor: float):
    """The source's alpha = (factor h)(pi omega/theta)^2 (h for the printed h/2), "rad/s^2"."""
    return height_factor * np.asarray(h) * (math.pi * np.asarray(omega) / theta) ** 2


def shm_accel_source(h, v, r_src: float, theta, height_factor: float):
    """The source's a = r alpha (a linear acceleration multiplied by r: unit m^2/s^2)."""
    omega = np.asarray(v) / r_src
    return r_src * shm_alpha_source(h, omega, theta, height_factor)


def circular_hump_accel(v, R: float, r_wheel: float):
    """Vertical acceleration of the hub over a circular hump: v^2/(R + r)."""
    return np.asarray(v) ** 2 / (R + r_wheel)


def circular_hump_entry_slope(L: float, R: float) -> float:
    """Slope of a circular hump of chord L and radius R at its entry: tan of the half angle."""
    half = L / 2
    return half / math.sqrt(R**2 - half**2)


# ----------------------------------------------------------------------------- 2.4 strut


def strut_angles(A: float, B: float) -> tuple[float, float]:
    """(phi from horizontal, beta from vertical) of a strut of length B and projection A, rad."""
    return math.acos(A / B), math.asin(A / B)


def strut_force(F_v, beta: float):
    """Textbook: the force along a strut inclined by beta from the vertical, F_v/cos(beta)."""
    return np.asarray(F_v) / math.cos(beta)


def strut_force_source(F_v, beta: float):
    """The source: F_v / sin(beta) (sin for cos; diverges for a vertical strut)."""
    return np.asarray(F_v) / math.sin(beta)


# ----------------------------------------------------------------------------- 2.6 rod


def euler_load(d, C: float, E: float, l_e: float):
    """Critical load P_c = C pi^2 E I / l_e^2, I = pi d^4/64, N."""
    I = math.pi * np.asarray(d) ** 4 / 64
    return C * math.pi**2 * E * I / l_e**2


def euler_diameter(P_c, C: float, E: float, l_e: float):
    """Inverse of :func:`euler_load`: d_min = (64 P_c l_e^2 / (C pi^3 E))^(1/4), m."""
    return (64 * np.asarray(P_c) * l_e**2 / (C * math.pi**3 * E)) ** 0.25


def slenderness(l_e: float, d: float) -> float:
    """l_e / k with the radius of gyration k = d/4 of a solid round rod."""
    return l_e / (d / 4)


def transition_slenderness(E: float, sigma_y: float) -> float:
    """Euler-Johnson transition lambda_c = sqrt(2 pi^2 E / sigma_y)."""
    return math.sqrt(2 * math.pi**2 * E / sigma_y)


def yield_diameter(P: float, allowable: float) -> float:
    """Smallest solid rod carrying P at a direct stress <= allowable, m."""
    return math.sqrt(4 * P / (math.pi * allowable))


def hub_path_table(r: float, Y: float, v: float, n: int = 601) -> pd.DataFrame:
    """The rigid-wheel hub path over the edge (Fig. 3.4/3.5 data): origin at the edge foot."""
    e = EdgeGeometry(r, Y, v)
    t = np.linspace(0.0, e.t_climb, n)
    x = e.x(t)
    return pd.DataFrame({"t_s": t, "x_hub_m": -x, "z_hub_m": Y + np.sqrt(
        e.r**2 - x**2), "hub_rise_m": e.rise(t), "u_m_s": e.u(t), "du_dt_m_s2": e.du_dt(t)})
