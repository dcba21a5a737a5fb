"""vibreport.hooks: the scheduler's wake-up timers are cancelled, nothing else."""

from __future__ import annotations

import threading

from vibreport.hooks import cancel_reschedule_timers


class _Scheduler:
    """Arms its timer as Snakemake's JobScheduler does (a lambda in the method)."""

    def __init__(self) -> None:
        self.woken = threading.Event()

    def _schedule_reevalutation(self, delay: float) -> threading.Timer:
        timer = threading.Timer(delay, lambda: self.woken.set())
        timer.start()
        return timer


def test_cancels_the_schedulers_timers_only():
    scheduler = _Scheduler()
    armed = [scheduler._schedule_reevalutation(60.0) for _ in range(2)]
    other_fired = threading.Event()
    other = threading.Timer(60.0, other_fired.set)
    other.start()
    try:
        assert cancel_reschedule_timers() == 2
        for timer in armed:
            timer.join(5.0)
            assert not timer.is_alive()  # the exit no longer waits for it
        assert not scheduler.woken.is_set()  # cancelled, not fired
        assert other.is_alive()  # a timer the scheduler did not arm is left alone
        assert cancel_reschedule_timers() == 0  # nothing pending any more
    finally:
        other.cancel()
    assert not other_fired.is_set()


def test_snakemake_still_arms_them_in_that_method():
    """The hook finds the timers by the scheduler method's name: a Snakemake that renames it
    makes the hook a no-op (a second longer per build), which this test reports."""
    import inspect

    from snakemake.scheduling.job_scheduler import JobScheduler

    source = inspect.getsource(JobScheduler._schedule_reevalutation)
    assert "threading.Timer(" in source


def test_skip_final_collections_freezes_the_heap_and_keeps_collecting_new_garbage():
    """In a fresh interpreter (this one's heap stays as it is): every object alive at the
    call is frozen, later cyclic garbage is still collected, and the process exits 0."""
    import subprocess
    import sys

    code = """
import gc
from vibreport.hooks import skip_final_collections
alive = [[] for _ in range(1000)]
skip_final_collections()
frozen = gc.get_freeze_count()
class Node:
    pass
for _ in range(100):
    a, b = Node(), Node()
    a.other, b.other = b, a
del a, b
print(frozen >= 1000, gc.collect() >= 200)
"""
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True)
    assert out.stdout.split() == ["True", "True"]
