"""Hypothesis strategies for a study's config section, from its ``ranges.yaml``.

Each study declares, beside its ``inputs.yaml``, the physically valid ranges of the
inputs a user may edit (``src/vibreport/studies/<id>/ranges.yaml``), one entry a key:

``key``
    dotted key of the section; list items as ``cases[0].n``, or ``cases[*].n`` for
    every item (each drawn on its own);
one of
    ``scale: [lo, hi]`` (a log-uniform factor times the default; an array is scaled
    by one factor), ``range: [lo, hi]`` (uniform), ``log_range: [lo, hi]``
    (log-uniform), ``integers: [lo, hi]``, ``choices: [...]``;
``always: true`` (optional)
    draw it in every example; otherwise each key is left at its default or drawn,
    a coin toss per key, so that a failing example shrinks to the keys that matter.

Inputs that are coupled (a time step below a stability limit, a matrix system of
1 to 4 degrees of freedom) are drawn by ``tests/property_strategies/<id>.py``:
``adjust(draw, section) -> section`` runs after the ranges, and ``EXAMPLES`` (a
list of ``{dotted key: value}`` overrides) are the failures found so far, always
run as ``@example``.
"""

from __future__ import annotations

import copy
import importlib.util
import math
import re
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from hypothesis import strategies as st

REPO = Path(__file__).resolve().parents[1]
STUDIES_DIR = REPO / "src" / "vibreport" / "studies"
HOOKS_DIR = Path(__file__).resolve().parent / "property_strategies"
KINDS = ("scale", "range", "log_range", "integers", "choices")
_PART = re.compile(r"^([^\[\]]+)((?:\[(?:\d+|\*)\])*)$")


def load_ranges(study: str) -> list[dict[str, Any]]:
    path = STUDIES_DIR / study / "ranges.yaml"
    if not path.is_file():
        return []
    entries = yaml.safe_load(path.read_text(encoding="utf-8")) or []
    for e in entries:
        kinds = [k for k in KINDS if k in e]
        if len(kinds) != 1:
            raise ValueError(f"{path}: {e.get('key')}: exactly one of {KINDS}, not {kinds}")
    return entries


def hooks(study: str):
    """The study's ``tests/property_strategies/<id>.py`` module, or None."""
    path = HOOKS_DIR / f"{study}.py"
    if not path.is_file():
        return None
    spec = importlib.util.spec_from_file_location(f"property_strategies_{study}", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _steps(key: str) -> list[str | int]:
    steps: list[str | int] = []
    for part in key.split("."):
        m = _PART.match(part)
        if not m:
            raise ValueError(f"bad key {key!r}")
        steps.append(m.group(1))
        steps += [("*" if i == "*" else int(i)) for i in re.findall(r"\[(\d+|\*)\]", m.group(2))]
    return steps


def expand(node: Any, key: str) -> list[list[str | int]]:
    """Concrete paths of ``key`` in ``node`` (``[*]`` over every list item)."""
    paths: list[list[str | int]] = [[]]
    for step in _steps(key):
        nxt = []
        for p in paths:
            here = get(node, p)
            if step == "*":
                nxt += [[*p, i] for i in range(len(here))]
            else:
                nxt.append([*p, step])
        paths = nxt
    return paths


def get(node: Any, path: list[str | int]) -> Any:
    for step in path:
        node = node[step]
    return node


def put(node: Any, path: list[str | int], value: Any) -> None:
    get(node, path[:-1])[path[-1]] = value


def set_dotted(section: dict, key: str, value: Any) -> None:
    for path in expand(section, key):
        put(section, path, copy.deepcopy(value))


def _float(x: float) -> float:
    """A drawn float with 6 significant digits, as an engineer would type it."""
    return float(f"{x:.6g}")


def _value(draw, entry: dict[str, Any], default: Any) -> Any:
    if "choices" in entry:
        return copy.deepcopy(draw(st.sampled_from(entry["choices"])))
    if "integers" in entry:
        lo, hi = entry["integers"]
        return draw(st.integers(int(lo), int(hi)))
    if "range" in entry:
        lo, hi = (float(v) for v in entry["range"])
        return _float(draw(st.floats(lo, hi)))
    if "log_range" in entry:
        lo, hi = (math.log(float(v)) for v in entry["log_range"])
        return _float(math.exp(draw(st.floats(lo, hi))))
    lo, hi = (math.log(float(v)) for v in entry["scale"])
    factor = math.exp(draw(st.floats(lo, hi)))
    arr = np.asarray(default, dtype=float) * factor
    out = np.vectorize(_float)(arr) if arr.ndim else _float(float(arr))
    if isinstance(default, list):
        return np.asarray(out, dtype=float).tolist()
    if isinstance(default, int) and not isinstance(default, bool):
        return max(1, round(float(out)))
    return float(out)


def section_strategy(study: str, base: dict[str, Any]) -> st.SearchStrategy[dict]:
    """Valid-looking config sections of ``study`` around ``base`` (its default section)."""
    entries = load_ranges(study)
    mod = hooks(study)

    @st.composite
    def build(draw) -> dict:
        section = copy.deepcopy(base)
        for e in entries:
            for path in expand(section, e["key"]):
                if e.get("always") or draw(st.booleans()):
                    put(section, path, _value(draw, e, get(section, path)))
        if mod is not None and hasattr(mod, "adjust"):
            section = mod.adjust(draw, section)
        return section

    return build()


def examples(study: str, base: dict[str, Any]) -> list[dict]:
    """The study's kept failures (``EXAMPLES`` of its hook module) as whole sections."""
    mod = hooks(study)
    out = []
    for overrides in getattr(mod, "EXAMPLES", []) if mod else []:
        section = copy.deepcopy(base)
        for key, value in overrides.items():
            set_dotted(section, key, value)
        out.append(section)
    return out
