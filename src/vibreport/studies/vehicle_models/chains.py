"""Matrix models driven by the road: M2a pitch-bounce, M2b quarter car, M3 quarter car + seat.

Each model is ``M q'' + C q' + K q = Kr u + Cr u'`` with road inputs ``u`` (one
wheel, or front and rear wheel for M2a). Undamped modes by ``scipy.linalg.eigh(K, M)``,
damped poles from the first-order form, frequency responses by a stacked solve of
``(K - w^2 M + j w C) X = (Kr + j w Cr) u``, time responses by exact modal FOH simulation, LSODA as the check. SI units.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from scipy.linalg import eigh
from scipy.optimize import minimize_scalar

from vibreport.numerics import mck_ode

from .inputs import M3, Bump, M2a, M2b

G_STD = 9.81


@dataclass(frozen=True)
class Chain:
    """A linear road-driven model; ``tyre`` = (dof, k, c) of the tyre, or None."""

    name: str
    dofs: tuple[str, ...]
    M: np.ndarray
    C: np.ndarray
    K: np.ndarray
    Kr: np.ndarray  # (n, n_in)
    Cr: np.ndarray
    delays: tuple[float, ...] = (0.0,)  # input delays relative to the first wheel, s
    tyre: tuple[int, float, float] | None = None
    body_dof: int = 0  # dof whose acceleration is the ride metric
    travel: tuple[int, int] | None = None  # (upper, lower) dofs of the suspension travel
    axle: tuple[tuple[float, ...], float, float] | None = None  # M2a front point, k_f, c_f

    def state_matrix(self) -> np.ndarray:
        n = len(self.dofs)
        Minv = np.linalg.inv(self.M)
        return np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ self.K, -Minv @ self.C]])


def quarter_car(p: M2b) -> Chain:
    M = np.diag([p.m1, p.m2])
    C = np.array([[p.c1 + p.c2, -p.c2], [-p.c2, p.c2]])
    K = np.array([[p.k1 + p.k2, -p.k2], [-p.k2, p.k2]])
    return Chain("m2b", ("x1 unsprung", "x2 sprung"), M, C, K, np.array([[p.k1], [0.0]]),
                 np.array([[p.c1], [0.0]]), tyre=(0, p.k1, p.c1), body_dof=1, travel=(1, 0))


def seat_car(p: M3, k2: float) -> Chain:
    M = np.diag([p.m1, p.m2, p.m3])
    C = np.array([[p.c1 + p.c2, -p.c2, 0], [-p.c2, p.c2 + p.c3, -p.c3], [0, -p.c3, p.c3]])
    K = np.array([[p.k1 + k2, -k2, 0], [-k2, k2 + p.k3, -p.k3], [0, -p.k3, p.k3]])
    return Chain("m3", ("x1 unsprung", "x2 sprung", "x3 seat"), M, C, K,
                 np.array([[p.k1], [0.0], [0.0]]), np.array([[p.c1], [0.0], [0.0]]),
                 tyre=(0, p.k1, p.c1), body_dof=2, travel=(1, 0))


def pitch_bounce(p: M2a, *, road_damping: bool = False, speed: float | None = None) -> Chain:
    """Bounce z and pitch theta (front down positive); ``speed`` (m/s) sets the rear delay."""
    lf, lr = p.l_f, p.l_r
    cf, cr = (p.c_f_road, p.c_r_road) if road_damping else (p.c_f, p.c_r)
    M = np.diag([p.m, p.J])
    K = np.array([[p.k_f + p.k_r, p.k_r * lr - p.k_f * lf],
                  [p.k_r * lr - p.k_f * lf, p.k_f * lf**2 + p.k_r * lr**2]])
    C = np.array([[cf + cr, cr * lr - cf * lf], [cr * lr - cf * lf, cf * lf**2 + cr * lr**2]])
    Kr = np.array([[p.k_f, p.k_r], [-p.k_f * lf, p.k_r * lr]])
    Cr = np.array([[cf, cr], [-cf * lf, cr * lr]])
    delays = (0.0, p.wheelbase / speed) if speed else (0.0, 0.0)
    return Chain("m2a", ("z heave", "theta pitch"), M, C, K, Kr, Cr, delays=delays, body_dof=0,
                 axle=((1.0, -lf), p.k_f, cf))


# --------------------------------------------------------------------------- modes


@dataclass(frozen=True)
class Modes:
    omega: np.ndarray  # undamped, rad/s, ascending
    shapes: np.ndarray  # columns, normalised to max |.| = 1 (largest entry positive)
    phi_mass: np.ndarray  # mass-normalised eigenvectors
    damped_omega: np.ndarray  # |lambda| of the damped poles, matched by order
    zeta: np.ndarray


def normalise(v: np.ndarray) -> np.ndarray:
    i = int(np.argmax(np.abs(v)))
    return v / v[i]


def modes(ch: Chain) -> Modes:
    w2, phi = eigh(ch.K, ch.M)
    omega = np.sqrt(w2)
    shapes = np.column_stack([normalise(phi[:, i]) for i in range(len(omega))])
    lam = np.linalg.eigvals(ch.state_matrix())
    if np.allclose(ch.C, 0):
        dw, z = omega.copy(), np.zeros_like(omega)
    else:
        up = lam[lam.imag > 1e-12]
        up = up[np.argsort(np.abs(up))]
        dw = np.abs(up)
        z = -up.real / np.abs(up)
        if len(up) != len(omega):  # an overdamped mode: no damped frequency; the damping
            # ratio of each undamped mode from the modal damping phi' C phi / (2 w)
            dw = np.full_like(omega, np.nan)
            z = np.array([phi[:, i] @ ch.C @ phi[:, i] / (2 * omega[i])
                          for i in range(len(omega))])
    return Modes(omega=omega, shapes=shapes, phi_mass=phi, damped_omega=dw, zeta=z)


def char_poly_roots(ch: Chain) -> np.ndarray:
    """Roots ``w^2`` of ``det(K - w^2 M) = 0`` by exact polynomial interpolation of det."""
    n = len(ch.dofs)
    scale = np.trace(ch.K) / np.trace(ch.M)
    lam = scale * np.arange(n + 1, dtype=float)
    dets = [np.linalg.det(ch.K - x * ch.M) for x in lam]
    coef = np.polyfit(lam / scale, dets, n)
    return np.sort(np.roots(coef).real) * scale


def det_relative(ch: Chain, w: float) -> float:
    """``det(K - w^2 M)`` relative to the product of the diagonal stiffnesses."""
    return float(np.linalg.det(ch.K - w**2 * ch.M) / np.prod(np.diag(ch.K)))


# --------------------------------------------------------------------------- frequency domain


def frf(ch: Chain, omega) -> np.ndarray:
    """``X(j w)`` per metre of road, shape (n_w, n_dof); rear wheels delayed by ``delays``."""
    w = np.atleast_1d(np.asarray(omega, dtype=float))
    D = (ch.K[None] - (w**2)[:, None, None] * ch.M[None] + 1j * w[:, None, None] * ch.C[None])
    u = np.exp(-1j * np.outer(w, ch.delays))  # (n_w, n_in)
    rhs = np.einsum("ij,wj->wi", ch.Kr, u) + 1j * w[:, None] * np.einsum("ij,wj->wi", ch.Cr, u)
    return np.linalg.solve(D, rhs[..., None])[..., 0]


def outputs(ch: Chain, omega) -> dict[str, np.ndarray]:
    """Ride outputs per metre of road: body acceleration, travel, tyre deflection and force."""
    w = np.atleast_1d(np.asarray(omega, dtype=float))
    X = frf(ch, w)
    out = {"body_acc": -(w**2) * X[:, ch.body_dof]}
    if ch.travel is not None:
        out["travel"] = X[:, ch.travel[0]] - X[:, ch.travel[1]]
    if ch.tyre is not None:
        dof, k, c = ch.tyre
        defl = X[:, dof] - 1.0
        out["tyre_deflection"] = defl
        out["tyre_force"] = -(k + 1j * w * c) * defl  # k (y - x1) + c (y' - x1')
    elif ch.axle is not None:  # pitch-bounce: front axle point against the front road input
        a, k, c = ch.axle
        defl = X @ np.asarray(a) - 1.0
        out["travel"] = defl
        out["tyre_deflection"] = defl
        out["tyre_force"] = -(k + 1j * w * c) * defl
    return out


def peak_gain(ch: Chain, dof: int, w_lo: float, w_hi: float, n: int = 4000
              ) -> tuple[float, float]:
    """Maximum of ``|X_dof/Y|`` over ``[w_lo, w_hi]`` rad/s: (value, omega)."""
    w = np.geomspace(w_lo, w_hi, n)
    mag = np.abs(frf(ch, w)[:, dof])
    i = int(np.argmax(mag))
    lo, hi = w[max(i - 1, 0)], w[min(i + 1, n - 1)]
    res = minimize_scalar(lambda x: -abs(frf(ch, x)[0, dof]), bounds=(lo, hi),
                          method="bounded", options={"xatol": 1e-10})
    return float(-res.fun), float(res.x)


# --------------------------------------------------------------------------- time domain


def simulate(ch: Chain, road, road_dot, t_eval: np.ndarray, t_breaks=(), *,
             method: str = "modal") -> dict[str, np.ndarray]:
    """Response from rest on the uniform grid ``t_eval``.

    ``method="modal"``: exact for inputs linear between samples (first-order hold),
    by modal decomposition (:func:`vibreport.numerics.lti_modal.simulate`);
    ``method="ode"``: LSODA (rtol 1e-10) of the M, C, K form
    (:func:`vibreport.numerics.mck_ode.integrate`), the second method of the checks. ``road(t)``, ``road_dot(t)`` give the first wheel's
    input; later wheels are delayed.
    """
    n = len(ch.dofs)
    Minv = np.linalg.inv(ch.M)
    d = np.asarray(ch.delays)

    def u_of(t):
        tt = np.atleast_1d(t)[None, :] - d[:, None]
        return road(tt), road_dot(tt)

    if method == "modal":
        from vibreport.numerics.lti_modal import simulate as lti_simulate

        u, ud = u_of(t_eval)
        m = ch.Kr.shape[1]
        B = np.vstack([np.zeros((n, 2 * m)), Minv @ np.hstack([ch.Kr, ch.Cr])])
        X = lti_simulate(ch.state_matrix(), B, np.eye(2 * n), np.zeros((2 * n, 2 * m)),
                         np.vstack([u, ud]), float(t_eval[1] - t_eval[0]))
        return _history(ch, Minv, t_eval, X, u, ud)

    def force(t):
        tt = t - d
        return ch.Kr @ road(tt) + ch.Cr @ road_dot(tt)

    x, xd = mck_ode.integrate(ch.M, ch.C, ch.K, force, t_eval, t_breaks=t_breaks)
    X = np.vstack([x, xd])
    u, ud = u_of(t_eval)
    return _history(ch, Minv, t_eval, X, u, ud)


def _history(ch: Chain, Minv, t_eval, X, u, ud) -> dict[str, np.ndarray]:
    n = len(ch.dofs)
    F = ch.Kr @ u + ch.Cr @ ud
    acc = Minv @ (F - ch.C @ X[n:] - ch.K @ X[:n])
    out = {"t": t_eval, "x": X[:n], "v": X[n:], "a": acc, "y": u[0], "yd": ud[0]}
    if ch.tyre is not None:
        dof, k, c = ch.tyre
        out["tyre_force_dyn"] = k * (u[0] - X[dof]) + c * (ud[0] - X[n + dof])
    return out


def bump_road(b: Bump, v: float):
    """1 - cos bump of height h and length L crossed at ``v`` m/s: (y(t), y'(t), duration)."""
    T = b.length / v
    w = 2 * np.pi / T

    def y(t):
        t = np.asarray(t, dtype=float)
        return np.where((t >= 0) & (t <= T), b.height / 2 * (1 - np.cos(w * t)), 0.0)

    def yd(t):
        t = np.asarray(t, dtype=float)
        return np.where((t >= 0) & (t <= T), b.height / 2 * w * np.sin(w * t), 0.0)

    return y, yd, T


def static_load(ch: Chain, g: float) -> float:
    """Static tyre load (N) of a quarter-car model: total mass times g."""
    return float(np.trace(ch.M) * g)


@dataclass(frozen=True)
class BumpResult:
    speed_km_h: float
    peak_body_acc: float
    max_travel: float
    min_tyre_force_dyn: float
    static_load: float
    lift_off: bool
    t_lift_off: float  # first time of F_t < 0 (nan without lift-off)
    history: dict
    min_contact_force: float = float("nan")  # static + dynamic, N
    lift_off_duration: float = 0.0  # total time with F_t < 0, s
    peak_acc_before_lift_off: float = float("nan")  # max |body acc| before lift-off
    t_peak_acc: float = float("nan")  # time of the overall peak body acceleration


def bump_response(ch: Chain, b: Bump, v_kmh: float, g: float, *, method: str = "modal"
                  ) -> BumpResult:
    v = v_kmh / 3.6
    y, yd, T = bump_road(b, v)
    t = np.arange(0.0, b.t_end + b.dt / 2, b.dt)
    h = simulate(ch, y, yd, t, t_breaks=(T,), method=method)
    static = static_load(ch, g)
    travel = h["x"][ch.travel[0]] - h["x"][ch.travel[1]]
    F = h["tyre_force_dyn"]
    lift = F + static < 0
    acc = np.abs(h["a"][ch.body_dof])
    i_lift = int(np.argmax(lift)) if lift.any() else t.size
    return BumpResult(speed_km_h=v_kmh, peak_body_acc=float(np.max(acc)),
                      max_travel=float(np.max(np.abs(travel))),
                      min_tyre_force_dyn=float(F.min()), static_load=static,
                      lift_off=bool(lift.any()),
                      t_lift_off=float(t[i_lift]) if lift.any() else float("nan"),
                      history={**h, "travel": travel},
                      min_contact_force=float(F.min() + static),
                      lift_off_duration=negative_time(t, F + static),
                      peak_acc_before_lift_off=float(np.max(acc[:max(i_lift, 1)])),
                      t_peak_acc=float(t[int(np.argmax(acc))]))


def negative_time(t: np.ndarray, F: np.ndarray) -> float:
    """Total time with ``F < 0``, crossings by linear interpolation between samples."""
    neg = F < 0
    if not neg.any():
        return 0.0
    total = 0.0
    for i in range(t.size - 1):
        a, b = F[i], F[i + 1]
        h = t[i + 1] - t[i]
        if a < 0 and b < 0:
            total += h
        elif (a < 0) != (b < 0):
            x = a / (a - b)  # crossing at t_i + x h
            total += x * h if a < 0 else (1 - x) * h
    return float(total)


def with_tyre_damping(ch: Chain, dc: float) -> Chain:
    """The same chain with ``dc`` more tyre damping (the lift-off sensitivity)."""
    dof, k, c = ch.tyre
    C = ch.C.copy()
    C[dof, dof] += dc
    Cr = ch.Cr.copy()
    Cr[dof, 0] += dc
    return replace(ch, C=C, Cr=Cr, tyre=(dof, k, c + dc))


# --------------------------------------------------------------------------- M2a closed forms


@dataclass(frozen=True)
class PitchBounceClosedForm:
    alpha: float
    beta: float
    gamma: float
    r_y: float
    omega: np.ndarray  # closed form, rad/s
    z_over_theta: np.ndarray  # m, node x = Z/Theta forward of the CG
    front_rear_ratio: np.ndarray  # |z_f / z_r| per mode
    single_end_Hz: tuple[float, float]
    dynamic_index: float
    source_formula_w2: np.ndarray  # the printed '+(alpha+gamma)^2/4' form


def pitch_bounce_closed_form(p: M2a) -> PitchBounceClosedForm:
    lf, lr, L = p.l_f, p.l_r, p.wheelbase
    r_y = np.sqrt(p.J / p.m)
    a = (p.k_f + p.k_r) / p.m
    b = (p.k_r * lr - p.k_f * lf) / p.m
    g = (p.k_f * lf**2 + p.k_r * lr**2) / (p.m * r_y**2)
    root = np.sqrt(((a - g) / 2) ** 2 + b**2 / r_y**2)
    w2 = np.array([(a + g) / 2 - root, (a + g) / 2 + root])
    zt = -b / (a - w2)
    front = zt - lf  # z_f = Z - lf Theta, per unit Theta
    rear = zt + lr
    src_root = np.sqrt((a + g) ** 2 / 4 + b**2 / r_y**2)
    return PitchBounceClosedForm(
        alpha=a, beta=b, gamma=g, r_y=float(r_y), omega=np.sqrt(w2), z_over_theta=zt,
        front_rear_ratio=np.abs(front / rear),
        single_end_Hz=(float(np.sqrt(p.k_f / (p.m * lr / L)) / (2 * np.pi)),
                       float(np.sqrt(p.k_r / (p.m * lf / L)) / (2 * np.pi))),
        dynamic_index=float(r_y**2 / (lf * lr)),
        source_formula_w2=np.array([(a + g) / 2 - src_root, (a + g) / 2 + src_root]))


# --------------------------------------------------------------------------- M2b closed forms


@dataclass(frozen=True)
class QuarterCarClosedForm:
    omega: np.ndarray
    ratio: np.ndarray  # A1/A2 = k2/(k1 + k2 - m1 w^2)
    ratio_alt: np.ndarray  # (k2 - m2 w^2)/k2
    uncoupled: tuple[float, float]
    ride_rate: float
    zeta_single: float
    source_det: float  # the source's det(r_sys) with the uncoupled frequencies
    source_X1F1_0: float
    source_X1F1_5j: float
    matrix_X1F1_5j: float


def quarter_car_closed_form(p: M2b) -> QuarterCarClosedForm:
    a = (p.k1 + p.k2) / p.m1 + p.k2 / p.m2
    disc = np.sqrt(a**2 - 4 * p.k1 * p.k2 / (p.m1 * p.m2))
    w2 = np.array([(a - disc) / 2, (a + disc) / 2])
    # source method: k_sys = k2, k_tire = k1, m_car = m2, m_tire = m1, uncoupled frequencies
    w_car2, w_tire2 = p.k2 / p.m2, p.k1 / p.m1
    r1 = p.k2 + p.k1 - p.m2 * w_car2
    r2 = p.k1 - p.m1 * w_tire2
    det = r1 * r2 - p.k1**2

    def x1f1(s):
        num = p.m2 * s**2 + p.k2 + p.k3
        return num / ((p.m1 * s**2 + p.k1 + p.k2) * (p.m2 * s**2 + p.k2 + p.k3) - p.k2**2)

    K = np.array([[p.k1 + p.k2, -p.k2], [-p.k2, p.k2 + p.k3]])
    Minv5 = np.linalg.inv(K - 25.0 * np.diag([p.m1, p.m2]))
    return QuarterCarClosedForm(
        omega=np.sqrt(w2), ratio=p.k2 / (p.k1 + p.k2 - p.m1 * w2),
        ratio_alt=(p.k2 - p.m2 * w2) / p.k2,
        uncoupled=(float(np.sqrt(p.k2 / p.m2)), float(np.sqrt((p.k1 + p.k2) / p.m1))),
        ride_rate=p.k1 * p.k2 / (p.k1 + p.k2), zeta_single=p.c2 / (2 * np.sqrt(p.k2 * p.m2)),
        source_det=float(det), source_X1F1_0=float(np.real(x1f1(0.0))),
        source_X1F1_5j=float(np.real(x1f1(5j))), matrix_X1F1_5j=float(Minv5[0, 0]))


def with_sprung_mass(p: M2b, m2: float) -> M2b:
    return replace(p, m2=m2)
