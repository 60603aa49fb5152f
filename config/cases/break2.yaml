# Break2 (seed §III, Table I): as Break1 (see break1.yaml for the reconstruction) at dx = 0.02 m
# (3.1e7 particles, seed: 3.2e7).
#
# Seed data: inflow height H = 1 m, Fn_H = U / sqrt(g H) = 2 -> U = 6.264 m/s; forced inflow,
# free outflow, solid bottom and side walls; the right wall (looking downstream, +x) is the
# ruled surface S(t,u) = u alpha(t) + (1-u) beta(t), u in [0,1], t in [0,5],
# alpha = (5, 0, t), beta = (5 + L, sqrt(2)/2 t + L/4, sqrt(2)/2 t); ~4e6 particles at dx = 0.04.
#
# RECONSTRUCTION (the seed gives neither L nor the channel size; chosen here):
# * the seed's flow reaches "a steady state" at t = 18 sqrt(H/g), so the channel must pass the inflow
#   discharge: the throat at the wall's end is W - L/4 wide at the bed and narrows upwards (the wall
#   leans in at 45 deg), and a frictionless section at the inflow's specific energy E = H + U^2/2g
#   = 3 m passes at most q_c = sqrt(g) (2E/3)^(3/2) = 8.86 m^2/s, against U H = 6.26 m^2/s per metre
#   of inflow width: the throat must keep more than 71 % of the width.  The first reconstruction
#   (L = 20 m, W = 12 m, throat 7 m) was choked: out/in mass flux 0.85 at every resolution, no
#   steady state (docs/validation.md, Break1).  With ~4e6 particles at dx = 0.04 (Table I) as the
#   second constraint, (5 + L) W - L^2/8 = 256 m^3:
# * L = 10 m: the wall's foot moves from y = 0 at x = 5 to y = L/4 = 2.5 m at x = 15 (a 14 deg
#   "bow" half-angle at the bed, set by the seed's beta and independent of L), its top (t = 5)
#   leans out to y = 6 m at z = 3.54 m.
# * channel x in [0, 15] m (inlet 5 m upstream of the wall, outlet at the wall's end), width
#   18 m (free-slip mirror wall at y = 18), free-slip bed z = 0 and right wall y = 0 upstream of the
#   ruled surface (mirror walls: "solid walls" of the seed, taken free-slip as everywhere here).
#   Throat 15.5 m at the bed: Q_c / Q = 1.13 with the leaning wall.  The oblique front from the
#   wall's leading edge (about 48 deg to the stream at Fn = 2 and a 14 deg deflection) reaches the
#   far wall at x = 5 + 0.9 W = 21 m, past the outlet: no reflected front inside the channel.
#   Measured at dx = 1/3: out/in 0.970 for 4 < t <= 5.75 s (L = 8, W = 21: 0.981; L = 20, W = 12: 0.844).
# * fluid volume at t = 0: 15 x 18 x 1 m minus the wedge behind the wall (12.5 m^3) = 257.5 m^3,
#   i.e. 4.0e6 particles at dx = 0.04 (seed: 4e6) and 3.2e7 at dx = 0.02 (seed: 3.2e7).
# * no damping zone (the seed mentions none; the default 2 pi U^2/g = 25 m would cover the whole
#   channel); outflow buffer at x = 15 (hydrostatic outflow, below).
# * start-up ramp 1 s (not given in the seed); t_end = 18 sqrt(H/g) = 5.75 s, the time of the
#   seed's Figures 7-9 (2.7 flow-throughs after the ramp).
#
# The wall is a shipwave-hull file, results/hull/ruled_L10.h5; its elements must be <= 0.5 h of the
# run (shipwave run refuses edges > h).  The pipeline meshes it per scale (config/config.yaml
# `hulls:`); by hand, e.g. for --scale 8.3333333333 (dx = 1/3 m, h = 0.443 m; docs/validation.md):
#   shipwave hull --ruled --ruled-length 10 --element-size 0.21 --out results/hull/ruled_L10.h5
# or for any scale: shipwave hull --ruled --ruled-length 10 --scene config/cases/break2.yaml
#   --scene-scale S --out results/hull/ruled_L10.h5.  --scale must keep H / dx = 1 m / dx an integer.

name: break2
description: "Seed Break2: Fn_H = 2 stream along a flared ruled wall (L = 10 m, W = 18 m reconstruction), dx = 0.02"

domain:
  min: [-2.6, 0.0, 0.0]            # the inflow buffer: 6 planes + 1 dx upstream of x = 0 at dx <= 1/3
  max: [17.4, 18.0, 6.0]           # the outflow buffer past x = 15; room above for the splash-up

walls:
  - {axis: y, side: min}           # right wall upstream of the ruled surface
  - {axis: y, side: max}           # left wall
  - {axis: z, side: min}           # bed

fluid:
  - box: {min: [0.0, 0.0, 0.0], max: [15.0, 18.0, 1.0]}   # the fill behind the ruled wall is removed

bodies:
  - {name: ruled_wall, file: ../../results/hull/ruled_L10.h5}   # see the generation command above

open_boundaries:
  inflow: {position: 0.0, velocity: 6.264, depth: 1.0, ramp_time: 1.0}
  outflow: {position: 15.0, mode: hydrostatic}   # mode free (extrapolated state) was measured to stagnate
                                   #   at the choked outlet of the first (L = 20 m) reconstruction
  damping: {length: 0.0}           # free outflow, no damping zone

physics:
  u_max: 6.264                     # c0 = 10 U = 62.6 m/s

numerics:
  dx: 0.02
  alpha: 0.01                      # seed value
  body_pressure_form: symmetric    # the seed's (p_j + p_i); the default 'difference' form blew up
                                   #   at t = 0.16 s at --scale 8 (|rho - rho0|/rho0 = 0.23 next to the
                                   #   wall), the symmetric one did not (measured, docs/validation.md)

run:
  t_end: 5.75                      # 18 sqrt(H/g)
  snapshot_interval: 0.2875        # 20 snapshots
  diagnostics_interval: 0.02
