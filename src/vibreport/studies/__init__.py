"""The studies: one package per documented study, and the registry that finds them.

Every study is a package ``vibreport.studies.<id>`` with the same modules
(``__init__`` with ``STUDY``, ``validate``, ``run``; ``inputs``, the computation,
``pipeline``, ``source``, ``checks``, ``figures``) and its package data
``inputs.yaml`` and ``printed.yaml`` beside its code; see
``docs/adding-a-study.md``. Outside the package a study adds its rule file
``workflow/rules/<id>.smk``, its template section ``templates/studies/<id>.md.j2``
and its sections of ``config/config.yaml`` and ``config/schema.yaml``. Nothing
in the frame needs to change.

This module imports no study: :func:`load_study` imports one study's light
``__init__`` (and its ``inputs``), :func:`study_code_parts` only reads source files.
"""

from __future__ import annotations

import ast
import importlib
import pkgutil
from pathlib import Path
from types import ModuleType

__all__ = ["available_studies", "load_study", "study_code_parts"]


def available_studies() -> list[str]:
    """Ids of the study packages in this package, sorted."""
    return sorted(m.name for m in pkgutil.iter_modules(__path__)
                  if m.ispkg and not m.name.startswith("_"))


def load_study(study_id: str) -> ModuleType:
    """Import ``vibreport.studies.<study_id>``."""
    if study_id not in available_studies():
        from vibreport.config import ConfigError

        raise ConfigError(study_id, study_id,
                          "unknown study; known studies: " + ", ".join(available_studies()))
    return importlib.import_module(f"{__name__}.{study_id}")


def study_code_parts(study_id: str) -> tuple[str, ...]:
    """Package paths whose content determines a study's results (for the rerun digest).

    The study's folder (its code and package data) and every ``vibreport`` module
    its files import, followed transitively through the source (relative imports
    resolved), so the list cannot go stale. Another study's folder is never part
    of it unless this study imports from there.
    """
    if study_id not in available_studies():
        from vibreport.config import ConfigError

        raise ConfigError(study_id, study_id,
                          "unknown study; known studies: " + ", ".join(available_studies()))
    own = f"studies/{study_id}"
    imported: set[str] = set()
    for f in sorted((_ROOT / own).rglob("*.py")):
        imported |= _imported_files(f.relative_to(_ROOT).as_posix())
    inside = sorted(p for p in imported if not p.startswith(own + "/"))
    return tuple(dict.fromkeys([own, *inside]))


_ROOT = Path(__file__).resolve().parents[1]


def _module_file(name: str) -> str | None:
    """Package-relative file of module ``vibreport.x.y``, or None if it is not one."""
    parts = name.split(".")[1:]
    for candidate in (Path(*parts).with_suffix(".py") if parts else None,
                      Path(*parts, "__init__.py")):
        if candidate is not None and (_ROOT / candidate).is_file():
            return candidate.as_posix()
    return None


def _imported_files(rel: str, seen: set[str] | None = None) -> set[str]:
    """Files of the ``vibreport`` modules imported by ``rel``, transitively."""
    seen = set() if seen is None else seen
    tree = ast.parse((_ROOT / rel).read_text(encoding="utf-8"))
    names = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names += [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            names += [node.module, *(f"{node.module}.{a.name}" for a in node.names)]
        elif isinstance(node, ast.ImportFrom) and node.level > 0:
            # relative import inside a package: resolve against this file's package
            pkg = ["vibreport", *Path(rel).parent.parts]
            base = pkg[: len(pkg) - (node.level - 1)]
            mod = ".".join(base + ([node.module] if node.module else []))
            names += [mod, *(f"{mod}.{a.name}" for a in node.names)]
    for name in names:
        if name == "vibreport" or name.startswith("vibreport."):
            path = _module_file(name)
            if path and path not in seen:
                seen.add(path)
                _imported_files(path, seen)
    return seen
