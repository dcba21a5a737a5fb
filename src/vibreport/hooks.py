"""What the workflow does when Snakemake has run its last job.

:func:`cancel_reschedule_timers`: Snakemake's job scheduler (9.x), after each round that
starts jobs, arms a :class:`threading.Timer` of its job rate limit's timespan
(``--max-jobs-per-timespan``, by default 100 jobs per 1 s) that wakes the scheduler up
again. Those timers are not daemon threads, so the interpreter waits for the last of
them before the process exits: every build that ran a job ended about one second after
Snakemake had printed its elapsed time (1.4 s from that line to the exit, 0.4 s in a dry
run). Once the scheduler has returned (the ``onsuccess`` and ``onerror`` hooks) nothing
is left to wake, so the workflow cancels them.

The same hooks and every job's entry point end with :func:`skip_final_collections`: a
process that has done its work spent about half a second exiting (the study job of
nonlinear_transmissibility 0.45-0.63 s, measured from its last statement to its exit),
nearly all of it in the garbage collections of the interpreter's shutdown; with its
objects frozen first it exits in about 0.05 s.

Cheap to import: only the standard library.
"""

from __future__ import annotations

import gc
import threading

__all__ = ["cancel_reschedule_timers", "skip_final_collections"]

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


def skip_final_collections() -> None:
    """The process is about to exit: move every object to the collector's permanent
    generation (:func:`gc.freeze`), so the shutdown does not search them for cycles.

    Nothing is lost: objects are still freed by reference counting, ``atexit`` handlers,
    ``finally`` blocks and file closes run as before; only cyclic garbage created before
    the call is not collected, and the process ends. Call it last, on success.
    """
    gc.freeze()
