# Run the workflow on a SLURM cluster:
#   pip install snakemake-executor-plugin-slurm
#   snakemake --profile profiles/slurm
# Each study is one job; adjust the account/partition to your site.
executor: slurm
jobs: 20
latency-wait: 60
default-resources:
  mem_mb: 4000
  runtime: 30
  slurm_partition: "standard"
  # slurm_account: "my_account"
set-resources:
  tuned_mass_dampers:
    mem_mb: 8000
    runtime: 60
  report:
    mem_mb: 2000
    runtime: 10
