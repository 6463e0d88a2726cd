title: 45 degree circular bend, 8 straight quartic elements, 15 load increments
# Source: thesis 2.4.3 (second "2.4.3" in the OCR: Circular bend), fig. 2.19 (Bathe and
# Bolourchi 1979; Surana and Sorem 1989). Units lb, in.
# Data (fig. 2.19.a): R = 100 in, 45 degree arc, 1 x 1 in square section, E = 1.0e7 psi,
# GJ = 5.417e5 lb in2, fixed at one end, tip load P along +z (out of the bend's plane),
# P = 600 lb in 15 equal increments.
# Geometry: the arc lies in the x-y plane from the fixed end at the origin (tangent +x,
# centre (0, 100, 0)) to the free tip at (R sin 45, R (1 - cos 45), 0) = (70.71, 29.29, 0).
# Section: `elastic` resultants A = 1, Iy = Iz = 1/12; nu = 0.3 gives G = E/2.6 and
# J = 0.140842 gives GJ = 5.41700e5 exactly.
# Elements: 8 straight quartic elements (no imperfection) between the arc points at
# 0, 5.625, ..., 45 degrees: the faceted model of Bathe and Bolourchi's 8 straight beam
# elements (bend_45.yaml models the arc with 2 imperfect quartic elements instead).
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
  1: [0.0000000000, 0.0000000000, 0]
  2: [9.8017140330, 0.4815273328, 0]
  3: [19.5090322016, 1.9214719597, 0]
  4: [29.0284677254, 4.3059664268, 0]
  5: [38.2683432365, 7.6120467489, 0]
  6: [47.1396736826, 11.8078735652, 0]
  7: [55.5570233020, 16.8530387697, 0]
  8: [63.4393284164, 22.6989546637, 0]
  9: [70.7106781187, 29.2893218813, 0]
elements:
  - {type: quartic, section: square,
     connect: [[1, 2], [2, 3], [3, 4], [4, 5], [5, 6], [6, 7], [7, 8], [8, 9]]}
restraints:
  - {node: 1, dofs: all}
loads:
  reference:
    - {node: 9, dof: uz, force: 1.0}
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
    - {node: 9, dof: ux}
    - {node: 9, dof: uy}
    - {node: 9, dof: uz}
    - {node: 9, dof: rx}
    - {node: 9, dof: ry}
    - {node: 9, dof: rz}
    - {reaction: {node: 1, dof: uz}}
