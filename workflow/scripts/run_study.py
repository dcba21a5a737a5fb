"""Snakemake shim: run one study through the package's uniform entry point."""

from vibreport.cli import run_from_snakemake

# The guard matters: the study's figure workers are spawned processes, which
# import this file again (as __mp_main__) and must not run the study.
if __name__ == "__main__":
    run_from_snakemake(snakemake)  # noqa: F821  (injected by Snakemake)
