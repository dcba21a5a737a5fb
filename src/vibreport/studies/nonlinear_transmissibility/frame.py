"""The frame calls this study uses (claims, progress, study stops), with stand-ins.

The frame update (``StudyOutput.claim``, :mod:`vibreport.progress`,
:class:`vibreport.config.StudyStop`) may not be merged yet; these wrappers call it
when it is there and behave the same way otherwise (claims kept in ``out.results``,
progress logged, a stop raised as a one-line :class:`~vibreport.config.ConfigError`).
"""

from __future__ import annotations

import logging
import time

log = logging.getLogger("vibreport")


def claim(out, cid: str, text: str, *, verdict: str, value=None, unit: str = "",
          evidence=(), about: str = "inputs") -> dict:
    """``out.claim(...)`` if the frame has it; always also kept in ``out.results['claims']``."""
    import math

    if value is not None and not math.isfinite(float(value)):
        value = None  # the frame takes finite numbers only; the text says "n/a"
    rec = {"id": cid, "text": text, "verdict": verdict,
           "value": None if value is None else float(value), "unit": unit,
           "evidence": list(evidence), "about": about}
    if hasattr(out, "claim"):
        out.claim(cid, text, verdict=verdict, value=value, unit=unit, evidence=list(evidence),
                  about=about)
    out.results.setdefault("claims", {})[cid] = rec
    return rec


def progress(iterable, stage: str, total: int | None = None):
    """:func:`vibreport.progress.progress` or a plain logging stand-in."""
    try:
        from vibreport.progress import progress as _p
    except ImportError:
        return _fallback(iterable, stage, total)
    return _p(iterable, stage, total=total)


def _fallback(iterable, stage, total):
    t0 = last = time.perf_counter()
    items = list(iterable) if total is None else iterable
    n = len(items) if total is None else total
    for i, x in enumerate(items, 1):
        yield x
        now = time.perf_counter()
        if now - last > 2.0 or i == n:
            el = now - t0
            left = el / i * (n - i)
            log.info("%s: %d/%d (%.0f %%), %.1f s elapsed, about %.0f s left", stage, i, n,
                     100.0 * i / max(n, 1), el, left)
            last = now


def announce(stage: str, estimate_s: float, key: str | None = None) -> None:
    try:
        from vibreport.progress import announce as _a
    except ImportError:
        if estimate_s > 60:
            log.warning("%s: estimated %.0f s%s", stage, estimate_s,
                        f" (budget key {key})" if key else "")
        return
    _a(stage, estimate_s, key=key)


def stop(key: str, value, what: str):
    """Raise the frame's one-line study stop (``StudyStop``, else ``ConfigError``)."""
    try:
        from vibreport.config import StudyStop
    except ImportError:
        from vibreport.config import ConfigError as StudyStop
    raise StudyStop(key, value, what)
