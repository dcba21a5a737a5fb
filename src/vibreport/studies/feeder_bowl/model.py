"""The feeder_bowl model: torsional 1-DOF bowl on leaf-spring plates, and the plate-set search.

Part of the ``feeder_bowl`` study (see :mod:`vibreport.studies.feeder_bowl`). SI units
throughout: rad, s, N, m, Pa, kg.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from itertools import product
from typing import Any

from vibreport.numerics import air_damping, plates, sdof

from .inputs import Inputs

INERTIA_FACTORS = {"solid_disc": 0.5, "thin_ring": 1.0}  #: I_O / (m R^2)


# ============================================================================ model


@dataclass(frozen=True)
class Params:
    """The physical inputs of the lumped torsional model, SI units.

    Attributes
    ----------
    m : float
        Bowl mass, kg.
    R : float
        Bowl radius = radius of the plate attachment, m.
    inertia_factor : float
        ``I_O / (m R^2)`` (0.5 for a solid disc).
    E : float
        Young's modulus of the plates, Pa.
    l, b : float
        Free length and width of a plate, m.
    t1, t2 : float
        Thickness of a thick and of a thin plate, m.
    boundary : str
        ``cantilever`` or ``fixed_guided``.
    amplitude : float
        The source's ``F0`` (20 000), N m or N according to ``amplitude_kind``.
    amplitude_kind : str
        ``moment``: ``M_0 = amplitude``; ``force``: ``M_0 = amplitude * R``.
    f : float
        Drive frequency, Hz.
    c_air : float
        Air-damping coefficient used as torsional, N m s/rad (as in the source code).
    theta_max : float
        Allowed angular amplitude, rad.
    """

    m: float
    R: float
    inertia_factor: float
    E: float
    l: float
    b: float
    t1: float
    t2: float
    boundary: str
    amplitude: float
    amplitude_kind: str
    f: float
    c_air: float
    theta_max: float

    @property
    def I_O(self) -> float:
        """Mass moment of inertia about the bowl axis (the code's ``meq``), kg m^2."""
        return self.inertia_factor * self.m * self.R**2

    @property
    def omega(self) -> float:
        """Drive circular frequency, rad/s."""
        return 2.0 * math.pi * self.f

    @property
    def M0(self) -> float:
        """Excitation moment amplitude, N m."""
        return self.amplitude if self.amplitude_kind == "moment" else self.amplitude * self.R

    @property
    def k1(self) -> float:
        """Tip stiffness of one thick plate, N/m."""
        return plates.plate_stiffness(self.E, self.b, self.t1, self.l, self.boundary)

    @property
    def k2(self) -> float:
        """Tip stiffness of one thin plate, N/m."""
        return plates.plate_stiffness(self.E, self.b, self.t2, self.l, self.boundary)


def source_code_air_damping(mu: float, d: float, h: float, l1: float) -> float:
    """The source code's air-damping formula (eq. 2 as coded), N s as written.

    ``pi mu d^2 (l1 - h) / (2 d) + pi mu d^3 / (32 h)``: its units are Pa s m^2 = N s,
    neither torsional nor translational; the source uses it as torsional.
    """
    return math.pi * mu * d**2 * (l1 - h) / (2.0 * d) + math.pi * mu * d**3 / (32.0 * h)


def air_damping_variants(inp: Inputs, omega: float) -> dict[str, float]:
    """Torsional air-damping coefficients of the three formulas, N m s/rad.

    ``source_code`` (as coded, units inconsistent), ``couette`` (dimensionally
    consistent, with the bowl diameter D as the code's comments say) and
    ``stokes_layer`` (oscillating boundary layer at ``omega``, in rad/s, over the
    bottom disc and a side wall of height ``l1 - h``).
    """
    a = inp.air_damping
    mu, d, h, l1 = a.viscosity_Pa_s, a.d_m, a.h_m, a.l1_m
    D = inp.bowl.diameter_m
    rho = inp.assumed_not_from_source.air_density_kg_m3
    return {
        "source_code": source_code_air_damping(mu, d, h, l1),
        "couette": (air_damping.couette_cylinder(mu, D, l1 - h, d)
                    + air_damping.couette_disc(mu, D, h)),
        "stokes_layer": air_damping.stokes_layer(mu, rho, omega, D, l1 - h),
    }


def params_of(inp: Inputs) -> Params:
    """The model parameters of the typed inputs."""
    bowl, pl, ex = inp.bowl, inp.plates, inp.excitation
    omega = 2.0 * math.pi * ex.frequency_Hz
    return Params(
        m=bowl.mass_kg, R=bowl.radius_m,
        inertia_factor=INERTIA_FACTORS[bowl.inertia_model],
        E=pl.youngs_modulus_Pa, l=pl.length_m, b=pl.width_m,
        t1=pl.types["thick"].thickness_m, t2=pl.types["thin"].thickness_m,
        boundary=str(pl.boundary_condition),
        amplitude=ex.amplitude, amplitude_kind=str(ex.amplitude_kind), f=ex.frequency_Hz,
        c_air=air_damping_variants(inp, omega)[inp.air_damping.formula],
        theta_max=inp.constraint.theta_max_rad,
    )


@dataclass(frozen=True)
class PlateSet:
    """Response of one plate set at the drive frequency (undamped unless stated).

    Attributes
    ----------
    n_thick, n_thin : int
        Plates fitted.
    k_total : float
        Total translational stiffness ``k_T``, N/m.
    k_eq : float
        Torsional stiffness ``k_T R^2``, N m/rad.
    omega_n : float
        Natural circular frequency, rad/s.
    beta : float
        Frequency ratio ``omega / omega_n``.
    zeta_air : float
        Air-damping ratio (the source's formula unless configured otherwise).
    theta : float
        Undamped steady amplitude (source eq. 14), rad (``inf`` at resonance).
    theta_air : float
        Steady amplitude with air damping, rad.
    phase_air : float
        Phase lag with air damping, rad.
    sigma_thick, sigma_thin : float
        Bending stress amplitude of a thick / thin plate at ``R theta``, Pa.
    """

    n_thick: int
    n_thin: int
    k_total: float
    k_eq: float
    omega_n: float
    beta: float
    zeta_air: float
    theta: float
    theta_air: float
    phase_air: float
    sigma_thick: float
    sigma_thin: float
    theta_max: float

    @property
    def f_n(self) -> float:
        """Natural frequency, Hz."""
        return self.omega_n / (2.0 * math.pi)

    @property
    def daf(self) -> float:
        """Dynamic amplification ``1 / |1 - beta^2|``."""
        return _safe_div(1.0, abs(1.0 - self.beta**2))

    @property
    def within_limit(self) -> bool:
        """Steady amplitude within the gap limit."""
        return bool(self.theta <= self.theta_max)

    @property
    def margin(self) -> float:
        """Margin to the limit ``(theta_max - Theta) / theta_max`` (negative: exceeded)."""
        return (self.theta_max - self.theta) / self.theta_max

    @property
    def above_resonance(self) -> bool:
        return bool(self.beta > 1.0)

    @property
    def stress_max(self) -> float:
        """Largest plate stress of the set (thick plates when fitted), Pa."""
        return self.sigma_thick if self.n_thick > 0 else self.sigma_thin

    @property
    def label(self) -> str:
        return f"{self.n_thick}+{self.n_thin}"


def _safe_div(a: float, b: float) -> float:
    return math.inf if b == 0.0 else a / b


def evaluate(p: Params, n_thick: int, n_thin: int) -> PlateSet:
    """Stiffness, natural frequency, amplitude and plate stress of one plate set.

    Parameters
    ----------
    p : Params
        Model parameters.
    n_thick, n_thin : int
        Plates fitted (not both zero).
    """
    k_total = n_thick * p.k1 + n_thin * p.k2
    k_eq = k_total * p.R**2
    omega_n = sdof.natural_frequency(p.I_O, k_eq)
    beta = p.omega / omega_n
    zeta = sdof.damping_ratio(p.I_O, p.c_air, k_eq)
    theta = _safe_div(p.M0 / k_eq, abs(1.0 - beta**2))  # source eq. (14), undamped
    theta_air, lag = sdof.harmonic_steady_state(p.I_O, p.c_air, k_eq, p.M0, p.omega)
    delta = p.R * theta
    return PlateSet(
        n_thick=n_thick, n_thin=n_thin, k_total=k_total, k_eq=k_eq, omega_n=omega_n,
        beta=beta, zeta_air=zeta, theta=theta, theta_air=theta_air, phase_air=-lag,
        sigma_thick=float(plates.tip_stress(p.E, p.t1, p.l, delta, p.boundary)),
        sigma_thin=float(plates.tip_stress(p.E, p.t2, p.l, delta, p.boundary)),
        theta_max=p.theta_max,
    )


def damped_amplitude(s: PlateSet, M0: float, zeta: float) -> float:
    """Steady amplitude with damping ratio ``zeta``, rad (the damped form of eq. 14)."""
    return (M0 / s.k_eq) / math.hypot(1.0 - s.beta**2, 2.0 * zeta * s.beta)


def damping_reduction(beta: float, zeta: float) -> float:
    """Relative amplitude change ``1 - Theta_d / Theta`` from damping ``zeta``, accurately.

    ``Theta_d / Theta = 1 / sqrt(1 + x)``, ``x = (2 zeta beta)^2 / (1 - beta^2)^2``;
    computed as ``-expm1(-log1p(x)/2)`` so that values far below machine epsilon
    survive (about ``x/2`` for small ``x``).
    """
    x = (2.0 * zeta * beta) ** 2 / (1.0 - beta**2) ** 2
    return -math.expm1(-0.5 * math.log1p(x))


# ============================================================================ search


@dataclass(frozen=True)
class SearchResult:
    """Every plate set of the search, and the sets the objective picks.

    ``best``: largest feasible ``Theta``; ``best_below``: the same among sets below
    resonance; ``best_margin``: largest ``Theta`` with at least the design margin.
    Each is ``None`` when no set qualifies.
    """

    sets: tuple[PlateSet, ...]
    best: PlateSet | None
    best_below: PlateSet | None
    best_margin: PlateSet | None


def search(p: Params, n_thick_range, n_thin_range, *, design_margin: float = 0.0,
           include_above_resonance: bool = True) -> SearchResult:
    """Evaluate every plate set in the (inclusive) count ranges, excluding (0, 0).

    Parameters
    ----------
    p : Params
        Model parameters.
    n_thick_range, n_thin_range : (int, int)
        Inclusive ranges of plate counts.
    design_margin : float
        Required margin ``(theta_max - Theta)/theta_max`` for ``best_margin``.
    include_above_resonance : bool
        Let sets with ``beta > 1`` be chosen. They are evaluated (and shown in the
        figures) either way; the configurations table drops them when this is false.
    """
    sets = []
    for n1, n2 in product(range(n_thick_range[1], n_thick_range[0] - 1, -1),
                          range(n_thin_range[1], n_thin_range[0] - 1, -1)):
        if n1 == 0 and n2 == 0:
            continue
        sets.append(evaluate(p, n1, n2))

    def pick(cands):
        cands = [s for s in cands if math.isfinite(s.theta)]
        return max(cands, key=lambda s: s.theta) if cands else None

    feasible = [s for s in sets if s.within_limit
                and (include_above_resonance or not s.above_resonance)]
    return SearchResult(
        sets=tuple(sets), best=pick(feasible),
        best_below=pick([s for s in feasible if not s.above_resonance]),
        best_margin=pick([s for s in feasible if s.margin >= design_margin]),
    )


def find_set(sets, n_thick: int, n_thin: int) -> PlateSet | None:
    """The set with these counts, or ``None``."""
    return next((s for s in sets if (s.n_thick, s.n_thin) == (n_thick, n_thin)), None)


# ============================================================================ robustness

#: inputs of the elasticity (tornado) analysis: Params field, label
SENSITIVITY_INPUTS = (
    ("t1", "thick-plate thickness t1"), ("t2", "thin-plate thickness t2"),
    ("l", "plate length l"), ("E", "Young's modulus E"), ("b", "plate width b"),
    ("R", "radius R"), ("f", "drive frequency f"), ("m", "bowl mass m"),
    ("amplitude", "excitation amplitude F0"),
)


def theta_of(p: Params, n_thick: int, n_thin: int) -> float:
    """Undamped steady amplitude of one set, rad."""
    return evaluate(p, n_thick, n_thin).theta


def error_to_limit(p: Params, field: str, n_thick: int, n_thin: int,
                   max_error: float = 0.5) -> float:
    """The smallest relative error in input ``field`` (either sign, at most ``max_error``)
    that brings the set's ``Theta`` to ``theta_max``: a scan of the relative error on a
    geometric grid in both directions, the first crossing refined with ``brentq``. NaN if no
    error within ``max_error`` reaches the limit; 0 if the set is already over it."""
    from scipy.optimize import brentq

    x = getattr(p, field)

    def g(e: float) -> float:
        return theta_of(replace(p, **{field: x * (1 + e)}), n_thick, n_thin) - p.theta_max

    if g(0.0) >= 0:
        return 0.0
    grid = [0.0] + [max_error * 10.0 ** (-k / 40) for k in range(240, -1, -1)]
    best = math.nan
    for sign in (1.0, -1.0):
        for a, b in zip(grid[:-1], grid[1:], strict=True):
            if g(sign * b) >= 0:
                e = brentq(lambda v: g(sign * v), a, b, xtol=1e-14, rtol=1e-12)
                best = e if not math.isfinite(best) else min(best, e)
                break
    return best


def elasticity(p: Params, field: str, n_thick: int, n_thin: int, h: float = 1e-6) -> float:
    """``d ln Theta / d ln x`` for the Params field ``x``, by central differences in ``ln x``."""
    x = getattr(p, field)
    up = theta_of(replace(p, **{field: x * math.exp(h)}), n_thick, n_thin)
    dn = theta_of(replace(p, **{field: x * math.exp(-h)}), n_thick, n_thin)
    return (math.log(up) - math.log(dn)) / (2.0 * h)


def drive_frequency_at_limit(p: Params, s: PlateSet) -> float:
    """Drive frequency at which the set's undamped amplitude reaches ``theta_max``, Hz.

    Below resonance ``Theta`` rises with ``omega`` and reaches the limit at
    ``omega^2 = (k_eq - M_0/theta_max) / I_O`` (0 if already exceeded statically);
    above resonance it falls as ``omega`` rises, and the limit is met again
    going down at ``omega^2 = (k_eq + M_0/theta_max) / I_O``. ``M_0`` does not depend
    on the frequency in either reading.
    """
    sign = 1.0 if s.above_resonance else -1.0
    w2 = (s.k_eq + sign * p.M0 / p.theta_max) / p.I_O
    return math.sqrt(max(w2, 0.0)) / (2.0 * math.pi)


def added_mass_at_limit(p: Params, s: PlateSet) -> float:
    """Part mass (distributed like the bowl) that brings ``Theta`` to ``theta_max``, kg.

    Below resonance extra inertia raises ``Theta``; the limit is reached at
    ``I_O' = (k_eq - M_0/theta_max) / omega^2``. Above resonance extra mass lowers
    ``Theta`` (``inf``: no mass reaches the limit).
    """
    if s.above_resonance:
        return math.inf
    I_lim = (s.k_eq - p.M0 / p.theta_max) / p.omega**2
    return I_lim / (p.inertia_factor * p.R**2) - p.m


# ============================================================================ labels


def amplitude_label(p: Params) -> str:
    """How the excitation amplitude is applied, for every table and plot."""
    if p.amplitude_kind == "moment":
        return (f"M0 = {p.M0:.6g} N m (the source's F0, applied as a moment as in the source "
                "code)")
    return (f"M0 = F0 R = {p.amplitude:.6g} N x {p.R:.6g} m = {p.M0:.6g} N m (force reading of "
            "the source's F0: sensitivity case)")


def set_summary(s: PlateSet) -> dict[str, Any]:
    """The scalars of one set for the template."""
    return {"label": s.label, "n_thick": s.n_thick, "n_thin": s.n_thin,
            "k_total_N_m": s.k_total, "k_eq_N_m_rad": s.k_eq, "omega_n_rad_s": s.omega_n,
            "f_n_Hz": s.f_n, "beta": s.beta, "zeta_air": s.zeta_air, "theta_rad": s.theta,
            "margin": s.margin, "within_limit": s.within_limit,
            "sigma_thick_MPa": s.sigma_thick / 1e6, "sigma_thin_MPa": s.sigma_thin / 1e6,
            "above_resonance": s.above_resonance}
