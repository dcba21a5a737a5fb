"""Exact step response of a stable rational transfer function, for checking sampled metrics.

``Y(s) = N(s)/(D(s) s)`` expanded in partial fractions (``scipy.signal.residue``,
simple poles) gives ``y(t) = sum r_i exp(p_i t)`` and ``y'(t)``. Crossing times are
found by ``scipy.optimize.brentq`` between grid samples. This is a second method
for the metrics that python-control's ``step_info`` reads off a sampled record;
it is not used to produce results.
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import brentq
from scipy.signal import residue

__all__ = ["ExactStep"]


class ExactStep:
    """``y(t)`` of the unit step through ``num/den`` (coefficients, highest power first)."""

    def __init__(self, num, den):
        r, p, k = residue(np.asarray(num, float), np.polymul(np.asarray(den, float), [1.0, 0.0]))
        if np.size(k):
            raise ValueError("improper transfer function")
        self.r, self.p = r, p

    def y(self, t):
        t = np.asarray(t, dtype=float)
        return np.real(np.exp(np.multiply.outer(t, self.p)) @ self.r)

    def dy(self, t):
        t = np.asarray(t, dtype=float)
        return np.real(np.exp(np.multiply.outer(t, self.p)) @ (self.r * self.p))

    def crossing(self, level: float, t_grid: np.ndarray, *, last: bool = False,
                 of_band: float | None = None, final: float = 1.0) -> float:
        """First (or last) time ``y`` crosses ``level`` (or leaves ``final +- of_band``)."""
        if of_band is not None:
            g = np.abs(self.y(t_grid) - final) - of_band * abs(final)

            def f(t):
                return abs(float(self.y(t)) - final) - of_band * abs(final)
        else:
            g = self.y(t_grid) - level

            def f(t):
                return float(self.y(t)) - level
        idx = np.flatnonzero(np.sign(g[:-1]) != np.sign(g[1:]))
        if idx.size == 0:
            return float("nan")
        i = idx[-1] if last else idx[0]
        return float(brentq(f, t_grid[i], t_grid[i + 1], xtol=1e-14))

    def first_peak(self, t_grid: np.ndarray) -> tuple[float, float]:
        """(time, value) of the first local maximum (y' changes sign from + to -)."""
        d = self.dy(t_grid)
        idx = np.flatnonzero((d[:-1] > 0) & (d[1:] <= 0))
        if idx.size == 0:
            return float("nan"), float("nan")
        i = idx[0]
        tp = brentq(lambda t: float(self.dy(t)), t_grid[i], t_grid[i + 1], xtol=1e-14)
        return float(tp), float(self.y(tp))
