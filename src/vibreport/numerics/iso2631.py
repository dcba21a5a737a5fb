"""Frequency weightings of ISO 2631-1:1997 (whole-body vibration) and the comfort scale.

A weighting is the product of four analogue filters in ``s = j 2 pi f``:

* band limiting: a 2nd-order Butterworth high-pass at ``f1`` and low-pass at ``f2``
  (quality factor ``Q1 = 1/sqrt(2)``);
* acceleration-velocity transition ``(1 + s/w3) / (1 + s/(Q4 w4) + s^2/w4^2)``;
* upward step ``(w5/w6)^2 (1 + s/(Q5 w5) + s^2/w5^2) / (1 + s/(Q6 w6) + s^2/w6^2)``.

:data:`W_K` holds the parameters of ``W_k`` (vertical, seated / standing). The
filter is generic: other weightings are other :class:`Weighting` parameter sets.
Frequencies in Hz, accelerations in m/s^2. No source inputs.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

__all__ = ["COMFORT_BANDS", "W_D", "W_K", "Weighting", "comfort_band", "crest_factor",
           "vibration_dose_value", "weighted_rms"]


@dataclass(frozen=True)
class Weighting:
    """Parameters of an ISO 2631-1 weighting filter (frequencies in Hz)."""

    f1: float
    f2: float
    f3: float
    f4: float
    Q4: float
    f5: float
    Q5: float
    f6: float
    Q6: float
    K: float = 1.0
    Q1: float = 1.0 / np.sqrt(2.0)

    def response(self, f) -> np.ndarray:
        """Complex weighting ``W(j 2 pi f)`` at frequencies ``f`` (Hz)."""
        s = 2j * np.pi * np.asarray(f, dtype=float)
        num, den = self._polynomials
        return np.polyval(num, s) / np.polyval(den, s)

    @cached_property
    def _polynomials(self) -> tuple[np.ndarray, np.ndarray]:
        # computed once per weighting: building them (eight polymul) cost 60 times the
        # evaluation, and the adaptive quadrature of the checks evaluates one f at a time
        return self.numerator(), self.denominator()

    def factors(self) -> list[tuple[np.ndarray, np.ndarray]]:
        """(numerator, denominator) in ``s`` of the four factors, gain ``K`` not included."""
        w1, w2, w3, w4, w5, w6 = (2 * np.pi * x for x in (self.f1, self.f2, self.f3, self.f4,
                                                          self.f5, self.f6))
        q1 = self.Q1
        return [
            (np.array([1.0, 0.0, 0.0]), np.array([1.0, w1 / q1, w1**2])),  # high-pass
            (np.array([w2**2]), np.array([1.0, w2 / q1, w2**2])),  # low-pass
            (np.array([1.0 / w3, 1.0]), np.array([1.0 / w4**2, 1.0 / (self.Q4 * w4), 1.0])),
            ((w5 / w6) ** 2 * np.array([1.0 / w5**2, 1.0 / (self.Q5 * w5), 1.0]),
             np.array([1.0 / w6**2, 1.0 / (self.Q6 * w6), 1.0])),
        ]

    def numerator(self) -> np.ndarray:
        """Numerator polynomial in ``s`` (highest power first)."""
        num = np.array([self.K])
        for n, _ in self.factors():
            num = np.polymul(num, n)
        return num

    def denominator(self) -> np.ndarray:
        """Denominator polynomial in ``s`` (highest power first)."""
        den = np.array([1.0])
        for _, d in self.factors():
            den = np.polymul(den, d)
        return den


#: ISO 2631-1 Table 3: W_k (vertical acceleration, z axis, seated/standing/recumbent).
W_K = Weighting(f1=0.4, f2=100.0, f3=12.5, f4=12.5, Q4=0.63, f5=2.37, Q5=0.91, f6=3.35,
                Q6=0.91)

#: ISO 2631-1 Table 3: W_d (horizontal acceleration, x and y axes, seated). It has no upward
#: step: the fourth factor is 1 (f5 = f6 with Q5 = Q6).
W_D = Weighting(f1=0.4, f2=100.0, f3=2.0, f4=2.0, Q4=0.63, f5=1e6, Q5=1.0, f6=1e6, Q6=1.0)

#: ISO 2631-1 Annex C: likely reactions in public transport (overlapping ranges, m/s^2).
COMFORT_BANDS = (
    ("not uncomfortable", 0.0, 0.315),
    ("a little uncomfortable", 0.315, 0.63),
    ("fairly uncomfortable", 0.5, 1.0),
    ("uncomfortable", 0.8, 1.6),
    ("very uncomfortable", 1.25, 2.5),
    ("extremely uncomfortable", 2.0, np.inf),
)


def comfort_band(a_w: float) -> str:
    """ISO 2631-1 Annex C reaction for a weighted r.m.s. ``a_w`` (m/s^2).

    The standard's ranges overlap; a value inside two ranges gets both names
    joined by " to " (e.g. 0.55 -> "a little uncomfortable to fairly uncomfortable").
    """
    if not np.isfinite(a_w) or a_w < 0:
        return "undefined"
    names = [n for n, lo, hi in COMFORT_BANDS if lo <= a_w < hi]
    return " to ".join(names)


def weighted_rms(a_weighted) -> float:
    """r.m.s. of an already weighted acceleration history."""
    a = np.asarray(a_weighted, dtype=float)
    return float(np.sqrt(np.mean(a * a)))


def crest_factor(a_weighted) -> float:
    """Peak over r.m.s. of a weighted acceleration history."""
    a = np.asarray(a_weighted, dtype=float)
    return float(np.max(np.abs(a)) / weighted_rms(a))


def vibration_dose_value(a_weighted, dt: float) -> float:
    """Vibration dose value ``VDV = (integral a_w^4 dt)^(1/4)`` in m/s^1.75."""
    a = np.asarray(a_weighted, dtype=float)
    return float(np.sum(a**4) * dt) ** 0.25
