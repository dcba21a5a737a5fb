"""Stable CSV writing: the same data always gives the same bytes."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

__all__ = ["FLOAT_FORMAT", "write_csv"]

#: Ten significant digits: above any tolerance a study asserts, and stable
#: across reruns on the same platform (no shortest-repr noise in the last digit).
FLOAT_FORMAT = "%.10g"


def write_csv(df: pd.DataFrame, path: str | Path) -> Path:
    """Write ``df`` without index, with ``\\n`` line ends and :data:`FLOAT_FORMAT`."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    _preformatted(df).to_csv(path, index=False, float_format=FLOAT_FORMAT, lineterminator="\n")
    return path


def _preformatted(df: pd.DataFrame) -> pd.DataFrame:
    """``df`` with its float64 columns already formatted as pandas would write them.

    The same bytes as ``to_csv(float_format=FLOAT_FORMAT)`` (``%.10g``, NaN as the empty
    string), but formatted by one list comprehension per column instead of pandas'
    per-value formatter and NA test, about three times faster for long tables.
    """
    cols = [c for c, t in df.dtypes.items() if t == np.float64]
    if not cols or not df.columns.is_unique:
        return df
    out = df.copy(deep=False)
    for c in cols:
        x = df[c].to_numpy()
        txt = [FLOAT_FORMAT % v for v in x.tolist()]
        for i in np.flatnonzero(np.isnan(x)):
            txt[i] = ""
        out[c] = txt
    return out
