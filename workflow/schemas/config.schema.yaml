$schema: "https://json-schema.org/draft/2020-12/schema"
description: Configuration of the chuteflow pipeline (Baker, Barker & Gray 2016, Figures 2-11).
type: object
additionalProperties: false
definitions:
  slope_deg:
    type: number
    exclusiveMinimum: 0
    exclusiveMaximum: 90
    description: slope angle zeta in degrees; the theory needs zeta_1 < zeta < zeta_2 (checked by the solver)
  eps:
    type: number
    exclusiveMinimum: 0
    description: channel aspect ratio h0/W
  wall_deg:
    type: number
    minimum: 0
    exclusiveMaximum: 90
    description: Coulomb wall-friction angle zeta_w in degrees
  wall:
    description: a wall, an angle in degrees (constant Coulomb friction), no-slip, frictionless (0 degrees), or a rate-strengthening law
    oneOf:
      - {enum: [no-slip, frictionless]}
      - {$ref: "#/definitions/wall_deg"}
      - type: object
        additionalProperties: false
        required: [static_deg, dynamic_deg, scale]
        description: the law of chuteflow.physics.walls, dynamic_deg >= static_deg (checked when parsed)
        properties:
          static_deg: {$ref: "#/definitions/wall_deg"}
          dynamic_deg: {$ref: "#/definitions/wall_deg"}
          scale: {type: number, exclusiveMinimum: 0, description: velocity scale in units of u0 (4.8)}
  points:
    type: integer
    minimum: 2
    description: number of sample points
  surface_velocity:
    type: object
    description: a surface-velocity figure (10 or 11)
    additionalProperties: false
    required: [W_mm, h0_mm, slope_deg, walls, full_wall, y_points]
    properties:
      W_mm: {type: number, exclusiveMinimum: 0, description: channel width in mm}
      h0_mm: {type: number, exclusiveMinimum: 0, description: flow thickness in mm}
      slope_deg: {$ref: "#/definitions/slope_deg"}
      walls: {type: array, minItems: 1, items: {$ref: "#/definitions/wall"}, description: walls of the depth-averaged curves}
      full_wall: {$ref: "#/definitions/wall"}
      y_points: {$ref: "#/definitions/points"}
properties:
  material:
    type: object
    description: overrides of the Table 1 material parameters (chuteflow.physics.material.Material fields)
    additionalProperties: false
    default: {}
    properties:
      zeta1_deg: {type: number, description: "zeta_1 in degrees"}
      zeta2_deg: {type: number, description: "zeta_2 in degrees"}
      beta: {type: number, description: "beta of the friction law (2.5)"}
      length_scale_m: {type: number, description: "L of the friction law (2.5), in metres"}
      grain_diameter_m: {type: number, description: "grain diameter d in metres"}
      solid_fraction: {type: number, description: "solids volume fraction Phi"}
      grain_density_kg_m3: {type: number, description: "intrinsic grain density rho* in kg/m^3"}
      gravity_m_s2: {type: number, description: "gravitational acceleration g in m/s^2"}
  fig02:
    type: object
    description: Figure 2, no-slip profiles for several aspect ratios
    additionalProperties: false
    required: [slope_deg, eps, y_points]
    properties:
      slope_deg: {$ref: "#/definitions/slope_deg"}
      eps: {type: array, minItems: 1, items: {$ref: "#/definitions/eps"}, description: aspect ratios}
      y_points: {$ref: "#/definitions/points"}
  fig03:
    type: object
    description: Figure 3, Coulomb-wall profiles and the slip-velocity inset
    additionalProperties: false
    required: [slope_deg, eps, zeta_w_deg, y_points, inset_zeta_w_max_deg, inset_points]
    properties:
      slope_deg: {$ref: "#/definitions/slope_deg"}
      eps: {$ref: "#/definitions/eps"}
      zeta_w_deg: {type: array, minItems: 1, items: {$ref: "#/definitions/wall_deg"}, description: wall-friction angles}
      y_points: {$ref: "#/definitions/points"}
      inset_zeta_w_max_deg: {$ref: "#/definitions/wall_deg"}
      inset_points: {$ref: "#/definitions/points"}
  fig04a:
    type: object
    description: Figure 4(a), critical wall friction against aspect ratio
    additionalProperties: false
    required: [slope_deg, eps_min, eps_max, points]
    properties:
      slope_deg: {$ref: "#/definitions/slope_deg"}
      eps_min: {$ref: "#/definitions/eps"}
      eps_max: {$ref: "#/definitions/eps"}
      points: {$ref: "#/definitions/points"}
  fig04b:
    type: object
    description: Figure 4(b), critical wall friction against slope angle
    additionalProperties: false
    required: [eps, slope_min_deg, slope_max_deg, points]
    properties:
      eps: {$ref: "#/definitions/eps"}
      slope_min_deg: {$ref: "#/definitions/slope_deg"}
      slope_max_deg: {$ref: "#/definitions/slope_deg"}
      points: {$ref: "#/definitions/points"}
  cross_sections:
    type: object
    description: the two channels of Figures 5-8
    additionalProperties: false
    required: [slope_deg, cases, y_points, z_points, profile_y_hat]
    properties:
      slope_deg: {$ref: "#/definitions/slope_deg"}
      cases:
        type: array
        minItems: 1
        description: named channels, each with its wall
        items:
          type: object
          additionalProperties: false
          required: [name, eps, wall]
          properties:
            name: {type: string, pattern: "^[a-z0-9_]+$", description: case name used in tables}
            eps: {$ref: "#/definitions/eps"}
            wall: {$ref: "#/definitions/wall"}
      y_points: {$ref: "#/definitions/points"}
      z_points: {$ref: "#/definitions/points"}
      profile_y_hat:
        type: array
        minItems: 1
        description: cross-slope positions of the vertical profiles
        items: {type: number, minimum: 0, maximum: 1}
  depth_averaged_convergence:
    type: object
    description: quadrature refinement study of the depth-averaged solver
    additionalProperties: false
    required: [panels]
    properties:
      panels: {type: array, minItems: 3, items: {type: integer, minimum: 1}, description: panels per segment, doubling}
  full_rheology:
    type: object
    description: numerics of the full mu(I) solves
    additionalProperties: false
    required: [levels, regularisation, regularisation_study, regularisation_study_level]
    properties:
      levels:
        type: array
        minItems: 3
        items: {type: integer, minimum: 1}
        description: mesh levels of the convergence study; the three finest grow by a common ratio
      regularisation: {type: number, exclusiveMinimum: 0, maximum: 1, description: final regularisation r of the solves}
      regularisation_study:
        type: array
        minItems: 2
        items: {type: number, exclusiveMinimum: 0, maximum: 1}
        description: regularisations r of the regularisation study
      regularisation_study_level: {type: integer, minimum: 1, description: mesh level of the regularisation study}
  fig10: {$ref: "#/definitions/surface_velocity"}
  fig11: {$ref: "#/definitions/surface_velocity"}
  fig09:
    type: object
    description: Figure 9, mass flux against thickness
    additionalProperties: false
    required: [wall, series, h0_min_mm, h0_max_mm, points]
    properties:
      wall: {$ref: "#/definitions/wall"}
      series:
        type: array
        minItems: 1
        description: channels (width, slope) drawn as curves
        items:
          type: object
          additionalProperties: false
          required: [W_mm, slope_deg]
          properties:
            W_mm: {type: number, exclusiveMinimum: 0, description: channel width in mm}
            slope_deg: {$ref: "#/definitions/slope_deg"}
      h0_min_mm: {type: number, exclusiveMinimum: 0, description: smallest thickness in mm}
      h0_max_mm: {type: number, exclusiveMinimum: 0, description: largest thickness in mm}
      points: {$ref: "#/definitions/points"}
  experiments:
    type: object
    description: measured-data files (optional) and the wall friction of the theory compared with them
    additionalProperties: false
    required: [mass_flux, surface_velocity, wall]
    properties:
      mass_flux: {type: string, description: path of the mass-flux file (used if it exists)}
      surface_velocity: {type: string, description: path of the surface-velocity file (used if it exists)}
      wall: {$ref: "#/definitions/wall"}
  experiment_fit:
    type: object
    description: the wall-friction fit to the measured files (chuteflow.measured.fitting)
    additionalProperties: false
    required: [models, theories, resolution]
    properties:
      models:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: string, enum: [constant, law]}
        description: wall models to fit, a constant zeta_w and/or the rate-strengthening law
        default: [constant]
      theories:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: string, enum: [depth-averaged, full]}
        description: theories to fit, the depth-averaged theory and/or the full mu(I) rheology
        default: [depth-averaged]
      resolution:
        type: integer
        minimum: 1
        maximum: 256
        description: mesh level of the full-rheology fit (its mesh check is at twice it)
        default: 8
  x1:
    type: object
    description: Figure X1 (beyond the paper), plug flow relaxing to the (4.17) profile, periodic in x
    additionalProperties: false
    required: [channels, wall, cells_x, length_m, output_interval_s, profile_times_s, fit_above_final_factor, fit_below_initial_fraction]
    properties:
      channels:
        type: array
        minItems: 1
        description: channels run with no-slip and with Coulomb walls
        items:
          type: object
          additionalProperties: false
          required: [name, W_mm, h0_mm, slope_deg, cells_y, end_time_s]
          properties:
            name: {type: string, pattern: "^[a-z0-9]+$", description: case name (lower-case letters and digits)}
            W_mm: {type: number, exclusiveMinimum: 0, description: channel width in mm}
            h0_mm: {type: number, exclusiveMinimum: 0, description: flow thickness in mm}
            slope_deg: {$ref: "#/definitions/slope_deg"}
            cells_y: {type: integer, minimum: 8, description: cells across the fine grid (the coarse grid has half)}
            end_time_s: {type: number, exclusiveMinimum: 0, description: simulated time in s}
      wall: {$ref: "#/definitions/wall", description: the wall each channel is also run with (besides no-slip walls)}
      cells_x: {type: integer, minimum: 4, description: cells along the periodic x (the flow is x-independent)}
      length_m: {type: number, exclusiveMinimum: 0, description: periodic length in m}
      output_interval_s: {type: number, exclusiveMinimum: 0, description: time between output frames in s}
      profile_times_s: {type: array, minItems: 1, items: {type: number, minimum: 0}, description: times of the profiles drawn in (a)}
      fit_above_final_factor: {type: number, exclusiveMinimum: 1, description: the e-folding fit takes errors above this factor times the final error}
      fit_below_initial_fraction: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, description: and below this fraction of the initial error}
  x2:
    type: object
    description: Figure X2 (beyond the paper), the chute fed with mass flux M at x = 0
    additionalProperties: false
    required: [slope_deg, wall, series, output_interval_s, stations_m]
    properties:
      slope_deg: {$ref: "#/definitions/slope_deg"}
      wall: {$ref: "#/definitions/wall"}
      series:
        type: array
        minItems: 1
        description: channels, each fed with several mass fluxes
        items:
          type: object
          additionalProperties: false
          required: [name, W_mm, M_kg_s, length_m, cells_x, cells_y, end_time_s]
          properties:
            name: {type: string, pattern: "^[a-z0-9]+$", description: case name (lower-case letters and digits)}
            W_mm: {type: number, exclusiveMinimum: 0, description: channel width in mm}
            M_kg_s: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0}, description: inflow mass fluxes in kg/s}
            length_m: {type: number, exclusiveMinimum: 0, description: chute length in m}
            cells_x: {type: integer, minimum: 8, description: cells along the fine grid (the coarse grid has half)}
            cells_y: {type: integer, minimum: 8, description: cells across the fine grid (the coarse grid has half)}
            end_time_s: {type: number, exclusiveMinimum: 0, description: simulated time in s}
      output_interval_s: {type: number, exclusiveMinimum: 0, description: time between output frames in s}
      stations_m: {type: array, minItems: 1, items: {type: number, minimum: 0}, description: x positions of the velocity profiles in (b)}
  x3:
    type: object
    description: Figure X3 (beyond the paper), roll-wave growth rates and a forced roll-wave train, one-dimensional
    additionalProperties: false
    required: [slope_deg, h0_mm, wavelengths_m, cells_per_wavelength, amplitude, end_time_s, output_interval_s, dispersion_points, roll_waves]
    properties:
      slope_deg: {$ref: "#/definitions/slope_deg"}
      h0_mm: {type: number, exclusiveMinimum: 0, description: thickness of the steady uniform flow in mm}
      wavelengths_m: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0}, description: wavelengths of the growth-rate runs in m}
      cells_per_wavelength: {type: integer, minimum: 8, description: cells of the fine growth-rate runs (the coarse ones have half)}
      amplitude: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, description: relative thickness amplitude of the eigenmode}
      end_time_s: {type: number, exclusiveMinimum: 0, description: simulated time of a growth-rate run in s}
      output_interval_s: {type: number, exclusiveMinimum: 0, description: time between the frames the growth rate is fitted to, in s}
      dispersion_points: {$ref: "#/definitions/points"}
      roll_waves:
        type: object
        description: the roll-wave train fed from x = 0 with a periodically forced flux
        additionalProperties: false
        required: [length_m, cells_x, amplitude, period_s, end_time_s, output_interval_s, stretches]
        properties:
          length_m: {type: number, exclusiveMinimum: 0, description: chute length in m}
          cells_x: {type: integer, minimum: 8, description: cells along the chute of the fine run (the coarse one has half)}
          amplitude: {type: number, minimum: 0, exclusiveMaximum: 1, description: relative amplitude a of the forcing M(1 + a sin 2 pi t/T)}
          period_s: {type: number, exclusiveMinimum: 0, description: period T of the forcing in s}
          end_time_s: {type: number, exclusiveMinimum: 0, description: simulated time in s}
          output_interval_s: {type: number, exclusiveMinimum: 0, description: time between output frames in s}
          stretches: {type: integer, minimum: 1, description: equal stretches of the chute in which the wave heights are tabulated}
  x4:
    type: object
    description: Figure X4 (beyond the paper), a box of grains released between walls onto the dry bed
    additionalProperties: false
    required: [W_mm, slope_deg, wall, thickness_mm, box_length_m, length_m, cells_x, cells_y, end_time_s, output_interval_s, front_threshold_mm, animation_fps]
    properties:
      W_mm: {type: number, exclusiveMinimum: 0, description: channel width in mm}
      slope_deg: {$ref: "#/definitions/slope_deg"}
      wall: {$ref: "#/definitions/wall", description: the slip wall of the viscous and inviscid runs (the viscous run is repeated between no-slip walls)}
      thickness_mm: {type: number, exclusiveMinimum: 0, description: thickness of the released box in mm}
      box_length_m: {type: number, exclusiveMinimum: 0, description: downslope length of the box in m}
      length_m: {type: number, exclusiveMinimum: 0, description: chute length in m (closed at both ends)}
      cells_x: {type: integer, minimum: 8, description: cells along the fine grid (the coarse grid has half)}
      cells_y: {type: integer, minimum: 8, description: cells across the fine grid (the coarse grid has half)}
      end_time_s: {type: number, exclusiveMinimum: 0, description: simulated time in s}
      output_interval_s: {type: number, exclusiveMinimum: 0, description: time between output frames in s}
      front_threshold_mm: {type: number, exclusiveMinimum: 0, description: the front is the largest x with h above this thickness in mm}
      animation_fps: {type: integer, minimum: 1, description: frames per second of the GIF}
  x5:
    type: object
    description: Figure X5 (beyond the paper), one wall law for the depth-averaged and full theories?
    additionalProperties: false
    required: [pairs, fits, full_wall, constant_sweep, levels, y_points]
    properties:
      pairs:
        type: array
        minItems: 1
        description: named pairs of walls compared, one for each theory
        items:
          type: object
          additionalProperties: false
          required: [name, depth_averaged, full]
          properties:
            name: {type: string, minLength: 1}
            depth_averaged: {$ref: "#/definitions/wall"}
            full: {$ref: "#/definitions/wall"}
      full_wall: {$ref: "#/definitions/wall"}
      fits:
        type: array
        description: least-squares fits, each of one wall for both theories or of the depth-averaged wall against full_wall
        items:
          type: object
          additionalProperties: false
          required: [walls, model]
          properties:
            walls: {enum: [common, depth-averaged]}
            model: {enum: [constant, law]}
            min_static_deg:
              $ref: "#/definitions/wall_deg"
              description: lower bound of the fitted static angle
              default: 0.0
      constant_sweep:
        type: object
        additionalProperties: false
        required: [min_deg, max_deg, points]
        description: common constant angles of the discrepancy curve, evenly spaced
        properties:
          min_deg: {$ref: "#/definitions/wall_deg"}
          max_deg: {$ref: "#/definitions/wall_deg"}
          points: {type: integer, minimum: 2}
      levels:
        type: array
        minItems: 2
        maxItems: 2
        items: {type: integer, minimum: 1}
        description: coarse and fine mesh levels of the full rheology
      y_points:
        type: integer
        minimum: 3
        not: {multipleOf: 2}
        description: "points of the grid y = s^2/2, odd, so that every other point is a grid too"
  validity_map:
    type: object
    description: Figure X6, the map of agreement between the depth-averaged theory and the full mu(I) rheology
    additionalProperties: false
    required: [walls, slope_deg, eps_min, eps_max, eps_per_decade, levels, y_points]
    properties:
      walls:
        type: array
        minItems: 1
        uniqueItems: true
        description: wall types, each "no-slip" or a Coulomb wall-friction angle in degrees
        items:
          oneOf: [{const: no-slip}, {$ref: "#/definitions/wall_deg"}]
      slope_deg:
        type: array
        minItems: 1
        uniqueItems: true
        items: {$ref: "#/definitions/slope_deg"}
        description: slope angles, one job per wall type and slope
      eps_min: {$ref: "#/definitions/eps"}
      eps_max: {$ref: "#/definitions/eps"}
      eps_per_decade: {type: integer, minimum: 1, description: "aspect ratios 10^(k/eps_per_decade) within [eps_min, eps_max]"}
      levels:
        type: array
        minItems: 3
        items: {type: integer, minimum: 1}
        description: mesh levels of the full solve at each map point; the three finest grow by a common ratio
      y_points: {$ref: "#/definitions/points"}
required: [material, full_rheology, fig10, fig11, fig09, experiments, experiment_fit, fig02, fig03, fig04a, fig04b, cross_sections, depth_averaged_convergence, x1, x2, x3, x4, x5, validity_map]
