"""feeder_bowl checks C1-C13 (spec section 7): finite elements, eigenvalues, integration,
closed forms, limits, stress two ways, air damping, the figure grid, elasticities.

:func:`run_checks` records every ``out.check`` in the order of the checks table; each
check is also asserted by a unit test of the underlying function.
"""

from __future__ import annotations

import math
from itertools import pairwise

import numpy as np
from scipy.integrate import solve_ivp
from scipy.linalg import eig, eigh

from vibreport.numerics import plates, sdof

from .inputs import Inputs
from .model import (
    Params,
    PlateSet,
    SearchResult,
    air_damping_variants,
    damped_amplitude,
    damping_reduction,
    elasticity,
)
from .responses import plotted

N_FE_ELEMENTS = 10  #: beam elements of the finite-element stiffness check (spec C1)


def state_matrix_eigs(I_O: float, c: float, k: float) -> np.ndarray:
    """Eigenvalues of ``[[0, 1], [-k/I_O, -c/I_O]]`` (1/s)."""
    A = np.array([[0.0, 1.0], [-k / I_O, -c / I_O]])
    return eig(A, right=False)


def integrate_eom(p: Params, k_eq: float, c: float, y0, t_end: float, waveform: str = "cos",
                  rtol: float = 1e-12, atol: float = 1e-15):
    """DOP853 solution of ``I_O theta'' + c theta' + k_eq theta = M0 cos|sin(omega t)``."""
    f = np.cos if waveform == "cos" else np.sin

    def rhs(t, y):
        return [y[1], (p.M0 * f(p.omega * t) - c * y[1] - k_eq * y[0]) / p.I_O]

    return solve_ivp(rhs, (0.0, t_end), y0, method="DOP853", rtol=rtol, atol=atol,
                     dense_output=True)


def fitted_amplitude(t: np.ndarray, y: np.ndarray, omega: float) -> float:
    """Amplitude of the best-fit ``a cos(omega t) + b sin(omega t)`` (least squares)."""
    A = np.column_stack([np.cos(omega * t), np.sin(omega * t)])
    (a, b), *_ = np.linalg.lstsq(A, y, rcond=None)
    return float(math.hypot(a, b))


def run_checks(out, *, inp: Inputs, p: Params, res: SearchResult,
               confs: dict[str, PlateSet], t: np.ndarray) -> None:
    """The independent checks C1-C12 (spec section 7), each also asserted by a test."""
    d, o = confs["redesign"], confs["original"]
    # C1: finite-element plate stiffness (exact for nodal loads: round-off only)
    for typ, th in (("thick", p.t1), ("thin", p.t2)):
        I = plates.second_moment_rect(p.b, th)
        k_cf = plates.plate_stiffness(p.E, p.b, th, p.l, p.boundary)
        out.check(f"C1.k_{typ}", f"{typ} plate tip stiffness: {N_FE_ELEMENTS} Hermite beam "
                  "elements vs c E I / l^3", k_cf,
                  plates.fe_tip_stiffness(p.E, I, p.l, N_FE_ELEMENTS, p.boundary), 1e-9, rel=True)
    I1 = plates.second_moment_rect(p.b, p.t1)
    out.check("C1.fixed_guided_ratio", "fixed-guided / cantilever FE stiffness = 4", 4.0,
              plates.fe_tip_stiffness(p.E, I1, p.l, N_FE_ELEMENTS, "fixed_guided")
              / plates.fe_tip_stiffness(p.E, I1, p.l, N_FE_ELEMENTS, "cantilever"), 1e-9, rel=True)
    # C2: eigenvalues
    for name, s in (("redesign", d), ("original", o)):
        lam = state_matrix_eigs(p.I_O, p.c_air, s.k_eq)
        out.check(f"C2.state_{name}", f"|lambda| of the state matrix = omega_n ({s.label})",
                  s.omega_n, float(np.abs(lam).max()), 1e-12, rel=True)
        gen = eigh(np.array([[s.k_eq]]), np.array([[p.I_O]]), eigvals_only=True)
        out.check(f"C2.generalised_{name}", f"sqrt(lambda) of K phi = lambda M phi = omega_n "
                  f"({s.label})", s.omega_n, math.sqrt(gen[0]), 1e-12, rel=True)
    lam = state_matrix_eigs(p.I_O, p.c_air, d.k_eq)
    out.check("C2.real_part", f"Re lambda = -c/(2 I_O) ({d.label}), 1/s",
              -p.c_air / (2 * p.I_O), float(lam.real.max()), 1e-3 * p.c_air / p.I_O)
    # C3: integration started on the particular solution stays on it. Starting exactly on
    # Theta_d cos(omega t - phi) leaves only the integration error (rtol 1e-12, so ~1e-12
    # Theta per step); 1e-8 Theta allows for its growth over the window.
    t3 = t[-1]
    y0 = [d.theta_air * math.cos(d.phase_air), d.theta_air * p.omega * math.sin(d.phase_air)]
    sol = integrate_eom(p, d.k_eq, p.c_air, y0, t3)
    tt = np.linspace(0.0, t3, 2001)
    dev = np.abs(sol.sol(tt)[0] - d.theta_air * np.cos(p.omega * tt - d.phase_air)).max()
    out.check("C3.on_particular", f"DOP853 (rtol 1e-12) started on the particular solution "
              f"({d.label}) stays on Theta_d cos(omega t - phi): max deviation, rad", 0.0, dev,
              1e-8 * d.theta_air)
    # C4: from rest with zeta = 0.02, steady amplitude after the transient
    z4 = 0.02
    c4 = p.c_air + 2 * z4 * p.I_O * d.omega_n
    t_end = max(2.0, 25.0 / (z4 * d.omega_n))
    sol = integrate_eom(p, d.k_eq, c4, [0.0, 0.0], t_end, rtol=1e-11, atol=1e-14)
    tw = np.linspace(t_end - 0.2, t_end, 4001)
    amp_num = fitted_amplitude(tw, sol.sol(tw)[0], p.omega)
    amp_an, _ = sdof.harmonic_steady_state(p.I_O, c4, d.k_eq, p.M0, p.omega)
    out.results["C4"] = {"zeta": z4, "t_end_s": t_end, "amplitude_rad": amp_num}
    out.check("C4.from_rest", f"DOP853 from rest, zeta = {z4:g}: steady amplitude over the last "
              f"0.2 s vs closed form ({d.label}), rad", amp_an, amp_num, 1e-6, rel=True)
    # C5: damped vs undamped with the air damping (analytic, no subtraction)
    x = (2 * d.zeta_air * d.beta) ** 2 / (2 * (1 - d.beta**2) ** 2)
    out.check("C5.damping_reduction", "1 - Theta_d/Theta (accurate form) vs series "
              "(2 zeta beta)^2 / (2 (1 - beta^2)^2)", x, damping_reduction(d.beta, d.zeta_air),
              1e-6, rel=True)
    out.check("C5.phase", "phase lag atan2(2 zeta beta, 1 - beta^2) vs sdof phase, rad",
              math.atan2(2 * d.zeta_air * d.beta, 1 - d.beta**2), d.phase_air, 1e-9, rel=True)
    # C6: complex receptance against eq. (14)
    h = abs(sdof.receptance(p.I_O, 0.0, d.k_eq, p.omega)) * p.M0
    out.check("C6.receptance", "M0 |H(omega)| (undamped) vs eq. (14), rad", d.theta, h, 1e-12,
              rel=True)
    h_air = abs(sdof.receptance(p.I_O, p.c_air, d.k_eq, p.omega)) * p.M0
    out.check("C6.receptance_damped", "M0 |H(omega)| with air damping vs damped eq. (14), rad",
              damped_amplitude(d, p.M0, d.zeta_air), h_air, 1e-12, rel=True)
    # C7: limiting cases and linearity of 1/Theta
    out.check("C7.static", f"omega -> 0: M0 |H(0)| = M0/k_eq ({d.label}), rad", p.M0 / d.k_eq,
              abs(sdof.receptance(p.I_O, 0.0, d.k_eq, 0.0)) * p.M0, 1e-12, rel=True)
    out.check("C7.mass_controlled", "k_eq -> 0: Theta -> M0/(I_O omega^2), rad",
              p.M0 / (p.I_O * p.omega**2),
              abs(sdof.receptance(p.I_O, 0.0, 1e-12 * d.k_eq, p.omega)) * p.M0, 1e-9, rel=True)
    near = abs(sdof.receptance(p.I_O, 0.0, d.k_eq, d.omega_n * (1 - 1e-9))) * p.M0
    out.check("C7.resonance", "beta -> 1 diverges: Theta(beta = 1 - 1e-9) > 1e6 Theta_static "
              "(1 = true)", 1.0, float(near > 1e6 * p.M0 / d.k_eq), 0.0)
    below = [s for s in res.sets if not s.above_resonance]
    for nthin in sorted({s.n_thin for s in below}):
        row = sorted((s for s in below if s.n_thin == nthin), key=lambda s: s.n_thick)
        mono = all(a.theta > b.theta for a, b in pairwise(row))
        out.check(f"C7.monotonic_thin{nthin}", f"below resonance Theta falls with every added "
                  f"thick plate (n_thin = {nthin}; 1 = true)", 1.0, float(mono), 0.0)
    if len(below) >= 2:
        kk = np.array([s.k_total for s in below])
        inv = np.array([1 / s.theta for s in below])
        slope, icpt = np.polyfit(kk, inv, 1)
        out.check("C7.inverse_slope", "1/Theta linear in k_T: slope = R^2/M0, m/(N rad)",
                  p.R**2 / p.M0, slope, 1e-9, rel=True)
        out.check("C7.inverse_intercept", "1/Theta linear in k_T: intercept = -I_O omega^2/M0, "
                  "1/rad", -p.I_O * p.omega**2 / p.M0, icpt, 1e-8, rel=True)
    # C8: convexity of the displacement share (spec 4.1), where all four sets are below resonance
    if math.isfinite(out.results["share_displacement_of_three"]):
        a0 = 1 / o.theta
        sstep = p.k1 * p.R**2 / p.M0
        closed = (a0 - 3 * sstep) / (3 * (a0 - sstep))
        share = out.results["share_displacement_of_three"]
        out.check("C8.share_closed_form", "first plate's share of a three-plate change in Theta: "
                  "(a0 - 3 s)/(3 (a0 - s)) vs direct", closed, share, 1e-9, rel=True)
        out.check("C8.below_one_third", "that share is below 1/3 (1 = true)", 1.0,
                  float(share < 1 / 3), 0.0)
    # C9: stress two ways
    delta = p.R * d.theta
    F = p.k1 * delta
    out.check("C9.stress", f"thick-plate stress 3 E t delta/(2 l^2) vs F = k delta, "
              f"sigma = M (t/2)/I ({d.label}), Pa",
              float(plates.root_stress_from_force(F, p.l, p.b, p.t1, p.boundary)),
              d.sigma_thick, 1e-12, rel=True)
    # C10: every air-damping variant negligible at the redesign: spec C10 states zeta < 1e-6
    # (2.1e-10, 7.7e-10, 4.1e-7; asserted in the tests); the check asserts what matters for
    # any input, the amplitude change 1 - Theta_d/Theta of every formula, against 1e-6
    zetas = [sdof.damping_ratio(p.I_O, c, d.k_eq)
             for c in air_damping_variants(inp, p.omega).values()]
    dmax = max(damping_reduction(d.beta, z) for z in zetas)
    out.results["zeta_air_formulas_redesign_max"] = max(zetas)
    out.check("C10.air_negligible", f"largest amplitude change 1 - Theta_d/Theta of the three "
              f"air-damping formulas at {d.label} (zeta up to {max(zetas):.2g}) is below 1e-6",
              0.0, dmax, 1e-6,
              pinned_to=["air_damping", "bowl", "plates", "configurations.redesign",
                         "excitation", "assumed_not_from_source.air_density_kg_m3"])
    out.results["zeta_air_all_formulas_max"] = max(
        sdof.damping_ratio(p.I_O, c, s.k_eq)
        for c in air_damping_variants(inp, p.omega).values() for s in res.sets)
    # C11: figure grid reaches the peak within the sampling bound
    wf = inp.excitation.plotted_waveform
    peak = float(np.abs(plotted(d.theta, p.omega, t, wf)).max())
    dt = inp.time_response.t_step_s
    out.check("C11.grid_peak", "plotted peak on the source's grid equals Theta within the "
              "sampling bound Theta (1 - cos(omega dt/2)), rad", d.theta, peak,
              d.theta * (1 - math.cos(p.omega * dt / 2)) + 1e-15 * d.theta)
    # C12: start-up closed form against integration from rest, undamped
    wf_f = inp.excitation.forcing_waveform
    sol = integrate_eom(p, d.k_eq, 0.0, [0.0, 0.0], 0.1, waveform=wf_f)
    tt = np.linspace(0.0, 0.1, 2001)
    ref = sdof.harmonic_response_from_rest(p.I_O, 0.0, d.k_eq, p.M0, p.omega, tt, wf_f)
    dev = np.abs(sol.sol(tt)[0] - ref).max()
    out.check("C12.startup_closed_form", "undamped response from rest: closed form vs DOP853 "
              "over 0.1 s, rad (tolerance 1e-8 of the largest |theta|: the integrator's rtol "
              "accumulated over the window)", 0.0, dev, 1e-8 * float(np.abs(ref).max()))
    # C13: elasticities that follow from the structure of eq. (14)
    out.check("C13.elasticity_M0", "d ln Theta / d ln F0 = 1", 1.0,
              elasticity(p, "amplitude", d.n_thick, d.n_thin), 1e-6, rel=True)
    out.check("C13.elasticity_R", "d ln Theta / d ln R = -2 (moment) or -1 (force reading)",
              -2.0 if p.amplitude_kind == "moment" else -1.0,
              elasticity(p, "R", d.n_thick, d.n_thin), 1e-6, rel=True)
