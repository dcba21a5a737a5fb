"""Viscous (air) damping of a body rotating about its axis, torsional coefficients.

Each function returns a torsional viscous coefficient ``c_t`` in N m s/rad: the
in-phase damping moment is ``c_t theta'`` for a rotation rate ``theta'``. The
body is a cylinder of diameter ``D`` (m): a flat bottom and a side wall.

:func:`couette_cylinder`
    the side wall of wetted height ``L`` shears a still-air gap of width ``gap``
    (linear velocity profile): ``c_t = pi mu D^3 L / (4 gap)``;
:func:`couette_disc`
    the bottom face shears a gap of height ``gap``: ``c_t = pi mu D^4 / (32 gap)``;
:func:`stokes_layer`
    oscillation at ``omega`` in otherwise still air: the wall shear is carried
    by a Stokes layer of thickness ``delta_v = sqrt(2 nu / omega)``; its
    in-phase part gives ``c_t = (mu / delta_v) * sum integral r^2 dA`` over the
    wetted bottom disc and side wall.
"""

from __future__ import annotations

import math

__all__ = ["couette_cylinder", "couette_disc", "stokes_layer", "stokes_layer_thickness"]


def couette_cylinder(mu: float, D: float, L: float, gap: float) -> float:
    """Torsional coefficient of a cylinder side wall over a Couette gap, N m s/rad.

    Parameters
    ----------
    mu : float
        Dynamic viscosity, Pa s.
    D : float
        Cylinder diameter, m.
    L : float
        Wetted height of the wall, m.
    gap : float
        Radial width of the sheared air gap, m.
    """
    # shear stress mu*(omega D/2)/gap on the area pi D L, lever arm D/2
    return math.pi * mu * D**3 * L / (4.0 * gap)


def couette_disc(mu: float, D: float, gap: float) -> float:
    """Torsional coefficient of a disc face over a Couette gap, N m s/rad.

    Parameters
    ----------
    mu : float
        Dynamic viscosity, Pa s.
    D : float
        Disc diameter, m.
    gap : float
        Height of the sheared air gap, m.
    """
    # integral of mu*(omega r/gap) * r * 2 pi r dr from 0 to D/2
    return math.pi * mu * D**4 / (32.0 * gap)


def stokes_layer_thickness(mu: float, rho: float, omega: float) -> float:
    """Oscillating boundary-layer thickness ``delta_v = sqrt(2 mu / (rho omega))``, m.

    Parameters
    ----------
    mu : float
        Dynamic viscosity, Pa s.
    rho : float
        Density, kg/m^3.
    omega : float
        Oscillation circular frequency, rad/s (> 0).
    """
    return math.sqrt(2.0 * mu / (rho * omega))


def stokes_layer(mu: float, rho: float, omega: float, D: float, L: float) -> float:
    """Torsional coefficient of an oscillating cylinder in still air (Stokes layer), N m s/rad.

    Parameters
    ----------
    mu : float
        Dynamic viscosity, Pa s.
    rho : float
        Density, kg/m^3.
    omega : float
        Oscillation circular frequency, rad/s.
    D : float
        Diameter of the bottom disc and the side wall, m.
    L : float
        Wetted height of the side wall, m.

    Notes
    -----
    The wall shear of a plate oscillating at velocity amplitude ``U`` in still
    fluid is ``mu U sqrt(2) / delta_v`` at 45 degrees ahead of the velocity; its
    in-phase (dissipative) part is ``mu U / delta_v``. With ``U = r theta'``:
    ``c_t = (mu / delta_v) (pi R^4 / 2 + 2 pi R^3 L)``, ``R = D/2``.
    """
    R = D / 2.0
    r2_area = math.pi * R**4 / 2.0 + 2.0 * math.pi * R**3 * L
    return mu / stokes_layer_thickness(mu, rho, omega) * r2_area
