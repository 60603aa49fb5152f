# JSON Schema (draft 2020-12) for shipwave scene files (config/cases/*.yaml).
#
# This is the ONE copy of the schema; it ships inside the package and is
# loaded with importlib.resources by shipwave.config.  config/schema/README.md
# points here.
#
# Conventions: SI units throughout (m, s, kg/m^3, m/s, m/s^2).  Every key has a
# `description` (with unit and default) and, when optional, a `default`.
# Two non-standard annotation keywords are used by the error formatter and are
# ignored by JSON Schema validators:
#   x-fix     : the "how to fix it" half of an error message for this key
#   examples  : (standard annotation) first entry is shown as "e.g. key: value"
# Checks that JSON Schema cannot express (max > min, fluid inside the walls,
# extent >= dx, duplicate walls, overlapping blocks, c0 derivation) live in
# shipwave/config/checks.py.

$schema: "https://json-schema.org/draft/2020-12/schema"
$id: "urn:shipwave:scene-schema:1"
title: shipwave scene
description: >-
  One SPH case: the domain box, planar mirror walls on its faces, fluid blocks
  filled on a cubic lattice of spacing dx, physical constants, numerical
  parameters and run control.  Lengths in metres, times in seconds.
type: object
additionalProperties: false
required: [name, domain, walls, fluid, numerics, run]
$defs:
  vec3:
    type: array
    minItems: 3
    maxItems: 3
    items: {type: number}
    x-fix: "give exactly three numbers [x, y, z]"
  box:
    type: object
    additionalProperties: false
    required: [min, max]
    x-fix: "give the box as {min: [x, y, z], max: [x, y, z]} in metres"
    properties:
      min:
        $ref: "#/$defs/vec3"
        description: "Lower corner [x, y, z] of the box, m. Required."
        x-fix: "give the lower corner as three numbers in metres"
        examples: [[0.0, 0.0, 0.0]]
      max:
        $ref: "#/$defs/vec3"
        description: "Upper corner [x, y, z] of the box, m; each component > the matching min. Required."
        x-fix: "give the upper corner as three numbers in metres, each larger than the matching min"
        examples: [[0.1, 0.02, 0.2]]
properties:
  name:
    type: string
    pattern: "^[A-Za-z0-9_-]+$"
    description: "Case name, letters/digits/underscore/hyphen only (used in output file names). Required."
    x-fix: "use only letters, digits, '_' and '-'"
    examples: [dam_break_quasi2d]
  description:
    type: string
    default: ""
    description: "Free-text description of the case. Optional, default empty."
    x-fix: "give a quoted string"
    examples: ["Martin & Moyce dam break"]
  domain:
    $ref: "#/$defs/box"
    description: >-
      The axis-aligned box that holds the simulation, m; max > min on every
      axis.  Walls sit on its faces.  Required.
    x-fix: "give the domain as {min: [x, y, z], max: [x, y, z]} in metres"
  walls:
    type: array
    description: >-
      Planar free-slip mirror walls, each on one face of the domain box (the
      wall plane is that face).  Required; write [] for no walls.  No
      duplicates.
    x-fix: "give a list of {axis: x|y|z, side: min|max}, or [] for no walls"
    examples: [[{axis: z, side: min}]]
    items:
      type: object
      additionalProperties: false
      required: [axis, side]
      x-fix: "write each wall as {axis: x|y|z, side: min|max}"
      properties:
        axis:
          enum: [x, y, z]
          description: "Axis normal to the wall: x, y or z. Required."
          x-fix: "use x, y or z"
          examples: [z]
        side:
          enum: [min, max]
          description: "Which face of the domain along that axis: min or max. Required."
          x-fix: "use min or max"
          examples: [min]
  fluid:
    type: array
    minItems: 1
    description: >-
      Fluid blocks (at least one), each filled with particles on a cubic
      lattice of spacing dx.  Each block lies inside the domain, has extent
      >= dx on every axis, and blocks do not overlap.  Required.
    x-fix: "give a list of at least one block, e.g. fluid: [{box: {min: [0, 0, 0], max: [0.1, 0.02, 0.2]}}]"
    items:
      type: object
      additionalProperties: false
      required: [box]
      x-fix: "write each block as {box: {min: [x, y, z], max: [x, y, z]}}"
      properties:
        box:
          $ref: "#/$defs/box"
          description: "The block's axis-aligned box, m. Required."
  physics:
    type: object
    additionalProperties: false
    default: {}
    description: "Physical constants. Optional; every key has a default."
    x-fix: "give a mapping of physics keys"
    properties:
      rho0:
        type: number
        exclusiveMinimum: 0
        default: 1000.0
        description: "Reference density, kg/m^3, > 0. Default 1000."
        x-fix: "give the reference density in kg/m^3"
        examples: [1000.0]
      gravity:
        $ref: "#/$defs/vec3"
        default: [0.0, 0.0, -9.81]
        description: "Gravity vector, m/s^2. Default [0, 0, -9.81]."
        x-fix: "give the gravity vector in m/s^2 as three numbers"
        examples: [[0.0, 0.0, -9.81]]
      c0:
        type: [number, "null"]
        exclusiveMinimum: 0
        default: null
        description: >-
          Numerical speed of sound, m/s, > 0.  Default null: derived as
          c0 = c0_factor * max(u_max, sqrt(|g| * H_max)), H_max = tallest fluid
          block height (extent along gravity).
        x-fix: "give the speed of sound in m/s, or null to derive it"
        examples: [20.0]
      c0_factor:
        type: number
        minimum: 1
        default: 10.0
        description: "Safety factor on the reference speed when c0 is null, >= 1. Default 10 (density variations ~1%)."
        x-fix: "give a factor >= 1 (10 is the usual weakly-compressible choice)"
        examples: [10.0]
      u_max:
        type: number
        minimum: 0
        default: 0.0
        description: "Expected maximum flow speed, m/s, >= 0. Default 0. For a dam break of height H give sqrt(2 g H)."
        x-fix: "give the expected peak flow speed in m/s"
        examples: [1.98]
  numerics:
    type: object
    additionalProperties: false
    required: [dx]
    description: "Numerical parameters. Required (dx has no default)."
    x-fix: "give a mapping with at least dx"
    properties:
      dx:
        type: number
        exclusiveMinimum: 0
        description: "Particle spacing, m, > 0. Required. Multiplied by --scale."
        x-fix: "give the particle spacing in metres"
        examples: [0.01]
      h_over_dx:
        type: number
        minimum: 0.5
        maximum: 3.0
        default: 1.33
        description: "Smoothing length over particle spacing, h/dx, in [0.5, 3.0]. Default 1.33."
        x-fix: "use a value between 0.5 and 3.0; 1.33 is the usual choice"
        examples: [1.33]
      kernel:
        enum: [gaussian, wendland_c2]
        default: gaussian
        description: "Smoothing kernel: gaussian or wendland_c2. Default gaussian."
        x-fix: "use gaussian or wendland_c2"
        examples: [gaussian]
      cfl:
        type: number
        exclusiveMinimum: 0
        maximum: 3.2
        default: 1.5
        description: >-
          Acoustic CFL number on h/(c0 + |u|max), in (0, 3.2].  Default 1.5.
          3.2 is the RK4 stability limit for this scheme (von Neumann:
          omega_max h/c0 = 0.86, RK4 imaginary-axis limit 2*sqrt(2) -> 3.29,
          minus a margin).
        x-fix: "keep 0 < cfl <= 3.2: above 3.2 the RK4 time integration of this scheme is unstable (von Neumann limit 3.29); 1.5 is the default"
        examples: [1.5]
      density_diffusion:
        enum: [antuono, molteni_colagrossi, none]
        default: antuono
        description: "Density diffusion term of delta-SPH: antuono, molteni_colagrossi or none. Default antuono."
        x-fix: "use antuono, molteni_colagrossi or none"
        examples: [antuono]
      delta:
        type: number
        minimum: 0
        default: 0.1
        description: "Density diffusion coefficient delta, dimensionless, >= 0. Default 0.1."
        x-fix: "give a non-negative coefficient; 0.1 is the usual choice"
        examples: [0.1]
      alpha:
        type: number
        minimum: 0
        default: 0.01
        description: "Artificial viscosity coefficient alpha, dimensionless, >= 0. Default 0.01."
        x-fix: "give a non-negative coefficient, e.g. 0.01"
        examples: [0.01]
      neighbour_skin:
        type: number
        minimum: 0
        maximum: 1
        default: 0.05
        description: "Verlet-list skin as a fraction of the kernel support radius, in [0, 1]. Default 0.05 (measured in docs/performance.md: as fast as 0.1 in a developed dam break, faster in slow flows, 0.25 kB less per particle)."
        x-fix: "give a fraction between 0 and 1"
        examples: [0.1]
      density_bound:
        type: number
        exclusiveMinimum: 0
        maximum: 1
        default: 0.2
        description: "Blow-up guard: the run stops if max |rho - rho0|/rho0 exceeds this, in (0, 1]. Default 0.2."
        x-fix: "give a fraction in (0, 1]"
        examples: [0.2]
  run:
    type: object
    additionalProperties: false
    required: [t_end]
    description: "Run control. Required (t_end has no default)."
    x-fix: "give a mapping with at least t_end"
    properties:
      t_end:
        type: number
        exclusiveMinimum: 0
        description: "Physical end time, s, > 0. Required."
        x-fix: "give the simulated end time in seconds"
        examples: [1.0]
      snapshot_interval:
        type: [number, "null"]
        exclusiveMinimum: 0
        default: null
        description: "Physical time between particle snapshots, s, > 0. Default null: t_end/20."
        x-fix: "give the time between snapshots in seconds, or null for t_end/20"
        examples: [0.05]
      diagnostics_interval:
        type: number
        minimum: 0
        default: 0.0
        description: "Physical time between diagnostics records, s, >= 0; 0 means every step. Default 0."
        x-fix: "give a time in seconds, or 0 for every step"
        examples: [0.0]
      progress_interval_s:
        type: number
        exclusiveMinimum: 0
        default: 5.0
        description: "Wall-clock seconds between console progress lines, > 0. Default 5."
        x-fix: "give a wall-clock interval in seconds"
        examples: [5.0]
