# An override file for a cluster run of Figures X1-X4 on grids twice as fine in each direction
# (about 4x the cells and 2-8x the steps of the shipped config, so about 10-30x its CPU time per
# run: minutes per job). `snakemake --workflow-profile none --profile workflow/profiles/slurm
# --configfile config/examples/beyond_fine.yaml --default-resources slurm_account=A slurm_partition=P`
# runs every case as its own cluster job (docs/tutorials/cluster.md). The coarse grid of
# each case is then the shipped fine grid, so the error estimates shrink with the grid.
x1:
  channels:
    - {name: w100, W_mm: 100.0, h0_mm: 4.55, slope_deg: 26.0, cells_y: 128, end_time_s: 6.0}
    - {name: w15, W_mm: 15.0, h0_mm: 3.01, slope_deg: 28.0, cells_y: 48, end_time_s: 14.0}
x2:
  series:
    - {name: w15, W_mm: 15.0, M_kg_s: [0.007, 0.012, 0.018, 0.025, 0.035], length_m: 0.6, cells_x: 60, cells_y: 24, end_time_s: 8.0}
    - {name: w100, W_mm: 100.0, M_kg_s: [0.07, 0.14, 0.25, 0.4, 0.7], length_m: 2.0, cells_x: 200, cells_y: 32, end_time_s: 10.0}
x3:
  cells_per_wavelength: 256
  roll_waves: {length_m: 4.0, cells_x: 2000, amplitude: 0.02, period_s: 0.5, end_time_s: 14.0, output_interval_s: 0.1, stretches: 8}
x4:
  cells_x: 480
  cells_y: 32
