title: 45 degree circular bend, 2 imperfect quartic elements, 15 load increments
# Source: thesis 2.4.3 (second "2.4.3" in the OCR: Circular bend), fig. 2.19 (Bathe and
# Bolourchi 1979; Surana and Sorem 1989). Units lb, in.
# Data (fig. 2.19.a): R = 100 in, 45 degree arc, 1 x 1 in square section, E = 1.0e7 psi,
# GJ = 5.417e5 lb in2, fixed at one end, tip load P along +z (out of the bend's plane),
# P = 600 lb in 15 equal increments.
# Geometry: the arc lies in the x-y plane from the fixed end at the origin (tangent +x,
# centre (0, 100, 0)) to the free tip at (R sin 45, R (1 - cos 45), 0) = (70.71, 29.29, 0).
# Section: `elastic` resultants A = 1, Iy = Iz = 1/12; nu = 0.3 gives G = E/2.6 and
# J = 0.140842 gives GJ = 5.41700e5 exactly.
# Elements: 2 quartic elements between the arc points at 0, 22.5 and 45 degrees. Default
# orientation (global Z): local y = +Z (the load direction), local z = x × Z points away from
# the centre, so the arc's offsets from each chord are along +z. Each chord subtends
# 2b = 22.5 degrees (b = pi/16): offset at distance xi from the chord's midpoint
# sqrt(R^2 - xi^2) - R cos b, i.e. at 0.25L, 0.5L, 0.75L (xi = -L/4, 0, L/4, L = 2 R sin b)
#   [1.4445819173, 1.9214719597, 1.4445819173]  (the middle one R (1 - cos b)).
# Reference (issue 4 acceptance, thesis fig. 2.19.b/c, Bathe and Bolourchi): tip displacements
# at P = 600 lb (ux, uy, uz) = (-23.5, -13.5, 53.4) in. These are also Simo and Vu-Quoc's
# numbers for GJ = EI; with the thesis's GJ = 5.417e5 the converged chord answer is
# (-24.27, -14.00, 53.85) (docs/space-frames.md).
# The load factor is the tip load in lb (nominal load 1 lb).
dimension: 3
sections:
  square: {type: elastic, E: 1.0e7, nu: 0.3, A: 1.0, Iy: 0.0833333333333333, Iz: 0.0833333333333333,
           J: 0.140842}
nodes:
  1: [0, 0, 0]
  2: [38.2683432365, 7.6120467489, 0]
  3: [70.7106781187, 29.2893218813, 0]
elements:
  - {type: quartic, section: square, connect: [[1, 2], [2, 3]],
     imperfection: {z: [1.4445819173, 1.9214719597, 1.4445819173]}}
restraints:
  - {node: 1, dofs: all}
loads:
  reference:
    - {node: 3, dof: uz, force: 1.0}
analysis:
  type: static
  phases:
    - {control: load, increment: 40.0, steps: 15}
  solution:
    iterations: 20
    tolerance: 1.0e-8
    reference: {force: 600.0, moment: 60000.0}
output:
  track:
    - {node: 3, dof: ux}
    - {node: 3, dof: uy}
    - {node: 3, dof: uz}
    - {node: 3, dof: rx}
    - {node: 3, dof: ry}
    - {node: 3, dof: rz}
    - {reaction: {node: 1, dof: uz}}
