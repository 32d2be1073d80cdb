# Dam break with constant Coulomb friction (delta = 20 deg < zeta = 26 deg), inviscid, 1-D:
# the Ritter solution in the frame accelerating with g cos(zeta) (tan zeta - tan delta)
# (Mangeney, Heinrich & Roche 2000).
slope_deg: 26.0
basal_friction: {coulomb_deg: 20.0}
viscous: false
domain:
  length_m: 1.2
  cells_x: 400
  x_boundary: closed
initial:
  kind: dam_break
  thickness_m: 0.01
  dam_position_m: 0.6
end_time_s: 0.5
output_interval_s: 0.05
cfl: 0.4
