# Cluster runs with snakemake-executor-plugin-slurm (pip install -e ".[slurm]"):
#   snakemake --profile workflow/profiles/slurm
# Each full-rheology channel, each sweep and each figure is its own job, so they run in parallel.
# Set the account/partition of your cluster (or export SNAKEMAKE_SLURM_* equivalents).
executor: slurm
jobs: 50
latency-wait: 60
rerun-incomplete: true
retries: 1
default-resources:
  slurm_partition: "standard"
  slurm_account: "changeme"
  runtime: 10
  mem_mb: 2000
  cpus_per_task: 1
set-resources:
  full_rheology_case:
    runtime: 60
    mem_mb: 8000
  validity_column:
    runtime: 60
    mem_mb: 8000
  fig04b_critical_wall_friction:
    runtime: 20
  figure:
    runtime: 5
    mem_mb: 1000
  # Figures X1-X4: each time-dependent case is one single-core job (numpy on one core); with
  # config/examples/beyond_fine.yaml they take minutes each.
  x1_run:
    runtime: 30
  x2_run:
    runtime: 30
  x4_run:
    runtime: 30
  x3_growth_rates:
    runtime: 30
  x3_roll_waves:
    runtime: 30
