"""Study bump_loads_and_sizing: bump loads, strut force, spring, piston rod and non-linear damper
of a two-wheeler rear suspension (source 001, sections 3.6 and 3.8).

The package: ``inputs`` (config parsed once), ``loads``/``springs``/``damper`` (the physics),
``chain`` (the design chain three ways), ``quarter_car`` (the time simulation over bumps),
``extensions`` (sensitivity, spring search, C_f uncertainty, material data), ``source``
(comparison with the printed values), ``checks``, ``figures`` and ``pipeline`` (order of work).
"""

from __future__ import annotations

from typing import Any

from vibreport.study import StudyInfo

from . import inputs

STUDY = StudyInfo(
    id="bump_loads_and_sizing",
    title="Bump loads and sizing of a two-wheeler rear suspension",
    source="001_c0ec95c2c784e3c3.txt",
    source_title=("Kamalesh Kumar A K (2018). Characteristic study of a non-linear vibration "
                  "passive suspension system. M.E. thesis, Engineering Design, Anna University, "
                  "Chennai. Sections 3.6 and 3.8"),
    summary=("Bump loads, strut force, spring, piston rod and damper of a rear suspension: the "
             "source's chain reproduced and corrected, and a design from stated requirements "
             "checked at the envelope of simulated bumps (the computed claim 'summary' "
             "replaces this line on the index card)."),
)


def validate(cfg: dict[str, Any]) -> None:
    """Parse the section (result discarded); raise ConfigError naming the key path."""
    inputs.parse(cfg)


def run(cfg: dict[str, Any], out) -> None:
    from . import pipeline

    pipeline.execute(inputs.parse(cfg), out)
