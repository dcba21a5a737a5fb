"""feeder_bowl calibration: turn two measurements into M0 and I_O, then choose the plate set.

The undamped steady amplitude of a set with torsional stiffness ``k = k_T R^2`` is
``Theta = M0 / |k - I_O omega^2|``: two unknowns, the drive moment ``M0`` and the inertia
``I_O``. One amplitude fixes neither. Two measurements do:

* **amplitude and natural frequency of one set** ``a`` (``Theta_a`` at the drive, ``f_a``
  from a tap or ring-down test with the magnet off):
  ``I_O = k_a / omega_a^2``, ``M0 = Theta_a |k_a - I_O omega^2|``;
* **amplitudes of two sets** ``a``, ``b`` on the same side of resonance (signed
  ``s = sign(k - I_O omega^2)``, below resonance ``s = +1``):
  ``M0 = s (k_a - k_b) / (1/Theta_a - 1/Theta_b)``, ``I_O = (k_a - s M0/Theta_a) / omega^2``.

With ``M0`` and ``I_O`` the search over the inventory is rerun and picks the set. The worked
example takes a "truth" that differs from the model in its inertia (the other inertia model of
the study, the thin ring for the source's disc), synthesises the measurements from it, and
shows that the one-measurement advice picks a set the truth puts over the limit, while both
two-measurement procedures recover the truth and its choice.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import pandas as pd

from .model import Params, PlateSet, evaluate, search


@dataclass(frozen=True)
class Calibration:
    """``M0`` (N m) and ``I_O`` (kg m^2) from measurements; ``method`` names the procedure."""

    method: str
    M0: float
    I_O: float


def from_amplitude_and_frequency(k_a: float, theta_a: float, f_a_Hz: float,
                                 omega: float) -> Calibration:
    """Procedure 1: amplitude ``theta_a`` (rad) at the drive ``omega`` (rad/s) and natural
    frequency ``f_a_Hz`` of the same set, torsional stiffness ``k_a`` (N m/rad).

    """
    wa = 2.0 * math.pi * f_a_Hz
    I_O = k_a / wa**2
    beta2 = (omega / wa) ** 2
    M0 = theta_a * k_a * abs(1.0 - beta2)
    return Calibration("amplitude and natural frequency of one set", M0, I_O)


def from_two_amplitudes(k_a: float, theta_a: float, k_b: float, theta_b: float,
                        omega: float, above_resonance: bool = False) -> Calibration:
    """Procedure 2: amplitudes of two sets (stiffnesses ``k_a != k_b``, N m/rad) at the same
    drive, both on the same side of resonance (``above_resonance``).

    ``1/Theta`` is linear in ``k`` with slope ``s/M0``; sets close in stiffness amplify the
    measurement error (the worst case is in :func:`error_gain`).
    """
    s = -1.0 if above_resonance else 1.0
    ia, ib = 1.0 / theta_a, 1.0 / theta_b
    M0 = s * (k_a - k_b) / (ia - ib)
    I_O = (k_a - s * M0 * ia) / omega**2
    return Calibration("amplitudes of two plate sets", M0, I_O)


def from_one_amplitude(k_a: float, theta_a: float, I_O_assumed: float,
                       omega: float) -> Calibration:
    """The one-measurement advice: ``M0`` from one amplitude with an assumed inertia."""
    return Calibration("one amplitude, inertia assumed",
                       theta_a * abs(k_a - I_O_assumed * omega**2), I_O_assumed)


def error_gain(procedure, measurements: tuple[float, ...], rel: float = 0.01) -> tuple[float,
                                                                                       float]:
    """Worst relative error of (M0, I_O) per unit relative error of every measurement.

    ``procedure(*measurements)`` is perturbed by ``+-rel`` in each measurement (all sign
    combinations) and the largest relative change of each result is divided by ``rel``.
    """
    from itertools import product

    base = procedure(*measurements)
    gm = gi = 0.0
    for signs in product((-1.0, 1.0), repeat=len(measurements)):
        c = procedure(*(m * (1 + sg * rel) for m, sg in zip(measurements, signs, strict=True)))
        gm = max(gm, abs(c.M0 / base.M0 - 1) / rel)
        gi = max(gi, abs(c.I_O / base.I_O - 1) / rel)
    return gm, gi


def params_with(p: Params, M0: float, I_O: float) -> Params:
    """``p`` with the calibrated moment (as a moment) and inertia."""
    return replace(p, amplitude=M0, amplitude_kind="moment",
                   inertia_factor=I_O / (p.m * p.R**2))


@dataclass(frozen=True)
class WorkedExample:
    truth_label: str
    truth: Params
    measured: PlateSet  #: set a under the truth
    second: PlateSet | None  #: set b under the truth (None: no second set on a's side)
    table: pd.DataFrame
    rows: dict[str, dict]
    truth_best: PlateSet | None = None  #: the truth's choice
    truth_best_below: PlateSet | None = None  #: the truth's best set below resonance


def worked_example(p: Params, set_a: tuple[int, int], set_b: tuple[int, int],
                   n_thick_range, n_thin_range, truth_inertia_factor: float,
                   truth_label: str, design_margin: float) -> WorkedExample:
    """Synthesise the measurements from a "truth" (``p`` with another inertia factor), apply
    the three procedures, rerun the search with each calibration and compare its choice with
    the truth's."""
    truth = replace(p, inertia_factor=truth_inertia_factor)
    ta, tb = evaluate(truth, *set_a), evaluate(truth, *set_b)
    if tb.above_resonance != ta.above_resonance or tb.k_eq == ta.k_eq:
        # the two-amplitude formula needs both sets on the same side of resonance: take the
        # set of the search on a's side farthest from it in stiffness (None: only a there)
        same = [s for s in search(truth, n_thick_range, n_thin_range).sets
                if s.above_resonance == ta.above_resonance and s.k_eq != ta.k_eq
                and math.isfinite(s.theta)]
        tb = max(same, key=lambda s: abs(s.k_eq - ta.k_eq)) if same else None
    truth_res = search(truth, n_thick_range, n_thin_range, design_margin=design_margin)
    w = p.omega
    above = ta.above_resonance
    procs = [
        ("one_amplitude", lambda th: from_one_amplitude(ta.k_eq, th, p.I_O, w), (ta.theta,)),
        ("amplitude_and_frequency",
         lambda th, f: from_amplitude_and_frequency(ta.k_eq, th, f, w), (ta.theta, ta.f_n)),
    ]
    if tb is not None:
        procs.append(("two_amplitudes",
                      lambda tha, thb: from_two_amplitudes(ta.k_eq, tha, tb.k_eq, thb, w, above),
                      (ta.theta, tb.theta)))
    cals = [(key, proc(*meas), error_gain(proc, meas)) for key, proc, meas in procs]
    # a calibration is usable only with a positive moment and inertia
    cals = [c for c in cals if c[1].M0 > 0 and c[1].I_O > 0]
    rows = {}
    for key, cal, (gm, gi) in cals:
        q = params_with(p, cal.M0, cal.I_O)
        res = search(q, n_thick_range, n_thin_range, design_margin=design_margin)
        pick = res.best
        true_pick = evaluate(truth, pick.n_thick, pick.n_thin) if pick else None
        rows[key] = {
            "procedure": cal.method, "M0_N_m": cal.M0, "I_O_kg_m2": cal.I_O,
            "M0_error": cal.M0 / truth.M0 - 1, "I_O_error": cal.I_O / truth.I_O - 1,
            "error_gain_M0": gm, "error_gain_I_O": gi if key != "one_amplitude" else 0.0,
            "chosen_set": (pick.label + (" (above resonance)" if pick.above_resonance else ""))
            if pick else "none",
            "theta_predicted_rad": pick.theta if pick else 0.0,
            "theta_true_rad": true_pick.theta if true_pick else 0.0,
            "true_within_limit": bool(true_pick and true_pick.within_limit),
            "same_choice_as_truth": bool(pick and truth_res.best
                                         and pick.label == truth_res.best.label),
        }
    rows["truth"] = {
        "procedure": f"truth ({truth_label})", "M0_N_m": truth.M0, "I_O_kg_m2": truth.I_O,
        "M0_error": 0.0, "I_O_error": 0.0, "error_gain_M0": 0.0, "error_gain_I_O": 0.0,
        "chosen_set": (truth_res.best.label
                       + (" (above resonance)" if truth_res.best.above_resonance else ""))
        if truth_res.best else "none",
        "theta_predicted_rad": truth_res.best.theta if truth_res.best else 0.0,
        "theta_true_rad": truth_res.best.theta if truth_res.best else 0.0,
        "true_within_limit": bool(truth_res.best), "same_choice_as_truth": True}
    table = pd.DataFrame([{"key": k, **v} for k, v in rows.items()])
    return WorkedExample(truth_label, truth, ta, tb, table, rows, truth_res.best,
                         truth_res.best_below)
