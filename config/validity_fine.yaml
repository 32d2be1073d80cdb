# Fine map of Figure X6 for a cluster: 40 aspect ratios x 20 slopes per wall type, 41 jobs
# (one per wall type and slope, plus the column of the paper's zeta_w = 7 deg channel), each
# solving 40 points on mesh levels 4, 8, 16 (a few minutes per job). Overrides the
# validity_map section of config/config.yaml only:
#   snakemake results/figures/x6.pdf --workflow-profile none --profile workflow/profiles/slurm \
#       --configfile config/validity_fine.yaml --default-resources slurm_account=A slurm_partition=P
# (targets before --configfile, which takes several files; see docs/tutorials/cluster.md). The
# zeta = 19 deg no-slip column stalls in one level-16 Newton solve at r = 1e-5 (measured: README).
validity_map:
  walls: [no-slip, 5.0]
  slope_deg: [19.0, 19.5, 20.0, 20.5, 21.0, 21.5, 22.0, 22.5, 23.0, 23.5,
             24.0, 24.5, 25.0, 25.5, 26.0, 26.5, 27.0, 27.5, 28.0, 28.5]
  eps_min: 0.005
  eps_max: 1.0
  eps_per_decade: 17
  levels: [4, 8, 16]
  y_points: 401
