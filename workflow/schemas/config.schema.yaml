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
  points:
    type: integer
    minimum: 2
    description: number of sample points
  surface_velocity:
    type: object
    description: a surface-velocity figure (10 or 11)
    additionalProperties: false
    required: [W_mm, h0_mm, zeta_deg, zeta_w_deg, full_zeta_w_deg, y_points]
    properties:
      W_mm: {type: number, exclusiveMinimum: 0, description: channel width in mm}
      h0_mm: {type: number, exclusiveMinimum: 0, description: flow thickness in mm}
      zeta_deg: {$ref: "#/definitions/slope_deg"}
      zeta_w_deg: {type: array, minItems: 1, items: {$ref: "#/definitions/wall_deg"}, description: wall friction of the depth-averaged curves}
      full_zeta_w_deg: {$ref: "#/definitions/wall_deg"}
      y_points: {$ref: "#/definitions/points"}
properties:
  material:
    type: object
    description: overrides of the Table 1 material parameters (chuteflow.materials.Material fields)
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
    required: [zeta_deg, eps, y_points]
    properties:
      zeta_deg: {$ref: "#/definitions/slope_deg"}
      eps: {type: array, minItems: 1, items: {$ref: "#/definitions/eps"}, description: aspect ratios}
      y_points: {$ref: "#/definitions/points"}
  fig03:
    type: object
    description: Figure 3, Coulomb-wall profiles and the slip-velocity inset
    additionalProperties: false
    required: [zeta_deg, eps, zeta_w_deg, y_points, inset_zeta_w_max_deg, inset_points]
    properties:
      zeta_deg: {$ref: "#/definitions/slope_deg"}
      eps: {$ref: "#/definitions/eps"}
      zeta_w_deg: {type: array, minItems: 1, items: {$ref: "#/definitions/wall_deg"}, description: wall-friction angles}
      y_points: {$ref: "#/definitions/points"}
      inset_zeta_w_max_deg: {$ref: "#/definitions/wall_deg"}
      inset_points: {$ref: "#/definitions/points"}
  fig04a:
    type: object
    description: Figure 4(a), critical wall friction against aspect ratio
    additionalProperties: false
    required: [zeta_deg, eps_min, eps_max, points]
    properties:
      zeta_deg: {$ref: "#/definitions/slope_deg"}
      eps_min: {$ref: "#/definitions/eps"}
      eps_max: {$ref: "#/definitions/eps"}
      points: {$ref: "#/definitions/points"}
  fig04b:
    type: object
    description: Figure 4(b), critical wall friction against slope angle
    additionalProperties: false
    required: [eps, zeta_min_deg, zeta_max_deg, points]
    properties:
      eps: {$ref: "#/definitions/eps"}
      zeta_min_deg: {$ref: "#/definitions/slope_deg"}
      zeta_max_deg: {$ref: "#/definitions/slope_deg"}
      points: {$ref: "#/definitions/points"}
  cross_sections:
    type: object
    description: the two channels of Figures 5-8
    additionalProperties: false
    required: [zeta_deg, cases, y_points, z_points, profile_y_hat]
    properties:
      zeta_deg: {$ref: "#/definitions/slope_deg"}
      cases:
        type: array
        minItems: 1
        description: named channels; zeta_w_deg null means no-slip walls
        items:
          type: object
          additionalProperties: false
          required: [name, eps, zeta_w_deg]
          properties:
            name: {type: string, pattern: "^[a-z0-9_]+$", description: case name used in tables}
            eps: {$ref: "#/definitions/eps"}
            zeta_w_deg:
              description: wall-friction angle in degrees, or null for no-slip walls
              oneOf: [{type: "null"}, {$ref: "#/definitions/wall_deg"}]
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
  uf_checks:
    type: object
    description: comparison of the reproduced mean velocities with the paper's
    additionalProperties: false
    required: [agreement]
    properties:
      agreement: {type: number, exclusiveMinimum: 0, description: largest |reproduced - paper| counted as agreement}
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
    required: [zeta_w_deg, series, h0_min_mm, h0_max_mm, points]
    properties:
      zeta_w_deg: {$ref: "#/definitions/wall_deg"}
      series:
        type: array
        minItems: 1
        description: channels (width, slope) drawn as curves
        items:
          type: object
          additionalProperties: false
          required: [W_mm, zeta_deg]
          properties:
            W_mm: {type: number, exclusiveMinimum: 0, description: channel width in mm}
            zeta_deg: {$ref: "#/definitions/slope_deg"}
      h0_min_mm: {type: number, exclusiveMinimum: 0, description: smallest thickness in mm}
      h0_max_mm: {type: number, exclusiveMinimum: 0, description: largest thickness in mm}
      points: {$ref: "#/definitions/points"}
  experiments:
    type: object
    description: measured-data files (optional) and the wall friction of the theory compared with them
    additionalProperties: false
    required: [mass_flux, surface_velocity, zeta_w_deg]
    properties:
      mass_flux: {type: string, description: path of the mass-flux file (used if it exists)}
      surface_velocity: {type: string, description: path of the surface-velocity file (used if it exists)}
      zeta_w_deg: {$ref: "#/definitions/wall_deg"}
  validity_map:
    type: object
    description: Figure X6, the map of agreement between the depth-averaged theory and the full mu(I) rheology
    additionalProperties: false
    required: [walls, zeta_deg, eps_min, eps_max, eps_per_decade, levels, y_points]
    properties:
      walls:
        type: array
        minItems: 1
        uniqueItems: true
        description: wall types, each "no-slip" or a Coulomb wall-friction angle in degrees
        items:
          oneOf: [{const: no-slip}, {$ref: "#/definitions/wall_deg"}]
      zeta_deg:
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
required: [material, full_rheology, fig10, fig11, fig09, experiments, fig02, fig03, fig04a, fig04b, cross_sections, depth_averaged_convergence, uf_checks, validity_map]
