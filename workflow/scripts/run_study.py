"""Snakemake shim: run one study through the package's uniform entry point."""

from vibreport.cli import run_from_snakemake

run_from_snakemake(snakemake)  # noqa: F821  (injected by Snakemake)
