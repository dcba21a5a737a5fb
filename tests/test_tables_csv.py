"""vibreport.tables.write_csv: the fast float formatting writes pandas' bytes."""

from __future__ import annotations

import numpy as np
import pandas as pd

from vibreport.tables import FLOAT_FORMAT, write_csv


def test_same_bytes_as_pandas_float_format(tmp_path):
    rng = np.random.default_rng(1)
    df = pd.DataFrame({
        "a": [np.nan, np.inf, -np.inf, -0.0, 1e-300, 1.2345678901234e20, 5e-324, 3.0],
        "b": ["x,y", 'q"', None, "", "1", "nan", "a b", "z"],
        "c": np.arange(8),
        "d": [True, False] * 4,
        "e": pd.array([1.5, None, 2, 3, 4, 5, 6, 7], dtype="Float64"),
        "f": np.float32([1.1] * 8),
        "g": [1.0, "s", None, 2.5, np.nan, 3, 4, 5],
        "h": rng.standard_normal(8) * 10.0 ** rng.integers(-12, 12, 8),
    })
    write_csv(df, tmp_path / "fast.csv")
    df.to_csv(tmp_path / "ref.csv", index=False, float_format=FLOAT_FORMAT, lineterminator="\n")
    assert (tmp_path / "fast.csv").read_bytes() == (tmp_path / "ref.csv").read_bytes()
    assert df["a"].dtype == np.float64  # the caller's frame is not changed
