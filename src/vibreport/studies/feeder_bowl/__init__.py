"""Study feeder_bowl: vibratory feeder bowl, spring-plate reconfiguration (source 004).

Green and Kreul (2009) model a feeder bowl on steel leaf-spring plates as a
torsional 1-DOF oscillator (rotation ``theta`` about the bowl axis)::

    I_O theta'' + c_eq theta' + k_T R^2 theta = M_0 cos(omega t),   I_O = m R^2 / 2

with ``k_T = n_thick k_1 + n_thin k_2`` and ``k_i = 3 E I_i / l^3``. They compute
the undamped steady amplitude ``Theta = (M_0 / k_eq) / |1 - beta^2|`` and remove
plates by trial until ``Theta`` reaches the 0.09 rad gap limit.

The study reproduces the chain of the printed MATLAB code with its defects
fixed in intent (``Theta``/``theta``, ``sin`` for ``cos`` in the velocity),
reads ``F0`` as a moment (as the code does; the force reading ``M_0 = F_0 R`` is
a labelled variant), searches every plate set of the inventory, and adds the
practitioner checks: frequency response, damping, start-up transient, plate
stress and fatigue, and the robustness of the margin.

All computations in SI units (rad, s, N, m, Pa); MPa, mm and Hz only in table
columns and figure axes that say so.

Modules: :mod:`.inputs` (typed config), :mod:`.model` (the 1-DOF model and the
plate-set search), :mod:`.design`, :mod:`.responses`, :mod:`.strength` (tables),
:mod:`.source`, :mod:`.checks`, :mod:`.figures`, :mod:`.pipeline` (the order of work).
"""

from __future__ import annotations

from typing import Any

from vibreport.study import StudyInfo

from . import inputs

STUDY = StudyInfo(
    id="feeder_bowl",
    title="Vibratory feeder bowl: spring-plate reconfiguration",
    source="004_815682b75e48df99.txt",
    source_title=("Green, C. and Kreul, J. (2009). Vibratory Feeder Bowl Analysis. The Journal "
                  "of Undergraduate Research (South Dakota State University), Vol. 7, Art. 7, "
                  "pp. 65-73"),
    summary=("Torsional 1-DOF feeder bowl on leaf-spring plates: under the source's own, "
             "uncalibrated model its redesign (5 thick + 1 thin plates) is the best set, but the "
             "0.09 rad target stresses the plates about 13 times beyond yield; measure the "
             "existing bowl's amplitude before choosing."),
)


def validate(cfg: dict[str, Any]) -> None:
    """Raise :class:`vibreport.config.ConfigError` (with the key path) if ``cfg`` is unusable."""
    inputs.parse(cfg)


def run(cfg: dict[str, Any], out) -> None:
    """Compute everything and write it through ``out`` (a :class:`vibreport.study.StudyOutput`)."""
    from . import pipeline

    pipeline.execute(inputs.parse(cfg), out)
