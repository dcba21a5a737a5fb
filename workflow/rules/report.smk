# The reports: HTML pages and one Markdown file from every enabled study.
#
# REQUIRED INPUTS: results/<study>/ of every enabled study; templates/.
# OUTPUTS: results/report/index.html, results/report/<study>.html,
# results/report/report.md.


rule report:
    """Render the HTML and Markdown reports from the study results."""
    input:
        studies=expand("results/{study}", study=ENABLED),
        templates=report_templates(),
    output:
        index="results/report/index.html",
        markdown="results/report/report.md",
        pages=expand("results/report/{study}.html", study=ENABLED),
    log:
        "logs/report.log",
    benchmark:
        "results/benchmarks/report.tsv"
    conda:
        "../envs/vibreport.yaml"
    params:
        studies=ENABLED,
        code=code_digest("report.py"),
        config_digest=config_digest(config),
    script:
        "../scripts/render_report.py"
