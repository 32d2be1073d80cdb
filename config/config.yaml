# Parameters of every table and figure. Validated against workflow/schemas/config.schema.yaml.
# Angles in degrees; eps = h0/W is the channel aspect ratio. A wall is no-slip, frictionless, a
# Coulomb angle in degrees, or a rate-strengthening law {static_deg, dynamic_deg, scale}.

# Overrides of the Table 1 material (chuteflow.physics.material.Material), e.g. {beta: 0.136, gravity_m_s2: 1.62}.
material: {}

fig02:
  slope_deg: 26.0
  # The paper does not list the aspect ratios of its Figure 2; this set spans wide to narrow channels.
  eps: [0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0]
  y_points: 201

fig03:
  slope_deg: 26.0
  eps: 0.1
  zeta_w_deg: [0.0, 2.0, 4.0, 6.0, 8.0, 10.0, 12.0]
  y_points: 201
  inset_zeta_w_max_deg: 20.0
  inset_points: 201

fig04a:
  slope_deg: 26.0
  eps_min: 0.005
  eps_max: 1.0
  points: 61

fig04b:
  eps: 0.1
  # The solver reaches the whole of (zeta_1, zeta_2) = (18.9, 29.0); the paper's Figure 4(b) does not.
  slope_min_deg: 18.95
  slope_max_deg: 28.95
  points: 201

# The two channels of Figures 5-8, both at zeta = 26 degrees.
cross_sections:
  slope_deg: 26.0
  cases:
    - {name: wide_slip, eps: 0.01, wall: 7.0}
    - {name: narrow_no_slip, eps: 0.1, wall: no-slip}
  y_points: 201
  z_points: 51
  profile_y_hat: [0.0, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5]

depth_averaged_convergence:
  panels: [1, 2, 4, 8, 16, 32, 64]

# Full mu(I) solves (Figures 6-8, 10-11): one job per channel. The mesh study gives the
# Richardson error estimate of the finest level; the regularisation study shows u_f as r -> 0.
full_rheology:
  levels: [4, 8, 16]
  regularisation: 1.0e-4
  regularisation_study: [1.0e-2, 1.0e-3, 1.0e-4, 1.0e-5]
  regularisation_study_level: 8

# Figures 10-11: depth-averaged surface velocity between each of walls, full rheology between full_wall.
fig10:
  W_mm: 100.0
  h0_mm: 4.55
  slope_deg: 26.0
  walls: [10.0, 3.3]
  full_wall: 10.0
  y_points: 201
fig11:
  W_mm: 15.0
  h0_mm: 3.01
  slope_deg: 28.0
  walls: [10.0, 3.3]
  full_wall: 10.0
  y_points: 201

# Figure 9: the paper does not list its series; these span its widths (15-600 mm) and slopes.
fig09:
  wall: 10.0
  series:
    - {W_mm: 15.0, slope_deg: 26.0}
    - {W_mm: 15.0, slope_deg: 28.0}
    - {W_mm: 50.0, slope_deg: 26.0}
    - {W_mm: 100.0, slope_deg: 26.0}
    - {W_mm: 600.0, slope_deg: 26.0}
  h0_min_mm: 0.5
  h0_max_mm: 10.0
  points: 40

# Measured data (see data/experiments/README.md): used when the files exist.
experiments:
  mass_flux: data/experiments/mass_flux.csv
  surface_velocity: data/experiments/surface_velocity.csv
  wall: 10.0

# Wall friction fitted to the measured files, when they exist (chuteflow fit): a constant
# zeta_w and/or the rate-strengthening law (chuteflow.physics.walls), for the depth-averaged
# theory and/or the full rheology (solved on mesh level resolution, checked on twice it).
experiment_fit:
  models: [constant]
  theories: [depth-averaged]
  resolution: 8

# Beyond the paper, Figures X1-X4: the paper's claims tested with the time-dependent solver
# (chuteflow.unsteady). Every run is made at two resolutions (the coarse one has half the cells
# in each direction); fine against coarse is the grid error estimate.

# X1: plug flow at u0 (4.8) relaxing to the (4.17) profile in the channels of Figures 10 and 11,
# periodic in x (the flow is x-independent, so cells_x is small), no-slip and Coulomb walls.
# The e-folding fit takes the times with error < fit_below_initial_fraction x initial error and
# > fit_above_final_factor x final (grid) error.
x1:
  channels:
    - {name: w100, W_mm: 100.0, h0_mm: 4.55, slope_deg: 26.0, cells_y: 64, end_time_s: 6.0}
    - {name: w15, W_mm: 15.0, h0_mm: 3.01, slope_deg: 28.0, cells_y: 24, end_time_s: 14.0}
  wall: 3.3
  cells_x: 4
  length_m: 0.1
  output_interval_s: 0.05
  profile_times_s: [0.0, 0.5, 1.0, 2.0, 4.0]
  fit_above_final_factor: 10.0
  fit_below_initial_fraction: 0.5

# X2: the chute fed at x = 0 with mass flux M (plug flow at its inviscid thickness), free
# outflow, walls zeta_w; h_inf is the width-averaged h over 0.7-0.9 of the length at the end.
x2:
  slope_deg: 26.0
  wall: 10.0
  series:
    - {name: w15, W_mm: 15.0, M_kg_s: [0.007, 0.012, 0.018, 0.025, 0.035], length_m: 0.6, cells_x: 30, cells_y: 12, end_time_s: 8.0}
    - {name: w100, W_mm: 100.0, M_kg_s: [0.07, 0.14, 0.25, 0.4, 0.7], length_m: 2.0, cells_x: 100, cells_y: 16, end_time_s: 10.0}
  output_interval_s: 0.5
  stations_m: [0.02, 0.1, 0.3]

# X3: roll waves on steady uniform flow (Fr > 2/3): (a) growth of the linear eigenmode in
# one-wavelength periodic domains, viscous and inviscid; (b) a roll-wave train from an inflow
# whose flux is forced periodically.
x3:
  slope_deg: 26.0
  h0_mm: 5.0
  wavelengths_m: [0.02, 0.03, 0.04, 0.05, 0.1, 0.2, 0.4]
  cells_per_wavelength: 128
  amplitude: 1.0e-3
  end_time_s: 0.5
  output_interval_s: 0.025
  dispersion_points: 200
  roll_waves: {length_m: 4.0, cells_x: 1000, amplitude: 0.02, period_s: 0.5, end_time_s: 14.0, output_interval_s: 0.1, stretches: 8}

# X4: a box of grains (full width, box_length_m long) released at rest at the top of a dry chute.
x4:
  W_mm: 100.0
  slope_deg: 26.0
  wall: 3.3
  thickness_mm: 20.0
  box_length_m: 0.1
  length_m: 1.5
  cells_x: 240
  cells_y: 16
  end_time_s: 2.0
  output_interval_s: 0.05
  front_threshold_mm: 0.2
  animation_fps: 10

# Figure X5 (beyond the paper): the paper's open question (end of Section 7), one wall law for both
# theories? In the channels of fig10 and fig11 (their W, h0 and zeta) the surface velocities of the
# depth-averaged theory (Bagnold, 5.9) and the full rheology are compared for the pairs of walls
# below and for least-squares walls (chuteflow.studies.unification): each fit is of one wall for both
# theories (common) or of the depth-averaged wall against full_wall, a constant angle or the law,
# with its static angle at least min_static_deg (walls that fit the measurements have friction:
# 3.3 deg is the smaller of the paper's two angles). A wall is an angle in degrees (constant
# Coulomb friction), no-slip, or a rate-strengthening law {static_deg: DEG, dynamic_deg: DEG,
# scale: S} (chuteflow.physics.walls; S in units of u0). The full rheology is solved on both
# levels (fits on the first, then again on the second from there; values from the second).
x5:
  pairs:
    - {name: 10/10, depth_averaged: 10.0, full: 10.0}
    - {name: 3.3/10 (paper), depth_averaged: 3.3, full: 10.0}
    - {name: no-slip, depth_averaged: no-slip, full: no-slip}
  fits:
    - {walls: common, model: law}
    - {walls: common, model: law, min_static_deg: 3.3}
    - {walls: depth-averaged, model: constant}
    - {walls: depth-averaged, model: law}
  full_wall: 10.0
  constant_sweep: {min_deg: 0.0, max_deg: 12.0, points: 13}
  levels: [4, 8]
  y_points: 41

# Figure X6 (beyond the paper): where the depth-averaged theory agrees with the full mu(I)
# rheology, over eps = 10^(k/eps_per_decade) in [eps_min, eps_max] and the slopes slope_deg, for
# each wall type (no-slip, or a Coulomb wall-friction angle). One job per (wall, slope) column.
# Map points are solved on the mesh levels below at full_rheology.regularisation; the channels of
# cross_sections are added on the full_rheology levels, so the map holds uf_checks' values.
# config/validity_fine.yaml is a fine map for a cluster.
validity_map:
  walls: [no-slip, 5.0]
  slope_deg: [20.0, 22.0, 24.0, 26.0, 28.0]
  eps_min: 0.005
  eps_max: 1.0
  eps_per_decade: 4
  levels: [1, 2, 4]
  y_points: 201
