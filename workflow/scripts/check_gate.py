"""Snakemake shim: fail the build when an independent check failed."""

from vibreport.cli import checks_from_snakemake

checks_from_snakemake(snakemake)  # noqa: F821  (injected by Snakemake)
