# Study tuned_mass_dampers: linear, V^2 and friction TMDs under random wind load (source 002).
#
# REQUIRED INPUTS: config section `tuned_mass_dampers`.
# OUTPUTS: results/tuned_mass_dampers/ (tables/, figures/, source_comparison.csv,
# checks.csv, manifest.json).
#
# With simulation.n_shards = K > 1 the Monte Carlo runs as shard jobs (rule
# tuned_mass_dampers_shard): every task (each case's no-TMD run, each damper,
# each optimisation scan) in K batches of samples, written to
# results/.shards/tuned_mass_dampers/<task>/<k>.npz; the nonlinear dampers and
# scans need their case's no-TMD shards (force calibration). The study's rule
# merges them; every table and figure is bit-identical for any K.

from vibreport.studies.tuned_mass_dampers import inputs as tmd_inputs
from vibreport.studies.tuned_mass_dampers import shards as tmd_shards

TMD_SHARD_DIR = "results/.shards/tuned_mass_dampers"


def tmd_shard_plan():
    """Task -> tasks its shards need; empty unless the study runs and n_shards > 1."""
    cfg = config["tuned_mass_dampers"]
    if not cfg["enabled"] or cfg["simulation"]["n_shards"] <= 1:
        return {}
    return tmd_shards.plan(tmd_inputs.parse(cfg))


TMD_PLAN = tmd_shard_plan()
TMD_K = config["tuned_mass_dampers"]["simulation"]["n_shards"]


def tmd_shard_files(tasks):
    return [
        str(tmd_shards.shard_file(TMD_SHARD_DIR, t, k))
        for t in tasks
        for k in range(TMD_K)
    ]


if TMD_PLAN:

    rule tuned_mass_dampers_shard:
        """One batch of samples of one Monte Carlo task (case x damper, or a scan)."""
        input:
            lambda wc: tmd_shard_files(TMD_PLAN[wc.task]),
        output:
            TMD_SHARD_DIR + "/{task}/{shard}.npz",
        log:
            "logs/tuned_mass_dampers_shard/{task}/{shard}.log",
        benchmark:
            "results/benchmarks/tuned_mass_dampers_shard/{task}_{shard}.tsv"
        wildcard_constraints:
            task="|".join(TMD_PLAN),
            shard=r"\d+",
        conda:
            "../envs/vibreport.yaml"
        threads: 1
        params:
            **study_params("tuned_mass_dampers"),
            study="tuned_mass_dampers",
            folder=TMD_SHARD_DIR,
        script:
            "../scripts/run_shard.py"


rule tuned_mass_dampers:
    """Linear TMD charts, V^2/friction linearisation, Sections 3-4 and the Monte Carlo of Figs 4, 6."""
    input:
        shards=tmd_shard_files(TMD_PLAN),
    output:
        directory("results/tuned_mass_dampers"),
    log:
        "logs/tuned_mass_dampers.log",
    benchmark:
        "results/benchmarks/tuned_mass_dampers.tsv"
    conda:
        "../envs/vibreport.yaml"
    threads: 2
    params:
        **study_params("tuned_mass_dampers"),
        shards=TMD_SHARD_DIR if TMD_PLAN else None,
    script:
        "../scripts/run_study.py"
