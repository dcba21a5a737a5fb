# Run the workflow on a SLURM cluster:
#   pip install snakemake-executor-plugin-slurm
#   snakemake --profile profiles/slurm
# Each study is one job; the tuned_mass_dampers Monte Carlo (simulation.n_shards > 1)
# and the nonlinear_transmissibility time domain (time_domain.n_shards > 1) also run
# as shard jobs (see the README). Adjust the account/partition to your site.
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
  nonlinear_transmissibility_shard:  # one batch of time-domain lanes (time_domain.n_shards)
    mem_mb: 1000
    runtime: 15
  report:
    mem_mb: 2000
    runtime: 10
