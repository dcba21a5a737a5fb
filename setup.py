"""Build hook: ship the workflow's templates, default config and schema in the wheel.

The top-level ``templates/`` and ``config/`` folders are the only copies in the
repository (the workflow reads them). A wheel is built from the repository or
its sdist, and this hook copies them into the built package as
``vibreport/_resources/{templates,config}/`` at build time, so an installed
``vibreport`` finds them anywhere (:mod:`vibreport.resources`). An editable
install copies nothing: the package then reads the checkout's folders.
Everything else about the build is in ``pyproject.toml``.
"""

from __future__ import annotations

import shutil
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py

HERE = Path(__file__).resolve().parent

#: (source in the repository, destination inside the package, file patterns)
RESOURCES = [
    ("templates", "_resources/templates", ("*.j2", "studies/*.j2")),
    ("config", "_resources/config", ("config.yaml", "schema.yaml", "quick.yaml")),
]


class BuildPyWithResources(build_py):
    """``build_py`` that also copies the workflow's templates and config into the package."""

    def run(self) -> None:
        super().run()
        if getattr(self, "editable_mode", False):
            return  # the checkout's own folders are used (vibreport.resources)
        package = Path(self.build_lib) / "vibreport"
        for src, dest, patterns in RESOURCES:
            target = package / dest
            if target.exists():
                shutil.rmtree(target)
            for pattern in patterns:
                for f in sorted((HERE / src).glob(pattern)):
                    out = target / f.relative_to(HERE / src)
                    out.parent.mkdir(parents=True, exist_ok=True)
                    shutil.copyfile(f, out)
            if not any(target.rglob("*")):
                raise FileNotFoundError(f"{src}/ has no {patterns}: cannot build vibreport")


setup(cmdclass={"build_py": BuildPyWithResources})
