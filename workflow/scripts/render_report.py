"""Snakemake shim: render the HTML and Markdown reports."""

from vibreport.cli import report_from_snakemake

report_from_snakemake(snakemake)  # noqa: F821  (injected by Snakemake)
