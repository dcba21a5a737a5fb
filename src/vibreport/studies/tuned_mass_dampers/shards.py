"""tuned_mass_dampers shards: the Monte Carlo split into jobs by case, damper and sample batch.

With ``simulation.n_shards = K > 1`` the workflow runs every :class:`Task` (a
case's no-TMD run, each of its dampers, each optimisation scan) as ``K`` shard
jobs, each over a contiguous batch of samples (:func:`vibreport.shards.shard_rows`); the study's
own job then merges them (:func:`from_files`) and does the rest as before. A
sample's forces come from its own block of the one random stream
(:func:`vibreport.numerics.monte_carlo.synthesize_unit_forces` with ``rows``)
and every lane is integrated independently, so the merged lane statistics, and
every table and figure, are bit-identical for any ``K`` (1 included: no shard
jobs, all in the study's job).

Phase 1 tasks (no TMD, linear dampers) need nothing; phase 2 tasks (nonlinear
dampers and scans run at scaled forces) need the case's whole no-TMD run for the
sample-max calibration, so their shards read the phase-1 no-TMD shards of their
case. The time-step halving check (a few samples) runs in the study's job.

Files: ``<folder>/<task>/<k>.npz`` (``folder`` = ``results/.shards/tuned_mass_dampers``
in the workflow). This module is light (no numba, scipy): the rule file reads
the plan from it when the workflow is parsed.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from vibreport.shards import save_npz, shard_file, shard_files, shard_rows

from .inputs import CASES, SCANS, Inputs, calibrations, case_levels

if TYPE_CHECKING:
    from .simulation import StatsProvider


@dataclass(frozen=True)
class Task:
    """One simulated set of lanes: a case's no-TMD run, one of its dampers, or a scan.

    ``phase`` 1 (no TMD, linear dampers: unit force) needs nothing; phase 2
    (nonlinear dampers and scans: scaled forces) needs the case's no-TMD run for
    the sample-max calibration. Lanes are combination-major: combination ``c``
    (calibration and level, or calibration and scan value) of sample ``i`` is lane
    ``c n + i``. A shard runs the lanes of samples ``a..b-1`` of every combination.
    """

    name: str  #: ``fig4-none``, ``fig6-d2-friction``, ``scan-fig6_Fr``
    case: str
    kind: str  #: none | linear | v2 | friction
    damper: int | None = None  #: index in the case's dampers
    scan: str | None = None

    @property
    def phase(self) -> int:
        return 1 if self.kind in ("none", "linear") else 2


def tasks(inp: Inputs) -> list[Task]:
    """Every task: per case its no-TMD run then its dampers in config order, then the scans."""
    out = []
    for case in CASES:
        out.append(Task(f"{case}-none", case, "none"))
        for i, d in enumerate(inp.simulation.cases[case].dampers):
            kind = {"linear": "linear", "V2": "v2", "friction": "friction"}[d.type]
            out.append(Task(f"{case}-d{i}-{kind}", case, kind, damper=i))
    for name, (case, kind) in SCANS.items():
        out.append(Task(f"scan-{name}", case, kind, scan=name))
    return out


def n_combos(inp: Inputs, task: Task) -> int:
    """Lane combinations of a task (calibration x level, or calibration x scan value)."""
    n_cal = len(calibrations(inp.simulation))
    if task.kind in ("none", "linear"):
        return 1
    if task.scan is not None:
        return n_cal * len(inp.simulation.optimisation_scans[task.scan].values)
    return n_cal * len(case_levels(inp, task.case))


def plan(inp: Inputs) -> dict[str, list[str]]:
    """Task name -> names of the tasks its shards need (phase 2: the case's no-TMD run)."""
    return {t.name: ([] if t.phase == 1 else [f"{t.case}-none"]) for t in tasks(inp)}


def _task(inp: Inputs, name: str) -> Task:
    found = [t for t in tasks(inp) if t.name == name]
    if not found:
        raise ValueError(f"unknown Monte Carlo task {name!r}; known: "
                         + ", ".join(t.name for t in tasks(inp)))
    return found[0]


def from_files(inp: Inputs, folder: Path, n_shards: int | None = None) -> StatsProvider:
    """``stats(task, run)`` merged from the ``n_shards`` shard files of each task."""
    import numpy as np

    from vibreport.numerics.monte_carlo import LaneStats

    from .simulation import merge_stats

    k_all = inp.simulation.n_shards if n_shards is None else n_shards

    def stats(task: Task, run) -> LaneStats:
        parts = []
        for k in range(k_all):
            with np.load(shard_file(folder, task.name, k)) as z:
                parts.append(LaneStats(z["max_x1"], z["max_xr"], z["sigma_1"], z["sigma_r"],
                                       int(z["n_steps"])))
        return merge_stats(parts, n_combos(inp, task))

    return stats


def run_shard(inp: Inputs, task_name: str, k: int, folder: Path,
              n_shards: int | None = None) -> Path:
    """Simulate shard ``k`` of a task into ``<folder>/<task>/<k>.npz`` and return the path.

    A phase-2 shard reads the case's no-TMD shards from ``folder`` first.
    """
    from .simulation import new_case_run, run_task

    n_shards = inp.simulation.n_shards if n_shards is None else n_shards
    task = _task(inp, task_name)
    run = new_case_run(inp, task.case)
    if task.phase == 2:
        run.none_stats = from_files(inp, folder, n_shards)(_task(inp, f"{task.case}-none"), run)
    rows = shard_rows(inp.simulation.n_samples, n_shards, k)
    st = run_task(inp, task, run, rows)
    return save_npz(shard_file(folder, task.name, k), max_x1=st.max_x1, max_xr=st.max_xr,
                    sigma_1=st.sigma_1, sigma_r=st.sigma_r, n_steps=st.n_steps)


# --------------------------------------------------------------------------- the workflow's view

#: where the workflow's shard jobs write (relative to the working directory)
FOLDER = "results/.shards/tuned_mass_dampers"


def workflow_plan(cfg: dict) -> dict[str, list[str]]:
    """:func:`plan` of a config section; empty unless the study runs with n_shards > 1."""
    if not cfg["enabled"] or cfg["simulation"]["n_shards"] <= 1:
        return {}
    from .inputs import parse

    return plan(parse(cfg))


def workflow_files(cfg: dict, task_names) -> list[str]:
    """The shard files of ``task_names`` (every shard of each) under :data:`FOLDER`."""
    return shard_files(FOLDER, task_names, cfg["simulation"]["n_shards"])
