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

from vibreport.studies.tuned_mass_dampers import shards as tmd_shards

#: task -> the tasks its shards need; empty with n_shards = 1 (all in the study's job)
TMD_PLAN = tmd_shards.workflow_plan(config["tuned_mass_dampers"])


if TMD_PLAN:

    rule tuned_mass_dampers_shard:
        """One batch of samples of one Monte Carlo task (case x damper, or a scan)."""
        input:
            lambda wc: tmd_shards.workflow_files(
                config["tuned_mass_dampers"], TMD_PLAN[wc.task]
            ),
        output:
            "results/.shards/tuned_mass_dampers/{task}/{shard}.npz",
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
            folder=tmd_shards.FOLDER,
        script:
            "../scripts/run_shard.py"


rule tuned_mass_dampers:
    """Linear TMD charts, V^2/friction linearisation, Sections 3-4 and the Monte Carlo of Figs 4, 6."""
    input:
        shards=tmd_shards.workflow_files(config["tuned_mass_dampers"], TMD_PLAN),
    output:
        study_output("tuned_mass_dampers"),
    log:
        "logs/tuned_mass_dampers.log",
    benchmark:
        "results/benchmarks/tuned_mass_dampers.tsv"
    priority: 200  # two threads, about 8 s (quick: one); job order: workflow/rules/common.smk
    conda:
        "../envs/vibreport.yaml"
    # the Monte Carlo kernel runs on both cores; a quick build's (10 samples per
    # point) is too small to gain from the second
    threads: 1 if QUICK else 2
    params:
        **study_params("tuned_mass_dampers"),
        shards=tmd_shards.FOLDER if TMD_PLAN else None,
    script:
        "../scripts/run_study.py"
