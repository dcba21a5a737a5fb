"""One way to make and save figures.

Figures are built on :class:`matplotlib.figure.Figure` directly (no pyplot
state machine, no global rcParams change) by :func:`new_figure`, inside the
project style (:func:`style_context`). :func:`save_figure` writes SVG and PNG with fixed
metadata and hash salt, so reruns give identical SVG bytes.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib as mpl
import matplotlib.style
from matplotlib.figure import Figure

__all__ = ["STYLE", "mark_source_value", "new_figure", "save_figure", "style_context"]

STYLE = str(Path(__file__).with_name("vibreport.mplstyle"))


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
    """Save ``stem.svg`` and ``stem.png`` (or only the ``formats`` given) deterministically."""
    stem = Path(stem)
    stem.parent.mkdir(parents=True, exist_ok=True)
    with style_context(), mpl.rc_context({"svg.hashsalt": "vibreport"}):
        if "svg" in formats:
            fig.savefig(stem.with_suffix(".svg"), format="svg", metadata={"Date": None})
        if "png" in formats:
            fig.savefig(stem.with_suffix(".png"), format="png", metadata={"Software": None})


def mark_source_value(ax, x, y, label: str = "source value", **kwargs) -> None:
    """Mark a value printed by the source (black open diamond) on ``ax``."""
    style = {"marker": "D", "mfc": "none", "mec": "black", "ms": 7, "ls": "none", "zorder": 5}
    style.update(kwargs)
    ax.plot(x, y, label=label, **style)
