# Study nonlinear_transmissibility: power-law suspension transmissibility (source 001).
#
# REQUIRED INPUTS: config section `nonlinear_transmissibility`.
# OUTPUTS: results/nonlinear_transmissibility/ (tables/, figures/, source_comparison.csv,
# checks.csv, manifest.json).
#
# With time_domain.n_shards = K > 1 the time-domain lanes (cases, checks, each
# sweep direction) run as K shard jobs (rule nonlinear_transmissibility_shard),
# contiguous batches of about equal run count, written to
# results/.shards/nonlinear_transmissibility/time_domain/<k>.npz. The study's
# rule merges them; every table and figure is bit-identical for any K.

from vibreport.studies.nonlinear_transmissibility import shards as nlt_shards

#: task -> the tasks its shards need; empty with n_shards = 1 (all in the study's job)
NLT_PLAN = nlt_shards.workflow_plan(config["nonlinear_transmissibility"])


if NLT_PLAN:

    rule nonlinear_transmissibility_shard:
        """One batch of time-domain lanes (time_domain.n_shards)."""
        output:
            "results/.shards/nonlinear_transmissibility/{task}/{shard}.npz",
        log:
            "logs/nonlinear_transmissibility_shard/{task}/{shard}.log",
        benchmark:
            "results/benchmarks/nonlinear_transmissibility_shard/{task}_{shard}.tsv"
        wildcard_constraints:
            task="|".join(NLT_PLAN),
            shard=r"\d+",
        conda:
            "../envs/vibreport.yaml"
        threads: 1
        params:
            **study_params("nonlinear_transmissibility"),
            study="nonlinear_transmissibility",
            folder=nlt_shards.FOLDER,
        script:
            "../scripts/run_shard.py"


rule nonlinear_transmissibility:
    """Energy vs harmonic-balance linearization, prescribed-force roots, time domain, multi-harmonic balance."""
    input:
        shards=nlt_shards.workflow_files(config["nonlinear_transmissibility"], NLT_PLAN),
    output:
        study_output("nonlinear_transmissibility"),
    log:
        "logs/nonlinear_transmissibility.log",
    benchmark:
        "results/benchmarks/nonlinear_transmissibility.tsv"
    priority: 100  # one core, about 12 s, the longest; job order: workflow/rules/common.smk
    conda:
        "../envs/vibreport.yaml"
    # one thread: its time-domain kernel gains about 1 s from a second thread, and
    # with one the job shares the two cores with another study
    threads: 1
    params:
        **study_params("nonlinear_transmissibility"),
        shards=nlt_shards.FOLDER if NLT_PLAN else None,
    script:
        "../scripts/run_study.py"
