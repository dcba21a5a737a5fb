"""The package outside a checkout: sdist and wheel built, installed in a fresh venv, used anywhere.

Slow (it builds the sdist, the wheel from the sdist, and a venv). The fresh venv
gets vibreport from the wheel only; its dependencies (numpy, scipy, ...) come
from this test environment through a ``.pth`` file, so nothing is downloaded.
A ``.pth`` line adds a folder to ``sys.path`` without running the ``.pth`` files
in it, so this environment's editable vibreport is not importable there.
"""

from __future__ import annotations

import os
import site
import subprocess
import sys
import tarfile
import zipfile
from pathlib import Path

import pytest

pytestmark = pytest.mark.slow


def _run(cmd: list[str], cwd: Path, env: dict | None = None) -> subprocess.CompletedProcess:
    proc = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, env=env, check=False)
    assert proc.returncode == 0, f"{' '.join(map(str, cmd))} failed:\n{proc.stdout}\n{proc.stderr}"
    return proc


@pytest.fixture(scope="module")
def dists(repo, tmp_path_factory) -> tuple[Path, Path]:
    """(sdist, wheel): the wheel is built from the sdist, as `python -m build` does."""
    from wf_helpers import copy_repo

    src = copy_repo(repo, tmp_path_factory.mktemp("src"))
    out = tmp_path_factory.mktemp("dist")
    _run([sys.executable, "-m", "build", "--outdir", str(out), str(src)], cwd=src)
    (sdist,) = out.glob("vibreport-*.tar.gz")
    (wheel,) = out.glob("vibreport-*.whl")
    return sdist, wheel


@pytest.fixture(scope="module")
def fresh_venv(dists, tmp_path_factory) -> Path:
    venv = tmp_path_factory.mktemp("venv") / "fresh"
    _run([sys.executable, "-m", "venv", str(venv)], cwd=venv.parent)
    py = venv / "bin" / "python"
    purelib = _run([str(py), "-c", "import sysconfig; print(sysconfig.get_path('purelib'))"],
                   cwd=venv.parent).stdout.strip()
    deps = [p for p in site.getsitepackages() if Path(p).is_dir()]
    (Path(purelib) / "_test_env_deps.pth").write_text("\n".join(deps) + "\n", encoding="utf-8")
    _run([str(py), "-m", "pip", "install", "-q", "--no-deps", "--no-index", str(dists[1])],
         cwd=venv.parent)
    return venv


def test_wheel_carries_templates_config_and_license(repo, dists):
    sdist, wheel = dists
    with zipfile.ZipFile(wheel) as z:
        names = set(z.namelist())
        for tpl in [*repo.glob("templates/*.j2"), *repo.glob("templates/studies/*.j2")]:
            inner = f"vibreport/_resources/{tpl.relative_to(repo).as_posix()}"
            assert inner in names, inner
            assert z.read(inner) == tpl.read_bytes()  # copied at build time, not hand-kept
        for cfg in ("config.yaml", "schema.yaml"):
            assert z.read(f"vibreport/_resources/config/{cfg}") == (repo / "config" / cfg).read_bytes()
        meta = next(n for n in names if n.endswith(".dist-info/METADATA"))
        metadata = z.read(meta).decode()
        assert "License-Expression: MIT" in metadata
        snakemake = [ln for ln in metadata.splitlines() if ln.startswith("Requires-Dist: snakemake")]
        assert snakemake and all('; extra == ' in ln for ln in snakemake)  # never a hard dep
        assert any(n.endswith(".dist-info/licenses/LICENSE") for n in names)
    with tarfile.open(sdist) as t:
        top = t.getnames()[0].split("/")[0]
        names = {n.split("/", 1)[1] for n in t.getnames() if "/" in n}
    for needed in ("Snakefile", "LICENSE", "setup.py", "config/config.yaml", "config/schema.yaml",
                   "templates/report.md.j2", "workflow/rules/common.smk",
                   "workflow/scripts/run_study.py", "tests/conftest.py", "tests/wf_helpers.py"):
        assert needed in names, f"{needed} missing from {top}"


def test_installed_tool_runs_a_study_and_renders_anywhere(fresh_venv, tmp_path):
    bin_ = fresh_venv / "bin"
    env = {**os.environ, "MPLBACKEND": "Agg", "PATH": f"{bin_}{os.pathsep}{os.environ['PATH']}"}
    env.pop("PYTHONPATH", None)
    where = tmp_path / "elsewhere"  # no config/, no templates/, no checkout
    where.mkdir()
    imported = _run([str(bin_ / "python"), "-c", "import vibreport; print(vibreport.__file__)"],
                    cwd=where, env=env).stdout.strip()
    assert imported.startswith(str(fresh_venv)), imported

    version = _run(["vibreport", "--version"], cwd=where, env=env).stdout
    assert version.strip().startswith("vibreport ")
    assert "valid" in _run(["vibreport", "validate"], cwd=where, env=env).stdout
    _run(["vibreport", "run", "feeder_bowl", "--out", "somewhere/"], cwd=where, env=env)
    study = where / "somewhere" / "feeder_bowl"
    assert (study / "manifest.json").is_file() and (study / "source_comparison.csv").is_file()
    _run(["vibreport", "report", "--results", "somewhere/"], cwd=where, env=env)
    report = where / "somewhere" / "report"
    assert (report / "feeder_bowl.html").is_file()
    index = (report / "index.html").read_text(encoding="utf-8")
    assert index.count('class="card not-built"') >= 2  # the studies not run
    md = (report / "report.md").read_text(encoding="utf-8")
    assert "## 3. " in md and "Not built" in md
