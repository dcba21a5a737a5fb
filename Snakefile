# vibreport: each documented vibration study is one rule (workflow/rules/<study>.smk);
# the report rules assemble their tables and figures into HTML and Markdown.
# Edit config/config.yaml and rerun `snakemake --cores 2`: only the studies whose
# config section (or code) changed, and the report, are rebuilt.

from snakemake.utils import min_version

min_version("9.0")


# vibreport reads the config files itself first: a YAML error gets its line and
# column, a duplicated key is refused, and 1e10 is a float (YAML 1.2). Snakemake's
# own loader has none of these; its result is replaced below.
from vibreport.config import workflow_config

VIBREPORT_CONFIG = workflow_config(workflow, "config/config.yaml")


configfile: "config/config.yaml"


config.clear()
config.update(VIBREPORT_CONFIG)


# `snakemake --report`: run times and each study's figures and source comparison;
# the product report is results/report/ (README).
report: "workflow/report/workflow.rst"


include: "workflow/rules/common.smk"


# One rule file per study, in the order of config/config.yaml.
for _study in STUDIES:

    include: f"workflow/rules/{_study}.smk"


include: "workflow/rules/report.smk"
include: "workflow/rules/checks.smk"


rule all:
    default_target: True
    input:
        # every enabled study itself, so a deleted or interrupted one is rebuilt
        expand("results/{study}", study=ENABLED),
        report_outputs(),
        "results/checks_passed.txt",
