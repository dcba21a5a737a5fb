"""Progress of long study stages, for the job log and the terminal.

A stage that takes more than a few seconds wraps its loop in :func:`progress`::

    for w in progress(omegas, "harmonic-balance sweep"):
        ...

which logs ``harmonic-balance sweep: 40/120 (33 %), 6.1 s elapsed, about 12 s left``
on the ``vibreport`` logger: the first item, then at most every ``every`` seconds,
and the last. The workflow sends that logger to ``logs/<study>.log``;
``vibreport run`` sends it to the terminal. :func:`announce` says before a run
starts that its cost estimate exceeds a minute.

Nothing here reaches a result file, so reruns stay byte-identical.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Iterable, Iterator
from typing import TypeVar

__all__ = ["announce", "progress", "progress_line"]

log = logging.getLogger("vibreport")
T = TypeVar("T")

#: a stage whose estimate exceeds this many seconds is announced as a warning
ANNOUNCE_S = 60.0


def progress_line(stage: str, done: int, total: int | None, elapsed: float) -> str:
    """``stage: done/total (pct), elapsed, about N s left`` (no total: ``done`` items)."""
    if total:
        pct = 100.0 * done / total
        left = elapsed / done * (total - done) if done else float("nan")
        eta = f", about {left:.0f} s left" if done and done < total else ""
        return f"{stage}: {done}/{total} ({pct:.0f} %), {elapsed:.1f} s elapsed{eta}"
    return f"{stage}: {done} done, {elapsed:.1f} s elapsed"


def progress(items: Iterable[T], stage: str, *, total: int | None = None,
             every: float = 2.0, clock=time.monotonic) -> Iterator[T]:
    """Yield ``items`` and log the stage's progress (see the module docstring).

    ``total`` defaults to ``len(items)`` where it has one. A stage that ends
    within ``every`` seconds logs only its last line.
    """
    if total is None:
        try:
            total = len(items)  # type: ignore[arg-type]
        except TypeError:
            total = None
    start = clock()
    last = start
    done = logged = 0
    for item in items:
        yield item
        done += 1
        now = clock()
        if now - last >= every:
            log.info(progress_line(stage, done, total, now - start))
            last, logged = now, done
    if logged != done or not done:
        log.info(progress_line(stage, done, total, clock() - start))


def announce(stage: str, estimate_s: float, *, key: str | None = None) -> bool:
    """Log, before it starts, that ``stage`` is estimated to take more than a minute.

    Returns True if it was announced. ``key`` names the input that sets its size.
    """
    if not estimate_s > ANNOUNCE_S:
        log.info("%s: estimated %.0f s", stage, estimate_s)
        return False
    where = f" (its size is set by {key})" if key else ""
    log.warning("%s: estimated %.0f s, more than a minute%s; progress follows",
                stage, estimate_s, where)
    return True
