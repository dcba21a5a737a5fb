"""nonlinear_transmissibility shards: the time-domain lanes split into jobs.

The time domain (:mod:`.time_domain`) integrates independent lanes: each case,
regularization check, start on the middle root, multi-harmonic check and
overlay run is a lane of one run; each sweep direction is one lane of its
points in turn (a point starts from the previous one's end state). With
``time_domain.n_shards = K > 1`` the workflow runs the one task ``time_domain``
as ``K`` shard jobs, each a contiguous batch of lanes of about equal run count
(:func:`.time_domain.lane_rows`); the study's job merges them
(:func:`from_files`) and does the rest as before. Every lane is integrated on
its own (no random numbers), so every table and figure is bit-identical for
any ``K`` (1 included: no shard jobs, all in the study's job).

A shard job rebuilds the lane plan from the config: it computes the sweep
case's folds (where the sweep refines) alone, not the whole root table.

Files: ``<folder>/time_domain/<k>.npz`` (``folder`` =
``results/.shards/nonlinear_transmissibility`` in the workflow). Light (no
numba, scipy): the rule file reads the plan from it when the workflow is parsed.
"""

from __future__ import annotations

import itertools
from pathlib import Path
from typing import TYPE_CHECKING

from vibreport.shards import save_npz, shard_file, shard_files

from .inputs import Inputs

if TYPE_CHECKING:
    from vibreport.numerics.periodic_response import Runs

    from .time_domain import Plan

#: the one task: every time-domain lane
TASK = "time_domain"


def plan(inp: Inputs) -> dict[str, list[str]]:
    """Task name -> names of the tasks its shards need (none)."""
    return {TASK: []}


def _fields() -> list[str]:
    import dataclasses

    from vibreport.numerics.periodic_response import Runs

    return [f.name for f in dataclasses.fields(Runs)]


def _lane_ids(p: Plan, rows: tuple[int, int]):
    """Runs per lane and every run's ``w`` of lanes ``rows``: what a shard must match."""
    import numpy as np

    a, b = rows
    lanes = p.lanes[a:b]
    return ([len(lane) for lane in lanes],
            np.array([r["w"] for lane in lanes for r in lane], dtype=float))


def run_shard(inp: Inputs, task_name: str, k: int, folder: Path,
              n_shards: int | None = None) -> Path:
    """Integrate shard ``k``'s lanes into ``<folder>/time_domain/<k>.npz``; return the path."""
    import numpy as np

    from . import time_domain as tdm

    if task_name != TASK:
        raise ValueError(f"unknown time-domain task {task_name!r}; known: {TASK}")
    n_shards = inp.time_domain.n_shards if n_shards is None else n_shards
    p = tdm.plan(inp, tdm.sweep_hb_folds(inp))
    rows = tdm.lane_rows(p, n_shards, k)
    res = tdm.simulate(inp, p, rows)
    lengths, w = _lane_ids(p, rows)
    arrays = {f: np.concatenate([getattr(r, f) for r in res]) for f in _fields()} if res else {}
    return save_npz(shard_file(folder, TASK, k), first_lane=rows[0],
                    lengths=np.array(lengths, dtype=np.int64), w=w, **arrays)


def from_files(inp: Inputs, p: Plan, folder: Path, n_shards: int | None = None) -> list[Runs]:
    """Every lane's :class:`Runs`, merged from the ``n_shards`` shard files in lane order.

    A file written for another plan (other lanes, other frequencies) is refused.
    """
    import numpy as np

    from vibreport.numerics.periodic_response import Runs

    from .time_domain import lane_rows

    k_all = inp.time_domain.n_shards if n_shards is None else n_shards
    fields, out = _fields(), []
    for k in range(k_all):
        path = shard_file(folder, TASK, k)
        rows = lane_rows(p, k_all, k)
        lengths, w = _lane_ids(p, rows)
        with np.load(path) as z:
            if (int(z["first_lane"]) != rows[0] or z["lengths"].tolist() != lengths
                    or not np.array_equal(z["w"], w)):
                raise ValueError(f"{path}: a shard of other time-domain lanes than this "
                                 "config's (written for another config?)")
            if lengths:
                cols = {f: z[f] for f in fields}
                for a, b in itertools.pairwise(np.r_[0, np.cumsum(lengths)]):
                    out.append(Runs(**{f: cols[f][a:b] for f in fields}))
    if len(out) != len(p.lanes):
        raise ValueError(f"{folder}: {len(out)} lanes in the shards, the plan has {len(p.lanes)}")
    return out


# --------------------------------------------------------------------------- the workflow's view

#: where the workflow's shard jobs write (relative to the working directory)
FOLDER = "results/.shards/nonlinear_transmissibility"


def workflow_plan(cfg: dict) -> dict[str, list[str]]:
    """:func:`plan` of a config section; empty unless the study runs with n_shards > 1."""
    if not cfg["enabled"] or cfg["time_domain"]["n_shards"] <= 1:
        return {}
    from .inputs import parse

    return plan(parse(cfg))


def workflow_files(cfg: dict, task_names) -> list[str]:
    """The shard files of ``task_names`` (every shard of each) under :data:`FOLDER`."""
    return shard_files(FOLDER, task_names, cfg["time_domain"]["n_shards"])
