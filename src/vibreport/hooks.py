"""What the workflow does when Snakemake has run its last job.

:func:`cancel_reschedule_timers`: Snakemake's job scheduler (9.x), after each round that
starts jobs, arms a :class:`threading.Timer` of its job rate limit's timespan
(``--max-jobs-per-timespan``, by default 100 jobs per 1 s) that wakes the scheduler up
again. Those timers are not daemon threads, so the interpreter waits for the last of
them before the process exits: every build that ran a job ended about one second after
Snakemake had printed its elapsed time (1.4 s from that line to the exit, 0.4 s in a dry
run). Once the scheduler has returned (the ``onsuccess`` and ``onerror`` hooks) nothing
is left to wake, so the workflow cancels them.

Cheap to import: only the standard library.
"""

from __future__ import annotations

import threading

__all__ = ["cancel_reschedule_timers"]

#: the scheduler method whose timers are cancelled (``JobScheduler._schedule_reevalutation``,
#: spelled as in Snakemake); a Snakemake that renames it only exits a second later
_ARMED_BY = "_schedule_reevalutation"


def cancel_reschedule_timers() -> int:
    """Cancel the job scheduler's pending wake-up timers; returns how many were pending.

    Only timers whose action was defined in the scheduler's re-evaluation method are
    touched; any other thread (a plugin's timer included) is left alone.
    """
    cancelled = 0
    for thread in threading.enumerate():
        if not isinstance(thread, threading.Timer) or thread.finished.is_set():
            continue
        if _ARMED_BY in getattr(thread.function, "__qualname__", ""):
            thread.cancel()
            cancelled += 1
    return cancelled
