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
import json
import pkgutil
from pathlib import Path
from types import ModuleType

__all__ = ["available_studies", "load_import_cache", "load_study", "save_import_cache",
           "study_code_parts"]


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
        _imported_files(f.relative_to(_ROOT).as_posix(), imported)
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


#: package-relative file -> ((mtime_ns, size), files it imports directly); every file is
#: parsed once per process, however many studies and files import it
_DIRECT: dict[str, tuple[tuple[int, int], frozenset[str]]] = {}


def _direct_imports(rel: str) -> frozenset[str]:
    """Files of the ``vibreport`` modules that ``rel`` imports itself (relative ones resolved)."""
    path = _ROOT / rel
    st = path.stat()
    key = (st.st_mtime_ns, st.st_size)
    hit = _DIRECT.get(rel)
    if hit is not None and hit[0] == key:
        return hit[1]
    tree = ast.parse(path.read_text(encoding="utf-8"))
    names = []
    for node in _import_statements(tree):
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
    files = frozenset(f for name in names if name == "vibreport" or name.startswith("vibreport.")
                      if (f := _module_file(name)) is not None)
    _DIRECT[rel] = (key, files)
    return files


def load_import_cache(path: str | Path) -> None:
    """Seed the per-process import cache from ``path`` (written by :func:`save_import_cache`).

    Entries are keyed by each file's modification time and size, so an edited file
    is parsed again; a missing or unreadable cache is ignored. The workflow keeps
    one in ``.snakemake/vibreport/`` so that a no-op ``snakemake -n`` parses nothing.
    """
    try:
        data = json.loads(Path(path).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return
    if not isinstance(data, dict) or data.get("root") != str(_ROOT):
        return
    for rel, (mtime, size, files) in data.get("files", {}).items():
        _DIRECT.setdefault(rel, ((int(mtime), int(size)), frozenset(files)))


def save_import_cache(path: str | Path) -> None:
    """Write the per-process import cache to ``path`` if it changed (errors are ignored)."""
    new = json.dumps({"root": str(_ROOT), "files": {
        rel: [key[0], key[1], sorted(files)] for rel, (key, files) in sorted(_DIRECT.items())}},
        sort_keys=True)
    path = Path(path)
    try:
        if path.is_file() and path.read_text(encoding="utf-8") == new:
            return
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(new, encoding="utf-8")
    except OSError:
        pass


def _import_statements(tree: ast.Module):
    """Every ``import`` statement, also inside functions, classes and blocks.

    Imports are statements, so only statement bodies are visited (not expressions):
    a tenth of the nodes of a full ``ast.walk``.
    """
    todo = list(tree.body)
    while todo:
        node = todo.pop()
        if isinstance(node, ast.Import | ast.ImportFrom):
            yield node
            continue
        for name in ("body", "orelse", "finalbody", "handlers", "cases"):
            sub = getattr(node, name, None)
            if isinstance(sub, list):
                todo.extend(sub)


def _imported_files(rel: str, seen: set[str] | None = None) -> set[str]:
    """Files of the ``vibreport`` modules imported by ``rel``, transitively."""
    seen = set() if seen is None else seen
    todo = [rel]
    while todo:
        for path in _direct_imports(todo.pop()):
            if path not in seen:
                seen.add(path)
                todo.append(path)
    return seen
