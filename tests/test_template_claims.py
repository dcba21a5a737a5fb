"""The decision blocks render computed claims: no verdict word or number as literal text.

A verdict on a page ("better", "worse", "safe", "optimal" ...) and the numbers it rests
on come from the study's results for the inputs used (``out.claim``), so that a page
built from a user's inputs cannot state the source's verdict. This test strips every
Jinja expression and statement and every ``$...$`` formula from each study's
"What this means" block and asserts that no digit and no verdict word is left.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
TEMPLATES = sorted((REPO / "templates" / "studies").glob("*.md.j2"))
VERDICT_WORDS = re.compile(
    r"\b(better|worse|safer?|unsafe|optimal|wrong|fails?|exceeds?|isolates?|survives?|"
    r"holds?|unconservative|conservative|too (?:early|late|high|low))\b", re.IGNORECASE)


def _decision(text: str) -> str:
    m = re.search(r"{%-?\s*block decision\s*-?%}(.*?){%-?\s*endblock", text, re.DOTALL)
    return m.group(1) if m else ""


def _literal(text: str) -> str:
    """The literal text of a template part: Jinja and maths removed."""
    text = re.sub(r"{#.*?#}", " ", text, flags=re.DOTALL)
    text = re.sub(r"{{.*?}}", " ", text, flags=re.DOTALL)
    text = re.sub(r"{%.*?%}", " ", text, flags=re.DOTALL)
    text = re.sub(r"\$\$.*?\$\$", " ", text, flags=re.DOTALL)
    text = re.sub(r"\$[^$]*\$", " ", text)
    text = re.sub(r"(?m)^\s*\d+\.\s", " ", text)  # the markers of a numbered list
    return re.sub(r"(?i)what the source gets wrong", " ", text)  # a heading, not a verdict


@pytest.mark.parametrize("path", TEMPLATES, ids=lambda p: p.name.split(".")[0])
def test_decision_block_holds_no_literal_verdict_or_number(path):
    literal = _literal(_decision(path.read_text(encoding="utf-8")))
    digits = re.findall(r"[^\s]*\d[^\s]*", literal)
    words = VERDICT_WORDS.findall(literal)
    assert not digits, f"numbers written into the decision block: {digits}"
    assert not words, f"verdict words written into the decision block: {words}"


def test_the_lint_sees_a_literal_verdict():
    tpl = "{% block decision %}The design {{ claim('x') }} is **better** at 3.2 kN.{% endblock %}"
    literal = _literal(_decision(tpl))
    assert VERDICT_WORDS.findall(literal) == ["better"]
    assert re.findall(r"[^\s]*\d[^\s]*", literal) == ["3.2"]
