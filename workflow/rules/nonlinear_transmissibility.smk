# Study nonlinear_transmissibility: power-law suspension transmissibility (source 001).
#
# REQUIRED INPUTS: config section `nonlinear_transmissibility`.
# OUTPUTS: results/nonlinear_transmissibility/ (tables/, figures/, source_comparison.csv,
# checks.csv, manifest.json).


rule nonlinear_transmissibility:
    """Energy vs harmonic-balance linearization, prescribed-force roots, time domain, multi-harmonic balance."""
    output:
        study_output("nonlinear_transmissibility"),
    log:
        "logs/nonlinear_transmissibility.log",
    benchmark:
        "results/benchmarks/nonlinear_transmissibility.tsv"
    conda:
        "../envs/vibreport.yaml"
    threads: 2
    params:
        **study_params("nonlinear_transmissibility"),
    script:
        "../scripts/run_study.py"
