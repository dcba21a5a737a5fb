"""vibreport.shards: the split of a study's items into contiguous shard batches."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from vibreport.shards import save_npz, shard_file, shard_files, shard_rows, weighted_rows


def _covers(rows, n):
    assert rows[0][0] == 0 and rows[-1][1] == n
    assert all(a[1] == b[0] for a, b in itertools.pairwise(rows))
    assert all(a <= b for a, b in rows)


def test_shard_rows_cover_every_sample_once():
    for n, k in ((7, 1), (7, 3), (7, 7), (100, 6), (10000, 50)):
        rows = [shard_rows(n, k, i) for i in range(k)]
        _covers(rows, n)
        assert max(b - a for a, b in rows) - min(b - a for a, b in rows) <= 1


@pytest.mark.parametrize("n_shards", [1, 2, 3, 7, 60])
def test_weighted_rows_cover_every_item_once_and_balance(n_shards):
    # the nonlinear_transmissibility lanes: single runs and two sweeps of 106 runs
    weights = [1] * 29 + [106, 106] + [1] * 18
    rows = [weighted_rows(weights, n_shards, k) for k in range(n_shards)]
    _covers(rows, len(weights))
    total = sum(weights)
    for a, b in rows:
        assert sum(weights[a:b]) <= total / n_shards + max(weights)
    if n_shards > 1:  # the two sweeps in different shards
        assert [k for k, (a, b) in enumerate(rows) if a <= 29 < b] != [
            k for k, (a, b) in enumerate(rows) if a <= 30 < b]
    if n_shards == 1:
        assert rows == [(0, len(weights))]


def test_weighted_rows_equal_weights_and_empty():
    for n, k in ((7, 3), (100, 6), (5, 7)):
        rows = [weighted_rows([1] * n, k, i) for i in range(k)]
        _covers(rows, n)
        assert max(b - a for a, b in rows) - min(b - a for a, b in rows) <= 1
    assert weighted_rows([], 3, 1) == (0, 0)
    with pytest.raises(ValueError, match="weights"):
        weighted_rows([1, 0], 2, 0)


def test_shard_files_and_atomic_save(tmp_path):
    assert shard_files("f", ["a", "b"], 2) == ["f/a/0.npz", "f/a/1.npz", "f/b/0.npz", "f/b/1.npz"]
    path = save_npz(shard_file(tmp_path, "t", 3), x=np.arange(3.0))
    assert path == tmp_path / "t" / "3.npz" and not list(tmp_path.rglob("*.partial.npz"))
    with np.load(path) as z:
        assert z["x"].tolist() == [0.0, 1.0, 2.0]
