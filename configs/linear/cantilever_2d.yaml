# Cantilever, 2D, linear elastic (elastic_beam, 4 elements).
#
# Data (N, mm): L = 1000 along global x, fixed at node 1 (x = 0), free at node 5 (x = L).
# Rectangular section b = 10 (local z), d = 20 (local y):
#   A = b d = 200,  I = b d^3 / 12 = 20000/3 = 6666.667,  E = 200000  ->  EI = 4/3 e9, EA = 4e7.
# Reference loads at node 5: P = -100 in y (down), H = 1000 in x (tension); one load phase
# of 4 steps of 0.25, so lambda = 1 at the end and every result is lambda times the values below.
#
# Expected at lambda = 1 (Euler-Bernoulli beam; a linear element is exact at the nodes for
# nodal loads, whatever the number of elements):
#   tip deflection  node5.uy = P L^3 / (3 EI)          = -100 * 1e9 / 4e9          = -25.0
#   tip rotation    node5.rz = P L^2 / (2 EI)          = -100 * 1e6 / (8/3 e9)     = -0.0375
#   elongation      node5.ux = H L / (EA)              = 1000 * 1000 / 4e7         = 0.025
#   midspan         node3.uy = P (L/2)^2 (3L - L/2) / (6 EI) = 5 P L^3 / (48 EI)   = -7.8125
#   reactions       reaction.node1.uy = -P = 100,  reaction.node1.ux = -H = -1000,
#                   reaction.node1.rz = -P L = 100000 (counter-clockwise)
# At lambda = 0.25, 0.5, 0.75 the same values scaled by lambda (the analysis is linear).
title: Cantilever PL^3/3EI, elastic_beam
dimension: 2

materials:
  steel: {type: elastic, E: 200000, nu: 0.3}

sections:
  bar: {type: rectangular, material: steel, width: 10, depth: 20}

nodes:
  1: [0, 0]
  2: [250, 0]
  3: [500, 0]
  4: [750, 0]
  5: [1000, 0]

elements:
  - {type: elastic_beam, section: bar, connect: [[1, 2], [2, 3], [3, 4], [4, 5]]}

restraints:
  - {node: 1, dofs: all}

loads:
  reference:
    - {node: 5, dof: uy, force: -100.0}
    - {node: 5, dof: ux, force: 1000.0}

analysis:
  type: static
  phases:
    - {control: load, increment: 0.25, steps: 4}
  solution:
    iterations: 6
    reformations: 6
    tolerance: 1.0e-6
    norm: force
    reference: {force: 100.0, moment: 100000.0}

output:
  track:
    - {node: 5, dof: uy}
    - {node: 5, dof: rz}
    - {node: 5, dof: ux}
    - {node: 3, dof: uy}
    - {reaction: {node: 1, dof: uy}}
    - {reaction: {node: 1, dof: rz}}
