# Study tuned_mass_dampers: linear, V^2 and friction TMDs under random wind load (source 002).
#
# REQUIRED INPUTS: config section `tuned_mass_dampers`.
# OUTPUTS: results/tuned_mass_dampers/ (tables/, figures/, source_comparison.csv,
# checks.csv, manifest.json).


rule tuned_mass_dampers:
    """Linear TMD charts, V^2/friction linearisation, Sections 3-4 and the Monte Carlo of Figs 4, 6."""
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
    script:
        "../scripts/run_study.py"
