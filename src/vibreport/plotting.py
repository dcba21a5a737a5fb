"""One way to make and save figures.

Figures are built on :class:`matplotlib.figure.Figure` directly (no pyplot
state machine, no global rcParams change) by :func:`new_figure`, inside the
project style (:func:`style_context`). :func:`save_figure` writes SVG and PNG with
fixed metadata and hash salt, so reruns give identical bytes. :class:`FigureSaver`
saves a study's figures in worker processes while the study goes on computing.
"""

from __future__ import annotations

import collections
import gc
import logging
import math
import os
import pickle
import re
import threading
import time
import types
import weakref
from pathlib import Path
from typing import Self

import matplotlib as mpl
import matplotlib.style
import numpy as np
from matplotlib.figure import Figure
from matplotlib.layout_engine import ConstrainedLayoutEngine
from matplotlib.ticker import LogFormatterSciNotation
from matplotlib.transforms import Bbox

__all__ = ["STYLE", "FigureSaver", "Task", "figure_workers", "mark_source_value", "new_figure",
           "save_figure", "style_context"]

STYLE = str(Path(__file__).with_name("vibreport.mplstyle"))

#: environment variable: worker processes that save a study's figures (0: in the job's process)
WORKERS_ENV = "VIBREPORT_FIGURE_WORKERS"


def style_context():
    """Context manager applying the project style; rcParams are restored on exit.

    :func:`vibreport.study.run_study` runs every study inside it, so artists a
    study draws after :func:`new_figure` returns get the style too.
    """
    return matplotlib.style.context(STYLE)


def new_figure(nrows: int = 1, ncols: int = 1, **kwargs):
    """A styled ``(Figure, axes)`` pair; kwargs go to ``Figure.subplots``."""
    figsize = kwargs.pop("figsize", None)
    with style_context():
        fig = Figure(figsize=figsize or mpl.rcParams["figure.figsize"], layout="constrained")
        axes = fig.subplots(nrows, ncols, **kwargs)
    return fig, axes


def save_figure(fig: Figure, stem: str | Path, formats: tuple[str, ...] = ("svg", "png")) -> None:
    """Save ``stem.svg`` and ``stem.png`` (or only the ``formats`` given) deterministically.

    The layout is computed once: the figure's layout engine (constrained layout)
    runs by itself, without a draw of every artist, the layout is then frozen, and
    each format is rendered in one pass. ``savefig`` with a layout engine and
    ``bbox_inches="tight"`` would lay out and draw every format twice. Measured on
    the 21 figures of vehicle_models (CPU time, same run): the layout pass 2.0 s
    instead of 3.4 s with a draw, SVG and PNG together 6.8 s instead of 8.3 s. A
    constrained layout fits every decoration inside the figure, so the figure is
    saved whole, not cropped to a tight bounding box, which would take one more
    pass over every text (on the 15 figures of nonlinear_transmissibility, 20 % of
    the saving time); a figure without a layout engine is cropped to its tight
    bounding box. The figure's layout engine is removed (it is saved, not shown
    again).
    """
    stem = Path(stem)
    stem.parent.mkdir(parents=True, exist_ok=True)
    with style_context(), mpl.rc_context({"svg.hashsalt": "vibreport"}):
        _plain_decades(fig)
        engine = fig.get_layout_engine()
        if engine is not None:
            engine.execute(fig)
            fig.set_layout_engine(None)
        if isinstance(engine, ConstrainedLayoutEngine):
            # the layout has fitted every decoration inside the figure (with its own pads):
            # the figure is its bounding box, and no second pass over every text is needed
            bbox = Bbox.from_bounds(0, 0, *fig.get_size_inches())
        else:
            bbox = fig.get_tightbbox().padded(mpl.rcParams["savefig.pad_inches"])
        if "svg" in formats:
            fig.savefig(stem.with_suffix(".svg"), format="svg", bbox_inches=bbox,
                        metadata={"Date": None})
        if "png" in formats:
            fig.savefig(stem.with_suffix(".png"), format="png", bbox_inches=bbox,
                        metadata={"Software": None})


_SUPERSCRIPT = str.maketrans("-0123456789", "\u207b\u2070\u00b9\u00b2\u00b3\u2074\u2075\u2076\u2077\u2078\u2079")
_MATHTEXT_POWER = re.compile(r"^\$\\mathdefault\{(-?)(\d+)\^\{(-?\d+)\}\}\$$")


class DecadeFormatter(LogFormatterSciNotation):
    r"""Log-axis labels ``10⁻²`` in plain text (Unicode superscripts), not mathtext.

    matplotlib's default, :class:`~matplotlib.ticker.LogFormatterSciNotation`,
    writes every decade as ``$\mathdefault{10^{-2}}$``, and each such label is
    parsed by mathtext in every render (13 % of the CPU time of saving the figures
    of vehicle_models). The labels read the same; a label that is not a plain power
    (``2×10⁻³`` on a short axis) stays mathtext.
    """

    def __call__(self, x, pos=None):
        label = super().__call__(x, pos)
        m = _MATHTEXT_POWER.match(label)
        if not m:
            return label
        sign, base, exponent = m.groups()
        minus = "\u2212" if sign else ""
        return f"{minus}{base}{exponent.translate(_SUPERSCRIPT)}"


def _plain_decades(fig: Figure) -> None:
    """Give every log axis of ``fig`` that uses matplotlib's default labels :class:`DecadeFormatter`."""
    for ax in fig.axes:
        for axis in (ax.xaxis, ax.yaxis):
            for get, put in ((axis.get_major_formatter, axis.set_major_formatter),
                             (axis.get_minor_formatter, axis.set_minor_formatter)):
                old = get()
                if type(old) is LogFormatterSciNotation:
                    new = DecadeFormatter(base=old._base, labelOnlyBase=old.labelOnlyBase,
                                          minor_thresholds=old.minor_thresholds,
                                          linthresh=old._linthresh)
                    put(new)


def _save_pickled(blob: bytes, stem: str, formats: tuple[str, ...]) -> float:
    """Worker task: unpickle a figure and save it; returns the CPU seconds it took."""
    t0 = time.process_time()
    save_figure(unpickle_figure(blob), stem, formats)
    return time.process_time() - t0


_LEAVES = (str, bytes, bytearray, int, float, complex, bool, type, types.ModuleType,
           types.FunctionType, types.BuiltinFunctionType, types.MethodType, np.ndarray)


def unpickle_figure(blob: bytes) -> Figure:
    """``pickle.loads`` a figure, with its transforms' parent links keyed by the new ids.

    matplotlib pickles each transform's ``_parents`` (the transforms to invalidate
    when it changes) keyed by the ``id()`` of the parents *in the pickling process*
    and restores those keys as they were. In the new process such a key can equal a
    live object's id; the weakref callback of a parent that dies then removes
    another parent's entry, that parent is no longer invalidated, and text is placed
    from a stale transform. When depends on the garbage collector: measured on
    matplotlib 3.11, about one save in 30 of an unpickled figure gave other bytes.
    So the collector is paused and every transform reachable from the figure gets
    its links re-keyed by the parents' real ids before anything is drawn; the
    unpickled figure then saves to exactly the bytes of the original.
    """
    from matplotlib.transforms import TransformNode

    enabled = gc.isenabled()
    gc.disable()
    try:
        fig = pickle.loads(blob)
        seen, stack = set(), [fig]
        while stack:
            obj = stack.pop()
            if id(obj) in seen or isinstance(obj, _LEAVES):
                continue
            seen.add(id(obj))
            if isinstance(obj, TransformNode):
                _rekey_parents(obj)
            stack.extend(gc.get_referents(obj))
    finally:
        if enabled:
            gc.enable()
    return fig


def _rekey_parents(node) -> None:
    parents = [ref() for ref in node._parents.values()]
    links: dict[int, weakref.ref] = {}
    for parent in parents:
        if parent is not None:
            key = id(parent)
            links[key] = weakref.ref(parent, lambda _, pop=links.pop, k=key: pop(k, None))
    node._parents = links


def _warm(records=None) -> None:
    """Worker initialiser: the first figure should not pay for the imports; the worker's
    ``vibreport`` log records go to ``records`` (read by the parent's listener)."""
    from matplotlib.backends import backend_agg, backend_svg  # noqa: F401

    if records is not None:
        import logging.handlers

        logging.getLogger().handlers[:] = []  # a forked worker's copies of the job's handlers
        logger = logging.getLogger("vibreport")
        logger.handlers[:] = [logging.handlers.QueueHandler(records)]
        logger.setLevel(logging.INFO)
        logger.propagate = False


def figure_workers() -> int:
    """Worker processes for saving figures: ``$VIBREPORT_FIGURE_WORKERS`` if set, else
    one if this process may use two CPUs or more and one of them is idle now, else
    none (the figures are saved in this process).

    A worker pays off only on a CPU the build leaves idle (a one-study rerun, the
    tail of a build); when another job keeps the second CPU busy it would cost its
    start-up (about 0.7 s CPU) and gain nothing. The bytes do not depend on it.
    """
    value = os.environ.get(WORKERS_ENV)
    if value is not None:
        refusal = f"{WORKERS_ENV}={value!r}: allowed is an integer 0..8"
        try:
            n = int(value)
        except ValueError:
            raise ValueError(refusal) from None
        if not 0 <= n <= 8:
            raise ValueError(refusal)
        return n
    cpus = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    if (cpus or 1) < 2:
        return 0
    busy = _runnable_elsewhere()
    return 1 if busy is None or busy <= cpus - 1.5 else 0


def _runnable_elsewhere(samples: int = 5, interval: float = 0.01) -> float | None:
    """Mean number of runnable threads other than this one (``/proc/loadavg``), or None."""
    counts = []
    for k in range(samples):
        try:
            with open("/proc/loadavg", encoding="ascii") as fh:
                counts.append(int(fh.read().split()[3].split("/")[0]) - 1)
        except (OSError, ValueError, IndexError):
            return None
        if k < samples - 1:
            time.sleep(interval)
    return sum(counts) / len(counts)


class _Item:
    """One piece of work of a :class:`FigureSaver`: ``fn(*args)``, done by a worker or here."""

    __slots__ = ("fn", "args", "name", "weight", "state", "value", "error", "done")

    def __init__(self, fn, args, name: str, weight: float = math.inf) -> None:
        self.fn, self.args, self.name = fn, args, name
        self.weight = weight  #: the expected cost: the costliest pending item goes first
        self.state = "pending"  # pending -> running -> done
        self.value = self.error = None
        self.done = threading.Event()


class Task:
    """A computation handed to :meth:`FigureSaver.call`; :meth:`result` returns its value."""

    def __init__(self, saver: FigureSaver, item: _Item) -> None:
        self._saver, self._item = saver, item

    def result(self):
        """The value of ``fn(*args)`` (its exception re-raised). If no worker has taken it,
        it runs here now; while a worker runs it, this process saves queued figures."""
        item = self._item
        self._saver._await(item)
        if item.error is not None:
            raise item.error
        return item.value


class FigureSaver:
    """Save figures (and run other work) in worker processes while the caller goes on.

    :meth:`submit` pickles the figure at once (later changes to it do not count)
    and queues it; :meth:`call` queues a computation and returns a :class:`Task`.
    The workers, and this process whenever it waits (:meth:`Task.result`, :meth:`close`),
    take the costliest pending item, so neither sits idle while work is queued and the
    cheapest figures come last (longest processing time first: the two processes end
    close together). A computation counts as the costliest (its result is waited for),
    a figure by :func:`_save_cost`. An item is handed to a worker
    only when that worker is free (a process pool's own queue would commit items to a
    busy worker). :meth:`close` saves whatever is left, waits for the rest and
    re-raises a worker's error. Every figure is saved from its unpickled copy, with
    or without workers, so the bytes do not depend on the number of workers (nor does
    a computation's value: the same code on the same inputs). A figure that cannot be
    pickled (say, a lambda formatter) is saved at once in this process. The workers are
    forked where that is safe, else spawned (:func:`_start_method`); their log records
    reach this process's ``vibreport`` logger.
    """

    def __init__(self, workers: int | None = None) -> None:
        self.workers = figure_workers() if workers is None else int(workers)
        self.start_method = None  #: "fork" or "spawn": how the workers were started
        self.cpu_seconds = 0.0  #: CPU time spent saving, summed over the processes
        self.count = 0
        self._items: list[_Item] = []  # every item, in submission order
        self._queue: collections.deque[_Item] = collections.deque()  # the pending ones
        self._cond = threading.Condition()
        self._closing = False
        self._pool = None
        self._feeders: list[threading.Thread] = []
        self._listener = None
        if self.workers > 0:
            import logging.handlers
            import multiprocessing
            from concurrent.futures import ProcessPoolExecutor

            self.start_method = _start_method()
            ctx = multiprocessing.get_context(self.start_method)
            records = ctx.Queue()
            self._pool = ProcessPoolExecutor(self.workers, mp_context=ctx, initializer=_warm,
                                             initargs=(records,))
            # start the workers now, while the study computes (forked: before this process
            # has a second thread)
            self._pool.submit(_noop)
            self._listener = logging.handlers.QueueListener(records, _Forward())
            self._listener.start()
            for _ in range(self.workers):
                t = threading.Thread(target=self._feed, daemon=True)
                t.start()
                self._feeders.append(t)

    # -- queueing -----------------------------------------------------------
    def submit(self, fig: Figure, stem: str | Path, formats: tuple[str, ...]) -> None:
        self.count += 1
        stem, formats = str(stem), tuple(formats)
        try:
            blob = pickle.dumps(fig, protocol=pickle.HIGHEST_PROTOCOL)
        except (pickle.PicklingError, TypeError, AttributeError):
            self.cpu_seconds += _save_timed(fig, stem, formats)
            return
        self._put(_Item(_save_pickled, (blob, stem, formats), stem, _save_cost(fig)))

    def call(self, fn, *args) -> Task:
        """Queue ``fn(*args)`` (``fn`` importable, ``args`` picklable); returns its :class:`Task`."""
        item = _Item(fn, args, getattr(fn, "__qualname__", repr(fn)))
        self._put(item)
        return Task(self, item)

    def _put(self, item: _Item) -> None:
        with self._cond:
            self._items.append(item)
            self._queue.append(item)
            self._cond.notify()

    # -- doing the work -------------------------------------------------------
    def _feed(self) -> None:
        """Feeder thread (one per worker): hand the costliest pending item to a free worker."""
        while True:
            with self._cond:
                while not self._queue and not self._closing:
                    self._cond.wait()
                if not self._queue:
                    return
                item = self._costliest()
                item.state = "running"
            try:
                item.value = self._pool.submit(item.fn, *item.args).result()
            except BaseException as err:  # noqa: BLE001 - handed to whoever waits for it
                item.error = err
            self._finish(item)

    def _run_here(self, item: _Item) -> None:
        try:
            item.value = item.fn(*item.args)
        except Exception as err:  # noqa: BLE001 - handed to whoever waits for it
            item.error = err
        self._finish(item)

    def _finish(self, item: _Item) -> None:
        with self._cond:
            item.state = "done"
            item.done.set()
            self._cond.notify_all()

    def _take(self, item: _Item | None = None) -> _Item | None:
        """``item`` if it is still pending, else the costliest pending item; None if none."""
        with self._cond:
            if item is not None and item.state == "pending":
                self._queue.remove(item)
            elif self._queue:
                item = self._costliest()
            else:
                return None
            item.state = "running"
            return item

    def _costliest(self) -> _Item:
        """Remove and return the pending item of the largest weight (the oldest of equals);
        called with the lock held."""
        item = max(self._queue, key=lambda it: it.weight)  # max keeps the first of equals
        self._queue.remove(item)
        return item

    def _await(self, item: _Item) -> None:
        while not item.done.is_set():
            mine = self._take(item)
            if mine is None:
                with self._cond:
                    self._cond.wait_for(lambda: item.done.is_set() or bool(self._queue))
                continue
            self._run_here(mine)

    def close(self) -> None:
        """Save what is left, wait for the workers, shut them down; re-raise the first error."""
        try:
            while (mine := self._take()) is not None:
                self._run_here(mine)
            for item in self._items:
                item.done.wait()
            for item in self._items:
                if item.fn is _save_pickled:
                    self._add(item)
        finally:
            self._shutdown()

    def _add(self, item: _Item) -> None:
        """Count the CPU seconds a figure's save reports; its error names the figure."""
        if item.error is not None:
            raise RuntimeError(f"saving figure {item.name} failed: {item.error}") from item.error
        self.cpu_seconds += item.value

    def _shutdown(self) -> None:
        with self._cond:
            self._closing = True
            self._queue.clear()
            self._cond.notify_all()
        for t in self._feeders:
            t.join()
        self._feeders.clear()
        if self._pool is not None:
            self._pool.shutdown(wait=True, cancel_futures=True)
            self._pool = None
        if self._listener is not None:
            self._listener.stop()
            self._listener = None
        self._items.clear()

    def __enter__(self) -> Self:
        return self

    def __exit__(self, *exc) -> None:
        if exc[0] is None:
            self.close()
        else:  # the study failed: drop what is queued
            self._shutdown()


class _Forward(logging.Handler):
    """Hand a worker's log record to this process's logger of the same name."""

    def emit(self, record: logging.LogRecord) -> None:
        logging.getLogger(record.name).handle(record)


def _noop() -> None:
    return None


def _start_method() -> str:
    """``fork`` where that is safe, else ``spawn``.

    A forked worker starts with every module the study has imported (numpy, scipy,
    matplotlib, the study's code and its compiled kernels), where a spawned one imports
    them again: about 1.5 s of CPU time on the critical path of a one-study rerun on two
    cores. Forking is safe only from a process with one thread: on Linux, with no other
    Python thread and numba's thread pool not started (a lock held by another thread at
    the fork stays locked in the child). Otherwise (a test run that has run a parallel
    kernel, macOS, Windows) the workers are spawned. The bytes do not depend on it.
    """
    import sys
    import threading

    if not sys.platform.startswith("linux") or threading.active_count() > 1:
        return "spawn"
    parallel = sys.modules.get("numba.np.ufunc.parallel")
    if parallel is not None and getattr(parallel, "_is_initialized", True):
        return "spawn"
    return "fork"


def _save_cost(fig: Figure) -> float:
    """The expected CPU seconds of saving ``fig`` (SVG and PNG), for the saver's order.

    A least-squares fit on the 15 figures of nonlinear_transmissibility (CPU time, best
    of 3): axes, legend entries and annotations follow the cost at a correlation of 0.76
    (the pickle's size: 0.56), and counting them takes under 0.1 ms (a walk over every
    artist, which follows it at 0.86, 15-125 ms).
    """
    entries = texts = 0
    for ax in fig.axes:
        legend = ax.get_legend()
        entries += len(legend.texts) if legend is not None else 0
        texts += len(ax.texts)
    return 0.218 + 0.0857 * len(fig.axes) + 0.0245 * entries + 0.0023 * texts


def _save_timed(fig: Figure, stem: str, formats: tuple[str, ...]) -> float:
    """Save in this process; returns the CPU seconds it took."""
    t0 = time.process_time()
    save_figure(fig, stem, formats)
    return time.process_time() - t0


def mark_source_value(ax, x, y, label: str = "source value", **kwargs) -> None:
    """Mark a value printed by the source (black open diamond) on ``ax``."""
    style = {"marker": "D", "mfc": "none", "mec": "black", "ms": 7, "ls": "none", "zorder": 5}
    style.update(kwargs)
    ax.plot(x, y, label=label, **style)
