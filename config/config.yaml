# vibreport workflow configuration: one section per study, named by the study id.
#
# Values are plain numbers in SI units; the unit is in the key name or in the
# comment. Set `enabled: false` to skip a study. Where each default comes from
# (source value, inferred, assumption) is listed in the report's inputs table;
# an input you change is marked "changed by the user" there, and the source
# values that depend on it are reported as not_applicable.
#
# After an edit, `snakemake --cores 2` reruns only the edited study and the report.
