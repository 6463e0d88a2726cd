title: Cantilever with a user beam element built on chord::beam
# Four user_beam elements (user_beam.cpp: BeamElement2d around a linear elastic chord law),
# L = 2 m along x, fixed at node 1; tip load P = -1 N (down) at node 5. EI = 2e11 * 5e-6 =
# 1e6 N m^2, EA = 2e11 * 1e-2 = 2e9 N. The element is the linear frame element at small
# displacements, exact at the nodes for a nodal load:
#   tip deflection  node5.uy = P L^3 / (3 EI) = -8 / 3e6 = -2.6666666666667e-6 m
#   tip rotation    node5.rz = P L^2 / (2 EI) = -4 / 2e6 = -2e-6
# The chord rotation (2e-6) makes the large-displacement answer differ from these by a
# relative O(theta^2) = 4e-12; the residual tolerance 1e-13 of the reference 1 N (and
# 1 N m) leaves a relative error of the same order. run_test.sh checks both to 1e-9.
dimension: 2
plugins: [build/libuser_beam.so]
sections:
  member: {type: elastic, E: 2.0e11, A: 1.0e-2, I: 5.0e-6}
nodes:
  1: [0, 0]
  2: [0.5, 0]
  3: [1.0, 0]
  4: [1.5, 0]
  5: [2.0, 0]
elements:
  - {type: user_beam, section: member, connect: [[1, 2], [2, 3], [3, 4], [4, 5]]}
restraints:
  - {node: 1, dofs: all}
loads:
  reference:
    - {node: 5, dof: uy, force: -1.0}
analysis:
  type: static
  phases:
    - {control: load, increment: 1.0, steps: 1}
  solution:
    iterations: 10
    tolerance: 1.0e-13
    norm: force
    reference: {force: 1.0, moment: 1.0}
output:
  track:
    - {node: 5, dof: uy}
    - {node: 5, dof: rz}
