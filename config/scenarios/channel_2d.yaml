# A channel of aspect ratio eps = h0/W = 0.1 with Coulomb walls (zeta_w = 5 deg < zeta_w*),
# periodic in x, started from plug flow at the steady uniform velocity of h0 = 5 mm: the
# velocity relaxes towards the steady cross-channel profile of (4.17)-(4.21).
slope_deg: 26.0
basal_friction: pouliquen
viscous: true
domain:
  length_m: 0.1
  width_m: 0.05
  cells_x: 4
  cells_y: 40
  x_boundary: periodic
  walls: 5.0
initial:
  kind: uniform
  thickness_m: 0.005
  velocity_m_s: steady
end_time_s: 2.0
output_interval_s: 0.1
cfl: 0.4
