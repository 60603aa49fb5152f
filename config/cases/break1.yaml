# Break1 (seed §III, Table I): breaking wave on a flared ruled side wall, dx = 0.04 m.
#
# Seed data: inflow height H = 1 m, Fn_H = U / sqrt(g H) = 2 -> U = 6.264 m/s; forced inflow,
# free outflow, solid bottom and side walls; the right wall (looking downstream, +x) is the
# ruled surface S(t,u) = u alpha(t) + (1-u) beta(t), u in [0,1], t in [0,5],
# alpha = (5, 0, t), beta = (5 + L, sqrt(2)/2 t + L/4, sqrt(2)/2 t); ~4e6 particles at dx = 0.04.
#
# RECONSTRUCTION (the seed gives neither L nor the channel size; chosen here):
# * L = 20 m: the wall's foot moves from y = 0 at x = 5 to y = L/4 = 5 m at x = 25 (a 14 deg
#   "bow" half-angle at the bed), its top (t = 5) leans out to y = 8.5 m at z = 3.54 m.
# * channel x in [0, 25] m (inlet 5 m upstream of the wall, outlet at the wall's end), width
#   12 m (free-slip mirror wall at y = 12, 3.5 m beyond the wall's top edge), free-slip bed
#   z = 0 and right wall y = 0 upstream of the ruled surface (mirror walls: "solid walls" of the
#   seed, taken free-slip as everywhere in this solver).
# * fluid volume at t = 0: 25 x 12 x 1 m minus the wedge behind the wall (~52 m^3) ~ 248 m^3,
#   i.e. 3.8e6 particles at dx = 0.04 (seed: 4e6; 3.1e7 at dx = 0.02, seed: 3.2e7).
# * no damping zone (the seed mentions none; the default 2 pi U^2/g = 25 m would cover the whole
#   channel); outflow buffer at x = 25 (free outflow).
# * start-up ramp 1 s = 0.25 flow-throughs (not given in the seed); t_end = 18 sqrt(H/g) = 5.75 s,
#   the time of the seed's Figures 7-9.
#
# The wall is a shipwave-hull file, results/hull/ruled_L20.h5; generate it with an element size
# <= 0.5 h of the run, e.g. for --scale 8.3333333333 (dx = 1/3 m, h = 0.443 m; docs/validation.md):
#   shipwave hull --ruled --ruled-length 20 --element-size 0.21 --out results/hull/ruled_L20.h5
# (--scale 6.25, dx = 0.25 m: --element-size 0.16).  --scale must keep H / dx = 1 m / dx an integer.
# (at the seed's dx = 0.04: --element-size 0.026, ~7e5 elements).

name: break1
description: "Seed Break1: Fn_H = 2 stream along a flared ruled wall (L = 20 m reconstruction), dx = 0.04"

domain:
  min: [-2.6, 0.0, 0.0]            # the inflow buffer: 6 planes + 1 dx upstream of x = 0 at dx <= 1/3
  max: [27.4, 12.0, 6.0]           # the outflow buffer past x = 25; room above for the splash-up

walls:
  - {axis: y, side: min}           # right wall upstream of the ruled surface
  - {axis: y, side: max}           # left wall
  - {axis: z, side: min}           # bed

fluid:
  - box: {min: [0.0, 0.0, 0.0], max: [25.0, 12.0, 1.0]}   # the fill behind the ruled wall is removed

bodies:
  - {name: ruled_wall, file: ../../results/hull/ruled_L20.h5}   # see the generation command above

open_boundaries:
  inflow: {position: 0.0, velocity: 6.264, depth: 1.0, ramp_time: 1.0}
  outflow: {position: 25.0, mode: hydrostatic}   # mode free (extrapolated state) was measured to stagnate
                                   #   at this choked outlet after t = 6 s (docs/validation.md, Break1)
  damping: {length: 0.0}           # free outflow, no damping zone

physics:
  u_max: 6.264                     # c0 = 10 U = 62.6 m/s

numerics:
  dx: 0.04
  alpha: 0.01                      # seed value
  body_pressure_form: symmetric    # the seed's (p_j + p_i); the default 'difference' form blew up
                                   #   at t = 0.16 s at --scale 8 (|rho - rho0|/rho0 = 0.23 next to the
                                   #   wall), the symmetric one did not (measured, docs/validation.md)

run:
  t_end: 5.75                      # 18 sqrt(H/g)
  snapshot_interval: 0.2875        # 20 snapshots
  diagnostics_interval: 0.02
