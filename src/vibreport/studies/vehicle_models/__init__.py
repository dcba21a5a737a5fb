"""Study vehicle_models: vehicle ride models and a PID test rig (source 003).

A student portfolio models a vehicle five ways (1-DOF body, pitch-bounce, quarter
car, quarter car with seat and driver, a roller mechanism) and a hydraulic test rig
under PID control. This study rebuilds each model, audits every printed number and
adds the ride metrics a practitioner uses (ISO 2631-1, ISO 8608).
"""

from __future__ import annotations

from typing import Any

from vibreport.study import StudyInfo

from . import inputs

STUDY = StudyInfo(
    id="vehicle_models",
    title="Vehicle ride models and a PID test rig",
    source="003_f890274f66e497cd.txt",
    source_title=("Student portfolio, ENEM2001 Advanced Modelling, Simulation & Control of "
                  "Dynamic Systems (vehicle: Jeep Grand Cherokee)"),
    summary=("1-DOF, pitch-bounce, quarter-car and seat models and a PID rig rebuilt from a "
             "portfolio whose printed numbers are often wrong: a 25-tonne body, a determinant "
             "called an eigenvalue, a Ziegler-Nichols table for a plant with no ultimate gain; "
             "plus ISO 2631 comfort on ISO 8608 roads."),
)


def validate(cfg: dict[str, Any]) -> None:
    """Parse the config section (raises ConfigError naming the key)."""
    inputs.parse(cfg)


def run(cfg: dict[str, Any], out) -> None:
    from . import pipeline

    pipeline.execute(inputs.parse(cfg), out)
