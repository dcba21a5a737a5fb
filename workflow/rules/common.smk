# Helpers shared by the workflow files: config validation and per-study params.
#
# The config is validated once, when the workflow starts: the schema
# (config/schema.yaml), then each enabled study's own checks. A rejected config
# stops the run before any job starts, with one message naming the key path, the
# bad value and what is allowed.


import sys
from pathlib import Path

from vibreport import code_digest
from vibreport.config import ConfigError, config_digest
from vibreport.studies import available_studies, study_code_parts
from vibreport.study import validate_config

try:
    validate_config(config, Path(workflow.basedir) / "config" / "schema.yaml")
except ConfigError as err:
    sys.exit(f"vibreport: {err}")

#: Studies known to the package that the config has a section for, in config order.
STUDIES = [s for s in config if s in available_studies()]
#: The studies that run.
ENABLED = [s for s in STUDIES if config[s]["enabled"]]


def study_params(study):
    """Params of a study's job, which are its own config section and its code digest.

    Only this study's section goes through params, so editing another study's
    section does not rerun it; the digest reruns it when its code changes.
    """
    return {"cfg": config[study], "code": code_digest(*study_code_parts(study))}


def report_templates():
    """Templates the report depends on: the page templates and each enabled study's section."""
    pages = sorted(str(p) for p in Path("templates").glob("*.j2"))
    sections = [f"templates/studies/{s}.md.j2" for s in ENABLED]
    return pages + [p for p in sections if Path(p).exists()]


def report_outputs():
    pages = [f"results/report/{s}.html" for s in ENABLED]
    return ["results/report/index.html", "results/report/report.md", *pages]
