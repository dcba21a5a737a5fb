# Run the workflow on a SLURM cluster:
#   pip install snakemake-executor-plugin-slurm
#   snakemake --profile profiles/slurm
# Each study is one job; the tuned_mass_dampers Monte Carlo also runs as shard jobs
# with simulation.n_shards > 1 (see the README). Adjust the account/partition to your site.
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
  tuned_mass_dampers_shard:  # one batch of Monte Carlo samples (simulation.n_shards)
    mem_mb: 2000
    runtime: 30
  report:
    mem_mb: 2000
    runtime: 10
