"""central_difference inputs: the config section parsed and checked once.

:func:`parse` turns the raw ``central_difference`` config section into the frozen
:class:`Inputs` every other module of the study takes, or raises
:class:`~vibreport.config.ConfigError` naming the full key path. It checks what
the schema cannot express: square, symmetric, definite matrices, one vector
entry per DOF, no load at an undamped natural frequency, unique case ids, step
counts within :data:`MAX_STEPS`, effective matrices that are not singular.
Only numpy is imported here (validation stays cheap).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from vibreport.config import ConfigError, Cost, check_costs

KEY = "central_difference"
#: time steps per run (t_end / dt); keeps a run within seconds. The total over all runs is
#: the cost estimate :func:`costs`, checked against ``budget.max_points``.
MAX_STEPS = 200_000


@dataclass(frozen=True)
class System:
    """The linear system and its harmonic load, SI units.

    ``M x'' + C x' + K x = F0 sin(omega t)``, ``x(0) = x0``, ``x'(0) = v0``.
    """

    M: np.ndarray  #: kg
    C: np.ndarray  #: N s/m
    K: np.ndarray  #: N/m
    F0: np.ndarray  #: N
    omega: float  #: rad/s
    x0: np.ndarray  #: m
    v0: np.ndarray  #: m/s

    @property
    def n(self) -> int:
        """Number of degrees of freedom."""
        return self.M.shape[0]

    def load(self, t: float) -> np.ndarray:
        """F(t) in N."""
        return self.F0 * np.sin(self.omega * t)

    def load_samples(self, dt: float, n_steps: int) -> np.ndarray:
        """F(t_k), k = 0..n_steps, shape (n_steps + 1, n), N."""
        t = dt * np.arange(n_steps + 1)
        return np.sin(self.omega * t)[:, None] * self.F0[None, :]


@dataclass(frozen=True)
class Case:
    """One configured run (a response figure): ``id``, time step ``dt`` and ``t_end`` (s)."""

    id: str
    dt: float
    t_end: float


@dataclass(frozen=True)
class Checks:
    """The ``checks`` section: time steps (s) of the convergence, sweep and stability runs."""

    convergence_dt: tuple[float, ...]
    sweep_dt: tuple[float, ...]
    stability_dt: tuple[float, ...]
    stability_t_end: float  #: s
    #: s, [start, end]; None: ``auto``, each run's window from the decay of its free part
    steady_state_window: tuple[float, float] | None


@dataclass(frozen=True)
class Newmark:
    """Newmark parameters of the comparison method (average acceleration: 1/2, 1/4)."""

    gamma: float
    beta: float


@dataclass(frozen=True)
class InitialCondition:
    x0: float  #: m
    v0: float  #: m/s


@dataclass(frozen=True)
class SdofCar:
    """The single-DOF free-vibration part with the car's spring and tyre."""

    m: float  #: kg (assumed)
    k_spring: float  #: N/m
    k_tyre: float  #: N/m
    zeta: tuple[float, ...]  #: damping ratios
    initial_conditions: tuple[InitialCondition, ...]
    dt: tuple[float, ...]  #: s
    t_end: float  #: s


@dataclass(frozen=True)
class Inputs:
    system: System
    cases: tuple[Case, ...]
    checks: Checks
    newmark: Newmark
    sdof_car: SdofCar


# --------------------------------------------------------------------------- checks


def _matrix(value: Any, path: str) -> np.ndarray:
    rows = [len(r) for r in value]
    if len(set(rows)) != 1 or rows[0] != len(value):
        raise ConfigError(path, value, "must be a square matrix (n lists of n numbers)")
    return np.array(value, float)


def _symmetric(A: np.ndarray, path: str, value: Any) -> None:
    if not np.allclose(A, A.T, rtol=1e-12, atol=1e-12 * max(1.0, np.abs(A).max())):
        raise ConfigError(path, value, "must be symmetric")


def _steps(dt: float, t_end: float, path: str) -> None:
    if not dt > 0:
        raise ConfigError(path, dt, "time step must be > 0 s")
    if t_end / dt > MAX_STEPS:
        raise ConfigError(path, dt, f"at most {MAX_STEPS} steps per run (t_end / dt)")


def _effective_ok(sys_: System, dt: float, gamma: float, beta: float, path: str) -> None:
    """Reject a dt for which an effective matrix (P or Newmark K_hat) is singular."""
    P = sys_.M / dt**2 + sys_.C / (2 * dt)
    K_hat = sys_.K + gamma / (beta * dt) * sys_.C + sys_.M / (beta * dt**2)
    for name, A in (("central-difference P = M/dt^2 + C/(2 dt)", P),
                    ("Newmark K_hat = K + gamma/(beta dt) C + M/(beta dt^2)", K_hat)):
        if not np.isfinite(np.linalg.cond(A)) or np.linalg.cond(A) > 1e12:
            raise ConfigError(path, dt, f"the effective matrix {name} is singular for this dt "
                                        "(with the given system.C); choose another dt or C")


def _state_eigenvalues(M: np.ndarray, C: np.ndarray, K: np.ndarray) -> np.ndarray:
    """Eigenvalues of ``[[0, I], [-M^-1 K, -M^-1 C]]`` (1/s), numpy only."""
    n = M.shape[0]
    Minv = np.linalg.inv(M)
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ K, -Minv @ C]])
    return np.linalg.eigvals(A)


def _system(cfg: dict[str, Any]) -> System:
    s, ic = cfg["system"], cfg["initial_conditions"]
    return System(M=np.array(s["M"], float), C=np.array(s["C"], float),
                  K=np.array(s["K"], float), F0=np.array(cfg["load"]["amplitude"], float),
                  omega=float(cfg["load"]["omega"]), x0=np.array(ic["x0"], float),
                  v0=np.array(ic["v0"], float))


#: mirrors of the ``auto`` window rule in :mod:`.steady_state` (kept numpy-only here)
STEADY_EPS, MAX_LEAD_STEPS, WINDOW_PERIODS, MIN_WINDOW_STEPS = 1e-6, 50_000, 10, 20


def cd_spectral_radius(M: np.ndarray, C: np.ndarray, K: np.ndarray, dt: float) -> float:
    """Spectral radius of the central-difference amplification matrix (numpy only)."""
    n = M.shape[0]
    P = M / dt**2 + C / (2 * dt)
    T, R = K - 2 * M / dt**2, M / dt**2 - C / (2 * dt)
    A = np.block([[-np.linalg.solve(P, T), -np.linalg.solve(P, R)],
                  [np.eye(n), np.zeros((n, n))]])
    return float(np.max(np.abs(np.linalg.eigvals(A))))


def steady_steps(cfg: dict[str, Any], dt: float) -> int:
    """Steps of one steady-state simulation at ``dt`` (configured or ``auto`` window).

    ``auto``: until the free part has decayed by STEADY_EPS at the central-difference rate
    (none if that takes more than MAX_LEAD_STEPS; Newmark's free part decays at the
    physical rate, no slower
    in practice), then WINDOW_PERIODS load periods.
    """
    w = cfg["checks"]["steady_state_window"]
    omega = float(cfg["load"]["omega"])
    if w != "auto":
        return int(math.ceil(float(w[1]) / dt)) + 1
    s = cfg["system"]
    M, C, K = (np.array(s[k], float) for k in ("M", "C", "K"))
    rho = cd_spectral_radius(M, C, K, dt)
    if not rho < 1.0:
        return 0
    n0 = int(math.ceil(math.log(STEADY_EPS) / math.log(rho)))
    if n0 > MAX_LEAD_STEPS:
        return 0  # not simulated: the free part cannot decay within the budget
    return max(n0, 0) + max(int(math.ceil(WINDOW_PERIODS * 2 * math.pi / omega / dt)),
                            MIN_WINDOW_STEPS) + 1


def costs(cfg: dict[str, Any]) -> list[Cost]:
    """Cost estimate of every size a user can set: time steps x DOF over all runs.

    Cases (central difference, Newmark, exact: 3 runs each), the convergence
    runs, the dt sweep (to the end of the steady-state window, two methods), the
    stability runs and the single-DOF car runs (zeta x starts x dt). Each run
    is also bounded by MAX_STEPS.
    """
    p, chk, car = KEY, cfg["checks"], cfg["sdof_car"]
    n = len(cfg["system"]["M"])
    t_conv = max(c["t_end"] for c in cfg["cases"])

    def steps(dts, t_end):
        return sum(t_end / dt + 1 for dt in dts)

    conv, sweep = chk["convergence_dt"], chk["sweep_dt"]
    return [
        Cost(f"{p}.cases", cfg["cases"],
             3 * n * sum(c["t_end"] / c["dt"] + 1 for c in cfg["cases"])),
        Cost(f"{p}.checks.convergence_dt[{conv.index(min(conv))}]", min(conv),
             n * steps(conv, t_conv), "inverse"),
        Cost(f"{p}.checks.steady_state_window", chk["steady_state_window"],
             2 * n * sum(steady_steps(cfg, dt)
                         for dt in sorted({*sweep, *(c["dt"] for c in cfg["cases"])}))),
        Cost(f"{p}.checks.stability_t_end", chk["stability_t_end"],
             n * steps(chk["stability_dt"], chk["stability_t_end"])),
        Cost(f"{p}.sdof_car.t_end", car["t_end"],
             len(car["zeta"]) * len(car["initial_conditions"]) * steps(car["dt"], car["t_end"])),
    ]


def parse(cfg: dict[str, Any]) -> Inputs:
    """The typed inputs of a ``central_difference`` section; :class:`ConfigError` if unusable."""
    p = KEY
    s = cfg["system"]
    M = _matrix(s["M"], f"{p}.system.M")
    n = M.shape[0]
    for name in ("C", "K"):
        A = _matrix(s[name], f"{p}.system.{name}")
        if A.shape != (n, n):
            raise ConfigError(f"{p}.system.{name}", s[name], f"must be {n}x{n} like system.M")
    C, K = np.array(s["C"], float), np.array(s["K"], float)
    _symmetric(M, f"{p}.system.M", s["M"])
    if np.linalg.eigvalsh(M).min() <= 0:
        raise ConfigError(f"{p}.system.M", s["M"], "must be positive definite")
    _symmetric(C, f"{p}.system.C", s["C"])
    if np.linalg.eigvalsh(C).min() < -1e-12 * max(1.0, np.abs(C).max()):
        raise ConfigError(f"{p}.system.C", s["C"], "must be positive semidefinite (a "
                          "negative damping makes the response grow: no steady state)")
    _symmetric(K, f"{p}.system.K", s["K"])
    if np.linalg.eigvalsh(K).min() < -1e-12 * max(1.0, np.abs(K).max()):
        raise ConfigError(f"{p}.system.K", s["K"], "must be positive semidefinite")
    for key, value in (("load.amplitude", cfg["load"]["amplitude"]),
                       ("initial_conditions.x0", cfg["initial_conditions"]["x0"]),
                       ("initial_conditions.v0", cfg["initial_conditions"]["v0"])):
        if len(value) != n:
            raise ConfigError(f"{p}.{key}", value, f"must have {n} entries, one per DOF")
    sys_ = _system(cfg)
    lam = _state_eigenvalues(M, C, K)
    if np.min(np.abs(lam - 1j * sys_.omega)) < 1e-9 * max(1.0, sys_.omega):
        raise ConfigError(f"{p}.load.omega", sys_.omega,
                          "must not equal an undamped natural frequency (no steady state)")

    nm = cfg["comparison_methods"]["newmark_average_acceleration"]
    gamma, beta = float(nm["gamma"]), float(nm["beta"])
    ids = set()
    for i, case in enumerate(cfg["cases"]):
        cp = f"{p}.cases[{i}]"
        if case["id"] in ids:
            raise ConfigError(f"{cp}.id", case["id"], "case ids must be unique")
        ids.add(case["id"])
        _steps(case["dt"], case["t_end"], f"{cp}.dt")
        if case["t_end"] < case["dt"]:
            raise ConfigError(f"{cp}.t_end", case["t_end"], f"must be >= dt = {case['dt']} s")
        _effective_ok(sys_, case["dt"], gamma, beta, f"{cp}.dt")

    chk = cfg["checks"]
    t_conv = max(c["t_end"] for c in cfg["cases"])
    for j, dt in enumerate(chk["convergence_dt"]):
        if dt > t_conv / 2:
            raise ConfigError(f"{p}.checks.convergence_dt[{j}]", dt,
                              f"must be <= half the longest case ({t_conv} s)")
    w2 = np.linalg.eigvals(np.linalg.solve(M, K)).real.max()
    dt_crit = 2.0 / math.sqrt(w2) if w2 > 0 else math.inf
    for j, dt in enumerate(chk["convergence_dt"]):
        if not dt < dt_crit:
            raise ConfigError(f"{p}.checks.convergence_dt[{j}]", dt,
                              f"must be below the stability limit 2/omega_max = {dt_crit:.6g} s "
                              "of the system (an order cannot be fitted to an unstable run)")
    for name, t_end in (("convergence_dt", t_conv), ("sweep_dt", t_conv),
                        ("stability_dt", chk["stability_t_end"])):
        for j, dt in enumerate(chk[name]):
            _steps(dt, t_end, f"{p}.checks.{name}[{j}]")
            _effective_ok(sys_, dt, gamma, beta, f"{p}.checks.{name}[{j}]")
    for j, dt in enumerate(chk["stability_dt"]):
        if chk["stability_t_end"] < 20 * dt:
            raise ConfigError(f"{p}.checks.stability_t_end", chk["stability_t_end"],
                              f"must be >= 20 steps of stability_dt[{j}] = {dt} s")
    window = None
    if chk["steady_state_window"] != "auto":
        t0, t1 = chk["steady_state_window"]
        period = 2 * math.pi / sys_.omega
        if not t1 - t0 >= period:
            raise ConfigError(f"{p}.checks.steady_state_window", chk["steady_state_window"],
                              f"must be [start, end] with end - start >= one load period "
                              f"({period:.4g} s), or auto")
        if t1 / min(chk["sweep_dt"] + [c["dt"] for c in cfg["cases"]]) > MAX_STEPS:
            raise ConfigError(f"{p}.checks.steady_state_window", chk["steady_state_window"],
                              f"end / smallest dt must be <= {MAX_STEPS} steps")
        window = (float(t0), float(t1))

    car = cfg["sdof_car"]
    dt_car = 2.0 / math.sqrt(car["k_spring"] / car["m"])
    for j, dt in enumerate(car["dt"]):
        _steps(dt, car["t_end"], f"{p}.sdof_car.dt[{j}]")
        if dt > car["t_end"] / 2:
            raise ConfigError(f"{p}.sdof_car.dt[{j}]", dt, "must be <= sdof_car.t_end / 2")
        if not dt < dt_car:
            raise ConfigError(f"{p}.sdof_car.dt[{j}]", dt,
                              f"must be below the stability limit 2/omega_n = {dt_car:.6g} s of "
                              "the car (an order cannot be fitted to an unstable run)")
    check_costs(costs(cfg), cfg["budget"]["max_points"], f"{p}.budget.max_points",
                what="points")

    def floats(values) -> tuple[float, ...]:
        return tuple(float(v) for v in values)

    return Inputs(
        system=sys_,
        cases=tuple(Case(str(c["id"]), float(c["dt"]), float(c["t_end"])) for c in cfg["cases"]),
        checks=Checks(floats(chk["convergence_dt"]), floats(chk["sweep_dt"]),
                      floats(chk["stability_dt"]), float(chk["stability_t_end"]),
                      window),
        newmark=Newmark(gamma, beta),
        sdof_car=SdofCar(
            m=float(car["m"]), k_spring=float(car["k_spring"]), k_tyre=float(car["k_tyre"]),
            zeta=floats(car["zeta"]),
            initial_conditions=tuple(InitialCondition(float(ic["x0"]), float(ic["v0"]))
                                     for ic in car["initial_conditions"]),
            dt=floats(car["dt"]), t_end=float(car["t_end"])),
    )
