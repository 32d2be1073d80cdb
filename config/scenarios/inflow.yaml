# A chute filling from x = 0: mass flux M = 0.05 kg/s spread over W = 0.05 m enters a dry
# 2-D channel with no-slip walls and leaves freely at x = L.  The given inflow state
# (h_in = 4 mm, Fr = 0.87) is subcritical, so only the flux is imposed.
slope_deg: 26.0
basal_friction: pouliquen
viscous: true
domain:
  length_m: 0.5
  width_m: 0.05
  cells_x: 100
  cells_y: 10
  x_boundary: {inflow: {mass_flux_kg_s: 0.05, thickness_m: 0.004}}
  walls: no-slip
initial:
  kind: uniform
  thickness_m: 0.0
end_time_s: 3.0
output_interval_s: 0.1
cfl: 0.4
