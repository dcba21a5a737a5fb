"""tuned_mass_dampers paired comparisons: two Monte Carlo means on common random numbers.

Every damper of a case is simulated on the same unit forces (common random
numbers), so the per-sample peaks of two dampers are positively correlated and
the confidence interval of their ratio is much narrower than the one that treats
the two means as independent. :func:`paired_ratio` is the ratio estimator with
its delta-method interval from the paired residuals ``x_i - r y_i``; on the
Gaussian basis the peaks are ``g_p sigma`` (``sigma^2`` the mean of per-sample
variances), so the ratio is the square root of a ratio of means.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd
from scipy import stats

from .simulation import PointResult


@dataclass(frozen=True)
class Ratio:
    """``value`` = mean ratio of two Monte Carlo peaks; 95 % half-widths paired and unpaired."""

    value: float
    ci_paired: float
    ci_independent: float
    n: int

    @property
    def excess(self) -> float:
        return self.value - 1

    def word(self, higher: str = "higher", lower: str = "lower",
             same: str = "not distinguishable") -> str:
        """``higher``/``lower`` if the paired interval excludes 1, else ``same``."""
        if self.value - self.ci_paired > 1:
            return higher
        if self.value + self.ci_paired < 1:
            return lower
        return same


def _ratio_of_means(x: np.ndarray, y: np.ndarray) -> tuple[float, float, float]:
    """``mean(x)/mean(y)``, its paired and its independent 95 % half-widths."""
    n = x.size
    t = float(stats.t.ppf(0.975, n - 1))
    mx, my = float(x.mean()), float(y.mean())
    r = mx / my
    paired = t * float(np.std(x - r * y, ddof=1)) / (np.sqrt(n) * my)
    indep = t * abs(r) * float(np.hypot(np.std(x, ddof=1) / mx if mx else 0.0,
                                        np.std(y, ddof=1) / my)) / np.sqrt(n)
    return r, paired, indep


def paired_ratio(num: PointResult, den: PointResult) -> Ratio:
    """Ratio of the peaks of two points simulated on the same forces (same calibration)."""
    if num.calibration != den.calibration or num.n_samples != den.n_samples:
        raise ValueError("a paired ratio needs two points of one calibration and sample set")
    if num.calibration == "sample_max":
        r, hp, hi = _ratio_of_means(num.a_samples_mg, den.a_samples_mg)
        return Ratio(r, hp, hi, num.n_samples)
    q, hp, hi = _ratio_of_means(num.s1_samples_m**2, den.s1_samples_m**2)
    r = float(np.sqrt(q))
    return Ratio(r, 0.5 * hp / r, 0.5 * hi / r, num.n_samples)


def penalty_table(points: list[PointResult], num: str = "v2", den: str = "linear") -> pd.DataFrame:
    """``num`` against ``den`` at every level, case and calibration where both are simulated."""
    by = {(p.case, p.damper, p.aref_mg, p.calibration): p for p in points}
    rows = []
    for (case, damper, aref, cal), p in sorted(by.items()):
        q = by.get((case, den, aref, cal))
        if damper != num or q is None:
            continue
        r = paired_ratio(p, q)
        rows.append({"case": case, "aref_mg": aref, "method": cal,
                     f"a_{num}_mg": p.a_peak_mg, f"a_{den}_mg": q.a_peak_mg,
                     "excess": r.excess, "ci_paired": r.ci_paired,
                     "ci_independent": r.ci_independent, "n_samples": r.n,
                     "verdict": r.word()})
    return pd.DataFrame(rows)
