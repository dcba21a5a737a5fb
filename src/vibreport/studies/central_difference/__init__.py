"""Study ``central_difference``: the automobile central-difference examples (source 000).

The source (a B.Sc. project, 2014) integrates a forced, damped 2-DOF system by
explicit central difference by hand (Example 1: dt = 0.04 s, Example 2:
dt = 0.05 s) and plots x1, x2 to 1 s. The study recomputes every printed
intermediate in the source's load-time convention and replays each step from
the printed predecessors (:mod:`.source`); runs textbook central difference,
Newmark average acceleration and the exact solution (:mod:`.model`); measures
convergence orders, the stability limit (:mod:`.stability`), the steady-state
amplitude against dt and load frequency (:mod:`.steady_state`); and adds SDOF
free vibration with the car stiffnesses (:mod:`.sdof_car`).
"""

from __future__ import annotations

from typing import Any

from vibreport.study import StudyInfo

from . import inputs

STUDY = StudyInfo(
    id="central_difference",
    title="Central-difference integration of a forced, damped 2-DOF system",
    source="000_5e973eddb04ba214.txt",
    source_title=("On the sinusoidal vibration of automobiles, B.Sc. project, Federal "
                  "University of Agriculture, Abeokuta, January 2014"),
    summary=("The source's hand-worked central-difference examples recomputed: five hand "
             "slips, a load sampled one step early and, for the source's system, accuracy "
             "rather than stability setting the step (1 % amplitude error at dt = 0.019 s)."),
)


def validate(cfg: dict[str, Any]) -> None:
    """Raise :class:`vibreport.config.ConfigError` (with the key path) if ``cfg`` is unusable."""
    inputs.parse(cfg)


def run(cfg: dict[str, Any], out) -> None:
    """Compute everything and write it through ``out`` (a :class:`vibreport.study.StudyOutput`)."""
    from . import pipeline

    pipeline.execute(inputs.parse(cfg), out)
