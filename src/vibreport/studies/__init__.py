"""One module per documented study.

A study plugs in by adding, under its id: this package's module
``<id>.py`` (``STUDY``, ``validate``, ``run`` and optionally ``CODE_DEPENDS``),
``vibreport/data/<id>/{inputs,printed}.yaml``, the rule file
``workflow/rules/<id>.smk``, the template section ``templates/studies/<id>.md.j2``,
and its sections of ``config/config.yaml`` and ``config/schema.yaml``.
Nothing in the frame needs to change.
"""

from __future__ import annotations

import importlib
import pkgutil
from types import ModuleType

__all__ = ["available_studies", "load_study", "study_code_parts"]


def available_studies() -> list[str]:
    """Ids of the study modules in this package, sorted."""
    return sorted(m.name for m in pkgutil.iter_modules(__path__) if not m.name.startswith("_"))


def load_study(study_id: str) -> ModuleType:
    """Import ``vibreport.studies.<study_id>``."""
    if study_id not in available_studies():
        from vibreport.config import ConfigError

        raise ConfigError(study_id, study_id,
                          "unknown study; known studies: " + ", ".join(available_studies()))
    return importlib.import_module(f"{__name__}.{study_id}")


def study_code_parts(study_id: str) -> tuple[str, ...]:
    """Package paths whose content determines a study's results (for the rerun digest)."""
    module = load_study(study_id)
    return (f"studies/{study_id}.py", f"data/{study_id}", *getattr(module, "CODE_DEPENDS", ()))
