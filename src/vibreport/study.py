"""The study runner and the contract every study module follows.

A study module ``vibreport.studies.<id>`` defines

``STUDY``
    a :class:`StudyInfo` (id, title, source document);
``validate(cfg)``
    raise :class:`vibreport.config.ConfigError` for what the schema cannot
    express (shapes, symmetry, definiteness ...);
``run(cfg, out)``
    compute and write everything through the :class:`StudyOutput` ``out``.

Its package data lives beside its code, in ``vibreport/studies/<id>/``:

``inputs.yaml``
    one entry per config key: ``key``, ``default``, ``unit``, ``origin``
    (``source`` / ``inferred`` / ``assumed``) and ``note`` (where the value
    comes from). The report marks every input that differs from its default as
    changed by the user.
``printed.yaml``
    every number the source prints: ``id``, ``quantity``, ``unit``, ``value``
    (scalar, vector or matrix), ``where``, optional ``depends_on`` (config key
    prefixes; default: every input) and ``note``.

:func:`run_study` writes into a temporary sibling directory and renames it onto
``results/<id>`` only when the study finished, so a killed or failed run never
leaves a half-written study directory behind.
"""

from __future__ import annotations

import contextlib
import importlib.metadata
import json
import logging
import math
import re
import shutil
import time
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import yaml

from vibreport.config import config_digest, set_integers, validate_schema

if TYPE_CHECKING:
    import pandas as pd

__all__ = [
    "CLAIM_ABOUT",
    "COUNTED_KINDS",
    "KINDS",
    "KIND_MEANING",
    "ORIGINS",
    "STATUSES",
    "STATUS_MEANING",
    "StudyInfo",
    "StudyOutput",
    "agrees_to_digits",
    "classify",
    "default_status",
    "get_path",
    "load_inputs",
    "load_printed",
    "package_versions",
    "run_study",
    "significant_digits",
    "status_contradiction",
    "validate_config",
    "validate_config_cached",
]

#: Status of a source number: the one rule, stated identically in the README, the
#: index page and report.md (all three render or quote :data:`STATUS_MEANING`).
STATUSES = ("reproduced", "close", "source_error", "not_reproducible", "not_applicable")
STATUS_MEANING = {
    "reproduced": "ours agrees with the printed value to the significant digits the source "
                  "prints, or within 0.5 %",
    "close": "within 5 %, and not reproduced; the note says why",
    "source_error": "the source slipped or erred; the note names the error, and ours is the "
                    "correct value",
    "not_reproducible": "anything else; the note gives the diagnosis",
    "not_applicable": "the user changed an input the printed value depends on",
}
#: What a row of the source comparison is (``kind:`` in ``printed.yaml``, default ``printed``).
KINDS = ("printed", "statement", "code", "reconstructed", "input", "circular", "structural")
KIND_MEANING = {
    "printed": "a number the source prints; only these count in the status counts",
    "statement": "a claim or verdict of the source without a number of its own, turned into a "
                 "number by us (the quantity says how)",
    "code": "a value the source's code or settings imply, which the text does not print",
    "reconstructed": "a number the source printed but the OCR lost, reconstructed by us",
    "input": "an input of the source echoed back (it checks nothing, so it is not counted)",
    "circular": "a value derived from the number it is compared with (not a reproduction, "
                "so it is not counted)",
    "structural": "a structural zero or identity of the model, trivially reproduced (counted "
                  "apart)",
}
#: Kinds that count in a study's status counts (the scorecard).
COUNTED_KINDS = ("printed",)
#: What a claim is about: this run's results, or the source document itself.
CLAIM_ABOUT = ("inputs", "source")
CLAIM_COLUMNS = ["id", "about", "claim", "verdict", "value", "unit", "evidence"]
#: Where an input value comes from.
ORIGINS = ("source", "inferred", "assumed")
REPRODUCED_REL = 0.005
CLOSE_REL = 0.05

COMPARISON_COLUMNS = [
    "id", "quantity", "unit", "source_value", "computed_value", "rel_deviation", "status", "note",
    "kind",
]
log = logging.getLogger("vibreport")

CHECK_COLUMNS = ["id", "description", "expected", "computed", "tolerance", "passed"]


@dataclass(frozen=True)
class StudyInfo:
    """Identity of a study, shown on the report's cards and pages."""

    id: str
    title: str
    source: str  #: seed file name of the source document
    source_title: str  #: bibliographic description of the source
    summary: str = ""  #: one sentence for the index card


# --------------------------------------------------------------------------- data


def _data_file(study_id: str, name: str) -> Path:
    """A study's package data file, beside its code (``studies/<id>/<name>``)."""
    return Path(__file__).parent / "studies" / study_id / name


def load_inputs(study_id: str) -> list[dict[str, Any]]:
    """The input metadata of a study (``studies/<id>/inputs.yaml``)."""
    entries = yaml.safe_load(_data_file(study_id, "inputs.yaml").read_text(encoding="utf-8"))
    for e in entries:
        if e.get("origin") not in ORIGINS:
            raise ValueError(f"{study_id} input {e.get('key')}: origin must be one of {ORIGINS}")
    return entries


def load_printed(study_id: str) -> dict[str, dict[str, Any]]:
    """The source's printed values of a study (``studies/<id>/printed.yaml``), by id."""
    path = _data_file(study_id, "printed.yaml")
    entries = yaml.safe_load(path.read_text(encoding="utf-8")) or []
    out: dict[str, dict[str, Any]] = {}
    for e in entries:
        if e["id"] in out:
            raise ValueError(f"{path}: duplicate printed id {e['id']}")
        if e.setdefault("kind", "printed") not in KINDS:
            raise ValueError(f"{path}: {e['id']}: kind must be one of {KINDS}, not {e['kind']!r}")
        if e.get("digits") is not None:  # the digits rule: the text as printed decides
            shown = e.get("printed_as")
            if shown is None:
                raise ValueError(f"{path}: {e['id']}: digits needs printed_as (the text as the "
                                 "source prints it)")
            if significant_digits(str(shown)) != int(e["digits"]):
                raise ValueError(f"{path}: {e['id']}: digits {e['digits']} but {shown!r} has "
                                 f"{significant_digits(str(shown))} significant digit(s)")
        out[e["id"]] = e
    return out


_NUMBER = re.compile(r"[-+]?(?:\d{1,3}(?:[ ,\u2009]\d{3})+|\d+)?(?:\.\d+)?(?:[eE][-+]?\d+)?")


def significant_digits(text: str) -> int | None:
    """Significant digits of a number as printed (``"0.0330"`` 3, ``"110 000"`` 2, ``"5.6"`` 2).

    Leading zeros never count; trailing zeros of a number without a decimal point do
    not either (``"110 000"`` is two digits). A fraction (``"1/3"``), or text with no
    number or with several numbers, has none (``None``): such a value is judged by the
    0.5 % / 5 % bands alone.
    """
    found = [m.group(0) for m in _NUMBER.finditer(text) if any(c.isdigit() for c in m.group(0))]
    if len(found) != 1 or "/" in text:
        return None
    mantissa = re.split(r"[eE]", found[0].lstrip("+-"))[0].replace(" ", "").replace(",", "")
    mantissa = mantissa.replace("\u2009", "")
    if "." in mantissa:
        digits = mantissa.replace(".", "").lstrip("0")
        return len(digits) if digits else 1
    digits = mantissa.lstrip("0").rstrip("0")
    return len(digits) if digits else 1


def get_path(cfg: Any, key: str) -> Any:
    """Value at a dotted key path (``system.M``) of a config section."""
    node = cfg
    for part in key.split("."):
        node = node[part]
    return node


def _same(a: Any, b: Any) -> bool:
    """Structural equality that treats 1 and 1.0 alike."""
    if isinstance(a, bool) or isinstance(b, bool):
        return a is b or a == b
    if isinstance(a, int | float) and isinstance(b, int | float):
        return float(a) == float(b)
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(_same(a[k], b[k]) for k in a)
    if isinstance(a, list | tuple) and isinstance(b, list | tuple):
        return len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b, strict=True))
    return a == b


def classify(rel_deviation: float) -> str:
    """Default status from the relative deviation: reproduced / close / not_reproducible.

    NaN (no printed number to compare with) is not_reproducible.
    """
    if not math.isfinite(rel_deviation):
        return "not_reproducible"
    if abs(rel_deviation) <= REPRODUCED_REL:
        return "reproduced"
    if abs(rel_deviation) <= CLOSE_REL:
        return "close"
    return "not_reproducible"


def default_status(printed: float, computed: float, rel_deviation: float,
                   digits: int | None = None) -> str:
    """The frame's status rule (:data:`STATUS_MEANING`) for a printed and a computed value.

    ``reproduced`` if ``computed`` rounds to the ``digits`` significant figures the
    source prints, or within 0.5 %; ``close`` within 5 %; else ``not_reproducible``.
    """
    if digits is not None and agrees_to_digits(printed, computed, int(digits)):
        return "reproduced"
    return classify(rel_deviation)


def _rel_dev(printed: float, computed: float, abs_tol: float = 1e-12) -> float:
    """``(computed - printed)/printed``; against a printed 0, 0 within ``abs_tol``, else inf.

    A printed NaN (a number the source states but the OCR lost, or a claim with
    no number) gives NaN: such a row is never reproduced.
    """
    if math.isnan(printed):
        return math.nan
    if printed == 0.0:
        return 0.0 if abs(computed) <= abs_tol else math.inf
    return (computed - printed) / printed


def agrees_to_digits(printed: float, computed: float, digits: int) -> bool:
    """True if ``computed`` rounded to ``digits`` significant figures equals ``printed``.

    This is the convention's "agrees to the significant digits the source
    prints": 0.162 agrees with a printed 0.16 (two digits), 0.289 with 0.3 (one).
    """
    if not (math.isfinite(printed) and math.isfinite(computed)) or printed == 0.0:
        return False
    exponent = math.floor(math.log10(abs(printed))) - digits + 1
    return abs(computed - printed) <= 0.5 * 10.0**exponent * (1 + 1e-12)


def _flat(value: Any) -> list[tuple[str, float]]:
    import numpy as np

    arr = np.asarray(value, dtype=float)
    if arr.ndim == 0:
        return [("", float(arr))]
    return [
        ("[" + ",".join(str(i) for i in idx) + "]", float(arr[idx]))
        for idx in np.ndindex(arr.shape)
    ]


# --------------------------------------------------------------------------- output


@dataclass
class StudyOutput:
    """Collects and writes everything one study run produces.

    All paths are below ``root`` (``results/<id>`` once the run is committed).
    """

    info: StudyInfo
    cfg: dict[str, Any]
    root: Path
    inputs: list[dict[str, Any]] | None = None  #: default: ``studies/<id>/inputs.yaml``
    printed: dict[str, dict[str, Any]] | None = None  #: default: ``studies/<id>/printed.yaml``
    #: keys the quick build reduced (``config/quick.yaml``); ``None``: a full build
    quick: list[str] | None = None
    #: folder of the study's shard jobs' results (a study that splits its work, e.g. the
    #: tuned_mass_dampers Monte Carlo); ``None``: the study computes everything itself
    shards: Path | None = None
    changed: set[str] = field(init=False)
    reduced: set[str] = field(init=False)  #: changed inputs that are quick-build reductions
    results: dict[str, Any] = field(default_factory=dict)
    _tables: list[dict[str, Any]] = field(default_factory=list)
    _figures: list[dict[str, Any]] = field(default_factory=list)
    _comparison: list[dict[str, Any]] = field(default_factory=list)
    _checks: list[dict[str, Any]] = field(default_factory=list)
    _compared: set[str] = field(default_factory=set)
    _checks_not_applicable: list[dict[str, Any]] = field(default_factory=list)
    _claims: list[dict[str, Any]] = field(default_factory=list)
    #: False: figures are drawn (so a drawing error still fails the run) but not saved
    #: (the property tests); their page entries then have no image
    save_figures: bool = True
    #: saves the figures (:class:`vibreport.plotting.FigureSaver`); ``None``: one that
    #: saves them in this process, made on the first figure
    saver: Any = None

    def __post_init__(self) -> None:
        if self.inputs is None:
            self.inputs = load_inputs(self.info.id)
        if self.printed is None:
            self.printed = load_printed(self.info.id)
        self.changed = set()
        self.reduced = set()
        known = {e["key"] for e in self.inputs}
        for key in _leaf_keys(self.cfg):
            if key != "enabled" and not any(key == k or key.startswith(k + ".") for k in known):
                raise ValueError(f"{self.info.id}: config key {key} has no entry in inputs.yaml")
        for e in self.inputs:
            if not _same(get_path(self.cfg, e["key"]), e["default"]):
                self.changed.add(e["key"])
                k = e["key"]
                if any(q == k or q.startswith(k + ".") or k.startswith(q + ".")
                       for q in self.quick or ()):
                    self.reduced.add(k)

    @property
    def is_quick(self) -> bool:
        """True in a quick build (``quick: true``): reduced sizes, not the full study."""
        return self.quick is not None

    # -- source comparison ----------------------------------------------------
    def depends_changed(self, depends_on: list[str] | None) -> list[str]:
        """Changed input keys among ``depends_on`` prefixes (all inputs if ``None``).

        A cost budget (``budget: true`` in inputs.yaml) changes no result.
        """
        budgets = {e["key"] for e in self.inputs if e.get("budget")}
        changed = self.changed - budgets
        if depends_on is None:
            return sorted(changed)
        return sorted(k for k in changed if any(
            k == d or k.startswith(d + ".") or d.startswith(k + ".") for d in depends_on))

    def compare(self, pid: str, computed: Any, *, status: str | None = None,
                note: str | None = None) -> list[dict[str, Any]]:
        """Compare a printed value with ours and record one row per component.

        Parameters
        ----------
        pid : str
            Id of the entry in ``printed.yaml``.
        computed : float or array_like
            Our value, same shape as the printed one.
        status : str, optional
            Override of the default status from the deviation; ``source_error``
            and ``not_reproducible`` need a note (here or in ``printed.yaml``).
        note : str, optional
            Appended to the entry's note.
        """
        entry = self.printed[pid]
        if pid in self._compared:
            raise ValueError(f"{self.info.id}: printed value {pid} compared twice")
        self._compared.add(pid)
        printed = _flat(entry["value"])
        ours = _flat(computed)
        if len(printed) != len(ours):
            raise ValueError(f"{pid}: printed has {len(printed)} values, computed {len(ours)}")
        notes = " ".join(x for x in (entry.get("note"), note) if x)
        changed = self.depends_changed(entry.get("depends_on"))
        digits = entry.get("digits")
        slips = entry.get("source_error") or {}
        if not isinstance(slips, str):
            unknown = set(slips) - {suffix for suffix, _ in printed}
            if unknown:
                raise ValueError(f"{pid}: source_error names unknown components {sorted(unknown)}")
        rows = []
        for (suffix, pv), (_, cv) in zip(printed, ours, strict=True):
            rel = _rel_dev(pv, cv, float(entry.get("abs_tol", 1e-12)))
            to_digits = digits is not None and agrees_to_digits(pv, cv, int(digits))
            st = status or default_status(pv, cv, rel, digits)
            row_note = notes
            if to_digits and abs(rel) > REPRODUCED_REL:
                row_note = f"agrees to the {digits} significant digit(s) printed. {notes}".strip()
            slip = slips if isinstance(slips, str) else slips.get(suffix)
            if slip and status is None:  # the source slipped: named in printed.yaml
                st, row_note = "source_error", f"source error: {slip} {notes}".strip()
            if changed:
                st = "not_applicable"
                row_note = _changed_note(changed, self.reduced)
            _check_status(pid, st, pv, cv, rel, row_note, digits)
            rows.append({
                "id": pid + suffix, "quantity": entry["quantity"], "unit": entry.get("unit", "-"),
                "source_value": pv, "computed_value": cv,
                "rel_deviation": rel if math.isfinite(rel) else float("nan"),
                "status": st, "note": row_note, "kind": entry.get("kind", "printed"),
            })
        self._comparison.extend(rows)
        return rows

    # -- checks ---------------------------------------------------------------
    def check(self, cid: str, description: str, expected: float, computed: float,
              tolerance: float, *, rel: bool = False,
              pinned_to: list[str] | None = None) -> bool:
        """Record an independent check; ``passed`` is ``|computed - expected| <= tol``.

        With ``rel=True`` the tolerance is relative to ``|expected|``. ``pinned_to``:
        ``expected`` is a number the spec computed for the default inputs, and these
        are the input keys (prefixes) it depends on. If the user changed one of them
        the check does not apply: it is not recorded in ``checks.csv`` but listed in
        the manifest (``checks_not_applicable``) and on the page, and returns True.
        """
        if pinned_to is not None:
            changed = [k for k in self.depends_changed(pinned_to) if k not in self.reduced]
            if changed:
                self._checks_not_applicable.append({"id": cid, "description": description,
                                                    "changed": changed})
                return True
        expected, computed, tolerance = float(expected), float(computed), float(tolerance)
        bound = tolerance * abs(expected) if rel else tolerance
        passed = bool(abs(computed - expected) <= bound)
        kind = "relative tolerance" if rel else "absolute tolerance"
        if any(c["id"] == cid for c in self._checks):
            raise ValueError(f"{self.info.id}: check {cid} recorded twice")
        self._checks.append({
            "id": cid, "description": f"{description} [{kind}]", "expected": expected,
            "computed": computed, "tolerance": tolerance, "passed": passed,
        })
        return passed

    # -- claims ---------------------------------------------------------------
    def claim(self, cid: str, text: str, *, verdict: str, value: float | None = None,
              unit: str = "", evidence: list[str] | tuple[str, ...] = (),
              about: str = "inputs") -> dict[str, Any]:
        """Record a conclusion of the page, computed by the study for the inputs used.

        ``text`` is the whole sentence (Markdown, ``$...$`` maths), written from the
        results; ``verdict`` the short computed word or phrase it rests on ("holds",
        "worse", "+3.2 %"); ``value``/``unit`` the number; ``evidence`` the tables and
        figures that show it (``"table:<name>"``, ``"figure:<name>"``, checked when the
        study finishes). ``about="source"`` marks a statement about the source document
        (its slips, its printed values) rather than about this run. Templates render a
        claim with ``{{ claim("<id>") }}``; the page lists every claim in its
        conclusions table, and the id ``summary`` is the index card's summary.
        """
        if about not in CLAIM_ABOUT:
            raise ValueError(f"{self.info.id}: claim {cid}: about must be one of {CLAIM_ABOUT}")
        if any(c["id"] == cid for c in self._claims):
            raise ValueError(f"{self.info.id}: claim {cid} recorded twice")
        if not str(text).strip() or not str(verdict).strip():
            raise ValueError(f"{self.info.id}: claim {cid} needs a text and a verdict")
        for e in evidence:
            kind, _, name = str(e).partition(":")
            if kind not in ("table", "figure") or not name:
                raise ValueError(f"{self.info.id}: claim {cid}: evidence {e!r} must be "
                                 "'table:<name>' or 'figure:<name>'")
        if value is not None:
            value = float(value)
            if not math.isfinite(value):
                raise ValueError(f"{self.info.id}: claim {cid}: value {value} is not finite")
        row = {"id": cid, "about": about, "claim": " ".join(str(text).split()),
               "verdict": str(verdict), "value": value, "unit": unit,
               "evidence": list(evidence)}
        self._claims.append(row)
        return row

    # -- tables and figures ---------------------------------------------------
    def table(self, name: str, df: pd.DataFrame, caption: str, *, show: int | bool = 30,
              columns: list[str] | None = None) -> Path:
        """Write ``tables/<name>.csv``; ``show`` = rows shown in the report (False: link only).

        ``columns``: the columns the report shows (default: all); the CSV has them all.
        """
        from vibreport.tables import write_csv

        path = write_csv(df, self.root / "tables" / f"{name}.csv")
        shown = list(df.columns) if columns is None else list(columns)
        if set(shown) - set(df.columns):
            raise ValueError(f"{name}: shown columns {sorted(set(shown) - set(df.columns))} "
                             "are not in the table")
        self._tables.append({"name": name, "file": f"tables/{name}.csv", "caption": caption,
                             "show": int(show) if show is not True else 30,
                             "columns": list(df.columns), "shown_columns": shown,
                             "rows": len(df)})
        return path

    def figure(self, name: str, fig, caption: str, *, data: list[str] | None = None) -> None:
        """Write ``figures/<name>.svg`` and ``.png``; ``data`` names the tables behind it.

        The figure is taken as it is now and saved by :attr:`saver` (in a worker
        process, while the study goes on); :meth:`finish` waits for it. A quick
        build writes the SVG only (the PNG costs as much again); its pages link no PNG.
        """
        if not self.save_figures:
            self._figures.append({"name": name, "caption": caption, "svg": None, "png": None,
                                  "data": [f"tables/{d}.csv" for d in (data or [])]})
            return
        if self.saver is None:
            from vibreport.plotting import FigureSaver

            self.saver = FigureSaver(workers=0)
        self.saver.submit(fig, self.root / "figures" / name,
                          ("svg",) if self.is_quick else ("svg", "png"))
        self._figures.append({"name": name, "caption": caption,
                              "svg": f"figures/{name}.svg",
                              "png": None if self.is_quick else f"figures/{name}.png",
                              "data": [f"tables/{d}.csv" for d in (data or [])]})

    def background(self, fn, *args):
        """Start ``fn(*args)`` in the figure saver's worker process if there is one (else
        it runs when its result is asked for); returns a :class:`vibreport.plotting.Task`
        whose ``result()`` gives the value. ``fn`` must be importable and ``args``
        picklable; the value must not depend on the process (it is the same code).
        While this process waits for a task, it saves queued figures itself.
        """
        if self.saver is None:
            from vibreport.plotting import FigureSaver

            self.saver = FigureSaver(workers=0)
        return self.saver.call(fn, *args)

    # -- commit ---------------------------------------------------------------
    def finish(self, code: str = "") -> dict[str, Any]:
        import pandas as pd

        from vibreport.tables import write_csv

        if self.saver is not None:
            self.saver.close()  # every figure is on disk before anything reads them
        missing = sorted(set(self.printed) - self._compared)
        if missing:
            raise ValueError(f"{self.info.id}: printed values without a comparison: {missing}")
        for t in self._tables + self._figures:
            for d in t.get("data", []):
                if not (self.root / d).exists():
                    raise ValueError(f"{self.info.id}: figure {t['name']} cites missing {d}")
        names = {"table": {t["name"] for t in self._tables},
                 "figure": {f["name"] for f in self._figures}}
        for c in self._claims:
            for e in c["evidence"]:
                kind, _, name = e.partition(":")
                if name not in names[kind]:
                    raise ValueError(f"{self.info.id}: claim {c['id']} cites missing {e}")
        write_csv(pd.DataFrame(self._comparison, columns=COMPARISON_COLUMNS),
                  self.root / "source_comparison.csv")
        write_csv(pd.DataFrame([{**c, "evidence": " ".join(c["evidence"])} for c in self._claims],
                               columns=CLAIM_COLUMNS), self.root / "claims.csv")
        write_csv(pd.DataFrame(self._checks, columns=CHECK_COLUMNS), self.root / "checks.csv")
        inputs = []
        for e in self.inputs:
            inputs.append({"key": e["key"], "value": get_path(self.cfg, e["key"]),
                           "default": e["default"], "unit": e.get("unit", "-"),
                           "origin": e["origin"], "note": e.get("note", ""),
                           "changed": e["key"] in self.changed,
                           "reduced": e["key"] in self.reduced})
        manifest = {
            "study": self.info.id, "title": self.info.title, "source": self.info.source,
            "source_title": self.info.source_title, "summary": self.info.summary,
            "code": code, "config_digest": config_digest(self.cfg), "inputs": inputs,
            "tables": self._tables, "figures": self._figures,
            "results": _plain(self.results), "claims": _plain(self._claims),
        }
        if self.is_quick:  # a full build's manifest stays as it was
            manifest["quick"] = {"reduced": sorted(self.reduced)}
        if self._checks_not_applicable:  # so does a default run's
            manifest["checks_not_applicable"] = self._checks_not_applicable
        (self.root / "manifest.json").write_text(
            json.dumps(manifest, indent=1, sort_keys=True, allow_nan=False) + "\n",
            encoding="utf-8")
        return manifest


def _changed_note(changed: list[str], reduced: set[str]) -> str:
    """Why a printed value is not_applicable: the quick build's reductions, the user's edits."""
    quick = [k for k in changed if k in reduced]
    user = [k for k in changed if k not in reduced]
    parts = []
    if quick:
        parts.append("quick build: depends on the reduced " + ", ".join(quick)
                     + " (the full build compares it)")
    if user:
        parts.append("inputs changed by the user: " + ", ".join(user))
    return "; ".join(parts)


def status_contradiction(status: str, printed: float, computed: float, rel: float,
                         digits: int | None = None) -> str | None:
    """Why ``status`` contradicts the deviation and the printed digits, or ``None``.

    ``reproduced`` and ``close`` must be what the rule (:func:`default_status`) gives;
    ``not_reproducible`` must not be a value the rule reproduces. ``source_error`` and
    ``not_applicable`` may have any deviation (their note says why).
    """
    if status not in STATUSES:
        return f"unknown status {status}"
    rule = default_status(printed, computed, rel, digits)
    if status in ("reproduced", "close") and rule != status:
        return f"marked {status} with deviation {rel:.3g} (the rule gives {rule})"
    if status == "not_reproducible" and rule == "reproduced":
        return f"marked not_reproducible with deviation {rel:.3g} (the rule gives reproduced)"
    return None


def _check_status(pid: str, status: str, printed: float, computed: float, rel: float,
                  note: str, digits: int | None = None) -> None:
    why = status_contradiction(status, printed, computed, rel, digits)
    if why and status != "not_applicable":
        raise ValueError(f"{pid}: {why}")
    if status in ("close", "source_error", "not_reproducible", "not_applicable") and not note:
        raise ValueError(f"{pid}: status {status} needs a note")


def _leaf_keys(cfg: dict[str, Any], prefix: str = "") -> list[str]:
    out = []
    for k, v in cfg.items():
        key = f"{prefix}{k}"
        if isinstance(v, dict) and v:
            out.extend(_leaf_keys(v, key + "."))
        else:
            out.append(key)
    return out


def _plain(obj: Any) -> Any:
    """numpy scalars/arrays to JSON-ready Python objects; NaN/inf to None."""
    import numpy as np  # here, not at the top: the report job imports this module, not numpy

    if isinstance(obj, dict):
        return {str(k): _plain(v) for k, v in obj.items()}
    if isinstance(obj, list | tuple):
        return [_plain(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return _plain(obj.tolist())
    if isinstance(obj, np.generic):
        obj = obj.item()
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    return obj


# --------------------------------------------------------------------------- runner


def validate_config(config: Mapping[str, Any], schema: str | Path | Mapping,
                    studies: list[str] | None = None) -> list[list]:
    """Validate a workflow config; raise :class:`ConfigError` on the first problem.

    The frame's checks and the schema run first on the whole config
    (:func:`vibreport.config.validate_schema`: no NaN or infinity anywhere, types,
    ranges, unknown keys; integral floats at integer keys converted in place).
    Then each study's ``validate(section)`` runs the checks a schema cannot
    express (matrix shapes, symmetry, definiteness, consistent vector lengths,
    cost budgets): every enabled study, or, when ``studies`` names them, exactly
    those, enabled or not (``vibreport run <study>`` runs it). Only the studies'
    light ``__init__``/``inputs`` modules are imported (no numba, scipy,
    matplotlib or pandas). Returns the key paths converted to ``int``.
    """
    from vibreport.studies import load_study

    converted = validate_schema(config, schema)
    for study_id, section in config.items():
        if studies is None:
            wanted = isinstance(section, Mapping) and section.get("enabled", False)
        else:
            wanted = study_id in studies
        if wanted:
            load_study(study_id).validate(section)
    return converted


def run_study(study_id: str, cfg: dict[str, Any], outdir: str | Path,
              quick: list[str] | None = None, shards: str | Path | None = None,
              save_figures: bool = True) -> dict[str, Any]:
    """Validate ``cfg``, run the study and commit ``outdir`` atomically.

    ``quick`` (a quick build): the keys of ``cfg`` the quick build reduced
    (:func:`vibreport.config.quick_keys`); the pages then say which source values
    depend on them. ``shards``: the folder of the study's shard jobs' results
    (:attr:`StudyOutput.shards`). ``save_figures=False`` draws every figure but saves
    none (the property tests). Returns the manifest written to ``outdir/manifest.json``.
    """
    from vibreport import code_digest
    from vibreport.plotting import FigureSaver, style_context
    from vibreport.studies import load_study, study_code_parts

    t_start = time.perf_counter()
    module = load_study(study_id)
    module.validate(cfg)
    _import_pipeline(module)
    outdir = Path(outdir)
    tmp = outdir.with_name(f".{outdir.name}.partial")
    if tmp.exists():
        shutil.rmtree(tmp)
    tmp.mkdir(parents=True)
    try:
        # the saver's worker processes start now and save figures while the study computes
        with FigureSaver(**({} if save_figures else {"workers": 0})) as saver:
            out = StudyOutput(module.STUDY, cfg, tmp,
                              quick=None if quick is None else list(quick),
                              shards=None if shards is None else Path(shards), saver=saver,
                              save_figures=save_figures)
            with style_context():  # every figure of the study gets the project style
                module.run(cfg, out)
            t_wait = time.perf_counter()
            manifest = out.finish(code=code_digest(*study_code_parts(study_id)))
            t_wait = time.perf_counter() - t_wait
        # benchmarks/bench_study_compute.py reads this line from logs/<study>.log
        log.info("timing %s: %.3f s total, %.3f s saving %d figures (%s), CPU time in %d "
                 "worker process(es)%s and this one; %.3f s finishing", study_id,
                 time.perf_counter() - t_start, saver.cpu_seconds, saver.count,
                 "SVG" if out.is_quick else "SVG+PNG", saver.workers,
                 f" ({saver.start_method})" if saver.start_method else "", t_wait)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    if outdir.exists():
        shutil.rmtree(outdir)
    tmp.replace(outdir)
    return manifest


def _import_pipeline(module) -> None:
    """Import the study's ``pipeline`` (its ``run`` imports it only when called, so that
    validating a config stays light) before the figure saver starts its workers: a forked
    worker then starts with every module the study uses, instead of importing them itself
    when its first task arrives (about 1 s of the worker's CPU time in a one-study rerun of
    nonlinear_transmissibility). A study without a ``pipeline`` module, or a stand-in that
    is no package (a test's), is left as it is."""
    import importlib.util

    if not hasattr(module, "__path__"):
        return
    name = f"{module.__name__}.pipeline"
    if importlib.util.find_spec(name) is not None:
        importlib.import_module(name)


def validate_config_cached(config: Mapping[str, Any], schema: str | Path,
                           cache_dir: str | Path) -> bool:
    """:func:`validate_config`, skipped if this exact config already passed it.

    The key is the SHA-256 of the config (canonical JSON), the schema file, the
    code digest of every study (which covers the studies' ``inputs`` and the
    frame's ``config.py`` and ``study.py``) and the versions of jsonschema and
    numpy. A pass leaves a file ``validated-<key>`` in ``cache_dir`` (holding the
    key paths whose integral floats the validation converted, replayed on a hit)
    (replacing an older one), so a no-op ``snakemake -n`` on a built tree does not
    import jsonschema again. A config that fails is never cached. Returns True if
    the validation ran.
    """
    import hashlib

    from vibreport import code_digest
    from vibreport.studies import available_studies, study_code_parts

    h = hashlib.sha256(json.dumps(config, sort_keys=True, default=str).encode())
    h.update(Path(schema).read_bytes())
    for study in available_studies():
        h.update(f"{study}={code_digest(*study_code_parts(study))}".encode())
    for dist in ("jsonschema", "numpy"):
        with contextlib.suppress(importlib.metadata.PackageNotFoundError):
            h.update(f"{dist}={importlib.metadata.version(dist)}".encode())
    stamp = Path(cache_dir) / f"validated-{h.hexdigest()[:32]}"
    if stamp.is_file():
        # replay what the validation changed: integral floats at integer keys
        with contextlib.suppress(ValueError, KeyError, IndexError, TypeError):
            set_integers(config, json.loads(stamp.read_text(encoding="utf-8") or "[]"))
            return False
    converted = validate_config(config, schema)
    try:
        stamp.parent.mkdir(parents=True, exist_ok=True)
        for old in stamp.parent.glob("validated-*"):
            old.unlink()
        stamp.write_text(json.dumps(converted), encoding="utf-8")
    except OSError:
        pass  # a read-only tree validates every time
    return True


def package_versions() -> dict[str, str]:
    """Versions of the packages a result depends on, for provenance."""
    import platform

    out = {"python": platform.python_version()}
    for name in ("vibreport", "numpy", "scipy", "pandas", "matplotlib", "numba", "jinja2",
                 "snakemake"):
        try:
            out[name] = importlib.metadata.version(name)
        except importlib.metadata.PackageNotFoundError:
            out[name] = "not installed"
    return out

