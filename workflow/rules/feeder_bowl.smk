# Study feeder_bowl: vibratory feeder bowl, spring-plate reconfiguration (source 004).
#
# REQUIRED INPUTS: config section `feeder_bowl`.
# OUTPUTS: results/feeder_bowl/ (tables/, figures/, source_comparison.csv,
# checks.csv, manifest.json).


rule feeder_bowl:
    """Torsional 1-DOF feeder bowl: source chain, plate-set search, damping, stress, robustness."""
    output:
        study_output("feeder_bowl"),
    log:
        "logs/feeder_bowl.log",
    benchmark:
        "results/benchmarks/feeder_bowl.tsv"
    priority: 10  # one core, about 4 s; job order: workflow/rules/common.smk
    conda:
        "../envs/vibreport.yaml"
    params:
        **study_params("feeder_bowl"),
    script:
        "../scripts/run_study.py"
