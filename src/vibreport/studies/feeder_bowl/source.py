"""feeder_bowl source: every stated or implied number of the source (``printed.yaml``)."""

from __future__ import annotations

import numpy as np

from vibreport.numerics import plates

from .inputs import Inputs
from .model import Params, PlateSet, SearchResult, damping_reduction, source_code_air_damping


def compare_all(out, *, inp: Inputs, p: Params, confs: dict[str, PlateSet], res: SearchResult,
                t: np.ndarray) -> None:
    """Every stated or implied number of the source (``printed.yaml``)."""
    o, one, d = confs["original"], confs["one_removed"], confs["redesign"]
    r = out.results
    out.compare("omega", p.omega)
    out.compare("I1", plates.second_moment_rect(p.b, p.t1))
    out.compare("I2", plates.second_moment_rect(p.b, p.t2))
    out.compare("k1", p.k1)
    out.compare("k2", p.k2)
    out.compare("k1_over_k2", p.k1 / p.k2)
    out.compare("meq", p.I_O)
    a = inp.air_damping
    out.compare("ceq", source_code_air_damping(a.viscosity_Pa_s, a.d_m, a.h_m, a.l1_m))
    out.compare("redesign.kT", d.k_total)
    out.compare("redesign.keq", d.k_eq)
    out.compare("redesign.wn", d.omega_n)
    out.compare("redesign.fn", d.f_n)
    out.compare("redesign.cc", 2 * p.I_O * d.omega_n)
    out.compare("redesign.beta", d.beta)
    out.compare("redesign.zeta", d.zeta_air)
    out.compare("redesign.theta", d.theta)
    out.compare("redesign.velocity_amplitude", d.theta * p.omega)
    out.compare("original.kT", o.k_total)
    out.compare("original.fn", o.f_n)
    out.compare("original.beta", o.beta)
    out.compare("original.theta", o.theta)
    out.compare("one_removed.theta", one.theta)
    out.compare("one_removed.fn", one.f_n)
    out.compare("claim.one_third.stiffness", r["share_stiffness_one_plate"])
    out.compare("claim.one_third.displacement", r["share_displacement_one_plate"])
    best = res.best
    removed = (o.n_thick - best.n_thick) if best and best.n_thin == o.n_thin else float("nan")
    out.compare("claim.three_plates", removed,
                note=(f"continuous model: {r['plates_to_remove_continuous']:.4f} plates to reach "
                      f"theta_max exactly; three plates give "
                      f"{100 * r['share_three_plates_stiffness']:.1f} % of the required "
                      "stiffness change."))
    out.compare("claim.damping_no_change", damping_reduction(d.beta, d.zeta_air))
    out.compare("claim.transient_ignored", 1.0 / (d.zeta_air * d.omega_n))
    sy = inp.assumed_not_from_source.yield_strength_Pa
    out.compare("claim.no_spring_damage", d.stress_max / sy)
    out.compare("theta_max", p.theta_max)
    out.compare("fig.t_end", float(t[-1]))
    out.compare("fig.n_points", len(t))
    out.compare("fig.periods", (t[-1] - t[0]) * p.f)

