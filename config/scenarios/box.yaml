# A box of grains released at rest in a 2-D chute with frictionless walls: it spreads across
# the chute, flows down the slope with Pouliquen friction and the viscous stress, and its
# dry fronts move over the bed.
slope_deg: 26.0
basal_friction: pouliquen
viscous: true
domain:
  length_m: 0.5
  width_m: 0.2
  cells_x: 100
  cells_y: 40
  x_boundary: closed
  walls: frictionless
initial:
  kind: box
  thickness_m: 0.01
  x0_m: 0.05
  x1_m: 0.15
  y0_m: 0.05
  y1_m: 0.15
end_time_s: 0.5
output_interval_s: 0.05
cfl: 0.4
