# JSON Schema (draft 2020-12) for shipwave scene files (config/cases/*.yaml).
#
# This is the ONE copy of the schema; it ships inside the package and is
# loaded with importlib.resources by shipwave.config.  config/schema/README.md
# points here.
#
# Conventions: SI units throughout (m, s, kg/m^3, m/s, m/s^2).  Every key has a
# `description` (with unit and default) and, when optional, a `default`: this
# file is the one home of the default values (the loaded tree arrives filled
# in; tests/unit/config/test_schema_defaults.py).  A default that depends on
# another value is `default: null` here, its rule one function of
# shipwave/config/derived.py.
# Two non-standard annotation keywords are used by the error formatter and are
# ignored by JSON Schema validators:
#   x-fix     : the "how to fix it" half of an error message for this key
#   examples  : (standard annotation) first entry is shown as "e.g. key: value"
# Checks that JSON Schema cannot express (max > min, fluid inside the walls,
# extent >= dx, duplicate walls, overlapping blocks) live in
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
  bodies:
    type: array
    default: []
    description: >-
      Fixed solid bodies imposed by boundary integrals over their surface
      elements (De Leffe et al. 2009).  Each body is exactly one of: a box, a
      parametric Wigley hull, or a shipwave-hull HDF5 file written by
      `shipwave hull`.  Fluid particles inside a body or closer than dx/2 to it
      are removed from the initial fill.  Optional, default [] (no body: no
      boundary-integral code).
    x-fix: "give a list of bodies, e.g. bodies: [{name: box, box: {min: [0, 0, 0], max: [0.1, 0.1, 0.1]}}]"
    items:
      type: object
      additionalProperties: false
      required: [name]
      x-fix: "write each body as {name: NAME, box: {...}} or {name: NAME, wigley: {...}} or {name: NAME, file: PATH}"
      properties:
        name:
          type: string
          pattern: "^[A-Za-z0-9_]+$"
          description: "Body name (used in the force columns of diagnostics.csv). Required."
          x-fix: "use only letters, digits and '_'"
          examples: [box]
        box:
          $ref: "#/$defs/box"
          description: "A closed axis-aligned box body, m (structured near-square elements)."
        wigley:
          type: object
          additionalProperties: false
          description: >-
            A Wigley hull y = +-B/2 (1-(2x/L)^2)(1-(z/T)^2), design waterline at
            position[2], midship at position[0:2]; closed by a deck lid at
            freeboard above the waterline.
          x-fix: "give {length: L, beam: B, draft: T, position: [x, y, z_waterline]} in metres"
          properties:
            length: {type: number, exclusiveMinimum: 0, default: 1.0, description: "L, m. Default 1.", x-fix: "give a length in metres"}
            beam: {type: number, exclusiveMinimum: 0, default: 0.186, description: "B, m. Default 0.186.", x-fix: "give a beam in metres"}
            draft: {type: number, exclusiveMinimum: 0, default: 0.063, description: "T, m. Default 0.063.", x-fix: "give a draft in metres"}
            freeboard: {type: [number, "null"], exclusiveMinimum: 0, default: null, description: "Deck height above the waterline, m. Default null: T/2.", x-fix: "give a height in metres or null"}
            position: {$ref: "#/$defs/vec3", default: [0.0, 0.0, 0.0], description: "Midship point on the design waterline [x, y, z], m. Default [0, 0, 0]."}
        file:
          type: string
          description: "A shipwave-hull HDF5 file (from `shipwave hull`), relative to the scene file's folder or absolute."
          x-fix: "give the path of a file written by `shipwave hull ... --out FILE.h5`"
          examples: [hulls/wigley.h5]
        element_size:
          type: [number, "null"]
          exclusiveMinimum: 0
          default: null
          description: "Target element size, m (box: square side <= 0.5 h; wigley and file: longest triangle edge <= h). Default null: 0.5 h for a box, 0.75 h for a Wigley hull (sqrt(area) ~ 0.45 h); a file keeps its own (shipwave hull --scene meshes at 0.5 h). The numbers: shipwave/config/derived.py ELEMENT_SIZE_DEFAULT, ELEMENT_SIZE_LIMIT."
          x-fix: "give a size in metres (at most 0.5 h for a box, h for a hull), or null"
  probes:
    type: array
    default: []
    description: >-
      Probes sampled during the run at the diagnostics interval and written to
      probes.csv: `height` gives the free-surface elevation above the point's
      (x, y) by the colour-function level set (docs/pipeline.md), `pressure`
      the Shepard-interpolated pressure at the point.  Optional, default [].
    x-fix: "give a list of {name: H1, quantity: height|pressure, position: [x, y, z]}"
    items:
      type: object
      additionalProperties: false
      required: [name, quantity, position]
      x-fix: "write each probe as {name: NAME, quantity: height|pressure, position: [x, y, z]}"
      properties:
        name: {type: string, pattern: "^[A-Za-z0-9_]+$", description: "Probe name (column prefix). Required.", x-fix: "use only letters, digits and '_'"}
        quantity: {enum: [height, pressure], description: "height (m) or pressure (Pa). Required.", x-fix: "use height or pressure"}
        position: {$ref: "#/$defs/vec3", description: "Probe point, m (for height only x and y matter). Required."}
  open_boundaries:
    type: [object, "null"]
    default: null
    additionalProperties: false
    required: [inflow, outflow]
    description: >-
      Open channel along +x in the body frame (Federico et al. 2012): an inflow
      buffer of lattice particles upstream of inflow.position moving with the
      ramped stream U(t) (hydrostatic pressure and density below the bed +
      depth level), an outflow buffer downstream of outflow.position with
      deletion at its end (outflow.mode: hydrostatic or free), and a damping
      zone before the outlet.  The fluid
      blocks give the initial fill between the two planes (the outflow buffer
      is filled automatically); no walls on the x faces.  Optional; absent =
      a closed scene with no open-boundary code at all.  Default null (closed).
    x-fix: "give {inflow: {position: X_IN, velocity: U, depth: H}, outflow: {position: X_OUT}}"
    properties:
      inflow:
        type: object
        additionalProperties: false
        required: [position, velocity, depth]
        description: "The inlet plane and the imposed stream. Required."
        x-fix: "give {position: X_IN, velocity: U, depth: H, ramp_time: T}"
        properties:
          position: {type: number, description: "x of the inlet plane, m. Required.", x-fix: "give the inlet's x in metres", examples: [0.0]}
          velocity: {type: number, exclusiveMinimum: 0, description: "Stream speed U along +x, m/s, > 0. Required.", x-fix: "give the stream speed in m/s", examples: [0.5]}
          depth: {type: number, exclusiveMinimum: 0, description: "Inflow depth above the bed (the domain's z min), m, > 0; the still-water level is bed + depth. Required.", x-fix: "give the inflow depth in metres", examples: [0.1]}
          ramp_time:
            type: [number, "null"]
            minimum: 0
            default: null
            description: >-
              Start-up ramp U(t) = U sin^2(pi t / 2T) for t < T, s, >= 0; the
              frame acceleration dU/dt is applied to the fluid during the ramp.
              0 = impulsive: the fluid starts at U.
              Default null: half a flow-through, (outflow.position - inflow.position) / (2 U).
            x-fix: "give a ramp duration in seconds (0 for a fluid starting at U), or null"
            examples: [0.5]
      outflow:
        type: object
        additionalProperties: false
        required: [position]
        description: "The outlet plane. Required."
        x-fix: "give {position: X_OUT, mode: free}"
        properties:
          position: {type: number, description: "x of the outlet plane, m, > inflow.position. Required.", x-fix: "give the outlet's x in metres, downstream of the inlet", examples: [1.0]}
          length:
            type: [number, "null"]
            exclusiveMinimum: 0
            default: null
            description: "Outflow buffer length, m; particles past outflow.position + length are deleted. Default null: 3h + skin + dx (the kernel support and one spacing)."
            x-fix: "give a length in metres of at least the kernel support 3h, or null"
          mode:
            type: string
            enum: [hydrostatic, free]
            default: hydrostatic
            description: >-
              What the outflow particles carry (solver/open_boundaries/outflow.py).
              hydrostatic: the still-water state of the inflow depth, moving with
              U(t) (u = U, p = rho0 g (bed + depth - z)); consistent behind a
              damping zone, which relaxes the flow to that state (the ship case;
              docs/validation.md), and its lower pressure under a deeper outlet flow
              draws that flow out.  free: the state of the fluid crossing the
              outlet, extrapolated every step with zero normal gradient through
              nodes mirrored into the fluid (Tafuni et al. 2018; density less its
              hydrostatic gradient, so p = rho0 g (eta_local - z) for a hydrostatic
              flow of any local level), the particles moving with their own
              velocity: imposes nothing, for a supercritical outlet whose state
              differs from the inflow's; it holds no level, so a subcritical outlet
              flow can stagnate (measured in Break1, docs/validation.md).  Default
              hydrostatic (passes both test flows; free stagnated the choked Break1
              outlet).
            x-fix: "use hydrostatic or free"
      damping:
        type: object
        additionalProperties: false
        default: {}
        description: >-
          Damping zone [outflow.position - length, outflow.position] relaxing
          (u - U) and (rho - rho_hydrostatic) by (1 - dt sigma_max xi^2)
          each step (the DualSPHysics damping law on the perturbation).  Optional; default {} = every key's
          default.
        x-fix: "give {length: L, sigma_max: S, relax_density: true, lateral_width: W}"
        properties:
          length:
            type: [number, "null"]
            minimum: 0
            default: null
            description: "Zone length, m, >= 0; 0 = no damping zone. Default null: one transverse wavelength 2 pi U^2 / g (capped at the channel length)."
            x-fix: "give a length in metres (0 for none), or null for 2 pi U^2/g"
          sigma_max:
            type: [number, "null"]
            exclusiveMinimum: 0
            default: null
            description: "Peak relaxation rate at the outlet, 1/s, > 0. Default null: 3 g / U (a few times the wave frequency)."
            x-fix: "give a rate in 1/s, or null for 3 g/U"
          relax_density:
            type: boolean
            default: true
            description: "Also relax the density towards the hydrostatic still-water value. Default true."
            x-fix: "use true or false"
          lateral_width:
            type: number
            minimum: 0
            default: 0.0
            description: >-
              Width, m, >= 0, of damping strips along the side walls (domain y min
              and y max) over the whole channel, with the same law across the strip
              (xi = distance into the strip / width, 1 at the wall), the same
              sigma_max and relax_density (where the Kelvin
              wedge, 19.47 deg, reaches the side wall).  Default 0: none.
            x-fix: "give a width in metres smaller than the channel's half-width (0 for none)"
          lateral_sides:
            type: array
            items: {enum: [min, max]}
            minItems: 1
            maxItems: 2
            default: [min, max]
            description: "Side walls that get a strip when lateral_width > 0: y min, y max or both (a ship run on its centre plane y min = 0 damps only max). Default [min, max]."
            x-fix: "give [max], [min] or [min, max]"
  relaxation:
    type: [object, "null"]
    default: null
    additionalProperties: false
    required: [duration]
    description: >-
      Damped relaxation of the initial particles at rest before t = 0
      (docs/validation.md, submerged box): every term and boundary of the scene on,
      the velocities multiplied by exp(-dt/damping_time) after each step, for
      `duration` seconds; the relaxed particles are the run's initial state
      (run.json records the relaxation).  Use it for boundary-integral walls,
      whose lattice start is not an equilibrium and rings the water column's
      acoustic mode.  Not available with open_boundaries.  Optional; default
      null (start from the lattice).
    x-fix: "give {duration: T, damping_time: TAU} in seconds"
    examples: [{duration: 0.5}]
    properties:
      duration:
        type: number
        exclusiveMinimum: 0
        description: "Relaxation time before t = 0, s, > 0. Required."
        x-fix: "give the relaxation time in seconds, > 0"
        examples: [0.5]
      damping_time:
        type: [number, "null"]
        exclusiveMinimum: 0
        default: null
        description: >-
          Velocity damping time tau, s, > 0 (u <- u exp(-dt/tau) each step).
          Default null = 10 h/c0 (about 7 steps at CFL 1.5: overdamps the
          acoustic modes of a column a few tens of h deep).
        x-fix: "give tau in seconds, > 0 (e.g. 10 h/c0), or null for the default"
        examples: [0.015]
  particle_shifting:
    type: [object, "null"]
    default: null
    additionalProperties: false
    description: >-
      Particle shifting after each step (solver/shifting.py; the delta-plus
      SPH technique of Sun et al. 2017): every particle moves by
      -C 4 h U dt sum_j [1 + 0.2 (W_ij/W(dx))^4] grad W_ij V_j towards a
      uniform distribution, only tangentially near the free surface and not at
      all on it, its density and velocity carried to first order.  It counters
      the tensile instability (the rotating square) and the disorder of a
      lattice whose volumes jump.  U is the scene's reference speed (the one
      c0 is derived from).  Serial runs of closed scenes only: not with bodies,
      open_boundaries or MPI ranks.  Optional; default null (no shifting).
    x-fix: "give {coefficient: 1.0}, or null for no shifting"
    examples: [{coefficient: 1.0}]
    properties:
      coefficient:
        type: number
        exclusiveMinimum: 0
        maximum: 10
        default: 1.0
        description: "The shift coefficient C, > 0, at most 10. Default 1 (Sun et al. 2017: CFL Ma (2h)^2 with Ma = U/c0)."
        x-fix: "give a coefficient between 0 and 10; 1 is Sun et al.'s"
        examples: [1.0]
  packing:
    type: [object, "null"]
    default: null
    additionalProperties: false
    description: >-
      Particle packing next to the bodies before t = 0 (solver/packing.py;
      Colagrossi et al. 2012): the particles within two kernel supports of a
      body move, at rest and without gravity, until the fluid sum and the wall
      term of the gradient of a uniform pressure cancel; their densities keep
      the hydrostatic relation.  When all fluid blocks share one top (still
      water) the free surface is closed by a mirror plane while packing, so
      the particles up to the waterline move; otherwise those within one
      support of the top of their block stay.  Removes the first-layer pressure defect that a
      lattice cut by a curved hull leaves (docs/validation.md, Wigley section).
      Runs before relaxation: when both are given.  Needs bodies.  In an open
      channel the fluid is packed at rest before the stream's ramp (the inflow
      buffer and the outflow buffer stay on their lattices, and so do the
      particles within one support of the inlet).  Optional; default null (no
      packing).
    x-fix: "give {iterations: N}, or null for no packing"
    examples: [{iterations: 60}]
    properties:
      iterations:
        type: integer
        minimum: 1
        maximum: 10000
        default: 60
        description: "Packing iterations, 1-10000 (each moves a particle by at most 0.05 dx). Default 60."
        x-fix: "give a whole number of iterations, e.g. 60"
        examples: [60]
  multi_resolution:
    type: [object, "null"]
    default: null
    additionalProperties: false
    required: [band_depth]
    description: >-
      Two-band layout (seed section V.B; one smoothing length everywhere, so only the particle
      spacing, mass and volume change, V = m/rho entering every sum): fine particles at numerics.dx
      from band_depth below the still-water level up to it, coarse particles at ratio x dx below,
      h = h_over_dx x dx in both.  The band holds a whole number of fine layers (band_depth rounded
      to it) and must be at least one kernel support (3h) thick; the coarse lattice fills the rest of
      each block exactly (its spacing per axis adjusted to a whole number of layers; in an open channel
      to the channel's length, width and the depth under the band, which the inflow buffer feeds and the
      outflow buffer removes lattice by lattice).  Needs still water (one common top of the fluid
      blocks, or an open channel's inflow depth).
      Optional; default null (one resolution).
    x-fix: "give {band_depth: METRES, ratio: 1.5}, or null for one resolution"
    examples: [{band_depth: 0.1, ratio: 1.5}]
    properties:
      band_depth:
        type: number
        exclusiveMinimum: 0
        description: "Depth of the fine band below the still-water level, m (at least 3h)."
        x-fix: "give the band's depth in metres, at least one kernel support (3 h)"
        examples: [0.1]
      ratio:
        type: number
        minimum: 1
        maximum: 2
        default: 1.5
        description: "Coarse spacing / fine spacing, 1-2 (the seed: 1.5). Default 1.5."
        x-fix: "give a ratio between 1 and 2, e.g. 1.5"
        examples: [1.5]
  extract:
    type: object
    additionalProperties: false
    default: {}
    description: >-
      Settings of the free-surface products of this scene (`shipwave extract`,
      whose options override them): the time-mean window, the longitudinal
      cuts and the grid spacing.  Not used by the solver.  Optional; default {}
      (every key's default).
    x-fix: "give {mean_window: [T0, T1], cuts: [Y, ...], spacing: DX}"
    examples: [{mean_window: [7.0, 9.0], cuts: [0.1509]}]
    properties:
      mean_window:
        type: [array, "null"]
        minItems: 2
        maxItems: 2
        items: {type: number, minimum: 0}
        default: null
        description: >-
          Time window [t0, t1] of the time-mean elevation, s, 0 <= t0 < t1 <=
          run.t_end (a ship run: after the steady pattern has filled the region
          compared).  Default null: the second half of the run.
        x-fix: "give two times in seconds [t0, t1] with t0 < t1 <= run.t_end, or null"
        examples: [[7.0, 9.0]]
      cuts:
        type: array
        items: {type: number}
        default: []
        description: "Transverse positions y of the longitudinal wave cuts, m. Default []: one cut mid-domain."
        x-fix: "give a list of y positions in metres, e.g. [0.1509]"
        examples: [[0.1509]]
      spacing:
        type: [number, "null"]
        exclusiveMinimum: 0
        default: null
        description: "Grid spacing of the elevation maps, m, > 0. Default null: the run's dx."
        x-fix: "give a spacing in metres, or null for the run's dx"
        examples: [0.01]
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
        maximum: 1.0e+5
        default: 1000.0
        description: "Reference density, kg/m^3, in (0, 1e5] (1 in non-dimensional scenes; mercury is 1.35e4). Default 1000."
        x-fix: "give the reference density in kg/m^3 (1000 for water, 1 for a non-dimensional scene)"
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
        maximum: 1
        default: 0.1
        description: "Density diffusion coefficient delta, dimensionless, in [0, 1]. Default 0.1 (Antuono et al. 2010 use 0.1; far above it the diffusion dominates the continuity equation)."
        x-fix: "give a coefficient between 0 and 1; 0.1 is the usual choice"
        examples: [0.1]
      alpha:
        type: number
        minimum: 0
        maximum: 1
        default: 0.01
        description: "Artificial viscosity coefficient alpha, dimensionless, in [0, 1]. Default 0.01 (the seed's; 0.05-0.1 for violent flows)."
        x-fix: "give a coefficient between 0 and 1, e.g. 0.01"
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
      body_pressure_form:
        enum: [symmetric, difference]
        default: symmetric
        description: >-
          Pressure gradient next to bodies: symmetric ((p_j + p_i), the seed's
          form; its discrete/continuous Shepard mismatch leaves ~0.05 (H/h) g at
          rest on a lattice (0.51 g next to a box, docs/validation.md), but the particles settle and it
          survives impacts) or difference ((p_j - p_i), 13x smaller force at
          rest but no restoring force on the wall layer: it drifts in still water
          and blew up at the SPHERIC Test 2 impact; docs/validation.md).  Default
          symmetric.
        x-fix: "use symmetric or difference"
        examples: [symmetric]
      body_fill_gap:
        type: number
        minimum: 0
        maximum: 1
        default: 0.5
        description: >-
          The initial fill keeps a fluid particle only if it lies outside every
          body and at least this fraction of dx from its surface, in [0, 1].
          Default 0.5 (the lattice's half spacing).  On the Wigley hull at
          dx = T/4, 0, 0.25 and 0.5 moved the time-mean hull force between
          0.94 and 1.01 of rho0 g V, none within 2 % at every instant
          (docs/validation.md).
        x-fix: "give a fraction of dx between 0 and 1"
        examples: [0.5]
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
