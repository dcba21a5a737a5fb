"""Assemble study results into HTML pages and one Markdown report.

One context per study (:func:`study_context`) is rendered by two sets of
templates: ``templates/*.html.j2`` (autoescaped) and ``templates/report.md.j2``.
Each study's prose lives in its template section ``templates/studies/<id>.md.j2``:
Markdown with Jinja, rendered once per output format. In HTML, Markdown becomes
HTML through markdown-it (raw HTML disabled, so config strings cannot inject
markup) and LaTeX becomes MathML (latex2mathml), so equations render without
network access; in Markdown, maths takes GitHub's forms (``$`...`$`` inline,
```` ```math ```` blocks).

Numbering: studies are numbered 1..n in config order; figures, tables and
equations are numbered within a study as ``Figure 2.3``, ``Table 2.1``,
``(2.4)``, identically in both outputs.

Nothing time-dependent is written: two builds from the same commit, config and
results give identical bytes.
"""

from __future__ import annotations

import csv
import functools
import json
import math
import re
import subprocess
from collections import Counter
from dataclasses import dataclass, field
from html import escape as html_escape
from pathlib import Path
from typing import Any

import jinja2
from latex2mathml.converter import convert as latex_to_mathml
from markdown_it import MarkdownIt
from markupsafe import Markup
from mdit_py_plugins.amsmath import amsmath_plugin
from mdit_py_plugins.dollarmath import dollarmath_plugin

from vibreport.config import config_digest
from vibreport.study import KIND_MEANING, KINDS, STATUS_MEANING, STATUSES

__all__ = ["build_report", "fmt_number", "git_commit", "study_context"]

#: rows of a long table shown inline; the CSV link always has the full table
MAX_ROWS = 40
#: the banner of every page of a quick build (``quick: true``, config/quick.yaml)
QUICK_BANNER = "quick build: reduced sizes, not the full study"

_INLINE_MATH = re.compile(r"(?<![\\$])\$(?!\s)([^$\n]+?)(?<!\s)\$(?!\$)")


# ----------------------------------------------------------------------------- formatting


def fmt_number(x: Any, digits: int = 6) -> str:
    """Compact, stable text for a table cell: ints as ints, floats to ``digits`` sig. figs."""
    if isinstance(x, bool) or x is None:
        return "" if x is None else str(x)
    if isinstance(x, int):
        return str(x)
    if isinstance(x, float):
        if math.isnan(x):
            return ""
        if math.isinf(x):
            return "inf" if x > 0 else "-inf"
        if x == int(x) and abs(x) < 1e15:
            return str(int(x))
        return f"{x:.{digits}g}"
    if isinstance(x, list | tuple):
        return "[" + ", ".join(fmt_number(v, digits) for v in x) + "]"
    if isinstance(x, dict):
        return "{" + ", ".join(f"{k}: {fmt_number(v, digits)}" for k, v in x.items()) + "}"
    return str(x)


def _number(x: Any) -> float:
    """A finite number for the prose filters; anything else is a template error."""
    if isinstance(x, bool) or not isinstance(x, int | float) or not math.isfinite(x):
        raise ValueError(f"a number filter got {x!r}; guard missing values in the template")
    return float(x)


def _sig(x: Any, n: int = 4) -> str:
    if isinstance(x, list | tuple):
        return fmt_number([_number(v) for v in x], n)
    return fmt_number(_number(x), n)


def _fixed(x: Any, n: int = 3) -> str:
    return f"{_number(x):.{n}f}"


def _pct(x: Any, n: int = 2) -> str:
    return f"{100 * _number(x):.{n}f} %"


def _signed_pct(x: Any, n: int = 2) -> str:
    return f"{100 * _number(x):+.{n}f} %"


def git_commit(repo: Path) -> str:
    """``git describe``-like commit id of ``repo`` (``+dirty`` if modified), or ``unknown``."""
    try:
        sha = subprocess.run(["git", "rev-parse", "--short=12", "HEAD"], cwd=repo,
                             capture_output=True, text=True, check=True).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"],
                               cwd=repo, capture_output=True, text=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        return "unknown"
    return sha + ("+dirty" if dirty.strip() else "")


# ----------------------------------------------------------------------------- numbering


@dataclass
class Numbering:
    """Figure / table / equation numbers of one study (``<study number>.<k>``)."""

    study_no: int
    figures: dict[str, str] = field(default_factory=dict)
    tables: dict[str, str] = field(default_factory=dict)
    equations: dict[str, str] = field(default_factory=dict)

    def add(self, kind: str, name: str) -> str:
        book = getattr(self, kind)
        if name not in book:
            book[name] = f"{self.study_no}.{len(book) + 1}"
        return book[name]


def anchor(kind: str, number: str) -> str:
    return f"{kind}-{number.replace('.', '-')}"


# ----------------------------------------------------------------------------- prose sections


class _Prose:
    r"""Renders a study's template section for one output format.

    Templates write maths as ``$...$`` (inline) and ``{% call eq(name) %}...{% endcall %}``
    (numbered display). For HTML, markdown-it parses the maths (mdit-py-plugins'
    ``dollarmath`` and ``amsmath``) and latex2mathml renders it; for Markdown the
    maths is rewritten in GitHub's forms, ``$`...`$`` and ```` ```math ```` blocks,
    which GitHub's renderer leaves alone (no ``\,`` eaten, no ``_`` as emphasis).
    """

    BLOCKS = ("decision", "purpose", "model", "discussion", "ambiguities")

    def __init__(self, env: jinja2.Environment, fmt: str, num: Numbering,
                 claims: dict[str, dict[str, Any]] | None = None):
        self.env, self.fmt, self.num = env, fmt, num
        self.claims = claims or {}
        self._md = _html_markdown() if fmt == "html" else None

    # helpers visible in the template section
    def eq(self, name: str, latex: str | None = None, caller=None) -> str:
        """Numbered display equation; LaTeX as argument or as a ``{% call %}`` body."""
        if caller is not None:
            latex = caller()
        no = self.num.add("equations", name)
        body = " ".join(latex.split())  # one line: no blank line can end the block
        if self.fmt == "md":
            return f"\n\n```math\n{body} \\qquad ({no})\n```\n\n"
        return f"\n\n$$\n{body}\n$$ ({no})\n\n"  # dollarmath: a labelled block

    def eqref(self, name: str) -> str:
        no = self.num.equations[name]
        return f"({no})" if self.fmt == "md" else f"[({no})](#{anchor('eq', no)})"

    def _ref(self, kind: str, word: str, name: str) -> str:
        book = getattr(self.num, kind)
        if name not in book:
            raise KeyError(f"{word.lower()} {name!r} is not in the study's results")
        no = book[name]
        text = f"{word} {no}"
        return text if self.fmt == "md" else f"[{text}](#{anchor(word.lower(), no)})"

    def fig(self, name: str) -> str:
        return self._ref("figures", "Figure", name)

    def tab(self, name: str) -> str:
        return self._ref("tables", "Table", name)

    def evidence(self, refs: list[str]) -> str:
        """``Table 3.4, Figure 3.2`` for a claim's ``table:<name>``/``figure:<name>`` list."""
        out = []
        for e in refs:
            kind, _, name = e.partition(":")
            out.append(self.tab(name) if kind == "table" else self.fig(name))
        return ", ".join(out)

    def claim(self, cid: str) -> str:
        """A claim of the study (``claims.csv``) as a sentence with its evidence."""
        if cid not in self.claims:
            raise KeyError(f"claim {cid!r} is not in the study's results")
        c = self.claims[cid]
        refs = self.evidence(c["evidence"])
        text = c["claim"]
        if not refs:
            return text
        if text.endswith("."):
            return f"{text[:-1]} ({refs})."
        return f"{text} ({refs})"

    def inline(self, text: str) -> str:
        """Markdown ``text`` as inline HTML (html) or GitHub Markdown (md)."""
        if self.fmt == "md":
            return gfm_math(text)
        return self._md.renderInline(text)

    def render(self, template_name: str, context: dict[str, Any]) -> dict[str, str]:
        try:
            tpl = self.env.get_template(template_name)
        except jinja2.TemplateNotFound:
            return dict.fromkeys(self.BLOCKS, "")
        ctx = tpl.new_context({**context, "eq": self.eq, "eqref": self.eqref,
                               "fig": self.fig, "tab": self.tab, "claim": self.claim,
                               "claims": self.claims})
        out = {}
        for block in self.BLOCKS:
            text = "".join(tpl.blocks[block](ctx)) if block in tpl.blocks else ""
            out[block] = self._finish(text.strip())
        return out

    def _finish(self, text: str) -> str:
        if not text:
            return text
        if self.fmt == "md":
            return re.sub(r"\n{3,}", "\n\n", gfm_math(text))
        return self._md.render(text)


@functools.lru_cache(maxsize=4096)
def _mathml(latex: str, display: bool) -> str:
    """MathML of a TeX formula (memoized: a report converts the same symbols hundreds of
    times)."""
    mathml = latex_to_mathml(latex.strip(), display="block" if display else "inline")
    # the TeX source as the accessible text of the formula
    alt = html_escape(" ".join(latex.split()), quote=True)
    return mathml.replace("<math", f'<math alttext="{alt}"', 1)


def _html_markdown() -> MarkdownIt:
    """markdown-it for the prose: CommonMark + tables, no raw HTML, maths to MathML."""
    md = MarkdownIt("commonmark", {"html": False, "typographer": False}).enable("table")
    md.use(dollarmath_plugin, allow_labels=True, allow_space=False, allow_digits=True,
           allow_blank_lines=False, label_normalizer=lambda label: label.strip())
    md.use(amsmath_plugin)

    def inline(self, tokens, idx, options, env):
        return _mathml(tokens[idx].content, display=False)

    def block(self, tokens, idx, options, env):
        return f'<div class="equation">{_mathml(tokens[idx].content, display=True)}</div>\n'

    def labelled(self, tokens, idx, options, env):
        no = tokens[idx].info
        return (f'<div class="equation" id="{anchor("eq", no)}">'
                f'{_mathml(tokens[idx].content, display=True)}'
                f'<span class="eqno">({html_escape(no)})</span></div>\n')

    md.add_render_rule("math_inline", inline)
    md.add_render_rule("math_inline_double", block)
    md.add_render_rule("math_block", block)
    md.add_render_rule("math_block_label", labelled)
    md.add_render_rule("amsmath", block)
    # prose tables scroll inside their own box on a narrow screen, like the data tables
    md.add_render_rule("table_open", lambda self, tokens, idx, options, env:
                       '<div class="tablewrap"><table>\n')
    md.add_render_rule("table_close", lambda self, tokens, idx, options, env:
                       "</table></div>\n")
    return md


_FENCE = re.compile(r"^(```|~~~).*?^\1[ \t]*$", re.MULTILINE | re.DOTALL)
_CODE_SPAN = re.compile(r"(`+).+?\1", re.DOTALL)


def gfm_math(text: str) -> str:
    """Inline ``$...$`` as GitHub's ``$`...`$`` (outside code); ``$$`` blocks as ```` ```math ````.

    The rule for inline maths is dollarmath's as used for HTML: no space after the
    opening or before the closing ``$``, no ``$`` escaped with a backslash.
    """
    def inline(chunk: str) -> str:
        out, pos = [], 0
        for m in _CODE_SPAN.finditer(chunk):
            out.append(_INLINE_MATH.sub(lambda x: f"$`{x.group(1)}`$", chunk[pos:m.start()]))
            out.append(m.group(0))
            pos = m.end()
        out.append(_INLINE_MATH.sub(lambda x: f"$`{x.group(1)}`$", chunk[pos:]))
        return "".join(out)

    text = re.sub(r"^\$\$\n(.*?)\n\$\$$", lambda m: f"```math\n{m.group(1)}\n```", text,
                  flags=re.MULTILINE | re.DOTALL)
    out, pos = [], 0
    for m in _FENCE.finditer(text):
        out.append(inline(text[pos:m.start()]))
        out.append(m.group(0))
        pos = m.end()
    out.append(inline(text[pos:]))
    return "".join(out)


def _bytecode_cache(folder: Path | None) -> jinja2.BytecodeCache | None:
    """Jinja's on-disk cache of compiled templates (keyed by each template's source
    checksum: an edited template is compiled again), or None. Compiling the report's
    templates was a third of a report build."""
    if folder is None:
        return None
    folder.mkdir(parents=True, exist_ok=True)
    return jinja2.FileSystemBytecodeCache(str(folder))


def _prose_env(template_dir: Path, cache: jinja2.BytecodeCache | None = None
               ) -> jinja2.Environment:
    env = jinja2.Environment(loader=jinja2.FileSystemLoader(template_dir), autoescape=False,
                             undefined=jinja2.StrictUndefined, keep_trailing_newline=True,
                             bytecode_cache=cache)
    env.filters.update(sig=_sig, fixed=_fixed, pct=_pct, signed_pct=_signed_pct)
    return env


# ----------------------------------------------------------------------------- context


@dataclass(frozen=True)
class _Csv:
    """A CSV table as the pages read it: the header and typed cells, row by row.

    :func:`_read_csv` types every column as ``pandas.read_csv(keep_default_na=False,
    na_values=[""])`` would (the report's reader before; importing pandas was a third of
    the report job): int if every cell is an integer, float if every cell is a number (an
    empty cell is NaN), bool if every cell is ``True`` or ``False`` (also ``TRUE``,
    ``true`` ...), else text (an empty cell is NaN). Tests compare the cells as the pages
    show them with pandas' on edge cases and on every CSV of five studies' default runs.
    """

    columns: list[str]
    rows: list[list[Any]]

    def __len__(self) -> int:
        return len(self.rows)

    def column(self, name: str) -> list[Any]:
        j = self.columns.index(name)
        return [row[j] for row in self.rows]

    def select(self, names: list[str]) -> _Csv:
        """Only the columns ``names``, in that order (a missing one is a KeyError)."""
        missing = [n for n in names if n not in self.columns]
        if missing:
            raise KeyError(f"no column {missing} in the table")
        js = [self.columns.index(n) for n in names]
        return _Csv(list(names), [[row[j] for j in js] for row in self.rows])

    def where(self, keep: list[bool]) -> _Csv:
        return _Csv(self.columns, [row for row, k in zip(self.rows, keep, strict=True) if k])

    def with_column(self, name: str, values: list[Any]) -> _Csv:
        """The table with column ``name`` set to ``values`` (added last if new)."""
        if name in self.columns:
            j = self.columns.index(name)
            rows = [[*r[:j], v, *r[j + 1:]] for r, v in zip(self.rows, values, strict=True)]
            return _Csv(self.columns, rows)
        return _Csv([*self.columns, name],
                    [[*r, v] for r, v in zip(self.rows, values, strict=True)])


_INT_CELL = re.compile(r"[+-]?[0-9]+\Z")
_FLOAT_CELL = re.compile(
    r"[+-]?(?:(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?|inf|infinity)\Z", re.IGNORECASE)
_TRUE_CELLS = frozenset({"True", "TRUE", "true"})
_BOOL_CELLS = _TRUE_CELLS | {"False", "FALSE", "false"}


def _typed(cells: list[str]) -> list[Any]:
    """One column's cells typed as pandas types them (see :class:`_Csv`)."""
    present = [c for c in cells if c != ""]
    complete = len(present) == len(cells)
    if present and all(_INT_CELL.match(c) for c in present):
        return [int(c) for c in cells] if complete else [float(c) if c else math.nan
                                                          for c in cells]
    if present and all(_FLOAT_CELL.match(c) for c in present):
        return [float(c) if c else math.nan for c in cells]
    if present and all(c in _BOOL_CELLS for c in present):
        return [(c in _TRUE_CELLS) if c else math.nan for c in cells]
    return [c if c else math.nan for c in cells]


def _column_names(header: list[str]) -> list[str]:
    """A repeated column name gets ``.1``, ``.2`` ... (as pandas names them)."""
    seen: Counter[str] = Counter()
    columns = []
    for name in header:
        columns.append(f"{name}.{seen[name]}" if seen[name] else name)
        seen[name] += 1
    return columns


def _csv_shape(path: Path) -> tuple[list[str], int]:
    """The column names and the row count of ``path``, without typing a cell (the long
    tables are linked, not shown)."""
    data = path.read_bytes()
    if b'"' not in data and b"\r" not in data:  # no quoted field, one line per row
        lines = [line for line in data.split(b"\n") if line]
        if not lines:
            return [], 0
        return _column_names(lines[0].decode("utf-8").split(",")), len(lines) - 1
    lines = _csv_lines(path)
    return (_column_names(lines[0]), len(lines) - 1) if lines else ([], 0)


def _csv_lines(path: Path) -> list[list[str]]:
    """The rows of ``path`` as the csv module reads them, blank lines skipped (as pandas)."""
    with path.open(newline="", encoding="utf-8") as fh:
        return [row for row in csv.reader(fh) if row]


def _read_csv(path: Path) -> _Csv:
    """``path`` as a :class:`_Csv`: blank lines skipped, repeated column names numbered
    (:func:`_column_names`); an empty file is a table without columns."""
    lines = _csv_lines(path)
    if not lines:
        return _Csv([], [])
    columns, body = _column_names(lines[0]), lines[1:]
    width = len(columns)
    body = [(row + [""] * (width - len(row)))[:width] for row in body]
    typed = [_typed([row[j] for row in body]) for j in range(width)]
    return _Csv(columns, [list(cells) for cells in zip(*typed, strict=True)] if body else [])


def _rows(table: _Csv, limit: int | None = None) -> list[list[str]]:
    rows = table.rows if limit is None else table.rows[:limit]
    return [[fmt_number(v) for v in row] for row in rows]


def _is_nan(x: Any) -> bool:
    return isinstance(x, float) and math.isnan(x)


def _numeric(x: Any, *, coerce: bool) -> float:
    """A cell as a float (``pandas.to_numeric``): text that is no number is NaN with
    ``coerce``, else a ValueError."""
    if isinstance(x, bool | int | float):
        return float(x)
    if isinstance(x, str) and _FLOAT_CELL.match(x.strip()):
        return float(x)
    if coerce:
        return math.nan
    raise ValueError(f"not a number: {x!r}")


def _collapse_notes(rows: list[list[str]], with_kind: bool = False) -> list[list[str]]:
    """Show a printed entry's note once: on its first component and on non-reproduced rows.

    The relative deviation is shown in percent.
    The CSV keeps the note on every row; the pages drop the repeats of a reproduced
    vector or matrix entry, which would otherwise fill the table with copies.
    With ``with_kind`` the rows carry the kind after the note (CSV order) and come
    back as ``..., status, kind, note`` (the pages' order).
    """
    out, previous = [], (None, None)
    for row in rows:
        base, status, note = row[0].split("[", 1)[0], row[6], row[7]
        shown = note if (base, note) != previous or status != "reproduced" else ""
        previous = (base, note)
        kind = [row[8]] if with_kind else []
        out.append([*row[:5], _rel_text(row[5]), row[6], *kind, shown])
    return out


def _rel_text(cell: str) -> str:
    """Relative deviation as a signed percentage (``-5.18 %``) for the pages."""
    try:
        value = float(cell)
    except ValueError:
        return cell
    if value == 0:
        return "0 %"
    return f"{100 * value:+.3g} %"


#: columns of the source comparison as the pages show them (the CSV has them all)
SHOWN_COMPARISON = ["id", "quantity", "unit", "source_value", "computed_value",
                    "rel_deviation", "status", "kind", "note"]


def _comparison_view(comparison: _Csv) -> dict[str, Any]:
    """What the pages show of a source comparison: counts, the rows that need attention.

    Status counts are over ``kind == printed`` rows only; the other kinds are counted
    apart. Every row that is not reproduced, or reproduced only to the printed digits
    (deviation over 0.5 %), is shown (any kind); the other reproduced rows are
    summarised (count by kind, largest deviation; the rows without a numeric deviation, such
    as statements that hold, counted apart) and stay in the CSV.
    """
    kinds = (comparison.column("kind") if "kind" in comparison.columns
             else ["printed"] * len(comparison))
    kinds = ["printed" if _is_nan(k) else k for k in kinds]
    df = comparison.with_column("kind", kinds)
    status = df.column("status")
    counts = Counter(s for s, k in zip(status, kinds, strict=True) if k == "printed")
    other_kinds = Counter(k for k in kinds if k != "printed")
    dev = [abs(_numeric(v, coerce=True)) for v in df.column("rel_deviation")]
    # shown: every row not reproduced, and the rows reproduced only to the printed digits
    show = [s != "reproduced" or d > 0.005 for s, d in zip(status, dev, strict=True)]
    rest = [i for i, shown in enumerate(show) if not shown]
    # a hidden row without a numeric deviation (a statement that holds, a structural row) is
    # not "reproduced within 0.5 %": counted apart
    numeric = [i for i in rest if not math.isnan(dev[i])]
    other = [i for i in rest if math.isnan(dev[i])]
    by_kind = Counter(kinds[i] for i in numeric)
    by_kind_other = Counter(kinds[i] for i in other)
    return {
        "counts": {s: counts.get(s, 0) for s in STATUSES}, "n_compared": kinds.count("printed"),
        "other_kinds": {k: other_kinds[k] for k in KINDS if other_kinds.get(k)},
        "other_counts": {s: sum(k != "printed" and t == s for k, t in zip(kinds, status, strict=True))
                         for s in STATUSES},
        "n_rows": len(df),
        "header": SHOWN_COMPARISON,
        "rows": _collapse_notes(
            _rows(df.where(show).select(SHOWN_COMPARISON[:7] + ["note", "kind"])), with_kind=True),
        "n_hidden": len(rest),
        "n_hidden_numeric": len(numeric),
        "hidden_by_kind": {k: by_kind[k] for k in KINDS if by_kind.get(k)},
        "n_hidden_other": len(other),
        "hidden_other_by_kind": {k: by_kind_other[k] for k in KINDS if by_kind_other.get(k)},
        "hidden_max_rel": max((dev[i] for i in numeric), default=0.0),
    }


def _passed(checks: _Csv) -> list[bool]:
    return [str(v) == "True" for v in checks.column("passed")]


def _checks_view(checks: _Csv) -> dict[str, Any]:
    """What the pages show of the checks: every failed one, and the tightest passed one."""
    if not len(checks):
        return {"rows": [], "n_hidden": 0, "tightest": None}
    passed = _passed(checks)
    tightest, share = None, -math.inf
    for i, row in enumerate(checks.select(["id", "description", "computed", "expected",
                                           "tolerance"]).rows):
        ident, description, computed, expected, tol = row
        computed, expected = _numeric(computed, coerce=False), _numeric(expected, coerce=False)
        bound = _numeric(tol, coerce=False)
        if isinstance(description, str) and description.endswith("[relative tolerance]"):
            bound *= abs(expected)
        if not (bound > 0 and passed[i]):
            continue
        ratio = abs(computed - expected) / bound
        if ratio > share:  # the first of equal maxima; NaN never counts
            tightest, share = {"id": ident, "description": description, "share": ratio}, ratio
    if share < 0.01:  # worth naming only if it uses its tolerance
        tightest = None
    return {"rows": _rows(checks.where([not p for p in passed])), "n_hidden": sum(passed),
            "tightest": tightest}


def _not_applicable_checks(manifest: dict[str, Any]) -> dict[str, Any] | None:
    """Checks pinned to the spec's numbers for inputs the user changed: count and keys."""
    rows = manifest.get("checks_not_applicable") or []
    if not rows:
        return None
    keys = sorted({k for r in rows for k in r["changed"]})
    return {"n": len(rows), "inputs": keys}


_SVG_SIZE = re.compile(r'<svg[^>]*?\swidth="([\d.]+)pt"\s+height="([\d.]+)pt"')


def _svg_size(path: Path) -> dict[str, int]:
    """CSS pixel ``width`` and ``height`` of a matplotlib SVG (for the ``<img>`` attributes)."""
    try:
        head = path.read_text(encoding="utf-8")[:2000]
    except OSError:
        return {"width": 0, "height": 0}
    m = _SVG_SIZE.search(head)
    if not m:
        return {"width": 0, "height": 0}
    return {"width": round(float(m.group(1)) * 4 / 3), "height": round(float(m.group(2)) * 4 / 3)}


def study_context(study_id: str, study_no: int, results_dir: Path,
                  template_dir: Path, cache: jinja2.BytecodeCache | None = None
                  ) -> dict[str, Any]:
    """Everything one study's page and Markdown section show, read once for both.

    Keys: ``id, no, title, source, source_title, summary, code, config_digest,
    inputs, comparison, counts, checks, checks_passed, figures, tables, prose``;
    ``prose`` maps each output format (``html``, ``md``) to the rendered blocks of
    the study's template section. Figure and table entries carry their number and
    paths relative to ``results_dir``.
    """
    root = results_dir / study_id
    manifest = json.loads((root / "manifest.json").read_text(encoding="utf-8"))
    num = Numbering(study_no)
    comparison = _read_csv(root / "source_comparison.csv")
    checks = _read_csv(root / "checks.csv")
    fixed_tables = {
        "claims": ("Conclusions of this page, each computed by the study for the inputs "
                   "used: the claim, its verdict, the number it rests on and the table or "
                   "figure that shows it (about: inputs = this run's results; source = the "
                   "source document). All rows are in the CSV."),
        "inputs": ("Inputs. Origin: source = printed in the source; inferred = derived from "
                   "the source with the evidence in the note; assumed = not in the source. "
                   "Inputs changed by the user are marked."),
        "source_comparison": ("Source value against ours: every row that is not reproduced "
                              "or is reproduced only to the printed digits (kind: printed = "
                              "a number the source prints; statement, code and "
                              "reconstructed rows are labelled). All rows are in the CSV."),
        "checks": ("Independent checks (closed forms, second methods, limiting cases) that "
                   "failed. All checks, with expected and computed values, are in the CSV."),
    }
    for name in fixed_tables:
        if name != "claims" or manifest.get("claims"):  # a study without claims: no table
            num.add("tables", name)
    for t in manifest["tables"]:
        num.add("tables", t["name"])
    for f in manifest["figures"]:
        num.add("figures", f["name"])

    prefix = f"{study_id}/"
    tables = []
    for t in manifest["tables"]:
        limit = min(t["show"], MAX_ROWS) if t["show"] else 0
        if limit:
            df = _read_csv(root / t["file"])
            columns, n_rows = df.columns, len(df)
            rows = _rows(df.select(t.get("shown_columns") or columns), limit)
        else:  # linked only: its shape is enough
            (columns, n_rows), rows = _csv_shape(root / t["file"]), []
        header = list(t.get("shown_columns") or columns)
        if set(header) - set(columns):
            raise KeyError(f"{t['file']}: no column {sorted(set(header) - set(columns))}")
        tables.append({**t, "number": num.tables[t["name"]], "path": prefix + t["file"],
                       "header": header, "rows": rows, "n_rows": n_rows,
                       "truncated": limit < n_rows, "n_columns": len(columns)})
    figures = [{**f, "number": num.figures[f["name"]],
                "svg": prefix + f["svg"] if f.get("svg") else None,
                "png": prefix + f["png"] if f.get("png") else None,
                "data": [prefix + d for d in f["data"]],
                **(_svg_size(root / f["svg"]) if f.get("svg") else {"width": 0, "height": 0})}
               for f in manifest["figures"]]
    view = _comparison_view(comparison)
    checks_view = _checks_view(checks)
    inputs = [{**i, "value_text": fmt_number(i["value"]),
               "default_text": fmt_number(i["default"])} for i in manifest["inputs"]]
    for i in inputs:
        i["origin_text"] = ("reduced for the quick build" if i.get("reduced") else
                            "changed by the user" if i["changed"] else i["origin"])
    quick = None
    if "quick" in manifest:  # a quick build: what was reduced, which source values it touches
        quick = {"reduced": [i for i in inputs if i.get("reduced")],
                 "not_applicable": sum(str(v).startswith("quick build")
                                       for v in comparison.column("note"))
                 if len(comparison) else 0}

    claims = {c["id"]: c for c in manifest.get("claims") or []}
    prose_ctx = {"r": manifest["results"], "inputs": inputs, "manifest": manifest}
    env = _prose_env(template_dir, cache)
    section = f"studies/{study_id}.md.j2"
    html_prose = _Prose(env, "html", num, claims)
    md_prose = _Prose(env, "md", num, claims)
    prose = {"html": {k: Markup(v) for k, v in html_prose.render(section, prose_ctx).items()},
             "md": md_prose.render(section, prose_ctx)}
    claim_rows = {"html": [], "md": []}
    for c in claims.values():
        value = "" if c.get("value") is None else fmt_number(c["value"]) + (
            f" {c['unit']}" if c.get("unit") else "")
        claim_rows["html"].append({
            "id": c["id"], "about": c["about"], "verdict": c["verdict"], "value": value,
            "claim": Markup(html_prose.inline(c["claim"])),
            "evidence": Markup(html_prose.inline(html_prose.evidence(c["evidence"])))})
        claim_rows["md"].append({
            "id": c["id"], "about": c["about"], "verdict": c["verdict"], "value": value,
            "claim": md_prose.inline(" ".join(c["claim"].split()).replace("|", "\\|")),
            "evidence": md_prose.evidence(c["evidence"])})
    summary = claims["summary"]["claim"] if "summary" in claims else manifest["summary"]
    summary = {"html": Markup(html_prose.inline(summary)), "md": md_prose.inline(summary)}
    changed_inputs = [i for i in inputs if i["changed"] and not i.get("reduced")]
    return {
        "id": study_id, "no": study_no, "title": manifest["title"],
        "source": manifest["source"], "source_title": manifest["source_title"],
        "summary": summary, "code": manifest["code"],
        "claims": claim_rows, "claims_number": num.tables.get("claims"),
        "claims_path": prefix + "claims.csv" if (root / "claims.csv").is_file() else None,
        "changed_inputs": changed_inputs,
        "config_digest": manifest["config_digest"],
        "inputs": inputs, "inputs_number": num.tables["inputs"],
        "comparison_header": view["header"], "comparison": view["rows"],
        "comparison_view": view,
        "comparison_number": num.tables["source_comparison"],
        "comparison_path": prefix + "source_comparison.csv",
        "counts": view["counts"], "n_compared": view["n_compared"],
        "checks_header": list(checks.columns), "checks": checks_view["rows"],
        "checks_view": checks_view,
        "checks_number": num.tables["checks"], "checks_path": prefix + "checks.csv",
        "checks_passed": sum(_passed(checks)) if len(checks) else 0,
        "n_checks": len(checks), "fixed_captions": fixed_tables,
        "checks_not_applicable": _not_applicable_checks(manifest),
        "figures": figures, "tables": tables, "prose": prose, "quick": quick,
    }


# ----------------------------------------------------------------------------- build


def _page_env(template_dir: Path, autoescape: bool,
              cache: jinja2.BytecodeCache | None = None) -> jinja2.Environment:
    env = jinja2.Environment(loader=jinja2.FileSystemLoader(template_dir),
                             autoescape=autoescape, undefined=jinja2.StrictUndefined,
                             trim_blocks=True, lstrip_blocks=True, keep_trailing_newline=True,
                             bytecode_cache=cache)
    env.filters.update(num=fmt_number, sig=_sig, pct=_pct, md_cell=_md_cell,
                       anchor_id=lambda no, kind: anchor(kind, no))
    return env


_MD_SPECIAL = re.compile(r"([\\`*_\[\]|])")


def md_escape(x: Any, *, markdown: bool = True) -> str:
    """Text for report.md that renders as itself: HTML and (optionally) Markdown escaped.

    ``<``, ``>`` and ``&`` become entities (no raw HTML reaches a viewer that
    renders it, as GitHub does); with ``markdown`` the inline syntax characters
    (backslash, backtick, ``*``, ``_``, brackets, ``|``) are backslash-escaped and
    newlines become spaces, so user text can neither format nor link nor break a
    table row.
    """
    text = str(x).replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
    if markdown:
        text = _MD_SPECIAL.sub(r"\\\1", text).replace("\r", " ").replace("\n", " ")
    return text


def _md_cell(x: Any) -> str:
    return md_escape(x)


def _md_study(c: dict[str, Any]) -> dict[str, Any]:
    """A study's context for report.md: captions HTML-escaped (cells go through md_cell)."""
    return {**c, "prose": c["prose"]["md"], "claims": c["claims"]["md"],
            "summary": c["summary"]["md"],
            "figures": [{**f, "caption": md_escape(f["caption"], markdown=False)}
                        for f in c["figures"]],
            "tables": [{**t, "caption": md_escape(t["caption"], markdown=False)}
                       for t in c["tables"]]}


def build_report(*, studies: list[str], results_dir: Path, out_dir: Path, template_dir: Path,
                 config: dict[str, Any], repo: Path | None = None,
                 missing: str = "error", bytecode_cache: Path | None = None) -> list[Path]:
    """Render ``index.html``, one ``<study>.html`` per study and ``report.md`` into ``out_dir``.

    Links to figures and CSV files are relative (``../<study>/...``), so the whole
    ``results/`` folder can be moved or uploaded as one artefact.

    A study without results (no ``<results_dir>/<study>/manifest.json``) is an
    error with ``missing="error"`` (the workflow, which built them all); with
    ``missing="card"`` (``vibreport report``) the reports show what exists and
    the index has a "not built" card for the rest. Studies keep their number
    in ``studies`` either way.

    ``bytecode_cache``: a folder for Jinja's compiled templates (the workflow's is
    ``.snakemake/vibreport/jinja``), None to compile them in every build; the pages are
    the same bytes either way.
    """
    from vibreport.integrity import prune_pages

    if missing not in ("error", "card"):
        raise ValueError(f"missing must be 'error' or 'card', not {missing!r}")
    absent = [s for s in studies if not (results_dir / s / "manifest.json").is_file()]
    if absent and missing == "error":
        raise FileNotFoundError(f"no results for {', '.join(absent)} in {results_dir}")
    numbers = {s: i + 1 for i, s in enumerate(studies)}
    not_built = [{"id": s, "no": numbers[s]} for s in absent]
    studies = [s for s in studies if s not in absent]
    from vibreport.study import package_versions

    out_dir.mkdir(parents=True, exist_ok=True)
    provenance = {
        "versions": package_versions(),
        "git_commit": git_commit(repo or Path.cwd()),
        "config_digest": config_digest(config),
    }
    written = []
    cache = _bytecode_cache(bytecode_cache)
    html_env = _page_env(template_dir, autoescape=True, cache=cache)
    md_env = _page_env(template_dir, autoescape=False, cache=cache)
    contexts = [study_context(s, numbers[s], results_dir, template_dir, cache) for s in studies]
    html_ctx = [{**c, "prose": c["prose"]["html"], "claims": c["claims"]["html"],
                 "summary": c["summary"]["html"]} for c in contexts]
    md_ctx = [_md_study(c) for c in contexts]
    nav = [{"id": c["id"], "no": c["no"], "title": c["title"]} for c in html_ctx]
    # a quick build (config/quick.yaml) is marked on every page
    quick = bool(config.get("quick")) or any(c["quick"] is not None for c in contexts)
    common = {"provenance": provenance, "nav": nav, "rel": "../", "statuses": STATUSES,
              "status_meaning": STATUS_MEANING, "kinds": KINDS, "kind_meaning": KIND_MEANING,
              "quick_build": quick, "quick_banner": QUICK_BANNER,
              "not_built": not_built}

    index = out_dir / "index.html"
    index.write_text(html_env.get_template("index.html.j2").render(studies=html_ctx, **common),
                     encoding="utf-8")
    written.append(index)
    for c in html_ctx:
        page = out_dir / f"{c['id']}.html"
        page.write_text(html_env.get_template("study.html.j2").render(s=c, **common),
                        encoding="utf-8")
        written.append(page)

    md = out_dir / "report.md"
    md.write_text(md_env.get_template("report.md.j2").render(studies=md_ctx, **common),
                  encoding="utf-8")
    written.append(md)
    # exactly the pages of this report: a disabled or removed study's page goes
    prune_pages(out_dir, written)
    return written
