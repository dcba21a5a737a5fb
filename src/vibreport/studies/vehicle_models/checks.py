"""Independent checks (``out.check``): closed forms, second methods and limits (spec section 6).

Every expected value is a closed form or a second method evaluated on the configured
inputs, so the checks hold for a user's own vehicle too; the spec's numbers for the
default inputs are asserted by the unit tests.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import control
import numpy as np
from scipy.optimize import brentq, minimize_scalar
from scipy.signal import lsim

from vibreport.numerics import iso2631, iso8608
from vibreport.numerics.step_exact import ExactStep

from . import body, chains, ride, rig
from .inputs import PlantForm

if TYPE_CHECKING:
    from .pipeline import Computed

#: ISO 2631-1 Table 3, W_k (x 1000 / 1000): frequency (Hz) -> weighting factor
WK_TABLE = {0.5: 0.418, 1.0: 0.482, 6.3: 1.054, 20.0: 0.636}


def run_checks(c: Computed, out) -> None:
    _m1(c, out)
    _m2a(c, out)
    _m2b(c, out)
    _m2c(c, out)
    _m3(c, out)
    _m4(c, out)
    _m5(c, out)
    _ride(c, out)


# --------------------------------------------------------------------------- M1


def m1_step_exact(p) -> ExactStep:
    return ExactStep([p.c, p.k], [p.m, p.c, p.k])


def _m1(c: Computed, out) -> None:
    for name, x in c.m1.items():
        p, tag = x.p, f"C-M1-1.{name}"
        sigma = p.c / (2 * p.m)
        if x.zeta >= 1:  # two real poles: their sum and product
            out.check(f"{tag}.sum", f"{name}: sum of the (real) poles = -c/m", -p.c / p.m,
                      float(np.sum(x.poles).real), 1e-9, rel=True)
            out.check(f"{tag}.prod", f"{name}: product of the (real) poles = k/m", p.k / p.m,
                      float(np.prod(x.poles).real), 1e-9, rel=True)
        else:
            out.check(f"{tag}.re", f"{name}: Re(pole) of damp() = -c/(2m)", -sigma,
                      x.poles[0].real, 1e-9, rel=True)
        out.check(f"{tag}.wn", f"{name}: w_n of damp() = sqrt(k/m)", np.sqrt(p.k / p.m), x.wn,
                  1e-9, rel=True)
        out.check(f"{tag}.zeta", f"{name}: zeta of damp() = c/(2 sqrt(k m))",
                  p.c / (2 * np.sqrt(p.k * p.m)), x.zeta, 1e-9, rel=True)
        if x.zeta < 1:
            out.check(f"{tag}.wd", f"{name}: |Im(pole)| = w_n sqrt(1 - zeta^2)",
                      x.wn * np.sqrt(1 - x.zeta**2), x.wd, 1e-9, rel=True)
        out.check(f"C-M1-2.{name}", f"{name}: DC gain Z/Y(0) = k/k = 1", 1.0, x.dc_gain, 1e-12)
        if x.zeta < 1:
            r_pk, T_pk = body.transmissibility_peak(x.zeta)
            G = body.base_tf(p)
            res = minimize_scalar(lambda w, G=G: -abs(control.evalfr(G, 1j * w)),
                                  bounds=(0.3 * x.wn, 1.5 * x.wn), method="bounded",
                                  options={"xatol": 1e-12})
            out.check(f"C-M1-3.{name}.peak", f"{name}: max |Z/Y| = closed-form T(r_peak)",
                      T_pk, -res.fun, 1e-9, rel=True)
            out.check(f"C-M1-3.{name}.r_peak", f"{name}: r of max |Z/Y| = sqrt(sqrt(1+8 z^2)-1)"
                      "/(2 z)", r_pk, res.x / x.wn, 1e-5, rel=True)
        out.check(f"C-M1-3.{name}.sqrt2", f"{name}: |Z/Y| = 1 at r = sqrt(2)", 1.0,
                  abs(control.evalfr(body.base_tf(p), 1j * np.sqrt(2) * x.wn)), 1e-12)
        ph = np.degrees(np.angle(control.evalfr(body.base_tf(p), 1j * x.wn)))
        out.check(f"C-M1-3.{name}.phase", f"{name}: phase at w_n = atan(2 zeta) - 90 deg",
                  np.degrees(np.arctan(2 * x.zeta)) - 90.0, ph, 1e-9)
        if x.zeta < 1:
            ex = m1_step_exact(p)
            grid = np.linspace(0, x.t[-1], 20001)
            tp, yp = ex.first_peak(grid)
            dt_s = x.t[1] - x.t[0]  # the sampled peak misses the true one by |y''| dt^2/8
            out.check(f"C-M1-4.{name}.overshoot", f"{name}: step_info overshoot = exact peak "
                      "(partial fractions), % (tolerance 1e-3 + 100 x 2 w_n^2 dt^2/8)",
                      100 * (yp - 1), x.step["Overshoot"],
                      1e-3 + 100 * 2 * x.wn**2 * dt_s**2 / 8)
            dt = x.t[1] - x.t[0]
            out.check(f"C-M1-4.{name}.peak_time", f"{name}: step_info peak time = exact",
                      tp, x.step["PeakTime"], dt)
            rise = ex.crossing(0.9, grid) - ex.crossing(0.1, grid)
            out.check(f"C-M1-4.{name}.rise", f"{name}: step_info 10-90 % rise = exact", rise,
                      x.step["RiseTime"], 2 * dt)
            settle = ex.crossing(0, grid, last=True, of_band=0.02)
            out.check(f"C-M1-4.{name}.settling", f"{name}: step_info 2 % settling = exact",
                      settle, x.step["SettlingTime"], 2 * dt)
    z = float(c.m1["source"].zeta)
    if z < 1 / np.sqrt(2):
        r_m, M_m = body.magnification_peak(z)
        res = minimize_scalar(lambda r: -body.magnification(r, z), bounds=(0.0, 1.0),
                              method="bounded", options={"xatol": 1e-12})
        out.check("C-M1-5.M_max", "source zeta: numerical max of M(r) = 1/(2 z sqrt(1 - z^2))",
                  M_m, -res.fun, 1e-9, rel=True)
        out.check("C-M1-5.r", "source zeta: r of max M = sqrt(1 - 2 z^2)", r_m, res.x, 1e-5,
                  rel=True)
    s = c.inp.road.sine
    src = c.m1["source"]
    w = body.rate_constant(s.wavelength) * s.speed_limit_km_h
    T = body.transmissibility(w / src.wn, src.zeta)
    out.check("C-M1-6.T", "source case at the speed limit: |H(j w_b)| (python-control) = "
              "closed-form T(r, zeta)", T,
              abs(control.evalfr(body.base_tf(src.p), 1j * w)), 1e-9, rel=True)
    out.check("C-M1-6.ode", "source case at the speed limit: ODE steady amplitude = |H| Y0",
              T * s.amplitude, body.ode_sine_amplitude(src.p, s.amplitude, w), 5e-3, rel=True)


# --------------------------------------------------------------------------- M2a


def _m2a(c: Computed, out) -> None:
    cf, md = c.m2a_cf, c.m2a_modes
    for i in range(2):
        out.check(f"C-M2a-1.w{i + 1}", f"mode {i + 1}: closed-form w = eigh(K, M)",
                  cf.omega[i], md.omega[i], 1e-9, rel=True)
        zt = md.shapes[0, i] / md.shapes[1, i]
        out.check(f"C-M2a-2.node{i + 1}", f"mode {i + 1}: Z/Theta = -beta/(alpha - w^2) from "
                  "the eigenvector", cf.z_over_theta[i], zt, 1e-8, rel=True)
    roots = np.sqrt(chains.char_poly_roots(c.m2a))
    out.check("C-G-1.m2a", "M2a: roots of det(K - w^2 M) = eigh (highest mode)",
              md.omega[-1], roots[-1], 1e-8, rel=True)
    out.check("C-M2a-3", "the source's printed '+(alpha+gamma)^2/4' form gives a negative "
              "w^2 (1 = yes)", 1.0, float(cf.source_formula_w2[0] < 0), 0.0)


# --------------------------------------------------------------------------- M2b


def quarter_car_delta(p, damped: bool = True) -> np.ndarray:
    """Delta(s) = (m1 s^2 + (c1+c2) s + k1 + k2)(m2 s^2 + c2 s + k2) - (c2 s + k2)^2."""
    c1, c2 = (p.c1, p.c2) if damped else (0.0, 0.0)
    a = np.polymul([p.m1, c1 + c2, p.k1 + p.k2], [p.m2, c2, p.k2])
    return np.polysub(a, np.polymul([c2, p.k2], [c2, p.k2]))


def quarter_car_x2_tf(p) -> tuple[np.ndarray, np.ndarray]:
    """X2/Y; numerator coefficients below 1e-12 of the largest dropped (a tiny c1 would give
    scipy a badly conditioned leading coefficient)."""
    num = np.polymul([p.c1, p.k1], [p.c2, p.k2])
    num = np.where(np.abs(num) < 1e-12 * np.max(np.abs(num)), 0.0, num)
    return np.trim_zeros(num, "f"), quarter_car_delta(p)


def _m2b(c: Computed, out) -> None:
    p, cf, md, ch = c.inp.m2b, c.m2b_cf, c.m2b_modes, c.m2b
    tf_poles = np.sort(np.abs(np.roots(quarter_car_delta(p, damped=False))))[::2]
    roots = np.sqrt(chains.char_poly_roots(ch))
    for i in range(2):
        n = i + 1
        out.check(f"C-M2b-1.w{n}", f"mode {n}: closed form w = eigh(K, M)", cf.omega[i],
                  md.omega[i], 1e-9, rel=True)
        out.check(f"C-M2b-1.det{n}", f"mode {n}: det(K - w^2 M)/(k1 k2) = 0", 0.0,
                  chains.det_relative(ch, md.omega[i]), 1e-9)
        out.check(f"C-G-1.m2b.det{n}", f"mode {n}: root of det(K - w^2 M) = eigh", md.omega[i],
                  roots[i], 1e-8, rel=True)
        out.check(f"C-G-1.m2b.tf{n}", f"mode {n}: |pole| of the undamped TF = eigh",
                  md.omega[i], tf_poles[i], 1e-8, rel=True)
        out.check(f"C-M2b-2.ratio{n}", f"mode {n}: A1/A2 = k2/(k1 + k2 - m1 w^2) from the "
                  "eigenvector", cf.ratio[i], md.shapes[0, i] / md.shapes[1, i], 1e-8, rel=True)
        out.check(f"C-M2b-2.alt{n}", f"mode {n}: k2/(k1+k2-m1 w^2) = (k2 - m2 w^2)/k2",
                  cf.ratio[i], cf.ratio_alt[i], 1e-8, rel=True)
    phi = md.phi_mass
    out.check("C-M2b-2.orth", "M-orthogonality phi1' M phi2 = 0", 0.0,
              phi[:, 0] @ ch.M @ phi[:, 1], 1e-12)
    if not np.allclose(ch.C, 0) and np.all(np.isfinite(md.damped_omega)):  # both oscillate
        pol = np.roots(quarter_car_delta(p))
        pol = pol[pol.imag > 0]
        pol = pol[np.argsort(np.abs(pol))]
        for i, z in enumerate(-pol.real / np.abs(pol)):
            out.check(f"C-M2b-3.zeta{i + 1}", f"mode {i + 1}: zeta of the state matrix = zeta "
                      "of the roots of Delta(s)", z, md.zeta[i], 1e-8, rel=True)
    X0 = chains.frf(ch, 0.0)[0]
    out.check("C-M2b-4.x1", "DC gain X1/Y(0) = 1", 1.0, abs(X0[0]), 1e-12)
    out.check("C-M2b-4.x2", "DC gain X2/Y(0) = 1", 1.0, abs(X0[1]), 1e-12)
    out.check("C-M2b-4.src0", "source's undamped X1/F1 at s = 0 = 1/k1 (k3 = 0)",
              1 / p.k1 if p.k3 == 0 else (p.k2 + p.k3) / (p.k1 * p.k2 + p.k1 * p.k3
                                                         + p.k2 * p.k3),
              cf.source_X1F1_0, 1e-12, rel=True)
    out.check("C-M2b-4.src5j", "source's X1/F1 at s = 5j = (K - 25 M)^-1 [0, 0]",
              cf.matrix_X1F1_5j, cf.source_X1F1_5j, 1e-9, rel=True)
    out.check("C-M2b-5", "source method: det(r_sys) with the uncoupled frequencies = -k1^2",
              -(p.k1**2), cf.source_det, 1e-12, rel=True)
    # C-M2b-6: FRF amplitudes against the ODE time history at the highest history speed
    v = max(c.sine_hist)
    h = c.sine_hist[v]
    period = 2 * np.pi / h["omega"]
    last = h["t"] >= h["t"][-1] - 2 * period
    o = chains.outputs(ch, h["omega"])
    Y0 = c.inp.road.sine.amplitude
    trav = h["x"][1] - h["x"][0]
    if h["t"][-1] > 12 / max(md.zeta[0] * md.omega[0], 1e-9):  # transient decayed
        out.check("C-M2b-6.travel", f"{v:g} km/h: FRF travel amplitude = ODE steady amplitude",
                  abs(o["travel"][0]) * Y0, np.ptp(trav[last]) / 2, 5e-3, rel=True)
        out.check("C-M2b-6.acc", f"{v:g} km/h: FRF body acceleration = ODE steady amplitude",
                  abs(o["body_acc"][0]) * Y0, np.ptp(h["a"][1][last]) / 2, 5e-3, rel=True)
    # C-G-2: lsim on the transfer function X2/Y and the exact modal simulation against the
    # ODE of the M, C, K form (at the highest time-history speed)
    from .pipeline import sine_history

    ode = sine_history(c.inp, ch, v, method="ode")
    num, den = quarter_car_x2_tf(p)
    _, y_ls, _ = lsim((num, den), ode["y"], ode["t"])
    scale = np.max(np.abs(ode["x"][1]))
    out.check(f"C-G-2.lsim.{v:g}", f"{v:g} km/h sine: lsim(X2/Y) = ODE of M, C, K (max error "
              "relative to max |x2|)", 0.0, np.max(np.abs(y_ls - ode["x"][1])) / scale, 1e-4)
    out.check(f"C-G-2.modal.{v:g}", f"{v:g} km/h sine: modal FOH simulation = ODE of M, C, K "
              "(max error relative to max |x2|)", 0.0,
              np.max(np.abs(h["x"][1] - ode["x"][1])) / scale, 1e-4)
    # C-M2b-7: bump by the modal simulation against the ODE; lift-off flag consistent
    b = c.bumps["m2b"][0]
    bo = chains.bump_response(ch, c.inp.road.bump, b.speed_km_h, c.inp.road.g, method="ode")
    # the modal method holds the input linear between samples: error up to (w_b dt)^2/8
    w_b = max(2 * np.pi * (b.speed_km_h / 3.6) / c.inp.road.bump.length, float(md.omega[-1]))
    tol_b = 2e-3 + 2 * (w_b * c.inp.road.bump.dt) ** 2 / 8
    out.check("C-M2b-7.acc", f"bump {b.speed_km_h:g} km/h: peak body acceleration, modal "
              "simulation = ODE (tolerance 2e-3 + 2 (w dt)^2/8, w the bump's or the highest mode's "
              "frequency)", bo.peak_body_acc,
              b.peak_body_acc, tol_b, rel=True)
    out.check("C-M2b-7.tyre", f"bump {b.speed_km_h:g} km/h: min dynamic tyre force, modal "
              "simulation = ODE (same tolerance)", bo.min_tyre_force_dyn, b.min_tyre_force_dyn,
              tol_b, rel=True)
    for bb in c.bumps["m2b"]:
        out.check(f"C-M2b-7.lift{bb.speed_km_h:g}", f"bump {bb.speed_km_h:g} km/h: lift-off flag "
                  "= (min dynamic tyre force < -static load)",
                  float(bb.min_tyre_force_dyn < -bb.static_load), float(bb.lift_off), 0.0)


# --------------------------------------------------------------------------- M2c


def _m2c(c: Computed, out) -> None:
    p, x = c.inp.m2c, c.m2c
    out.check("C-M2c-1.dyn", "|k - m w^2| = k |1 - r^2|", p.k * abs(1 - x.r**2),
              x.dyn_stiffness, 1e-12, rel=True)
    if p.c == 0:
        out.check("C-M2c-1.T", "undamped transmissibility 1/(r^2 - 1) = k/|k - m w^2|",
                  p.k / x.dyn_stiffness, x.T_undamped, 1e-12, rel=True)
        out.check("C-M2c-1.fT", "undamped: f_T = k x", p.k * x.x, x.f_T, 1e-12, rel=True)


# --------------------------------------------------------------------------- M3


def _m3(c: Computed, out) -> None:
    p = c.inp.m3
    for k2, ch in c.m3.items():
        md, tag = c.m3_modes[k2], f"k2={k2:g}"
        roots = np.sqrt(chains.char_poly_roots(ch))
        for i in range(3):
            out.check(f"C-M3-1.{tag}.w{i + 1}", f"{tag}: root of the cubic det(K - w^2 M) = "
                      f"eigh, mode {i + 1}", md.omega[i], roots[i], 1e-8, rel=True)
        phi = md.phi_mass
        off = phi.T @ ch.M @ phi - np.eye(3)
        out.check(f"C-M3-2.{tag}.orth", f"{tag}: M-orthonormality max |Phi' M Phi - I|", 0.0,
                  np.max(np.abs(off)), 1e-12)
        out.check(f"C-M3-3.{tag}.detK", f"{tag}: det K = k1 k2 k3", p.k1 * k2 * p.k3,
                  np.linalg.det(ch.K), 1e-9, rel=True)
        X0 = chains.frf(ch, 0.0)[0]
        out.check(f"C-M3-3.{tag}.static", f"{tag}: static response max |X/Y(0) - 1|", 0.0,
                  np.max(np.abs(X0 - 1)), 1e-12)
        pk, wpk = c.m3_peaks[k2]
        wg = np.geomspace(0.5 * wpk, 2.0 * wpk, 20001)
        out.check(f"C-M3-3.{tag}.peak", f"{tag}: refined max |X3/Y| = dense-grid max",
                  np.max(np.abs(chains.frf(ch, wg)[:, 2])), pk, 1e-6, rel=True)


# --------------------------------------------------------------------------- M4


def routh_stable_cubic(a: np.ndarray) -> bool:
    """Routh-Hurwitz for a0 s^3 + a1 s^2 + a2 s + a3 (a0 > 0): all a > 0 and a1 a2 > a0 a3."""
    a0, a1, a2, a3 = a
    return bool(a0 > 0 and a1 > 0 and a2 > 0 and a3 > 0 and a1 * a2 > a0 * a3)


def _m4(c: Computed, out) -> None:
    p = c.inp.m4
    T = c.m4_T
    den = np.asarray(T.den[0][0], float)
    den = den / den[0]
    src = c.m4_rows[0]
    out.check("C-M4-1.routh", "Routh-Hurwitz verdict = all poles in the left half-plane",
              float(routh_stable_cubic(den)), float(src.stable), 0.0)
    poles = np.sort_complex(np.roots(den))
    out.check("C-M4-1.poles", "python-control poles = roots of the characteristic polynomial "
              "(max |difference|, relative)", 0.0,
              np.max(np.abs(np.sort_complex(T.poles()) - poles)) / np.max(np.abs(poles)), 1e-9)
    if not src.stable:
        return
    out.check("C-M4-2.T0", "T(0) = 1 (integral action, final value theorem)", 1.0,
              float(np.real(control.dcgain(T))), 1e-12)
    G = rig.plant(p)
    kv = p.ki * float(np.real(control.dcgain(G)))
    out.check("C-M4-2.Kv", "velocity constant K_v = lim s L(s) = ki G(0)", kv,
              float(np.real(1e-7j * control.evalfr(c.m4_L, 1e-7j))), 1e-6, rel=True)
    num = np.asarray(T.num[0][0], float) / np.asarray(T.den[0][0], float)[0]
    ex = ExactStep(num, den)
    grid = np.linspace(0.0, src.t[-1], 200001)
    out.check("C-M4-1.residues", "step residues sum to y(0) = 0", 0.0, float(np.sum(ex.r).real),
              1e-9)
    dt = src.t[1] - src.t[0]
    lo, hi = p.rise_limits
    rise = ex.crossing(hi, grid) - ex.crossing(lo, grid)
    out.check("C-M4-3.rise", "step_info rise time = exact (partial fractions)", rise,
              src.info["RiseTime"], 2 * dt)
    tl, yl = rig.first_local_max(src.t, src.y)
    if np.isfinite(tl) and rig.resolves(src):
        te, ye = ex.first_peak(grid)
        if np.isfinite(te):  # tolerance: the drop of the record's samples around the vertex
            i = int(np.argmin(np.abs(src.t - tl)))
            near = src.y[max(i - 1, 0):i + 2]
            out.check("C-M4-3.local_max", "first local maximum of the step record (parabola "
                      "through 3 samples) = exact (partial fractions); tolerance: the spread "
                      "of the samples around it", ye, yl,
                      1e-9 + float(np.max(np.abs(near - yl))))
    f_t = np.asarray(p.force_frequencies_Hz, dtype=float)
    if f_t.size:
        s_t = 2j * np.pi * f_t
        nT, dT = np.asarray(T.num[0][0], float), np.asarray(T.den[0][0], float)
        out.check("C-M4-9.tracking", "|T(j w)| by python-control = the polynomial ratio "
                  "(max relative difference)", 0.0,
                  float(np.max(np.abs(rig.tracking(T, f_t)[0]
                                      / np.abs(np.polyval(nT, s_t) / np.polyval(dT, s_t))
                                      - 1.0))), 1e-9)
    Ms, _ = rig.sensitivity_peak(c.m4_L)
    if np.isfinite(c.m4_margins.pm_deg) and c.m4_margins.pm_deg > 0:
        bound = 1.0 / (2.0 * np.sin(np.radians(c.m4_margins.pm_deg) / 2.0))
        out.check("C-M4-9.Ms", "M_s >= 1/(2 sin(PM/2)), |S| at the gain crossover (shortfall)",
                  0.0, max(0.0, bound - Ms), 1e-9)
    settle = ex.crossing(0, grid, last=True, of_band=p.settle_band)
    out.check("C-M4-3.settling", "step_info settling time = exact", settle,
              src.info["SettlingTime"], 2 * dt)
    m = c.m4_margins
    if np.isfinite(m.w_gc):
        wgc = brentq(lambda w: abs(control.evalfr(c.m4_L, 1j * w)) - 1.0, 1e-3, 1e5,
                     xtol=1e-13)
        pm = 180.0 + np.degrees(np.angle(control.evalfr(c.m4_L, 1j * wgc)))
        out.check("C-M4-4.pm", "phase margin: control.margin = 180 + arg L at |L| = 1 (brentq)",
                  pm, m.pm_deg, 1e-6)
        out.check("C-M4-4.wgc", "gain crossover: control.margin = brentq", wgc, m.w_gc, 1e-8,
                  rel=True)
    wg = np.geomspace(1e-3, 1e5, 20001)
    phase = np.degrees(np.angle(c.m4_L.frequency_response(wg).complex.ravel()))
    if not np.isfinite(m.gm):
        out.check("C-M4-4.gm", "gain margin infinite: arg L stays above -180 deg on 1e-3..1e5 "
                  "rad/s (1 = yes)", 1.0, float(np.all(phase > -180.0)), 0.0)
    # C-M4-5: no finite ultimate gain for P control of the bare (mass-normalised) plant
    a1, a0 = p.c / p.m, p.k / p.m
    K = np.geomspace(1e-3, 1e9, 400)
    hurwitz = np.all([np.all(np.roots([1.0, a1, a0 + k]).real < 0) for k in K])
    if a1 > 0:  # without damping P control is marginally stable for every gain
        out.check("C-M4-5.hurwitz", "P control s^2 + (c/m) s + (k/m + K) Hurwitz for "
                  "K = 1e-3..1e9 (1 = yes)", 1.0, float(hurwitz), 0.0)
    out.check("C-M4-5.gm", "gain margin of the bare plant is infinite (1 = yes)", 1.0,
              float(not np.isfinite(c.m4_ultimate[0].Ku)), 0.0)
    # C-M4-6: ultimate gain with lag, and the reaction-curve inflection
    for u in c.m4_ultimate[1:]:
        out.check(f"C-M4-6.Ku{u.tau:g}", f"lag {u.tau:g} s: Ku from control.margin = "
                  "(1 + a1 tau)(a1 + a0 tau)/tau - a0", u.Ku_closed_form, u.Ku, 1e-8, rel=True)
        out.check(f"C-M4-6.wu{u.tau:g}", f"lag {u.tau:g} s: w_u = sqrt((a1 + a0 tau)/tau)",
                  u.wu_closed_form, u.wu, 1e-8, rel=True)
    rc = c.m4_reaction
    sig = a1 / 2
    if a0 > sig**2:
        wd = np.sqrt(a0 - sig**2)
        G0 = rig.plant(p, PlantForm.SOURCE_MASS_NORMALISED)
        step_t = 8.0 / float(np.min(-np.real(G0.poles()))) / 50000  # reaction_curve's grid
        out.check("C-M4-6.inflection", "inflection of the open-loop step = peak of the impulse "
                  "response atan(wd/sigma)/wd (tolerance: the record's step)",
                  np.arctan2(wd, sig) / wd, rc.t_inflection, step_t)
    # C-M4-7: the other plant form's characteristic polynomial
    phys = rig.plant(p, PlantForm.PHYSICAL)
    char = np.polyadd(np.polymul([p.m, p.c, p.k], [1.0, 0.0]), [p.kd, p.kp, p.ki])
    Tp = control.feedback(rig.pid(p.kp, p.ki, p.kd) * phys, 1)
    out.check("C-M4-7.poly", "physical plant: poles = roots of m s^3 + (c + kd) s^2 + (k + kp) "
              "s + ki (max |difference|, relative)", 0.0,
              np.max(np.abs(np.sort_complex(Tp.poles()) - np.sort_complex(np.roots(char))))
              / np.max(np.abs(np.roots(char))), 1e-9)
    dom = next(r for r in c.m4_rows if r.structure.startswith("PI-D"))
    out.check("C-M4-7.dom", "derivative on measurement keeps the closed-loop poles (max |diff|)",
              0.0, np.max(np.abs(np.sort_complex(dom.poles) - np.sort_complex(src.poles))), 1e-6)
    # C-M4-8: ram force
    f = c.m4_force
    scale = p.m if p.plant_form is PlantForm.SOURCE_MASS_NORMALISED else 1.0
    out.check("C-M4-8.kick", "ram force u(0+) = (kp + kd N) per metre of step (x m)",
              (p.kp + p.kd * p.derivative_filter_N) * scale, f.F0_plus_per_m, 1e-6, rel=True)
    out.check("C-M4-8.static", "ram force F(inf) = k per metre of stroke", p.k, f.F_inf_per_m,
              1e-9, rel=True)


# --------------------------------------------------------------------------- M5


def _m5(c: Computed, out) -> None:
    p = c.inp.m5
    cd = c.m5_coded
    b, ke = p.c1 + p.c2, p.k1 + p.k2
    out.check("C-M5-1.identity", "c_damp = 2 x b/(2 sqrt(k_e m_eq,code))",
              2 * b / (2 * np.sqrt(ke * cd.m_eq)), cd.zeta, 1e-12, rel=True)
    q = np.sort(np.roots([1.0, 2 * cd.zeta * cd.wn, cd.wn**2]).real)
    out.check("C-M5-1.poles", "sys_1 poles = quadratic formula (slow pole)", q[-1],
              cd.poles.max(), 1e-9, rel=True)
    out.check("C-M5-1.dc", "sys_1 DC gain = 1/Wn^2", 1 / cd.wn**2, cd.dc_gain, 1e-12, rel=True)
    for x in c.m5_cases:
        tag = f"d={x.d:g}"
        q = np.sort(np.roots([x.m_eq, x.b, x.k_e]).real)
        out.check(f"C-M5-2.{tag}.slow", f"{tag}: slow pole = quadratic formula", q[-1],
                  x.poles.max(), 1e-9, rel=True)
        out.check(f"C-M5-2.{tag}.dc", f"{tag}: final value of eta/F = 1/k_e", 1 / x.k_e,
                  x.dc_gain, 1e-12, rel=True)
        if x.zeta > 5:
            out.check(f"C-M5-2.{tag}.approx", f"{tag}: slow pole ~ -k_e/b for zeta >> 1",
                      -x.k_e / x.b, x.poles.max(), 2.0 / (4 * x.zeta**2), rel=True)
        out.check(f"C-M5-2.{tag}.magnification", f"{tag}: magnification at r = 1 = 1/(2 zeta)",
                  1 / (2 * x.zeta), float(body.magnification(1.0, x.zeta)), 1e-12, rel=True)
    corr = c.m5_cases[0]
    if cd.zeta > 5 and corr.zeta > 5:
        out.check("C-M5-3", "doubled damping of the code doubles the slow time constant "
                  "(ratio coded/corrected, pulley term ~ 0)",
                  2.0, (-1 / cd.poles.max()) / (-1 / corr.poles.max()),
                  0.01, rel=True)


# --------------------------------------------------------------------------- ride


def _ride(c: Computed, out) -> None:
    for f, v in WK_TABLE.items():
        out.check(f"ISO-Wk.{f:g}Hz", f"|W_k({f:g} Hz)| = ISO 2631-1 Table 3 value", v,
                  float(abs(iso2631.W_K.response(f))), 5e-4)
    rr = c.inp.road.random
    v = rr.realisation_speed_km_h / 3.6
    for name, ch in ride.ride_models(c.inp, v).items():
        gl = ride.rms_per_class(ch, v, rr)
        ad = ride.rms_per_class(ch, v, rr, adaptive=True)
        out.check(f"ISO-8608.quad.{name}", f"{name}: panel Gauss-Legendre a_w = adaptive "
                  "Gauss-Kronrod (21 points)", ad[0], gl[0], 1e-7, rel=True)
    dt = 1.0 / rr.realisation_fs_Hz
    for r in c.realisations:
        # the record is one period of a periodic road: its mean square is the grid sum
        # (Parseval); the first-order-hold simulation errs by about (w_hi dt)^2/12
        tol_t = max(1e-3, 2 * (2 * np.pi * r.band_hi_Hz * dt) ** 2 / 12)
        for j, q in enumerate(ride.OUTPUTS):
            if r.periodic:
                out.check(f"ISO-8608.time.{r.model}.{q}", f"{r.model} class {r.road_class} "
                          f"{r.speed_km_h:g} km/h: r.m.s. {q}, time-domain realisation = sum "
                          "over its frequency grid (Parseval; FOH error)", r.grid[j], r.time[j],
                          tol_t, rel=True)
            est = abs(r.grid[j] - r.grid_coarse[j]) / max(abs(r.grid[j]), 1e-300)
            if not r.resolves_modes:  # fewer than 4 grid lines across a resonance
                continue
            out.check(f"ISO-8608.grid.{r.model}.{q}", f"{r.model}: r.m.s. {q}, sum over the "
                      "realisation's grid (trapezoid) = PSD integral (tolerance: 3 x the "
                      "trapezoid-Simpson difference, at least 1e-3)", r.psd[j], r.grid[j],
                      max(3 * est, 1e-3), rel=True)
    gd = [iso8608.class_gd0(x) for x in ("A", "B")]
    out.check("ISO-8608.classes", "class B / class A level = 4", 4.0, gd[1] / gd[0], 1e-12)
