"""The frame's guarantees against bad input (issue 12), without Snakemake.

YAML loading (YAML 1.2 numbers, duplicate keys, line and column), the CLI's
one-line errors with exit code 2, the check verdict, Markdown escaping of user
text, and the helpers that keep results/ consistent (vibreport.integrity).
"""

from __future__ import annotations

import json
import math

import pytest
import yaml

from vibreport.cli import main
from vibreport.config import (
    ConfigError,
    ConfigFileError,
    check_budget,
    check_values,
    load_config,
    parse_yaml,
)
from vibreport.integrity import clean_partials, failed_checks, prune_pages, withdraw_stale_report
from vibreport.study import validate_config

XSS = "<script>alert(1)</script><img src=x onerror=alert(2)>"

# ----------------------------------------------------------------------------- YAML


@pytest.mark.parametrize(("text", "value"), [
    ("x: 1e10", 1e10), ("x: 2E-3", 2e-3), ("x: 2.0e+9", 2e9), ("x: -1.5", -1.5), ("x: .5", 0.5),
    ("x: 3", 3), ("x: 010", 10), ("x: 0x1f", 31), ("x: 0o17", 15), ("x: 1.", 1.0),
    ("x: true", True), ("x: '1e10'", "1e10"), ("x: 1_000", "1_000"), ("x: 12:30", "12:30"),
])
def test_yaml_12_numbers(text, value):
    got = parse_yaml(text)["x"]
    assert got == value and type(got) is type(value)


def test_yaml_non_finite_are_read_then_refused():
    cfg = parse_yaml("a: .nan\nb: -.inf\n")
    assert math.isnan(cfg["a"]) and cfg["b"] == -math.inf
    with pytest.raises(ConfigError, match=r"config error at a: NaN is not allowed; must be a finite"):
        check_values(cfg)


@pytest.mark.parametrize(("text", "message"), [
    ("s:\n  enabled: true\n  enabled: false\n",
     "config error at s.enabled: duplicate key 'enabled' in c.yaml (lines 2 and 3)"),
    ("s:\n  cases:\n    - {id: a, id: b}\n",
     "config error at s.cases[0].id: duplicate key 'id' in c.yaml (line 3, columns 8 and 15)"),
    ("s:\n  a: [1, 2\n  b: 3\n", "config error at c.yaml, line 3, column 4: YAML syntax error"),
    ("s:\n\ta: 1\n", "config error at c.yaml, line 2, column 1: YAML syntax error"),
    ("s: a: b\n", "config error at c.yaml, line 1, column 5: YAML syntax error"),
])
def test_yaml_errors_name_the_place(text, message):
    with pytest.raises(ConfigFileError) as err:
        parse_yaml(text, "c.yaml")
    assert str(err.value).startswith(message)
    assert "\n" not in str(err.value)


def test_load_config_missing_empty_and_not_a_mapping(tmp_path):
    with pytest.raises(ConfigFileError, match="config error at .*nope.yaml: no such file"):
        load_config(tmp_path / "nope.yaml")
    (tmp_path / "list.yaml").write_text("- 1\n- 2\n")
    with pytest.raises(ConfigFileError, match="must be a mapping of study sections"):
        load_config(tmp_path / "list.yaml")
    (tmp_path / "empty.yaml").write_text("")
    (tmp_path / "base.yaml").write_text("s:\n  enabled: true\n")
    assert load_config(tmp_path / "base.yaml", tmp_path / "empty.yaml") == {
        "s": {"enabled": True}}  # an empty overlay changes nothing


@pytest.mark.parametrize(("text", "words"), [
    ("", "the file holds no study sections (it is empty or only comments); a config file maps "
         "each study id to its section"),
    ("# nothing here\n", "the file holds no study sections"),
    ("{}\n", "the file holds no study sections"),
    ("- a\n- b\n", "must be a mapping of study sections, found a list of 2 item(s)"),
    ("42\n", "must be a mapping of study sections, found the number 42"),
    ("hello\n", "must be a mapping of study sections, found the text 'hello'"),
])
def test_config_file_that_is_no_mapping_is_refused_in_vibreports_words(tmp_path, capsys, text,
                                                                       words):
    """Issue 20: not Snakemake's "Config file must be given as JSON or YAML with keys at top
    level", but the file and what is missing, from load_config, the CLI and the workflow."""
    path = tmp_path / "config.yaml"
    path.write_text(text)
    with pytest.raises(ConfigFileError) as err:
        load_config(path)
    assert str(err.value) == f"config error at {path}: {words}" or \
        str(err.value).startswith(f"config error at {path}: {words}")
    code, _, stderr = _cli(capsys, "validate", str(path))
    assert code == 2 and stderr.startswith(f"vibreport: config error at {path}: {words}")
    assert stderr.count("\n") == 1

    from types import SimpleNamespace

    from vibreport.config import workflow_config

    settings = SimpleNamespace(configfiles=(), replace_workflow_config=False, config={})
    with pytest.raises(SystemExit) as exit_:
        workflow_config(SimpleNamespace(config_settings=settings), path)
    assert exit_.value.code == 2
    assert capsys.readouterr().err.startswith(f"vibreport: config error at {path}: {words}")
    # the configfile: directive reads the default even when --configfile replaces it
    (tmp_path / "mine.yaml").write_text("s:\n  enabled: true\n")
    settings.configfiles, settings.replace_workflow_config = [str(tmp_path / "mine.yaml")], True
    with pytest.raises(SystemExit):
        workflow_config(SimpleNamespace(config_settings=settings), path)
    assert words in capsys.readouterr().err


@pytest.mark.slow
def test_snakemake_with_an_empty_config_or_a_bidi_override_says_so_in_one_line(repo, tmp_path):
    from wf_helpers import copy_repo, smk

    wd = copy_repo(repo, tmp_path / "wd")
    (wd / "config" / "config.yaml").write_text("")
    proc = smk(wd, "-n", check=False)
    assert proc.returncode == 2, proc.stdout + proc.stderr
    assert proc.stderr.strip() == (
        "vibreport: config error at config/config.yaml: the file holds no study sections (it "
        "is empty or only comments); a config file maps each study id to its section "
        "(central_difference:, feeder_bowl:, ... each with enabled: and its keys), as the "
        "default config shipped with vibreport does")
    assert "WorkflowError" not in proc.stdout + proc.stderr
    assert not (wd / "results").exists()
    # a refused value exits 2 as well (workflow/rules/common.smk), e.g. a bidi override
    (wd / "config" / "config.yaml").write_text((repo / "config" / "config.yaml").read_text())
    (tmp_path / "bidi.yaml").write_text('feeder_bowl:\n  plates:\n    material: "st\\u202eeel"\n')
    proc = smk(wd, "-n", "--configfile", str(tmp_path / "bidi.yaml"), check=False)
    assert proc.returncode == 2, proc.stdout + proc.stderr
    assert proc.stderr.strip().splitlines()[-1].startswith(
        'vibreport: config error at feeder_bowl.plates.material: "st\\u202eeel" is not allowed; '
        "must not contain Unicode format characters (U+202E RIGHT-TO-LEFT OVERRIDE")
    assert not (wd / "results").exists()


def test_load_config_merges_like_snakemake(tmp_path):
    (tmp_path / "a.yaml").write_text("s:\n  enabled: true\n  x: {a: 1, b: 2}\n")
    (tmp_path / "b.yaml").write_text("s:\n  x: {b: 1e3}\n")
    cfg = load_config(tmp_path / "a.yaml", tmp_path / "b.yaml", overrides={"t": {"enabled": 0}})
    assert cfg == {"s": {"enabled": True, "x": {"a": 1, "b": 1000.0}}, "t": {"enabled": 0}}


def test_repository_yaml_files_read_the_same_as_pyyaml(repo):
    """The repository's own files have no YAML 1.1-only numbers: both loaders agree."""
    from vibreport.config import load_yaml

    for path in [repo / "config" / "config.yaml", repo / "config" / "schema.yaml"]:
        assert load_yaml(path) == yaml.safe_load(path.read_text())


# ----------------------------------------------------------------------------- values


@pytest.mark.parametrize("text", [
    "steel", "Stahl 1.4301", "café", "Ø 12 mm", "µm", "नमस्ते", "क्\u200dष", "می\u200cخواهم",
    "👩\u200d💻", "emoji 🙂",
])
def test_ordinary_unicode_text_is_accepted(text):
    """Letters of any script, symbols, and a zero-width (non-)joiner between letters or
    emoji (where it belongs) are fine."""
    check_values({"s": {"material": text}})


@pytest.mark.parametrize(("text", "code"), [
    ("steel\u202e", "U+202E RIGHT-TO-LEFT OVERRIDE"), ("a\u202ab", "U+202A LEFT-TO-RIGHT EMBEDDING"),
    ("a\u2067b\u2069", "U+2067 RIGHT-TO-LEFT ISOLATE"), ("a\u200fb", "U+200F RIGHT-TO-LEFT MARK"),
    ("a\u061cb", "U+061C ARABIC LETTER MARK"), ("\ufeffsteel", "U+FEFF ZERO WIDTH NO-BREAK SPACE"),
    ("ste\u200bel", "U+200B ZERO WIDTH SPACE"), ("a\u2060b", "U+2060 WORD JOINER"),
    ("st\u00adeel", "U+00AD SOFT HYPHEN"), ("\u200dsteel", "U+200D ZERO WIDTH JOINER"),
    ("steel \u200c", "U+200C ZERO WIDTH NON-JOINER"),
])
def test_unicode_format_characters_are_refused_in_values_and_keys(text, code):
    """Issue 20: a bidirectional override reached the pages raw; every Cf character is
    refused with its code point, in values and in keys."""
    with pytest.raises(ConfigError) as err:
        check_values({"s": {"plates": {"material": text}}})
    message = str(err.value)
    assert message.startswith('config error at s.plates.material: "')
    assert f"must not contain Unicode format characters ({code} at position " in message
    assert message.isascii() and "\n" not in message  # the value is shown escaped
    with pytest.raises(ConfigError, match=r"keys must not contain Unicode format characters"):
        check_values({"s": {text: 1}})


def test_c1_controls_and_line_separators_are_refused():
    with pytest.raises(ConfigError, match=r"must not contain control characters .*U\+0085"):
        check_values({"s": "a\x85b"})
    with pytest.raises(ConfigError, match="must not contain line or paragraph separators"):
        check_values({"s": "a\u2029b"})


def test_full_match_pattern_and_strictly_decreasing():
    schema = {"type": "object", "properties": {
        "id": {"type": "string", "pattern": "^[a-z]+$"},
        "dt": {"type": "array", "strictlyDecreasing": True}}}
    validate_config({"id": "abc", "dt": [3, 2, 1]}, schema)
    # a trailing newline passes a plain JSON Schema search of ^...$; not here
    from vibreport.config import _validator_class

    assert list(_validator_class()(schema).iter_errors({"id": "abc\n"}))
    with pytest.raises(ConfigError, match=r"config error at dt: \[3, 3\] .*strictly decreasing"):
        validate_config({"dt": [3, 3]}, schema)


def test_check_budget_message():
    check_budget("s.n", 10, 100.0, 1000.0, "s.max_cost", 100)
    with pytest.raises(ConfigError) as err:
        check_budget("s.n", 10**9, 8e9, 1e8, "s.max_bytes", 12500000, what="memory", unit="B")
    assert str(err.value) == (
        "config error at s.n: 1000000000 is not allowed; estimated memory 8e+09 B exceeds the "
        "budget s.max_bytes = 1e+08 B; largest allowed value: 12500000")
    with pytest.raises(ConfigError, match="estimated cost inf"):
        check_budget("s.n", 10, math.inf, 1.0, "s.max", 1)


# ----------------------------------------------------------------------------- CLI


def _cli(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


@pytest.fixture
def cfg_file(tmp_path, repo):
    def write(text_edit=None, **kw):
        text = (repo / "config" / "config.yaml").read_text()
        if text_edit:
            old, new = text_edit
            assert old in text
            text = text.replace(old, new, 1)
        path = tmp_path / "config.yaml"
        path.write_text(text)
        return str(path)
    return write


@pytest.mark.parametrize(("edit", "fragment"), [
    (("  enabled: true", "  enabled: true\n  enabled: false"), "duplicate key 'enabled'"),
    (("omega: 12.5", "omega: [12.5"), "YAML syntax error"),
    (("omega: 12.5", "omega: .nan"), "central_difference.load.omega: NaN is not allowed"),
    (("mass_kg: 40.0", "mass_kg: -40.0"), "feeder_bowl.bowl.mass_kg: -40.0"),
])
def test_cli_validate_user_errors_are_one_line_exit_2(capsys, cfg_file, repo, edit, fragment):
    code, _, err = _cli(capsys, "validate", cfg_file(edit),
                          "--schema", str(repo / "config" / "schema.yaml"))
    assert code == 2
    assert fragment in err
    assert err.startswith("vibreport: config error at ") and err.count("\n") == 1


def test_cli_missing_file_and_unknown_study(capsys, tmp_path, repo):
    code, _, err = _cli(capsys, "validate", str(tmp_path / "missing.yaml"))
    assert code == 2 and "no such file" in err and err.count("\n") == 1
    code, _, err = _cli(capsys, "run", "nosuch", "--config", str(repo / "config" / "config.yaml"))
    assert code == 2 and err.startswith("vibreport: config error at nosuch:")
    assert "unknown study; known studies: " in err and "central_difference" in err
    assert err.count("\n") == 1


def test_cli_validate_checks_disabled_sections(capsys, cfg_file, repo):
    """A disabled section with a bad value is not "valid": `run` of it would fail."""
    text = (repo / "config" / "config.yaml").read_text()
    fb = text.index("feeder_bowl:\n  enabled: true")
    bad = text[:fb] + text[fb:].replace("enabled: true", "enabled: false", 1).replace(
        "l1_m: 0.2032", "l1_m: 0.1", 1)
    path = cfg_file()
    with open(path, "w") as fh:
        fh.write(bad)
    schema = str(repo / "config" / "schema.yaml")
    code, _, err = _cli(capsys, "validate", path, "--schema", schema)
    assert code == 2 and "feeder_bowl.air_damping.l1_m" in err
    code, _, err = _cli(capsys, "run", "feeder_bowl", "--config", path, "--schema", schema)
    assert code == 2 and "feeder_bowl.air_damping.l1_m" in err and err.count("\n") == 1


@pytest.mark.parametrize("where", ["proc", "below_a_file", "a_file"])
def test_cli_run_out_that_cannot_be_a_folder_is_one_line(capsys, tmp_path, repo, where):
    """Issue 20: --out /proc/... and --out below a regular file printed a traceback (the
    job's logging) before the one line; now one line at --out, nothing is created."""
    (tmp_path / "afile").write_text("x")
    out = {"proc": "/proc/vibreport_out", "below_a_file": str(tmp_path / "afile" / "sub"),
           "a_file": str(tmp_path / "afile")}[where]
    code, stdout, err = _cli(capsys, "run", "vehicle_models", "--quick", "--out", out,
                             "--config", str(repo / "config" / "config.yaml"))
    assert code == 2 and stdout == ""
    assert err.startswith(f'vibreport: config error at --out: "{out}" is not allowed; ')
    assert err.count("\n") == 1 and "Traceback" not in err
    why = {"proc": "no folder can be created in /proc (",
           "below_a_file": f"{tmp_path / 'afile'} is a file, not a folder",
           "a_file": "it is a file, not a folder"}[where]
    assert why in err
    assert not (tmp_path / ".vehicle_models.partial").exists()


def test_cli_run_failure_on_the_terminal_has_no_traceback(capsys, monkeypatch, tmp_path, repo):
    """An OSError while a study writes (a full disk) is one line, no logged traceback."""
    import vibreport.study

    def fail(*args, **kwargs):
        raise OSError(28, "No space left on device", str(tmp_path / "out"))

    monkeypatch.setattr(vibreport.study, "run_study", fail)
    code, _, err = _cli(capsys, "run", "vehicle_models", "--quick", "--out", str(tmp_path),
                        "--config", str(repo / "config" / "config.yaml"))
    assert code == 2 and err == f"vibreport: error at {tmp_path / 'out'}: No space left on device\n"


def test_cli_report_needs_results_unless_allow_empty(capsys, tmp_path, repo):
    """Issue 20: a --results folder that does not exist (or holds no study) is refused in
    one line and not created; --allow-empty renders the 'not built' cards on purpose."""
    config = str(repo / "config" / "config.yaml")
    missing = tmp_path / "nonexistent_results_dir"
    code, _, err = _cli(capsys, "report", "--results", str(missing), "--config", config)
    assert code == 2 and err.count("\n") == 1
    assert err.startswith(f'vibreport: config error at --results: "{missing}" is not allowed; '
                          "there is no such folder; run a study first")
    assert "--allow-empty" in err and not missing.exists()
    empty = tmp_path / "empty"
    empty.mkdir()
    (empty / "notes.txt").write_text("x")
    code, _, err = _cli(capsys, "report", "--results", str(empty), "--config", config)
    assert code == 2 and "the folder holds no study results (no <study>/manifest.json)" in err
    assert sorted(p.name for p in empty.iterdir()) == ["notes.txt"]
    code, _, err = _cli(capsys, "report", "--results", str(empty / "notes.txt"),
                        "--config", config)
    assert code == 2 and "it is a file, not a folder of study results" in err
    code, _, err = _cli(capsys, "report", "--results", str(missing), "--config", config,
                        "--allow-empty")
    assert code == 0, err
    index = (missing / "report" / "index.html").read_text(encoding="utf-8")
    assert 'class="card not-built"' in index


def test_cli_validate_good_file(capsys, repo):
    code, out, _ = _cli(capsys, "validate", str(repo / "config" / "config.yaml"),
                        "--schema", str(repo / "config" / "schema.yaml"))
    assert code == 0 and out.endswith(": valid\n")


# ----------------------------------------------------------------------------- results


def _fake_study(results, study="toy", passed=(True, True), text="plain"):
    root = results / study
    (root / "tables").mkdir(parents=True)
    (root / "figures").mkdir()
    (root / "tables" / "t.csv").write_text(f"name,x\n{text},1\n")
    (root / "source_comparison.csv").write_text(
        "id,quantity,unit,source_value,computed_value,rel_deviation,status,note\n"
        "a,q,-,1,1,0,reproduced,\n")
    (root / "checks.csv").write_text(
        "id,description,expected,computed,tolerance,passed\n"
        + "".join(f"c{i},closed form,1,{1 if p else 2},0.1,{p}\n" for i, p in enumerate(passed)))
    manifest = {
        "study": study, "title": "Toy", "source": "000.md", "source_title": "toy source",
        "summary": "", "code": "x", "config_digest": "y",
        "inputs": [{"key": "plates.material", "value": text, "default": "steel", "unit": "-",
                    "origin": "assumed", "note": text, "changed": True}],
        "tables": [{"name": "t", "file": "tables/t.csv", "caption": f"Table of {text}",
                    "show": 30, "columns": ["name", "x"], "rows": 1}],
        "figures": [{"name": "f", "caption": f"Figure of {text}", "svg": "figures/f.svg",
                     "png": "figures/f.png", "data": []}],
        "results": {},
    }
    (root / "manifest.json").write_text(json.dumps(manifest))
    return root


def test_user_text_is_escaped_in_html_and_markdown(tmp_path, repo):
    from markdown_it import MarkdownIt

    from vibreport.report import build_report

    results = tmp_path / "results"
    _fake_study(results, text=XSS)
    build_report(studies=["toy"], results_dir=results, out_dir=results / "report",
                 template_dir=repo / "templates", config={"toy": {"enabled": True}})
    md = (results / "report" / "report.md").read_text()
    html = (results / "report" / "toy.html").read_text()
    for text in (md, html):
        assert "<script" not in text and "<img src=x" not in text
    assert "&lt;script&gt;alert(1)&lt;/script&gt;" in md
    # rendered by a viewer that allows raw HTML (as GitHub's sanitizer would not): still text
    rendered = MarkdownIt("commonmark", {"html": True}).enable("table").render(md)
    assert "<script" not in rendered and "<img src=x" not in rendered
    assert "&lt;script&gt;" in rendered


def test_report_folder_holds_exactly_the_current_pages(tmp_path, repo):
    from vibreport.report import build_report

    results = tmp_path / "results"
    _fake_study(results, "toy")
    _fake_study(results, "gone")
    kw = {"results_dir": results, "out_dir": results / "report", "template_dir": repo / "templates",
          "config": {}}
    build_report(studies=["toy", "gone"], **kw)
    assert (results / "report" / "gone.html").is_file()
    build_report(studies=["toy"], **kw)  # "gone" disabled or removed
    assert sorted(p.name for p in (results / "report").iterdir()) == [
        "index.html", "report.md", "toy.html"]


def test_failed_checks_one_line_each(tmp_path):
    ok = _fake_study(tmp_path, "ok")
    bad = _fake_study(tmp_path, "bad", passed=(True, False))
    assert failed_checks(ok) == []
    lines = failed_checks(bad)
    assert lines == ["bad: check c1 failed: expected 1, computed 2, tolerance 0.1 (closed form)"]
    assert "did not finish" in failed_checks(tmp_path / "missing")[0]


def test_cli_run_with_failing_checks_exits_1(capsys, monkeypatch, tmp_path, repo):
    import vibreport.study

    def fake_run(study, cfg, out, **kw):
        _fake_study(out.parent, out.name, passed=(False,))

    monkeypatch.setattr(vibreport.study, "run_study", fake_run)
    code, _, err = _cli(capsys, "run", "feeder_bowl", "--out", str(tmp_path / "feeder_bowl"),
                        "--config", str(repo / "config" / "config.yaml"),
                        "--schema", str(repo / "config" / "schema.yaml"))
    assert code == 1
    assert err.startswith("vibreport: feeder_bowl: check c0 failed")


def test_partials_and_stale_report(tmp_path):
    results = tmp_path
    (results / ".a.partial" / "tables").mkdir(parents=True)
    (results / "a").mkdir()
    assert [p.name for p in clean_partials(results)] == [".a.partial"]
    assert (results / "a").is_dir() and not (results / ".a.partial").exists()
    report = results / "report"
    report.mkdir()
    for name in ("index.html", "report.md", "a.html", "b.html"):
        (report / name).write_text("x")
    _fake_study(results, "b")
    assert withdraw_stale_report(results, ["b"]) == []  # everything present
    removed = withdraw_stale_report(results, ["a", "b"])  # a has no manifest: it failed
    assert sorted(p.name for p in removed) == ["a.html", "index.html", "report.md"]
    assert sorted(p.name for p in report.iterdir()) == ["b.html"]
    assert [p.name for p in prune_pages(report, [])] == ["b.html"]


def test_checks_rule_fails_the_build_with_one_line_per_failed_check(tmp_path, capsys):
    from types import SimpleNamespace

    from vibreport.cli import checks_from_snakemake

    _fake_study(tmp_path, "good")
    _fake_study(tmp_path, "bad", passed=(False, True, False))
    flag = tmp_path / "checks_passed.txt"
    smk = SimpleNamespace(output=[str(flag)], log=[str(tmp_path / "checks.log")],
                          params=SimpleNamespace(studies=["good", "bad"]))
    with pytest.raises(SystemExit) as exit_:
        checks_from_snakemake(smk)
    assert exit_.value.code == 1
    err = capsys.readouterr().err.splitlines()
    assert [line.split(" failed")[0] for line in err[:2]] == [
        "vibreport: bad: check c0", "vibreport: bad: check c2"]
    assert not flag.exists()
    smk.params.studies = ["good"]
    checks_from_snakemake(smk)
    assert flag.read_text() == "good: all checks pass\n"


def test_cached_validation_replays_the_integer_conversion(default_config, repo, tmp_path):
    """A config that passed before is not validated again, but still gets its ints."""
    import copy

    from vibreport.study import validate_config_cached

    schema = repo / "config" / "schema.yaml"
    first = copy.deepcopy(default_config)
    first["feeder_bowl"]["frf"]["n_points"] = 3001.0
    second = copy.deepcopy(first)
    assert validate_config_cached(first, schema, tmp_path) is True
    assert validate_config_cached(second, schema, tmp_path) is False  # the cached pass
    for cfg in (first, second):
        assert type(cfg["feeder_bowl"]["frf"]["n_points"]) is int
