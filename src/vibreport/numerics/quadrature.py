"""Adaptive Gauss-Kronrod quadrature of vector-valued integrands, vectorised over nodes.

:func:`adaptive_gk21` integrates ``f: (n,) -> (n, m)`` over ``[a, b]`` by the
21-point Gauss-Kronrod rule (QUADPACK ``qk21`` nodes, weights and error estimate)
with global adaptive bisection, like ``scipy.integrate.quad_vec``, but it evaluates
the integrand at every node of every interval of one refinement round in **one**
call: a few calls of ``f`` instead of one per node, which matters when ``f`` is a
vectorised frequency response. The stopping rule is per component (every output's
error estimate below ``epsrel`` times its own integral), so outputs of very different
scale (accelerations and forces) each get the requested accuracy.

No source inputs.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable

import numpy as np

__all__ = ["adaptive_gk21"]

# QUADPACK qk21: Kronrod nodes (descending, the 10 Gauss nodes at odd positions)
_X = np.array([0.995657163025808080735527280689003, 0.973906528517171720077964012084452,
               0.930157491355708226001207180059508, 0.865063366688984510732096688423493,
               0.780817726586416897063717578345042, 0.679409568299024406234327365114874,
               0.562757134668604683339000099272694, 0.433395394129247190799265943165784,
               0.294392862701460198131126603103866, 0.148874338981631210884826001129720])
_XK = np.concatenate([_X, [0.0], -_X[::-1]])
_WG10 = np.array([0.066671344308688137593568809893332, 0.149451349150580593145776339657697,
                  0.219086362515982043995534934228163, 0.269266719309996355091226921569469,
                  0.295524224714752870173892994651338])
_WK = np.array([0.011694638867371874278064396062192, 0.032558162307964727478818972459390,
                0.054755896574351996031381300244580, 0.075039674810919952767043140916190,
                0.093125454583697605535065465083366, 0.109387158802297641899210590325805,
                0.123491976262065851077958109831074, 0.134709217311473325928054001771707,
                0.142775938577060080797094273138717, 0.147739104901338491374841515972068,
                0.149445554002916905664936468389821])
_WK21 = np.concatenate([_WK, _WK[-2::-1]])
_WG21 = np.zeros(21)  # the Gauss weights on the Kronrod nodes (zero at the Kronrod-only ones)
_WG21[1:10:2] = _WG10
_WG21[11:21:2] = _WG10[::-1]


def _rule(f, lo: np.ndarray, hi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Integrals (k, m) and QUADPACK error estimates (k, m) on the intervals [lo, hi]."""
    c, h = (lo + hi) / 2, (hi - lo) / 2
    x = (c[:, None] + h[:, None] * _XK[None, :]).ravel()
    fv = np.asarray(f(x), dtype=float)
    fv = fv.reshape(lo.size, 21, -1)  # (k, 21, m)
    sk = np.einsum("j,kjm->km", _WK21, fv)
    sg = np.einsum("j,kjm->km", _WG21, fv)
    dabs = np.einsum("j,kjm->km", _WK21, np.abs(fv - (sk / 2)[:, None, :])) * h[:, None]
    err = np.abs(sk - sg) * h[:, None]
    with np.errstate(divide="ignore", invalid="ignore"):
        scaled = np.where((dabs != 0) & (err != 0),
                          dabs * np.minimum(1.0, (200 * err / dabs) ** 1.5), err)
    round_err = 50 * np.finfo(float).eps * h[:, None] * np.einsum("j,kjm->km", _WK21,
                                                                   np.abs(fv))
    return sk * h[:, None], np.maximum(scaled, round_err)


def adaptive_gk21(f: Callable[[np.ndarray], np.ndarray], a: float, b: float, *,
                  points=(), epsrel: float = 1e-8, epsabs: float = 0.0,
                  max_intervals: int = 20000, strict: bool = True
                  ) -> tuple[np.ndarray, np.ndarray]:
    """``integral_a^b f(x) dx`` for ``f(x: (n,)) -> (n, m)`` (real): (values (m,), errors (m,)).

    Starts from the intervals between ``a``, the ``points`` inside ``(a, b)`` (resonances,
    kinks) and ``b``. Global adaptive: with the error of each interval measured against
    the tolerance ``max(epsabs, epsrel |I_j|)`` of its worst component ``j``, each round
    bisects the worst intervals, as many as needed for the others to hold at most half
    the tolerance, and evaluates all new intervals in one call of ``f``; until the summed
    error estimate of every component is within its tolerance.

    Raises
    ------
    RuntimeError
        If the tolerance is not met within ``max_intervals`` intervals (with
        ``strict=False`` a ``RuntimeWarning`` instead, and the estimate so far is returned,
        as ``quad_vec`` does at its ``limit``).
    """
    edges = np.array([a, *sorted(p for p in points if a < p < b), b], dtype=float)
    lo, hi = edges[:-1], edges[1:]
    val, err = _rule(f, lo, hi)
    while True:
        total = val.sum(axis=0)
        tol = np.maximum(epsabs, epsrel * np.abs(total))
        total_err = err.sum(axis=0)
        if np.all(total_err <= tol):
            return total, total_err
        if lo.size > max_intervals:
            msg = (f"adaptive_gk21: tolerance {epsrel:g} not met with {max_intervals} "
                   f"intervals (error {total_err} of {tol})")
            if strict:
                raise RuntimeError(msg)
            warnings.warn(msg, RuntimeWarning, stacklevel=2)
            return total, total_err
        e = np.max(err / np.maximum(tol, np.finfo(float).tiny), axis=1)
        order = np.argsort(-e, kind="stable")
        rest = np.cumsum(e[order][::-1])[::-1]  # error left if order[:i] are bisected
        n_split = max(1, int(np.count_nonzero(rest > 0.5)))
        split = order[:n_split]
        keep = np.ones(lo.size, bool)
        keep[split] = False
        mid = (lo[split] + hi[split]) / 2
        new_lo = np.concatenate([lo[split], mid])
        new_hi = np.concatenate([mid, hi[split]])
        v_new, e_new = _rule(f, new_lo, new_hi)
        lo, hi = np.concatenate([lo[keep], new_lo]), np.concatenate([hi[keep], new_hi])
        val, err = np.vstack([val[keep], v_new]), np.vstack([err[keep], e_new])
