"""Stable CSV writing: the same data always gives the same bytes."""

from __future__ import annotations

from pathlib import Path

import pandas as pd

__all__ = ["FLOAT_FORMAT", "write_csv"]

#: Ten significant digits: above any tolerance a study asserts, and stable
#: across reruns on the same platform (no shortest-repr noise in the last digit).
FLOAT_FORMAT = "%.10g"


def write_csv(df: pd.DataFrame, path: str | Path) -> Path:
    """Write ``df`` without index, with ``\\n`` line ends and :data:`FLOAT_FORMAT`."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    df.to_csv(path, index=False, float_format=FLOAT_FORMAT, lineterminator="\n")
    return path
