# Portal frame, 2D, linear elastic (elastic_beam), on a pin and a roller (statically
# determinate, so the closed form below includes axial shortening exactly).
#
# Geometry (N, mm): columns h = 4000, beam b = 6000.
#   node 1 (0, 0)   pinned (ux, uy)        node 4 (6000, 0)   roller (uy only)
#   node 2 (0, 4000)                        node 3 (6000, 4000)
#   members 1-2 (left column), 2-3 (beam), 3-4 (right column), rigid joints at 2 and 3.
# Same elastic section everywhere: E = 200000, A = 5000, I = 5e7 -> EI = 1e13, EA = 1e9.
# Reference loads: H = 10000 in +x at node 2, V = 50000 down (-y) at node 3; lambda = 1
# after one load step.
#
# Statics (lambda = 1): reaction.node1.ux = -H = -10000; moments about node 1:
#   reaction.node4.uy = H h / b + V = 20000/3 + 50000 = 56666.667,
#   reaction.node1.uy = -H h / b = -6666.667.
# Member forces: left column M(y) = H y (0 at the pin, H h at node 2), axial tension H h / b;
# beam M(x) = H h (1 - x/b) (H h at node 2, 0 at node 3), no axial force; right column
# no moment, axial compression H h / b + V.
# Virtual work with a unit horizontal load at node 2 (unit-load system: left column
# M = y, tension h/b; beam M = h (1 - x/b); right column compression h/b):
#   node2.ux = H h^3/(3 EI) + H h^2 b/(3 EI)                 bending of column and beam
#            + 2 (H h/b)(h/b) h / EA                         axial, both columns, from H
#            + V (h/b) h / EA                                axial, right column, from V
#            = 160/3 + 8/225 + 2/15 = 12038/225 = 53.502222
#   (V bends nothing, but the right column's shortening V h/EA drops node 3 and rotates the
#   whole frame about the pin by V h/(EA b): node 2 moves by h times that = 2/15.)
#   node3.ux = node2.ux (the beam carries no axial force)          = 53.502222
#   node2.uy = (H h / b) h / EA  (left column stretches)          = 2/75 = 0.0266667
#   node3.uy = -(H h / b + V) h / EA  (right column shortens)     = -17/75 = -0.2266667
title: Portal frame on pin and roller, elastic_beam
dimension: 2

sections:
  frame: {type: elastic, E: 200000, A: 5000, I: 5.0e7}

nodes:
  1: [0, 0]
  2: [0, 4000]
  3: [6000, 4000]
  4: [6000, 0]

elements:
  - {id: 1, type: elastic_beam, section: frame, nodes: [1, 2]}
  - {id: 2, type: elastic_beam, section: frame, nodes: [2, 3]}
  - {id: 3, type: elastic_beam, section: frame, nodes: [3, 4]}

restraints:
  - {node: 1, dofs: [ux, uy]}
  - {node: 4, dofs: [uy]}

loads:
  reference:
    - {node: 2, dof: ux, force: 10000.0}
    - {node: 3, dof: uy, force: -50000.0}

analysis:
  type: static
  phases:
    - {control: load, increment: 1.0, steps: 1}
  solution:
    iterations: 6
    reformations: 6
    tolerance: 1.0e-6
    norm: force
    reference: {force: 10000.0, moment: 1.0e7}

output:
  track:
    - {node: 2, dof: ux}
    - {node: 3, dof: ux}
    - {node: 2, dof: uy}
    - {node: 3, dof: uy}
    - {reaction: {node: 1, dof: ux}}
    - {reaction: {node: 1, dof: uy}}
    - {reaction: {node: 4, dof: uy}}
