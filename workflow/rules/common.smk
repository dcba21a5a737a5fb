# Helpers shared by the workflow files: config validation and per-study params.
#
# The config is validated once, when the workflow starts: the schema
# (config/schema.yaml), then each enabled study's own checks. A rejected config
# stops the run before any job starts, with one message naming the key path, the
# bad value and what is allowed. A config that passed before with the same schema
# and study code is not validated again (stamp in .snakemake/vibreport/), so a
# no-op `snakemake -n` stays cheap.


import sys
from pathlib import Path

from vibreport import code_digest
from vibreport.config import ConfigError, config_digest, load_yaml, quick_keys
from vibreport.studies import (
    available_studies,
    load_import_cache,
    save_import_cache,
    study_code_parts,
)
from vibreport.study import validate_config_cached

#: which package modules each file imports, by file time and size (for the code digests)
_IMPORT_CACHE = Path(".snakemake") / "vibreport" / "imports.json"
load_import_cache(_IMPORT_CACHE)

# The code digests below hash the package that is imported. Development uses an
# editable install (pip install -e), so that is this checkout's src/vibreport;
# with a regular install edits under src/ would rerun nothing: say so.
import vibreport as _vibreport

_checkout_pkg = Path(workflow.basedir) / "src" / "vibreport"
if (
    _checkout_pkg.is_dir()
    and Path(_vibreport.__file__).resolve().parent != _checkout_pkg.resolve()
):
    print(
        f"vibreport: warning: the workflow imports {Path(_vibreport.__file__).parent}, "
        f"not {_checkout_pkg}; edits under src/ take effect (and rerun studies) only "
        "after a reinstall. Use `pip install -e .` for development.",
        file=sys.stderr,
    )

try:
    validate_config_cached(
        config,
        Path(workflow.basedir) / "config" / "schema.yaml",
        Path(".snakemake") / "vibreport",
    )
except ConfigError as err:
    print(f"vibreport: {err}", file=sys.stderr)
    sys.exit(2)  # a user error: exit status 2, as the command line and workflow_config

#: Studies known to the package that the config has a section for, in config order.
STUDIES = [s for s in config if s in available_studies()]
#: The studies that run.
ENABLED = [s for s in STUDIES if config[s]["enabled"]]
#: Code digest of each study: its folder and the package modules it imports.
CODE = {s: code_digest(*study_code_parts(s)) for s in STUDIES}
save_import_cache(_IMPORT_CACHE)
#: A quick build (`--configfile config/quick.yaml`): per study, the keys it reduced.
QUICK = bool(config.get("quick", False))
QUICK_KEYS = (
    quick_keys(config, load_yaml(Path(workflow.basedir) / "config" / "quick.yaml"))
    if QUICK
    else {}
)


# Job order. Every study job has a priority (the `priority` directive in its
# .smk file). The jobs that take both cores (threads 2) come first, then the
# single-core jobs longest first, so that a 2-core build keeps both cores busy
# to its end (longest processing time first). The ILP scheduler maximises the
# summed priority of the jobs it starts together, so a two-thread job's
# priority exceeds the sum of any two single-core ones. The job times behind
# the numbers are in benchmarks/README.md; a new study takes a priority by its
# job time (none means 0, last).


def study_params(study):
    """Params of a study's job, which are its own config section and its code digest.

    Only this study's section goes through params, so editing another study's
    section does not rerun it; the digest reruns it when its code changes. In a
    quick build, `quick` lists the keys the quick build reduced (None: full build).
    """
    return {
        "cfg": config[study],
        "code": CODE[study],
        "quick": QUICK_KEYS.get(study, []) if QUICK else None,
    }


def study_output(study):
    """The output of a study's rule: its results folder, tagged for `snakemake --report`.

    The built-in report shows the figures, the source comparison and the checks,
    with a caption (workflow/report/study.rst) pointing to the product report.
    """
    return report(
        directory(f"results/{study}"),
        patterns=["figures/{name}.svg", "{name,source_comparison|checks}.csv"],
        caption="../report/study.rst",
        category=study,
        labels={"study": study, "result": "{name}"},
    )


def report_templates():
    """Templates the report depends on: the page templates and each enabled study's section."""
    pages = sorted(str(p) for p in Path("templates").glob("*.j2"))
    sections = [f"templates/studies/{s}.md.j2" for s in ENABLED]
    return pages + [p for p in sections if Path(p).exists()]


def report_outputs():
    pages = [f"results/report/{s}.html" for s in ENABLED]
    return ["results/report/index.html", "results/report/report.md", *pages]
