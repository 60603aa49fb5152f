# Martin & Moyce (1952) dam break, quasi-2D.
#
# This file is also the commented reference example of the scene format: it
# writes out EVERY key (with its unit and default in the comment).  The formal
# definition is shipwave/config/scene.schema.yaml.  SI units throughout.
#
# Water column of width a = 0.1 m and height 2a = 0.2 m at the left end of a
# 0.6 m tank; the domain is 0.3 m tall with an open top.  The y direction is
# made thin (4 particle layers, dx = 0.005 -> 0.02 m) and closed by two mirror
# walls, so the flow is two-dimensional.

name: dam_break_quasi2d            # required; letters, digits, '_' and '-' only
description: "Martin & Moyce dam break, a = 0.1 m, quasi-2D (4 layers in y)"  # optional, default ""

domain:                            # required; the box holding the simulation, m
  min: [0.0, 0.0, 0.0]             # lower corner [x, y, z], m
  max: [0.6, 0.02, 0.3]            # upper corner, m, each > min; y extent = 4 * dx

walls:                             # required ([] for none); free-slip mirror walls on domain faces
  - {axis: x, side: min}           # axis: x | y | z ; side: min | max ; no duplicates
  - {axis: x, side: max}
  - {axis: y, side: min}
  - {axis: y, side: max}
  - {axis: z, side: min}           # no z max wall: open top

fluid:                             # required, >= 1 block, filled on a cubic lattice of spacing dx
  - box: {min: [0.0, 0.0, 0.0], max: [0.1, 0.02, 0.2]}   # m; inside the walls, >= dx thick

# bodies: []                       # optional, default []: fixed bodies imposed by boundary integrals
#   - name: box                    #   name (force_<name>_x.. columns of diagnostics.csv) and ONE shape:
#     box: {min: [0.3, 0.0, 0.0], max: [0.35, 0.02, 0.05]}        # a box, m
#     wigley: {length: 1.0, beam: 0.186, draft: 0.063, freeboard: null, position: [0.5, 0.0, 0.1]}
#     file: hulls/wigley.h5        #   or a file written by `shipwave hull` (relative to this file)
#     element_size: null           #   m (box <= 0.5 h, hull edges <= h); null -> 0.5 h box, 0.75 h wigley
# probes: []                       # optional, default []: sampled every diagnostics_interval -> probes.csv
#   - {name: H1, quantity: height, position: [0.3, 0.01, 0.0]}   # quantity: height (m) | pressure (Pa)
# open_boundaries: null             # optional, default null (closed scene): an open channel along +x
#   inflow: {position: 0.0, velocity: 0.5, depth: 0.1, ramp_time: null}  # x_in m, U m/s, depth m above
#                                  #   the bed (domain z min); ramp_time s, null -> (x_out - x_in)/(2U)
#   outflow: {position: 1.0, length: null, mode: hydrostatic}   # x_out m; buffer length m, null ->
#                                  #   3h + skin + dx; mode: hydrostatic (still water of the inflow
#                                  #   depth, default) | free (the crossing fluid's state extrapolated)
#   damping: {length: null, sigma_max: null, relax_density: true}  # m (0 = none; null -> 2 pi U^2/g),
#                                  #   1/s (null -> 3 g/U); see config/cases/open_channel.yaml
#     # lateral_width: 0.0, lateral_sides: [min, max]   # m, strips along the side walls (0 = none)

# relaxation: null                 # optional, default null: damped settling at rest before t = 0 (bodies)
#   duration: 0.5                  #   s, > 0: every term on, u <- u exp(-dt/damping_time) after each step
#   damping_time: null             #   s, > 0; null -> 10 h/c0; not with open_boundaries
# particle_shifting: null          # optional, default null: delta-plus particle shifting after each step
#   coefficient: 1.0               #   C in (0, 10]; serial closed 3D scenes only (no bodies, open boundaries,
#                                  #   MPI, or quasi-2D slab like this one)
# packing: null                    # optional, default null: particles packed next to the bodies before t = 0
#   iterations: 60                 #   1-10000; needs bodies; runs before relaxation (open channel: before the ramp)
# multi_resolution: null           # optional, default null: two bands (fine under the surface, coarse below)
#   band_depth: 0.1                #   m below the still-water level, >= 3h (whole fine layers); REQUIRED
#   ratio: 1.5                     #   coarse / fine spacing, 1-2; still water, no bodies or open boundaries yet
# extract: {}                      # optional: the settings of `shipwave extract` for this scene (its options win)
#   mean_window: null              #   [t0, t1] s of the time-mean elevation, t0 < t1 <= t_end; null: 2nd half
#   cuts: []                       #   y [m] of the longitudinal wave cuts; []: one mid-domain
#   spacing: null                  #   grid spacing [m] of the maps; null: dx
physics:                           # optional section
  rho0: 1000.0                     # reference density, kg/m^3, > 0; default 1000
  gravity: [0.0, 0.0, -9.81]       # m/s^2; default [0, 0, -9.81]
  c0: null                         # speed of sound, m/s, > 0; default null -> derived:
                                   #   c0 = c0_factor * max(u_max, sqrt(|g| * H_max)),
                                   #   H_max = tallest fluid block height (here 10 * 1.981 = 19.8 m/s)
  c0_factor: 10.0                  # >= 1; default 10; used only when c0 is null
  u_max: 1.981                     # expected peak flow speed, m/s, >= 0; default 0;
                                   #   dam break: sqrt(2 g H) = sqrt(2 * 9.81 * 0.2) = 1.981

numerics:                          # required section
  dx: 0.005                        # particle spacing, m, > 0; REQUIRED; multiplied by --scale
  h_over_dx: 1.33                  # smoothing length / dx, in [0.5, 3.0]; default 1.33
  kernel: gaussian                 # gaussian | wendland_c2; default gaussian
  cfl: 1.5                         # acoustic CFL on h/(c0 + |u|max), (0, 3.2]; default 1.5
                                   #   (3.2 = RK4 stability limit of this scheme minus a margin)
  density_diffusion: antuono       # antuono | molteni_colagrossi | none; default antuono
  delta: 0.1                       # density diffusion coefficient, >= 0; default 0.1
  alpha: 0.01                      # artificial viscosity, >= 0; default 0.01
  neighbour_skin: 0.05             # Verlet skin / kernel support radius, [0, 1]; default 0.05
  density_bound: 0.2               # stop if max |rho - rho0|/rho0 exceeds this, (0, 1]; default 0.2
  body_pressure_form: symmetric    # next to bodies: symmetric | difference; default symmetric
  body_fill_gap: 0.5               # the fill keeps particles >= this x dx from bodies (default 0.5)

run:                               # required section
  t_end: 0.3                       # physical end time, s, > 0; REQUIRED
  snapshot_interval: 0.015         # s between particle snapshots, > 0; default null -> t_end/20
  diagnostics_interval: 0.0        # s between diagnostics records, >= 0, 0 = every step; default 0
  progress_interval_s: 5.0         # wall-clock s between console progress lines, > 0; default 5
