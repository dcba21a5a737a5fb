"""Saving figures: one layout pass, worker processes, the same bytes either way."""

from __future__ import annotations

import hashlib
import io
import pickle

import numpy as np
import pytest
from matplotlib.ticker import FuncFormatter

from vibreport.plotting import (
    FigureSaver,
    figure_workers,
    new_figure,
    save_figure,
    unpickle_figure,
)


def _figure(unpicklable: bool = False):
    fig, (a, b) = new_figure(1, 2, figsize=(6.4, 3.0))
    t = np.linspace(0.0, 2.0, 400)
    a.plot(t, np.sin(2 * np.pi * t), label="x(t)")
    a.set(xlabel="time t (s)", ylabel="displacement x (m)", title="Response")
    a.legend()
    b.loglog(t[1:], 1 / t[1:], label="1/t")
    b.set(xlabel="frequency f (Hz)", ylabel=r"$|H|$ (-)")
    if unpicklable:
        b.yaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
    return fig


def _digests(folder):
    return {p.name: hashlib.sha256(p.read_bytes()).hexdigest() for p in sorted(folder.iterdir())}


def test_same_bytes_with_and_without_workers(tmp_path):
    """Every figure is saved from its unpickled copy, so the worker count changes no byte."""
    results = {}
    for workers in (0, 2):
        out = tmp_path / str(workers)
        with FigureSaver(workers) as saver:
            for k in range(3):
                saver.submit(_figure(), out / f"f{k}", ("svg", "png"))
        assert saver.count == 3 and saver.cpu_seconds > 0
        results[workers] = _digests(out)
    assert len(results[0]) == 6
    assert results[0] == results[2]


def test_unpickled_figure_saves_to_the_original_bytes(tmp_path):
    """matplotlib restores transform links keyed by the old process's ids; without the
    re-keying in unpickle_figure about one save in 30 differed (garbage-collector timing)."""
    import gc

    save_figure(_figure(), tmp_path / "orig", ("png",))
    original = (tmp_path / "orig.png").read_bytes()
    blob = pickle.dumps(_figure())
    for k in range(20):
        fig = unpickle_figure(blob)
        gc.collect()  # what made the stale links show
        save_figure(fig, tmp_path / f"copy{k}", ("png",))
        assert (tmp_path / f"copy{k}.png").read_bytes() == original, f"copy {k}"


def test_unpicklable_figure_is_saved_in_process(tmp_path):
    fig = _figure(unpicklable=True)
    with pytest.raises((pickle.PicklingError, AttributeError, TypeError)):
        pickle.dumps(fig)
    with FigureSaver(1) as saver:
        saver.submit(fig, tmp_path / "lam", ("svg",))
    assert (tmp_path / "lam.svg").stat().st_size > 1000


def test_later_changes_to_a_submitted_figure_do_not_count(tmp_path):
    fig = _figure()
    with FigureSaver(1) as saver:
        saver.submit(fig, tmp_path / "a", ("svg",))
        fig.axes[0].set_title("changed after submit")
    with FigureSaver(0) as saver:
        saver.submit(_figure(), tmp_path / "b", ("svg",))
    assert (tmp_path / "a.svg").read_bytes() == (tmp_path / "b.svg").read_bytes()


def test_worker_error_names_the_figure(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("a file where a folder should be")
    saver = FigureSaver(1)
    saver.submit(_figure(), blocker / "sub" / "fig", ("svg",))
    with pytest.raises(RuntimeError, match=r"^saving figure .*/file/sub/fig failed: "):
        saver.close()


def test_constrained_figure_is_saved_whole_with_nothing_outside(tmp_path):
    """A constrained figure is saved whole, not cropped: its layout put every decoration
    (tick labels, axis labels, titles, legends) inside the figure, so the tight bounding
    box after the layout lies within the figure, and the PNG is the figure's size."""
    from PIL import Image

    fig = _figure()
    fig.get_layout_engine().execute(fig)
    fig.set_layout_engine(None)
    tight = fig.get_tightbbox()
    w, h = fig.get_size_inches()
    assert tight.x0 >= 0 and tight.y0 >= 0 and tight.x1 <= w and tight.y1 <= h
    assert tight.width > 0.9 * w and tight.height > 0.9 * h  # and fills it
    save_figure(_figure(), tmp_path / "whole", ("png",))
    with Image.open(tmp_path / "whole.png") as im:
        assert im.size == (round(6.4 * 150), round(3.0 * 150))


def test_figure_without_a_layout_engine_is_cropped_to_its_tight_box():
    """The tight bounding box computed once gives the image savefig's tight bbox gives."""
    from PIL import Image

    def plain():
        fig = _figure()
        fig.set_layout_engine(None)
        return fig

    old = io.BytesIO()
    plain().savefig(old, format="png", bbox_inches="tight")
    path = io.BytesIO()
    fig = plain()
    bbox = fig.get_tightbbox().padded(0.1)
    fig.savefig(path, format="png", bbox_inches=bbox)
    (w0, h0), (w1, h1) = Image.open(old).size, Image.open(path).size
    assert abs(w1 - w0) <= 2 and abs(h1 - h0) <= 2  # pixels at 150 dpi


def test_save_figure_writes_the_formats_asked(tmp_path):
    save_figure(_figure(), tmp_path / "only", ("svg",))
    assert [p.name for p in tmp_path.iterdir()] == ["only.svg"]


@pytest.mark.parametrize("value, expected", [("0", 0), ("3", 3)])
def test_workers_from_the_environment(monkeypatch, value, expected):
    monkeypatch.setenv("VIBREPORT_FIGURE_WORKERS", value)
    assert figure_workers() == expected


@pytest.mark.parametrize("value", ["two", "-1", "9"])
def test_bad_worker_count_is_one_line(monkeypatch, value):
    monkeypatch.setenv("VIBREPORT_FIGURE_WORKERS", value)
    with pytest.raises(ValueError, match=r"^VIBREPORT_FIGURE_WORKERS=.*allowed is an integer 0\.\.8$"):
        figure_workers()


def test_log_axes_label_decades_in_plain_text():
    """Decades as 10⁻² (Unicode), not mathtext, which was parsed in every render;
    what is not a plain power stays as matplotlib writes it."""
    from matplotlib.ticker import LogFormatterSciNotation

    from vibreport.plotting import DecadeFormatter

    f = DecadeFormatter()
    assert [f(x) for x in (1e-3, 1e-1, 1.0, 10.0, 1e12)] == ["10⁻³", "10⁻¹", "10⁰", "10¹", "10¹²"]
    assert f(2e-3) == LogFormatterSciNotation()(2e-3)  # 2×10⁻³: mathtext as before
    from vibreport.plotting import _plain_decades

    fig = _figure()  # its right axes are log-log
    _plain_decades(fig)
    log_ax = fig.axes[1]
    assert type(log_ax.xaxis.get_major_formatter()) is DecadeFormatter
    assert type(log_ax.yaxis.get_minor_formatter()) is DecadeFormatter
    assert type(fig.axes[0].xaxis.get_major_formatter()) is not DecadeFormatter  # linear axis


def _pid_and_square(x):
    import logging
    import os

    logging.getLogger("vibreport").info("task in the worker: %s", x)
    return os.getpid(), x * x


def _fails():
    raise ZeroDivisionError("on purpose")


def test_call_runs_in_the_worker_and_gives_the_same_value(tmp_path, caplog):
    """A task runs in the worker while this process goes on; its log line reaches this
    process's logger; with no worker it runs when its result is asked for."""
    import logging
    import os

    with caplog.at_level(logging.INFO, logger="vibreport"), FigureSaver(1) as saver:
        task = saver.call(_pid_and_square, 7)
        saver.submit(_figure(), tmp_path / "w", ("svg",))
        pid, value = task.result()
    assert value == 49 and pid != os.getpid()
    assert any("task in the worker: 7" in r.getMessage() for r in caplog.records)
    assert (tmp_path / "w.svg").stat().st_size > 1000
    with FigureSaver(0) as saver:
        task = saver.call(_pid_and_square, 7)
        assert task.result() == (os.getpid(), 49)


def test_a_task_error_is_raised_by_its_result():
    for workers in (0, 1):
        with FigureSaver(workers) as saver:
            task = saver.call(_fails)
            with pytest.raises(ZeroDivisionError, match="on purpose"):
                task.result()


def test_while_waiting_this_process_saves_the_queued_figures(tmp_path):
    """The worker is busy with a task: the figures queued after it are saved here instead
    of waiting for the worker."""
    import time

    with FigureSaver(1) as saver:
        task = saver.call(time.sleep, 3.0)
        time.sleep(0.5)  # the worker has taken the task
        for k in range(2):
            saver.submit(_figure(), tmp_path / f"f{k}", ("svg",))
        t0 = time.perf_counter()
        task.result()
        waited = time.perf_counter() - t0
        done = [(tmp_path / f"f{k}.svg").exists() for k in range(2)]
    assert done == [True, True], "both figures were saved while the task ran"
    assert waited > 1.0  # (the task was still running when they were done)


@pytest.mark.parametrize("method", ["fork", "spawn"])
def test_forked_and_spawned_workers_save_the_same_bytes(tmp_path, monkeypatch, method):
    """A forked worker starts with this process's modules and rcParams, a spawned one
    imports them again: the figures are the same bytes as saved here, and the worker's
    log line reaches this process either way."""
    import os

    import vibreport.plotting as plotting

    monkeypatch.setattr(plotting, "_start_method", lambda: method)
    with FigureSaver(0) as saver:
        saver.submit(_figure(), tmp_path / "here" / "f", ("svg", "png"))
    with FigureSaver(1) as saver:
        assert saver.start_method == method
        task = saver.call(_pid_and_square, 3)  # the worker takes it while a figure is drawn
        saver.submit(_figure(), tmp_path / "worker" / "f", ("svg", "png"))
        pid, value = task.result()
    assert pid != os.getpid() and value == 9
    assert _digests(tmp_path / "worker") == _digests(tmp_path / "here")


def test_workers_are_forked_only_from_a_single_thread():
    """A lock another thread holds at the fork stays locked in the child: with a second
    thread alive the workers are spawned."""
    import sys
    import threading

    import vibreport.plotting as plotting

    stop = threading.Event()
    t = threading.Thread(target=stop.wait)
    t.start()
    try:
        assert plotting._start_method() == "spawn"
    finally:
        stop.set()
        t.join()
    if sys.platform.startswith("linux") and threading.active_count() == 1:
        parallel = sys.modules.get("numba.np.ufunc.parallel")
        started = parallel is not None and parallel._is_initialized
        assert plotting._start_method() == ("spawn" if started else "fork")


def test_the_costliest_pending_figure_is_saved_first(tmp_path, monkeypatch):
    """Longest processing time first: computations, then figures by expected cost (axes,
    legend entries, annotations), so the cheapest figures come last and the processes end
    close together; equal costs keep their order."""
    from vibreport import plotting
    from vibreport.plotting import _save_cost, new_figure

    order = []
    save = plotting._save_pickled

    def recording(blob, stem, formats):
        order.append(stem.rsplit("/", 1)[-1])
        return save(blob, stem, formats)

    monkeypatch.setattr(plotting, "_save_pickled", recording)

    def fig(n_axes, legend):
        f, axes = new_figure(1, n_axes)
        for ax in np.atleast_1d(axes):
            for k in range(legend):
                ax.plot([0, 1], [k, k + 1], label=f"line {k}")
            if legend:
                ax.legend()
        return f

    figs = {"one": fig(1, 0), "two_legends": fig(2, 5), "four": fig(4, 0), "one_again": fig(1, 0)}
    costs = {k: _save_cost(f) for k, f in figs.items()}
    assert costs["one"] == costs["one_again"] < costs["four"] < costs["two_legends"]
    with FigureSaver(0) as saver:
        for name, f in figs.items():
            saver.submit(f, tmp_path / name, ("svg",))
        task = saver.call(_pid_and_square, 2)
    assert task.result()[1] == 4
    assert order == ["two_legends", "four", "one", "one_again"]
