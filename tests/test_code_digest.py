"""The code digest that reruns a study when its code changes (Snakemake params trigger)."""

from __future__ import annotations

import shutil
from pathlib import Path

import vibreport
from vibreport import code_digest
from vibreport.studies import available_studies, study_code_parts


def _package_copy(tmp_path: Path) -> Path:
    root = tmp_path / "vibreport"
    shutil.copytree(Path(vibreport.__file__).parent, root,
                    ignore=shutil.ignore_patterns("__pycache__", "*.nbi", "*.nbc"))
    return root


def test_digest_follows_own_code_only(tmp_path):
    root = _package_copy(tmp_path)
    parts = study_code_parts("central_difference")
    before = code_digest(*parts, root=root)
    assert before == code_digest(*parts)  # the copy digests like the installed package

    # another study's module changes: this study's digest does not
    (root / "studies" / "feeder_bowl" / "model.py").write_text("# changed\n", encoding="utf-8")
    assert code_digest(*parts, root=root) == before

    # a printed value of this study changes: its digest does
    printed = root / "studies" / "central_difference" / "printed.yaml"
    printed.write_text(printed.read_text(encoding="utf-8") + "\n# edit\n", encoding="utf-8")
    assert code_digest(*parts, root=root) != before


def test_shared_frame_code_changes_every_digest(tmp_path):
    root = _package_copy(tmp_path)
    before = {s: code_digest(*study_code_parts(s), root=root) for s in available_studies()}
    (root / "study.py").write_text("# changed\n", encoding="utf-8")
    after = {s: code_digest(*study_code_parts(s), root=root) for s in available_studies()}
    assert all(before[s] != after[s] for s in before)


def test_every_code_dependency_exists():
    root = Path(vibreport.__file__).parent
    for study in available_studies():
        for part in study_code_parts(study):
            assert (root / part).exists(), f"{study}: code part {part} does not exist"


def test_code_parts_follow_imports():
    parts = study_code_parts("central_difference")
    # imported by the study module, and (transitively) the frame modules it uses
    for expected in ("numerics/integrators.py", "numerics/linear.py", "numerics/sdof.py",
                     "study.py", "plotting.py"):
        assert expected in parts
    assert "numerics/monte_carlo.py" not in parts  # another study's method


def test_digest_changes_with_own_folder_only(tmp_path):
    """Every pair of studies: an edit in another study's folder (code or package data) leaves
    a study's digest unchanged; the same edit in its own folder changes it."""
    studies = available_studies()
    assert len(studies) >= 2
    for own in studies:
        root = _package_copy(tmp_path / own)
        parts = study_code_parts(own)
        before = code_digest(*parts, root=root)
        for other in studies:
            if other == own:
                continue
            folder = root / "studies" / other
            (folder / "pipeline.py").write_text("# changed\n", encoding="utf-8")
            (folder / "printed.yaml").write_text("# changed\n", encoding="utf-8")
            (folder / "new_module.py").write_text("x = 1\n", encoding="utf-8")
            assert code_digest(*study_code_parts(own), root=root) == before, (own, other)
        folder = root / "studies" / own
        for name in ("pipeline.py", "inputs.yaml", "new_module.py"):
            path = folder / name
            path.write_text((path.read_text(encoding="utf-8") if path.exists() else "")
                            + "\n# edit\n", encoding="utf-8")
            after = code_digest(*parts, root=root)
            assert after != before, (own, name)
            before = after


def test_study_parts_are_own_folder_and_shared_modules():
    for study in available_studies():
        parts = study_code_parts(study)
        assert parts[0] == f"studies/{study}"
        others = [p for p in parts if p.startswith("studies/") and p != "studies/__init__.py"]
        assert others == [f"studies/{study}"], (study, others)


def test_import_cache_round_trip(tmp_path):
    import vibreport.studies as reg

    parts = {s: study_code_parts(s) for s in available_studies()}
    cache = tmp_path / "imports.json"
    reg.save_import_cache(cache)
    saved = dict(reg._DIRECT)
    reg._DIRECT.clear()
    reg.load_import_cache(cache)
    assert saved == reg._DIRECT
    assert {s: study_code_parts(s) for s in available_studies()} == parts
    reg._DIRECT.clear()
    cache.write_text("not json", encoding="utf-8")
    reg.load_import_cache(cache)  # ignored
    assert {s: study_code_parts(s) for s in available_studies()} == parts
