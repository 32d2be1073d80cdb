# Cluster runs with snakemake-executor-plugin-slurm (pip install -e ".[slurm]"); see the README,
# "Running on a cluster". Set the two placeholders below (or give them on the command line):
#   snakemake --workflow-profile none --profile workflow/profiles/slurm \
#       --default-resources slurm_account=<account> slurm_partition=<partition>
# (`--workflow-profile none`: workflow/profiles/default, which Snakemake would add by itself, is
# the local two-core profile.) Everything else is chosen for this workflow and measured.
executor: slurm
# At most this many SLURM jobs queued or running at once.
jobs: 100
# Jobs are submitted greedily, by priority, as in the default profile: SLURM places them, and
# the ILP scheduler would only start its solver before every submission.
scheduler: greedy
# With `jobs`, `cores` does not limit how many submissions run at once; it only caps how many
# CPUs a grouped submission (below) asks for: its jobs run one after another, so one.
cores: 1
default-resources:
  # The only two settings a user must change. With these placeholders sbatch refuses the first
  # job (invalid partition); the plugin (2.8.0) reports only "Error in group/rule ...
  # message: None" and the run stops after the retry.
  slurm_account: "SET_YOUR_ACCOUNT"
  slurm_partition: "SET_YOUR_PARTITION"
# Job status with squeue, not the plugin's default sacct: without accounting storage sacct
# fails and the plugin takes that as "still running", so the run waits for ever. squeue needs
# finished jobs to stay listed (MinJobAge >= 3 x the first status-check delay, SLURM's default
# 300 s is enough); if they do not, the plugin switches back to sacct by itself.
slurm-status-command: squeue
slurm-init-seconds-before-status-checks: 20
# Keep each job's SLURM log (.snakemake/slurm_logs/<rule or group>/<wildcards>/<jobid>.log):
# it names the SLURM job id of every Snakemake job. The plugin deletes logs older than 10 days.
slurm-keep-successful-logs: true
# A job the scheduler kills (node failure, preemption, memory or time limit) is submitted
# once more; the memory-hungry rules ask for more on each attempt ("1000 * attempt" below).
retries: 1
# A failing job's log (its traceback) is printed on the console with the SLURM log's path.
show-failed-logs: true
# A job's shell command carries its arguments as JSON (adapter in workflow/rules/common.smk),
# up to 0.1 MB for the manifest: `-p` prints them.
printshellcmds: false
rerun-incomplete: true
# Shared file systems can show a job's outputs late on the submitting node.
latency-wait: 60
# Small jobs (seconds each: the depth-averaged tables, the tables gathered from the solves, the
# figures) are submitted together: Snakemake joins every two unconnected pieces of group
# "gather" (a table with the figure drawn from it, say) into one SLURM job, so a cluster does
# not pay one queue round trip per few-second job. Inside a submission the plugin (2.8.0) runs
# the jobs one after another, so a larger number only makes the submissions longer; `cores: 1`
# (above) keeps each at one core. The solves (full_rheology_case, validity_column, the
# time-dependent runs, X5's fits, the X4 animation) stay one SLURM job each, run in parallel.
groups:
  - depth_averaged_convergence=gather
  - experiment_fit=gather
  - experiment_misfit=gather
  - fig02_profiles=gather
  - fig03_profiles=gather
  - fig04a_critical_wall_friction=gather
  - fig04b_critical_wall_friction=gather
  - fig05_cross_sections=gather
  - fig06_cross_sections=gather
  - fig07_depth_averaged=gather
  - fig08_width_averaged=gather
  - fig09_mass_flux=gather
  - full_rheology_convergence=gather
  - measurements=gather
  - surface_velocity=gather
  - uf_checks=gather
  - x1_relaxation=gather
  - x2_fed_chute=gather
  - x4_fronts=gather
  - x6_validity_map=gather
  - figure=gather
group-components:
  - gather=2
# Per-rule limits (runtime in minutes, mem_mb in MB, one CPU each: every step is single-threaded)
# from the benchmark files of a cold `snakemake -j2` of config/config.yaml (logs/benchmarks/*.tsv,
# on a loaded two-core machine; docs/tutorials/cluster.md has the measured values):
#   runtime = max(5, 10 x the largest measured wall time), the 5-minute floor covering the two
#     Snakemake start-ups in every SLURM job; the time-dependent runs 60 (config/examples/
#     beyond_fine.yaml makes them up to 16 times slower) and validity_column 30 (the columns of
#     config/validity_fine.yaml, measured by benchmarks/bench_slurm_fine_map.py);
#   mem_mb = 2 x (largest max_rss + 300 MB for the two Snakemake processes of a job), at least
#     1000; the rules with the largest footprint ask for that much more on each retry (attempt).
set-resources:
  depth_averaged_convergence: {runtime: 5, mem_mb: 1000}
  experiment_fit: {runtime: 5, mem_mb: 1000}
  experiment_misfit: {runtime: 5, mem_mb: 1000}
  fig02_profiles: {runtime: 5, mem_mb: 1000}
  fig03_profiles: {runtime: 5, mem_mb: 1000}
  fig04a_critical_wall_friction: {runtime: 5, mem_mb: 1000}
  fig04b_critical_wall_friction: {runtime: 5, mem_mb: 1000}
  fig05_cross_sections: {runtime: 5, mem_mb: 1000}
  fig06_cross_sections: {runtime: 5, mem_mb: 1000}
  fig07_depth_averaged: {runtime: 5, mem_mb: 1000}
  fig08_width_averaged: {runtime: 5, mem_mb: 1000}
  fig09_mass_flux: {runtime: 5, mem_mb: 1000}
  full_rheology_convergence: {runtime: 5, mem_mb: 1000}
  measurements: {runtime: 5, mem_mb: 1000}
  surface_velocity: {runtime: 5, mem_mb: 1000}
  uf_checks: {runtime: 5, mem_mb: 1000}
  x1_relaxation: {runtime: 5, mem_mb: 1000}
  x2_fed_chute: {runtime: 5, mem_mb: 1000}
  x4_fronts: {runtime: 5, mem_mb: 1000}
  x6_validity_map: {runtime: 5, mem_mb: 1000}
  figure: {runtime: 8, mem_mb: "1000 * attempt"}
  full_rheology_case: {runtime: 5, mem_mb: "1000 * attempt"}
  validity_column: {runtime: 30, mem_mb: "1000 * attempt"}
  x1_runs: {runtime: 60, mem_mb: 1000}
  x2_runs: {runtime: 60, mem_mb: 1000}
  x4_runs: {runtime: 60, mem_mb: 1000}
  x3_roll_waves: {runtime: 60, mem_mb: 1000}
  x5_wall_law: {runtime: 18, mem_mb: "1000 * attempt"}
  x4_animation: {runtime: 15, mem_mb: "1000 * attempt"}
