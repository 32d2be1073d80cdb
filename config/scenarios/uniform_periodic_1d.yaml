# Roll waves: steady uniform flow at h0 = 5 mm (Fr = 1.64 > 2/3, linearly unstable) on a
# periodic 1-D chute, seeded with a 1 % sinusoidal thickness perturbation of wavelength 0.1 m.
slope_deg: 26.0
material: {}
basal_friction: pouliquen
viscous: true
domain:
  length_m: 0.5
  cells_x: 250
  x_boundary: periodic
initial:
  kind: uniform
  thickness_m: 0.005
  velocity_m_s: steady
  perturbation: {amplitude: 1.0e-2, wavelength_m: 0.1}
end_time_s: 2.0
output_interval_s: 0.05
cfl: 0.4
