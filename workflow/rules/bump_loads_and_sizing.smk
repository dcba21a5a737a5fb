# Study bump_loads_and_sizing: bump loads, strut, spring, rod and damper (source 001, 3.6, 3.8).
#
# REQUIRED INPUTS: config section `bump_loads_and_sizing`.
# OUTPUTS: results/bump_loads_and_sizing/ (tables/, figures/, source_comparison.csv,
# checks.csv, manifest.json).


rule bump_loads_and_sizing:
    """Bump loads and suspension sizing: the design chain three ways, quarter car, spring search."""
    output:
        study_output("bump_loads_and_sizing"),
    log:
        "logs/bump_loads_and_sizing.log",
    benchmark:
        "results/benchmarks/bump_loads_and_sizing.tsv"
    priority: 30  # one core, about 6 s; job order: workflow/rules/common.smk
    conda:
        "../envs/vibreport.yaml"
    params:
        **study_params("bump_loads_and_sizing"),
    script:
        "../scripts/run_study.py"
