# Study vehicle_models: vehicle ride models and a PID test rig (source 003).
#
# REQUIRED INPUTS: config section `vehicle_models`.
# OUTPUTS: results/vehicle_models/ (tables/, figures/, source_comparison.csv,
# checks.csv, manifest.json).


rule vehicle_models:
    """Vehicle ride models M1-M5, PID rig, ISO 2631 comfort on ISO 8608 roads."""
    output:
        study_output("vehicle_models"),
    log:
        "logs/vehicle_models.log",
    benchmark:
        "results/benchmarks/vehicle_models.tsv"
    priority: 40  # one core, about 12 s; job order: workflow/rules/common.smk
    conda:
        "../envs/vibreport.yaml"
    params:
        **study_params("vehicle_models"),
    script:
        "../scripts/run_study.py"
