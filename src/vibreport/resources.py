"""Where the page templates, the default config and the config schema live.

The repository keeps one copy of each, in its top-level ``templates/`` and
``config/`` folders, which the Snakemake workflow reads. A built wheel carries
copies made at build time (``setup.py``) in ``vibreport/_resources/``; an
editable install (``pip install -e .``) reads the checkout's folders directly.
"""

from __future__ import annotations

from pathlib import Path

__all__ = ["default_config", "resource_dir", "schema", "templates"]

_PACKAGE = Path(__file__).resolve().parent
_CHECKOUT = _PACKAGE.parents[1]  # src/vibreport -> the repository (editable install)


def resource_dir(name: str) -> Path:
    """The folder ``name`` (``templates`` or ``config``) of this installation.

    The copy inside an installed package wins; otherwise the checkout the
    package is imported from (``src/vibreport`` of a repository).
    """
    packaged = _PACKAGE / "_resources" / name
    if packaged.is_dir():
        return packaged
    checkout = _CHECKOUT / name
    if checkout.is_dir() and (_CHECKOUT / "Snakefile").is_file():
        return checkout
    raise FileNotFoundError(
        f"vibreport's {name}/ folder is missing: neither {packaged} (installed package) nor "
        f"{checkout} (a checkout) exists; reinstall vibreport")


def templates() -> Path:
    """Folder of the page templates and the study sections (``studies/<id>.md.j2``)."""
    return resource_dir("templates")


def default_config() -> Path:
    """The default workflow config (``config/config.yaml``)."""
    return resource_dir("config") / "config.yaml"


def schema() -> Path:
    """The JSON schema of the config (``config/schema.yaml``)."""
    return resource_dir("config") / "schema.yaml"
