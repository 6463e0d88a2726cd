title: Shallow elastic arch, 2 quartic elements
# Source: thesis Appendix B.4.1 (ARCH_2.DAT), section 7.6.2, fig. 7.12 (Oliver and Onate 1986).
# Data: E = 72395 N/mm2; rectangular section 25.4 (width, along z) x 4.7625 (depth, along y):
# A = 120.97 mm2, I = 228.7 mm4; span 863.6 mm, rise 27.69 mm at the crown (node 2); the
# circular curvature is given as element imperfections 5.2, 6.93, 5.2 mm at 0.25L, 0.5L, 0.75L
# (upwards: the local y axis of both elements points up); both ends fixed; nominal load
# -100 N at the crown.
# Phase as in ARCH_2.DAT: displacement control of the crown's vertical displacement, -2 mm per
# step for 25 steps (ADAPTIC's -50 is the phase total), keep sign. Solution: 4 iterations,
# 4 reformations, n_R = 5, divergence check after 3, force norm 1e-6 with references 100 (force)
# and 1e5 (moment), max norm 1000.
# Reference: 2 and 4 elements agree (thesis: 4 elements "excellent", 2 "reasonable"); peak
# (symmetric limit point) 159.6 N at 10 mm by shallow-arch (Marguerre) theory on these data
# (computed in tests/integration/test_verification_static2d.cpp). chord: 164.1 N with 2
# elements, 159.5 N with 4.
dimension: 2
materials:
  aluminium: {type: elastic, E: 72395, nu: 0.3}
sections:
  bar: {type: rectangular, material: aluminium, width: 25.4, depth: 4.7625}
nodes:
  1: [0, 0]
  2: [431.8, 27.69]
  3: [863.6, 0]
elements:
  - {id: 1, type: quartic, section: bar, nodes: [1, 2], imperfection: [5.2, 6.93, 5.2]}
  - {id: 2, type: quartic, section: bar, nodes: [2, 3], imperfection: [5.2, 6.93, 5.2]}
restraints:
  - {nodes: [1, 3], dofs: all}
loads:
  reference:
    - {node: 2, dof: uy, force: -100.0}
analysis:
  type: static
  phases:
    - {control: displacement, node: 2, dof: uy, increment: -2.0, steps: 25, sign: keep}
  solution:
    iterations: 4
    reformations: 4
    step_reduction: 5
    divergence_check_after: 3
    tolerance: 1.0e-6
    norm: force
    reference: {force: 100.0, moment: 1.0e5}
    max_norm: 1000.0
output:
  track:
    - {node: 2, dof: uy}
    - {reaction: {node: 1, dof: uy}}
