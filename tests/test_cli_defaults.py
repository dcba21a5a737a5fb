"""The command line away from a checkout: packaged defaults, help, version, partial reports."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from vibreport import __version__, resources
from vibreport.cli import _parser, main


def test_version(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["--version"])
    assert exc.value.code == 0
    assert capsys.readouterr().out.strip() == f"vibreport {__version__}"


def test_every_option_has_help_with_its_default():
    parser = _parser()
    subs = next(a for a in parser._actions if a.dest == "cmd").choices
    assert set(subs) == {"validate", "run", "report"}
    for name, sub in subs.items():
        for action in sub._actions:
            if action.dest == "help":
                continue
            assert action.help, f"{name} {action.dest}: no help"
            if action.option_strings:  # an option: its help says what happens without it
                assert "default" in action.help, f"{name} {action.dest}: no default in help"


def test_packaged_resources_are_the_workflows(repo):
    import vibreport

    if Path(vibreport.__file__).resolve().parent == (repo / "src" / "vibreport").resolve():
        # editable install: the package reads the workflow's own folders
        assert resources.templates() == repo / "templates"
        assert resources.default_config() == repo / "config" / "config.yaml"
        assert resources.schema() == repo / "config" / "schema.yaml"
    # either way the files are the workflow's (a wheel's copies are made at build time)
    assert resources.default_config().read_bytes() == (repo / "config/config.yaml").read_bytes()
    assert resources.schema().read_bytes() == (repo / "config/schema.yaml").read_bytes()
    for tpl in (repo / "templates").rglob("*.j2"):
        packaged = resources.templates() / tpl.relative_to(repo / "templates")
        assert packaged.read_bytes() == tpl.read_bytes()


def test_validate_from_an_unrelated_folder(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)  # no config/ here: the packaged default config is used
    assert main(["validate"]) == 0
    assert capsys.readouterr().out.strip().endswith("config.yaml: valid")


def test_report_renders_what_exists(default_results, tmp_path, monkeypatch):
    results = tmp_path / "somewhere"
    shutil.copytree(default_results("feeder_bowl"), results / "feeder_bowl")
    monkeypatch.chdir(tmp_path)
    assert main(["report", "--results", "somewhere"]) == 0
    report = results / "report"
    index = (report / "index.html").read_text(encoding="utf-8")
    from vibreport.config import load_yaml

    config = load_yaml(resources.default_config())
    enabled = [s for s in config if isinstance(config[s], dict) and config[s].get("enabled")]
    assert index.count('class="card not-built"') == len(enabled) - 1
    assert "vibreport run central_difference" in index
    assert 'href="feeder_bowl.html"' in index and not (report / "central_difference.html").exists()
    md = (report / "report.md").read_text(encoding="utf-8")
    # numbers stay those of the full report: feeder_bowl is study 3 in the config
    assert "## 3. " in md and "## 1. " not in md
    assert "1. `central_difference`, 2. `tuned_mass_dampers`" in md


def test_workflow_report_still_requires_every_study(default_results, tmp_path):
    from vibreport.report import build_report

    with pytest.raises(FileNotFoundError, match="central_difference"):
        build_report(studies=["central_difference"], results_dir=tmp_path, out_dir=tmp_path / "r",
                     template_dir=resources.templates(), config={})


def test_library_works_without_snakemake(tmp_path):
    """numerics, studies and the report import with snakemake made unimportable."""
    import subprocess
    import sys

    code = ("import sys; sys.modules['snakemake'] = None\n"
            "import vibreport.cli, vibreport.report, vibreport.study, vibreport.config\n"
            "from vibreport.studies import available_studies, load_study\n"
            "[load_study(s) for s in available_studies()]\n"
            "from vibreport.study import package_versions\n"
            "print(package_versions()['vibreport'])\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         cwd=tmp_path, check=True).stdout
    assert out.strip() == __version__


def test_digest_hashes_the_imported_package():
    """The rerun digest follows the code that runs: the package that is imported."""
    import vibreport
    from vibreport import code_digest
    from vibreport.studies import study_code_parts

    parts = study_code_parts("feeder_bowl")
    assert code_digest(*parts) == code_digest(*parts, root=Path(vibreport.__file__).parent)
