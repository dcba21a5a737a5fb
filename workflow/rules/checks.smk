# The build's verdict on the independent checks, and the workflow's hooks that
# keep results/ consistent after failed or interrupted runs (vibreport.integrity)
# and let Snakemake exit as soon as its last job is done (vibreport.hooks).
#
# REQUIRED INPUTS: results/<study>/checks.csv of every enabled study; the reports.
# OUTPUTS: results/checks_passed.txt (one line per study). A failed check fails
# this rule after the reports are written: the page shows the failure and the
# run exits non-zero, one line per failed check; every rerun fails again until
# the checks pass.


rule checks:
    """Fail the build if any independent check of an enabled study failed."""
    input:
        studies=expand("results/{study}", study=ENABLED),
        reports=report_outputs(),
    output:
        "results/checks_passed.txt",
    log:
        "logs/checks.log",
    localrule: True
    conda:
        "../envs/vibreport.yaml"
    params:
        studies=ENABLED,
    script:
        "../scripts/check_gate.py"


onstart:
    from vibreport.integrity import clean_partials

    clean_partials("results")


onsuccess:
    # the scheduler's idle wake-up timers would hold the exit for a second, the shutdown's
    # garbage collections for a few tenths (vibreport.hooks)
    from vibreport.hooks import cancel_reschedule_timers, skip_final_collections

    cancel_reschedule_timers()
    skip_final_collections()


onerror:
    from vibreport.hooks import cancel_reschedule_timers, skip_final_collections
    from vibreport.integrity import withdraw_stale_report

    for _path in withdraw_stale_report("results", ENABLED):
        print(
            f"vibreport: removed {_path}: it links to results of a study that failed"
        )
    cancel_reschedule_timers()
    skip_final_collections()
