# Study central_difference: the automobile central-difference examples (source 000).
#
# REQUIRED INPUTS: config section `central_difference`.
# OUTPUTS: results/central_difference/ (tables/, figures/, source_comparison.csv,
# checks.csv, manifest.json).


rule central_difference:
    """Examples 1 and 2 by central difference, exact reference, stability, convergence."""
    output:
        study_output("central_difference"),
    log:
        "logs/central_difference.log",
    benchmark:
        "results/benchmarks/central_difference.tsv"
    priority: 20  # one core, about 5 s; job order: workflow/rules/common.smk
    conda:
        "../envs/vibreport.yaml"
    params:
        **study_params("central_difference"),
    script:
        "../scripts/run_study.py"
