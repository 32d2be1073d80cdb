# An override file: `snakemake -j2 results/figures/x5.png --configfile config/examples/x5_own_walls.yaml`
# merges it into config/config.yaml (keys given here replace those; the rest are kept).
# Figure X5 with walls of your own: each pair gives the depth-averaged and the full-rheology wall,
# an angle in degrees, no-slip, or a rate-strengthening law {static_deg, dynamic_deg, scale}
# (chuteflow.physics.walls; scale in units of u0). These two laws are examples, not fits.
x5:
  pairs:
    - {name: 10/10, depth_averaged: 10.0, full: 10.0}
    - {name: 3.3/10 (paper), depth_averaged: 3.3, full: 10.0}
    - {name: law 2-9/2-9, depth_averaged: {static_deg: 2.0, dynamic_deg: 9.0, scale: 0.2},
       full: {static_deg: 2.0, dynamic_deg: 9.0, scale: 0.2}}
    - {name: law 2-9/10, depth_averaged: {static_deg: 2.0, dynamic_deg: 9.0, scale: 0.2}, full: 10.0}
