"""Study tuned_mass_dampers: linear, V^2 and friction TMDs under random wind load (source 002).

Vickery, Galsworthy & Gerges (2001) design linear TMDs from exact flat-spectrum
H2 norms (Figs 2, 3; :mod:`.linear_charts`), linearise V^2 and friction dampers
by matching the mean energy per cycle over Rayleigh amplitudes, design a 250 t
V^2 TMD (Section 3, Fig. 4) and a U-tube damper (Section 4, Fig. 6;
:mod:`.chain`), and check them by time-domain simulation (:mod:`.simulation`,
on the numba kernel of :mod:`vibreport.numerics.monte_carlo`).
"""

from __future__ import annotations

from typing import Any

from vibreport.study import StudyInfo

from . import inputs

STUDY = StudyInfo(
    id="tuned_mass_dampers",
    title="Simple non-linear tuned mass dampers under random wind load",
    source="002_53df8ce38f919367.txt",
    source_title=("B. J. Vickery, J. K. Galsworthy, R. Gerges, The Behaviour of Simple "
                  "Non-Linear Tuned Mass Dampers, CTBUH 6th World Congress, Melbourne, 2001, "
                  "pp. 691-700"),
    summary=("Linear, V² and friction TMDs on a wind-excited building: design charts, the "
             "linearised design of two source examples and their Monte Carlo check (the "
             "computed summary claim replaces this line)."),
)


def validate(cfg: dict[str, Any]) -> None:
    """Raise :class:`vibreport.config.ConfigError` (with the key path) if ``cfg`` is unusable."""
    inputs.parse(cfg)


def run(cfg: dict[str, Any], out) -> None:
    """Compute everything and write it through ``out`` (a :class:`vibreport.study.StudyOutput`)."""
    from . import pipeline

    pipeline.execute(inputs.parse(cfg), out)
