# L-shaped space cantilever, 3D, linear elastic (elastic_beam): torsion + bending in both
# planes + axial, each with a closed form.
#
# Geometry (N, mm), all in the horizontal plane z = 0:
#   node 1 (0, 0, 0) fixed (all six freedoms); member 1: node 1 -> node 2 (a, 0, 0), a = 3000;
#   member 2: node 2 -> node 3 (a, b, 0), b = 2000; rigid joint at node 2.
#   Node 9 (0, 0, 1000) only orients member 1 (orient_node); member 2 uses the default
#   orientation (global Z for a non-vertical member). Either way both members have local
#   y = +Z (vertical) and local z horizontal: vertical bending uses Iz, horizontal bending Iy.
# Section (elastic resultants): E = 200000, G = 80000, A = 1e4, Iz = 2e8, Iy = 5e7, J = 1e8.
# Reference loads at node 3: P = 10000 down (-z), Q = 1000 in +x; lambda = 1 after one step.
#
# Vertical load P (Euler-Bernoulli, no shear deformation):
#   member 2: cantilever from node 2, tip load P           -> P b^3 / (3 E Iz)
#   member 1: tip load P                                     -> P a^3 / (3 E Iz)
#             torque P b about x: twist at node 2  rx = -P b a / (G J) = -0.0075
#             which moves node 3 by b * rx                   -> P b^2 a / (G J)
#   node3.uz = -[P (a^3 + b^3) / (3 E Iz) + P b^2 a / (G J)] = -(35/12 + 15) = -215/12 = -17.916667
#   node2.uz = -P a^3 / (3 E Iz) = -2.25;   node2.rx = -P b a / (G J) = -0.0075
#   node2.ry = P a^2 / (2 E Iz) = 0.001125   (ry = -dw/dx for a member along x)
#   node3.rx = node2.rx - P b^2 / (2 E Iz) = -0.0075 - 0.0005 = -0.008
# Horizontal load Q (bending in the horizontal plane uses Iy):
#   member 2: cantilever from node 2, tip load Q across it  -> Q b^3 / (3 E Iy)    = 4/15
#   member 1: end moment -Q b about z: rz at node 2 = -Q b a / (E Iy) = -0.0006,
#             which moves node 3 in +x by -rz * b            -> Q b^2 a / (E Iy)    = 1.2
#             axial tension Q: elongation                     -> Q a / (E A)         = 0.0015
#   node3.ux = 4/15 + 1.2 + 0.0015 = 1.4681667
#   node3.uy = node2.uy = -Q b a^2 / (2 E Iy) = -0.9  (member 2 carries no axial force)
# Reactions at node 1: reaction.node1.uz = P = 10000, reaction.node1.ux = -Q = -1000,
#   reaction.node1.rx = P b = 2.0e7, reaction.node1.ry = -P a = -3.0e7,
#   reaction.node1.rz = Q b = 2.0e6.
title: L-shaped space cantilever, torsion and bending, elastic_beam
dimension: 3

sections:
  member: {type: elastic, E: 200000, G: 80000, A: 1.0e4, Iz: 2.0e8, Iy: 5.0e7, J: 1.0e8}

nodes:
  1: [0, 0, 0]
  2: [3000, 0, 0]
  3: [3000, 2000, 0]
  9: [0, 0, 1000]

elements:
  - {id: 1, type: elastic_beam, section: member, nodes: [1, 2], orient_node: 9}
  - {id: 2, type: elastic_beam, section: member, nodes: [2, 3]}

restraints:
  - {node: 1, dofs: all}

loads:
  reference:
    - {node: 3, dof: uz, force: -10000.0}
    - {node: 3, dof: ux, force: 1000.0}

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
    - {node: 3, dof: uz}
    - {node: 3, dof: ux}
    - {node: 3, dof: uy}
    - {node: 2, dof: uz}
    - {node: 2, dof: rx}
    - {node: 3, dof: rx}
    - {reaction: {node: 1, dof: uz}}
    - {reaction: {node: 1, dof: rx}}
    - {reaction: {node: 1, dof: ry}}
    - {reaction: {node: 1, dof: rz}}
