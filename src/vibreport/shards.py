"""Shard jobs: the frame's part of a study's work split into Snakemake jobs.

A study whose work separates (independent Monte Carlo samples, independent
time-domain lanes) has a light ``shards.py`` of its own (see
docs/adding-a-study.md, "Work that splits"): ``plan(inp)`` (task -> the tasks
its shards need), ``run_shard(inp, task, k, folder)``, the workflow's
``FOLDER``, ``workflow_plan(cfg)`` and ``workflow_files(cfg, tasks)``. The
pieces every such study needs are here: the split of ``n`` items into
contiguous batches (:func:`shard_rows`, :func:`weighted_rows`), the file of a
shard (:func:`shard_file`, :func:`shard_files`) and its atomic write
(:func:`save_npz`). Light: numpy is imported inside the functions, so the rule
files can read a plan when the workflow is parsed.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from pathlib import Path


def shard_rows(n: int, n_shards: int, k: int) -> tuple[int, int]:
    """Items ``a..b-1`` of shard ``k`` of ``n_shards`` (contiguous, sizes differ by <= 1)."""
    return k * n // n_shards, (k + 1) * n // n_shards


def weighted_rows(weights: Sequence[int], n_shards: int, k: int) -> tuple[int, int]:
    """Items ``a..b-1`` of shard ``k``: contiguous batches of about equal total weight.

    Item ``i`` (integer weight ``w_i >= 1``, e.g. the runs of a time-domain lane)
    goes to the shard that holds the middle of its stretch ``[W_i, W_i + w_i)`` of
    the cumulative weight, so a shard's weight exceeds ``sum(w) / n_shards`` by at
    most one item's weight; a shard may be empty when one item outweighs a shard.
    """
    import numpy as np

    w = np.asarray(weights, dtype=np.int64)
    if w.size and w.min() < 1:
        raise ValueError("weights must be integers >= 1")
    total = int(w.sum())
    if total == 0:
        return 0, 0
    mid2 = 2 * (np.cumsum(w) - w) + w  # twice the middle of each item's stretch
    shard = np.minimum(n_shards - 1, n_shards * mid2 // (2 * total))
    return (int(np.searchsorted(shard, k, side="left")),
            int(np.searchsorted(shard, k + 1, side="left")))


def shard_file(folder: Path | str, task: str, k: int) -> Path:
    """``<folder>/<task>/<k>.npz``: shard ``k`` of a task."""
    return Path(folder) / task / f"{k}.npz"


def shard_files(folder: Path | str, tasks: Iterable[str], n_shards: int) -> list[str]:
    """Every shard file of ``tasks`` (the inputs of a study's rule, or of a shard's)."""
    return [str(shard_file(folder, t, k)) for t in tasks for k in range(n_shards)]


def save_npz(path: Path, **arrays) -> Path:
    """Write ``arrays`` to ``path`` (``.npz``) atomically: a job killed mid-write leaves none."""
    import numpy as np

    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".partial.npz")
    np.savez(tmp, **arrays)
    tmp.replace(path)
    return path


__all__ = ["save_npz", "shard_file", "shard_files", "shard_rows", "weighted_rows"]
