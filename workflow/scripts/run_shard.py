"""Snakemake shim: run one shard of a study's split work (see the study's shards module)."""

from vibreport.cli import shard_from_snakemake

shard_from_snakemake(snakemake)  # noqa: F821  (injected by Snakemake)
