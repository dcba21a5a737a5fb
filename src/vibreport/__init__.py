"""vibreport: reproducible, rerunnable engineering vibration studies.

The package holds the science (``vibreport.numerics``: generic methods;
``vibreport.studies``: one package per documented study), the study runner
(``vibreport.study``), config validation (``vibreport.config``), plotting
conventions (``vibreport.plotting``) and the report builder
(``vibreport.report``). The Snakemake workflow in the repository only wires
these together.
"""

from __future__ import annotations

import hashlib
from pathlib import Path

__version__ = "0.1.0"
__all__ = ["__version__", "code_digest"]

# Modules every study depends on; a change to any of them reruns every study.
_SHARED = ("__init__.py", "study.py", "config.py", "plotting.py", "tables.py", "vibreport.mplstyle")


def code_digest(*parts: str, root: str | Path | None = None) -> str:
    """Digest of the package code a workflow job depends on.

    Parameters
    ----------
    parts : str
        Paths relative to the package root (``"studies/central_difference"``,
        ``"numerics/linear.py"``). A directory contributes
        every file below it. The shared modules are always included.
    root : path, optional
        The package directory (default: this installed package).

    Returns
    -------
    str
        ``"<version>+<sha256 prefix>"``. Snakemake receives it through
        ``params:``, so a fix to a study's code reruns that study.
    """
    root = Path(root) if root is not None else Path(__file__).parent
    h = hashlib.sha256()
    for rel in sorted({*_SHARED, *parts}):
        node = root / rel
        files = sorted(node.rglob("*")) if node.is_dir() else [node]
        for f in files:
            if f.is_dir() or "__pycache__" in f.parts:
                continue
            h.update(f.relative_to(root).as_posix().encode())
            h.update(f.read_bytes())
    return f"{__version__}+{h.hexdigest()[:16]}"
