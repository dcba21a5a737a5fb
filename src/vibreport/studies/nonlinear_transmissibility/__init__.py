"""Study nonlinear_transmissibility: transmissibility of a power-law suspension (source 001).

An M.E. thesis (Anna University, 2018) linearizes
``M x'' + c_n |x'|^n sgn x' + k_m |x|^m sgn x = P sin(w t)`` with an equal-energy
criterion at a prescribed amplitude and concludes that a stiffening spring with a
sub-linear damper isolates better. This study regenerates its transmissibility
figures with both linearization criteria, solves the prescribed-force response
(all roots, stability, folds), validates against the time domain and a
multi-harmonic balance with Floquet (Hill) stability, and answers for road input in
the ride band; every verdict is a computed claim.
"""

from __future__ import annotations

from vibreport.study import StudyInfo

from . import inputs

STUDY = StudyInfo(
    id="nonlinear_transmissibility",
    title="Transmissibility of a power-law (non-linear) passive suspension",
    source="001_c0ec95c2c784e3c3.txt",
    source_title=("M.E. thesis, Characteristic study of a non-linear vibration passive suspension "
                  "system, Anna University, 2018 (sections 3.5, 3.7, chapter 4)"),
    summary=("Power-law suspension: the source's energy linearization against harmonic balance "
             "and the time domain, the prescribed-force response with its jumps, multi-harmonic "
             "balance with Floquet stability, and the answer under road input in the ride band "
             "(the computed verdicts are the summary claim)."),
)


def validate(cfg: dict) -> None:
    """Parse the section (result discarded); raise ConfigError with the full key path."""
    inputs.parse(cfg)


def run(cfg: dict, out) -> None:
    from . import pipeline

    pipeline.execute(inputs.parse(cfg), out)
