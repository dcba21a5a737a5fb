"""Command line and Snakemake entry points.

``vibreport validate [CONFIG]``
    validate a config file against ``config/schema.yaml`` and the studies' checks;
``vibreport run STUDY [--config CONFIG] [--configfile OVERLAY ...] [--quick] [--out DIR]``
    run one study outside Snakemake (into ``DIR/STUDY/``);
``vibreport report [--results DIR] [--config CONFIG] [--allow-empty]``
    render the HTML and Markdown reports from existing study results (a folder
    that does not exist or holds no study is refused unless ``--allow-empty``).

``--configfile`` merges a file over the config as Snakemake's ``--configfile``
does; ``--quick`` is ``--configfile config/quick.yaml`` (the quick build).

Exit status: 0 success; 2 a user error (a YAML error, a missing file, a
refused value, an unknown study), reported as one line on stderr starting
``vibreport: ``; 1 a study that ran but whose independent checks failed (its
results are written, the failures listed on stderr, one line each).

Snakemake rules call :func:`run_from_snakemake` and :func:`report_from_snakemake`
through the shims in ``workflow/scripts/``.
"""

from __future__ import annotations

import argparse
import contextlib
import logging
import os
import sys
from pathlib import Path

from vibreport.config import ConfigError, load_config, load_yaml, quick_keys
from vibreport.hooks import skip_final_collections

__all__ = ["main", "report_from_snakemake", "run_from_snakemake", "shard_from_snakemake"]

log = logging.getLogger("vibreport")


@contextlib.contextmanager
def _logging_to(path: str | None):
    """Send log records (and warnings) to ``path`` for the duration of a job."""
    handler = logging.FileHandler(path, mode="w") if path else logging.StreamHandler()
    handler.setFormatter(logging.Formatter("%(levelname)s %(name)s: %(message)s"))
    root = logging.getLogger()
    root.addHandler(handler)
    root.setLevel(logging.INFO)
    logging.captureWarnings(True)
    try:
        yield
    except ConfigError as err:  # a valid input the study's method cannot handle: one line
        if path:  # the job log; on the terminal the caller prints the one line
            log.error("%s", err)
        raise
    except Exception:
        if path:  # a job's log file keeps the traceback; on a terminal the caller reports
            log.exception("job failed")  # (one line for a user error, see main)
        raise
    finally:
        root.removeHandler(handler)
        handler.close()


#: thread-pool sizes of numba and of the BLAS and OpenMP libraries numpy and scipy load
THREAD_VARIABLES = ("NUMBA_NUM_THREADS", "OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS",
                    "MKL_NUM_THREADS")


def _use_threads(n: int) -> None:
    """Size every thread pool of this job to the rule's ``threads`` (unless already set).

    The job is a fresh interpreter, so this runs before numpy, scipy or numba load.
    Without it OpenBLAS starts a thread per core in every job; two jobs on two
    cores then spin for each other's cores (measured: the quick build took 21 %
    more CPU time and 21 % more wall time).
    """
    for name in THREAD_VARIABLES:
        os.environ.setdefault(name, str(max(1, int(n))))


def run_from_snakemake(smk) -> None:
    """Entry point of every study rule: the rule's name is the study id.

    Compiled kernels (numba) and the BLAS use the rule's ``threads``, not every core.
    """
    _use_threads(smk.threads)
    from vibreport.study import run_study

    try:
        with _logging_to(smk.log[0] if smk.log else None):
            log.info("study %s, code %s", smk.rule, smk.params.code)
            quick = smk.params.get("quick")  # None: a full build
            manifest = run_study(smk.rule, dict(smk.params.cfg), smk.output[0],
                                 quick=None if quick is None else list(quick),
                                 shards=smk.params.get("shards"))
            log.info("wrote %d tables, %d figures", len(manifest["tables"]),
                     len(manifest["figures"]))
    except ConfigError as err:  # StudyStop: one line on the terminal, no traceback
        print(f"vibreport: {smk.rule}: {err}", file=sys.stderr)
        sys.exit(2)
    skip_final_collections()  # the job's process exits next (vibreport.hooks)


def shard_from_snakemake(smk) -> None:
    """Entry point of a study's shard rule (``<study>_shard``, wildcards ``task`` and ``shard``).

    The study's ``shards`` module does the work: ``run_shard(inputs, task, k, folder)``
    writes ``<folder>/<task>/<k>.npz``, which the study's own job merges.
    """
    import importlib

    _use_threads(smk.threads)
    study = smk.params.study
    inputs = importlib.import_module(f"vibreport.studies.{study}.inputs")
    shards = importlib.import_module(f"vibreport.studies.{study}.shards")
    with _logging_to(smk.log[0] if smk.log else None):
        log.info("study %s, shard %s/%s, code %s", study, smk.wildcards.task,
                 smk.wildcards.shard, smk.params.code)
        shards.run_shard(inputs.parse(dict(smk.params.cfg)), smk.wildcards.task,
                         int(smk.wildcards.shard), Path(smk.params.folder))
    skip_final_collections()


def report_from_snakemake(smk) -> None:
    """Entry point of the report rule.

    The study results sit next to the report folder (``results/<study>``,
    ``results/report``); the page templates are the first inputs' folder.
    """
    from vibreport.report import build_report

    out_dir = Path(smk.output.index).parent
    with _logging_to(smk.log[0] if smk.log else None):
        build_report(
            studies=list(smk.params.studies),
            results_dir=out_dir.parent,
            out_dir=out_dir,
            template_dir=Path(smk.input.templates[0]).parent,
            config=dict(smk.config),
            bytecode_cache=Path(".snakemake") / "vibreport" / "jinja",
        )
    skip_final_collections()


def checks_from_snakemake(smk) -> None:
    """Entry point of the ``checks`` rule: exit 1, one line per failed check, if any failed."""
    from vibreport.integrity import failed_checks

    results = Path(smk.output[0]).parent
    failures, summary = [], []
    for study in smk.params.studies:
        lines = failed_checks(results / study, study)
        failures += lines
        summary.append(f"{study}: {'all checks pass' if not lines else f'{len(lines)} failed'}")
    text = "".join(f"vibreport: {line}\n" for line in failures)
    if smk.log:
        Path(smk.log[0]).write_text(text or "all checks pass\n", encoding="utf-8")
    if failures:
        sys.stderr.write(text + "vibreport: the reports show these checks; the build fails "
                         "until they pass\n")
        sys.exit(1)
    Path(smk.output[0]).write_text("\n".join(summary) + "\n", encoding="utf-8")


DESCRIPTION = """\
Rerunnable engineering vibration studies from documented sources.

Each study turns a thesis, paper or report into a computation that reproduces
or explains every number the source prints, adds independent checks and writes
tables, figures and a report (HTML pages and one Markdown file). The Snakemake
workflow of the repository runs every study; these commands work on their own,
from any folder, with the templates, default config and schema shipped in the
package.
"""

EPILOG = """\
examples:
  vibreport run feeder_bowl --out somewhere/     # one study into somewhere/feeder_bowl/
  vibreport report --results somewhere/          # somewhere/report/index.html, report.md
  vibreport validate my_config.yaml              # check a config, run nothing
"""

_CONFIG_HELP = ("workflow config (YAML); default: ./config/config.yaml if it exists, "
                "else the default config shipped with vibreport")


def _default_config() -> Path:
    """``./config/config.yaml`` in a checkout, else the packaged default config."""
    from vibreport import resources

    local = Path("config/config.yaml")
    return local if local.is_file() else resources.default_config()


def _first_existing(path: Path) -> Path:
    path = path.absolute()
    while not path.exists() and path != path.parent:
        path = path.parent
    return path


def prepare_out(out: Path) -> None:
    """Create the results folder ``--out`` before a study runs, or refuse it in one line.

    A folder below a file, below a folder that cannot hold new folders
    (``/proc``) or that is not writable is a :class:`ConfigError` at ``--out``.
    """
    shown = str(out)
    if out.exists() and not out.is_dir():
        raise ConfigError("--out", shown, "it is a file, not a folder; give a folder for the "
                                          "results")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        base = _first_existing(out)
        if base.is_file():
            why = f"{base} is a file, not a folder"
        else:
            why = f"no folder can be created in {base} ({err.strerror or err})"
        raise ConfigError("--out", shown, f"{why}; give a writable folder for the "
                                          "results") from None
    if not os.access(out, os.W_OK | os.X_OK):
        raise ConfigError("--out", shown, "the folder is not writable; give a writable folder "
                                          "for the results")


def require_results(results: Path, studies: list[str]) -> None:
    """Refuse a ``--results`` folder that does not exist or holds no study's results."""
    from vibreport.studies import available_studies

    hint = ("run a study first (vibreport run <study> --out DIR, or snakemake), or pass "
            "--allow-empty for a report of 'not built' cards")
    if not results.exists():
        raise ConfigError("--results", str(results), f"there is no such folder; {hint}")
    if not results.is_dir():
        raise ConfigError("--results", str(results), "it is a file, not a folder of study "
                                             "results")
    known = list(dict.fromkeys([*studies, *available_studies()]))
    if not any((results / s / "manifest.json").is_file() for s in known):
        raise ConfigError("--results", str(results),
                          f"the folder holds no study results (no <study>/manifest.json); {hint}")


def _parser() -> argparse.ArgumentParser:
    from vibreport import __version__

    fmt = argparse.RawDescriptionHelpFormatter
    parser = argparse.ArgumentParser(prog="vibreport", description=DESCRIPTION, epilog=EPILOG,
                                     formatter_class=fmt)
    parser.add_argument("--version", action="version", version=f"%(prog)s {__version__}")
    sub = parser.add_subparsers(dest="cmd", required=True, metavar="COMMAND")
    schema_help = "JSON schema of the config; default: the schema shipped with vibreport"

    p_val = sub.add_parser("validate", help="check a config file without running anything",
                           description="Check a config against the schema and every enabled "
                                       "study's own checks; print one line and exit 2 if "
                                       "a value is not allowed.")
    p_val.add_argument("config", nargs="?", default=None, help=_CONFIG_HELP)
    p_val.add_argument("--schema", default=None, help=schema_help)

    p_run = sub.add_parser("run", help="run one study without Snakemake",
                           description="Run one study with its section of the config and "
                                       "write its tables, figures, source comparison, checks "
                                       "and manifest to OUT/STUDY/.")
    p_run.add_argument("study", metavar="STUDY", help="study id, e.g. feeder_bowl")
    p_run.add_argument("--config", default=None, help=_CONFIG_HELP)
    p_run.add_argument("--schema", default=None, help=schema_help)
    p_run.add_argument("--out", default="results",
                       help="results folder; the study is written to OUT/STUDY/ "
                            "(default: %(default)s)")

    p_rep = sub.add_parser("report", help="render the reports from existing results",
                           description="Render RESULTS/report/index.html, one page per study "
                                       "and RESULTS/report/report.md from the study results "
                                       "that exist in RESULTS; an enabled study without "
                                       "results gets a 'not built' card.")
    p_rep.add_argument("--config", default=None, help=_CONFIG_HELP)
    p_rep.add_argument("--results", default="results",
                       help="results folder holding one folder per study "
                            "(default: %(default)s)")
    p_rep.add_argument("--templates", default=None,
                       help="page templates; default: the templates shipped with vibreport")
    p_rep.add_argument("--schema", default=None, help=schema_help)
    p_rep.add_argument("--allow-empty", action="store_true",
                       help="render the index even if RESULTS does not exist or holds no "
                            "study (every card 'not built'); default: such a folder is "
                            "refused")
    for p in (p_val, p_run, p_rep):
        p.add_argument("--configfile", action="append", default=[], metavar="OVERLAY",
                       help="merged over the config, as snakemake --configfile (repeatable; "
                            "default: none)")
        p.add_argument("--quick", action="store_true",
                       help="the quick build: --configfile quick.yaml beside the config "
                            "(default: off)")
    return parser


def main(argv: list[str] | None = None) -> int:
    from vibreport import resources

    args = _parser().parse_args(argv)
    # defaults: ./config/config.yaml in a checkout, else the files shipped with the package
    args.config = str(Path(args.config) if args.config is not None else _default_config())
    args.schema = str(args.schema or resources.schema())
    if args.cmd == "report":
        args.templates = str(args.templates or resources.templates())
    try:
        return _main(args)
    except ConfigError as err:
        print(f"vibreport: {err}", file=sys.stderr)
        return 2
    except OSError as err:  # a results file the report needs, an unwritable --out ...
        where = f" {err.filename}" if err.filename else ""
        print(f"vibreport: error at{where}: {err.strerror or err}", file=sys.stderr)
        return 2


def _main(args) -> int:
    from vibreport.studies import available_studies
    from vibreport.study import validate_config

    if args.cmd == "run" and args.study not in available_studies():
        raise ConfigError(args.study, args.study,
                          "unknown study; known studies: " + ", ".join(available_studies()))

    quick_file = Path(args.config).with_name("quick.yaml")
    overlays = [*args.configfile, *([quick_file] if args.quick else [])]
    config = load_config(args.config, *overlays)
    reduced = quick_keys(config, load_yaml(quick_file)) if config.get("quick") else {}
    if args.cmd == "validate":
        # every section present, enabled or not: `run <study>` may use any of them
        validate_config(config, args.schema,
                        studies=[s for s in config if s in available_studies()])
        print(f"{args.config}: valid")
        return 0
    if args.cmd == "run":
        if args.study not in config:
            raise ConfigError(args.study, None, f"{args.config} has no section for this study")
        validate_config(config, args.schema, studies=[args.study])
        from vibreport.integrity import failed_checks
        from vibreport.study import run_study

        prepare_out(Path(args.out))
        out = Path(args.out) / args.study
        with _logging_to(None):
            run_study(args.study, config[args.study], out,
                      quick=reduced.get(args.study, []) if config.get("quick") else None)
        failures = failed_checks(out, args.study)
        for line in failures:
            print(f"vibreport: {line}", file=sys.stderr)
        return 1 if failures else 0
    from vibreport.report import build_report

    validate_config(config, args.schema)
    studies = [s for s in config if s in available_studies() and config[s].get("enabled")]
    if not args.allow_empty:
        require_results(Path(args.results), studies)
    build_report(studies=studies, results_dir=Path(args.results),
                 out_dir=Path(args.results) / "report", template_dir=Path(args.templates),
                 config=config, missing="card")
    return 0


if __name__ == "__main__":
    sys.exit(main())
