# vibreport: each documented vibration study is one rule (workflow/rules/<study>.smk);
# the report rules assemble their tables and figures into HTML and Markdown.
# Edit config/config.yaml and rerun `snakemake --cores 2`: only the studies whose
# config section (or code) changed, and the report, are rebuilt.

from snakemake.utils import min_version

min_version("9.0")


configfile: "config/config.yaml"


include: "workflow/rules/common.smk"


# One rule file per study, in the order of config/config.yaml.
for _study in STUDIES:

    include: f"workflow/rules/{_study}.smk"


include: "workflow/rules/report.smk"


rule all:
    default_target: True
    input:
        report_outputs(),
