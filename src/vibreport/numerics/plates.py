"""Leaf-spring plates: tip stiffness and bending stress of a rectangular plate.

A plate of free length ``l`` (m), width ``b`` (m) and thickness ``t`` (m), of a
material with Young's modulus ``E`` (Pa), is loaded by a transverse force at
its free end and deflects by ``delta`` (m) there. Two boundary conditions:

``cantilever``
    clamped at the root, free at the tip: ``k = 3 E I / l^3``, root moment
    ``M = F l``;
``fixed_guided``
    clamped at both ends, one end sliding without rotation: ``k = 12 E I / l^3``,
    end moments ``M = F l / 2``.

With ``I = b t^3 / 12`` the largest bending stress ``sigma = M (t/2) / I`` is
``3 E t delta / (2 l^2)`` (cantilever) or ``3 E t delta / l^2`` (fixed-guided).
Linear Euler-Bernoulli theory throughout (small ``delta / l``).

:func:`fe_tip_stiffness` is an independent check of the closed forms: a beam
finite-element model with Hermite-cubic elements, which is exact for a beam
loaded only at its nodes.
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "BOUNDARY_CONDITIONS",
    "deflection_at_stress",
    "fe_tip_stiffness",
    "plate_stiffness",
    "root_stress_from_force",
    "second_moment_rect",
    "tip_stress",
]

#: Stiffness factor ``k l^3 / (E I)`` and moment factor ``M / (F l)`` per boundary condition.
BOUNDARY_CONDITIONS: dict[str, tuple[float, float]] = {
    "cantilever": (3.0, 1.0),
    "fixed_guided": (12.0, 0.5),
}


def _factors(boundary: str) -> tuple[float, float]:
    try:
        return BOUNDARY_CONDITIONS[boundary]
    except KeyError:
        raise ValueError(f"unknown boundary condition {boundary!r}; "
                         f"known: {', '.join(BOUNDARY_CONDITIONS)}") from None


def second_moment_rect(b: float, t: float) -> float:
    """Second moment of area ``I = b t^3 / 12`` of a rectangle, m^4.

    Parameters
    ----------
    b : float
        Width, m (parallel to the bending axis).
    t : float
        Thickness, m (in the bending direction).
    """
    return b * t**3 / 12.0


def plate_stiffness(E: float, b: float, t: float, l: float,
                    boundary: str = "cantilever") -> float:
    """Transverse tip stiffness of one plate, N/m.

    Parameters
    ----------
    E : float
        Young's modulus, Pa.
    b, t, l : float
        Width, thickness and free length, m.
    boundary : {"cantilever", "fixed_guided"}
        Boundary condition (see the module docstring).

    Returns
    -------
    float
        ``k = c E I / l^3`` with ``c = 3`` (cantilever) or ``12`` (fixed-guided).
    """
    c, _ = _factors(boundary)
    return c * E * second_moment_rect(b, t) / l**3


def tip_stress(E: float, t: float, l: float, delta, boundary: str = "cantilever"):
    """Largest bending stress of a plate whose tip deflects by ``delta``, Pa.

    Parameters
    ----------
    E : float
        Young's modulus, Pa.
    t, l : float
        Thickness and free length, m.
    delta : float or array_like
        Tip deflection, m.
    boundary : {"cantilever", "fixed_guided"}

    Returns
    -------
    float or numpy.ndarray
        ``3 E t delta / (2 l^2)`` (cantilever) or ``3 E t delta / l^2``
        (fixed-guided). The stress does not depend on the width.
    """
    c, mf = _factors(boundary)
    # sigma = (mf F l)(t/2)/I with F = c E I delta / l^3
    return c * mf * E * t * np.asarray(delta) / (2.0 * l**2)


def root_stress_from_force(F, l: float, b: float, t: float, boundary: str = "cantilever"):
    """Largest bending stress from the tip force, ``sigma = M (t/2) / I``, Pa.

    Parameters
    ----------
    F : float or array_like
        Transverse tip force, N.
    l, b, t : float
        Free length, width and thickness, m.
    boundary : {"cantilever", "fixed_guided"}
        Sets the largest moment ``M = F l`` or ``F l / 2``.
    """
    _, mf = _factors(boundary)
    return mf * np.asarray(F) * l * (t / 2.0) / second_moment_rect(b, t)


def deflection_at_stress(sigma: float, E: float, t: float, l: float,
                         boundary: str = "cantilever") -> float:
    """Tip deflection at which the bending stress reaches ``sigma``, m.

    The inverse of :func:`tip_stress`, e.g. ``2 sigma_y l^2 / (3 E t)`` for the
    first yield of a cantilever.
    """
    return float(sigma / tip_stress(E, t, l, 1.0, boundary))


def fe_tip_stiffness(E: float, I: float, l: float, n_elements: int = 10,
                     boundary: str = "cantilever") -> float:
    """Tip stiffness from an Euler-Bernoulli beam finite-element model, N/m.

    Parameters
    ----------
    E : float
        Young's modulus, Pa.
    I : float
        Second moment of area, m^4.
    l : float
        Beam length, m.
    n_elements : int
        Number of equal Hermite-cubic elements (>= 1).
    boundary : {"cantilever", "fixed_guided"}
        Root clamped; the tip free, or free to slide but not to rotate.

    Returns
    -------
    float
        Unit tip force divided by the computed tip deflection.
    """
    if n_elements < 1:
        raise ValueError(f"n_elements must be >= 1, got {n_elements}")
    _factors(boundary)
    h = l / n_elements
    ke = E * I / h**3 * np.array([
        [12.0, 6 * h, -12.0, 6 * h],
        [6 * h, 4 * h * h, -6 * h, 2 * h * h],
        [-12.0, -6 * h, 12.0, -6 * h],
        [6 * h, 2 * h * h, -6 * h, 4 * h * h],
    ])
    ndof = 2 * (n_elements + 1)  # (deflection, rotation) per node
    K = np.zeros((ndof, ndof))
    for e in range(n_elements):
        K[2 * e:2 * e + 4, 2 * e:2 * e + 4] += ke
    fixed = [0, 1] + ([ndof - 1] if boundary == "fixed_guided" else [])
    free = [i for i in range(ndof) if i not in fixed]
    f = np.zeros(ndof)
    f[ndof - 2] = 1.0
    u = np.linalg.solve(K[np.ix_(free, free)], f[free])
    tip = u[free.index(ndof - 2)]
    return float(1.0 / tip)
