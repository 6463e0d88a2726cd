title: Square diamond frame in tension and compression, 1 quartic element per member
# Source: thesis 2.4.2, fig. 2.16 (Jenkins, Seitz and Przemieniecki 1966; tabulated by
# Mattiasson 1981 from elliptic integrals, axial deformation neglected).
# Data (fig. 2.16.a): a square frame of four rigidly jointed members, L = 2 m each, standing on a
# corner; EA = 2.1e8 N, EI = 1.75e4 N m2 (the OCR of the figure lost the exponent of EI: 1.75e4
# is a solid square bar of A = 1e-3 m2 at E = 210 GPa; the reference below is dimensionless and
# EA enters only through the axial strain, 0.02 % here); forces 2P pull the top and bottom
# corners apart (tension) or push them together (compression). The bottom corner is pinned and
# the top one guided vertically (ux restrained): the support reaction is the bottom force 2P.
# The nominal load is 2 EI/L² = 8750 N at the top, so the load factor is p = P L²/EI.
# Phases: load control 0.5 per step to p = 10 (tension), then back through zero to p = -10
# (compression), keep sign. Output: v = change of the loaded diagonal = node1.uy; u = change of
# the other diagonal = node2.ux - node4.ux (fig. 2.16.b plots both against p).
# Reference: the elastica. By symmetry every half member is a cantilever clamped at 45° with
# the force P (along the loaded diagonal) at its free end, a point of inflection; the test
# integrates it (extensible, with this EA). Tension p = 10: v = 0.7206, u = -1.0636 m;
# compression p = -8: v = -2.3294, u = 0.9689 m. chord, one quartic per member: within 0.5 %
# for |p| <= 4, 1.7 % at p = -8 (thesis: "excellent agreement", "slight disagreement at very
# large compressive displacements").
dimension: 2
sections:
  bar: {type: elastic, E: 2.1e11, A: 1.0e-3, I: 8.3333333333333e-8}
nodes:
  1: [0, 1.4142135623731]
  2: [1.4142135623731, 0]
  3: [0, -1.4142135623731]
  4: [-1.4142135623731, 0]
elements:
  - {type: quartic, section: bar, connect: [[1, 2], [2, 3], [3, 4], [4, 1]]}
restraints:
  - {node: 3, dofs: [ux, uy]}
  - {node: 1, dofs: [ux]}
loads:
  reference:
    - {node: 1, dof: uy, force: 8750.0}
analysis:
  type: static
  phases:
    - {control: load, increment: 0.5, steps: 20, sign: keep}
    - {control: load, increment: -0.5, steps: 40, sign: keep}
  solution:
    iterations: 10
    reformations: 10
    step_reduction: 5
    divergence_check_after: 6
    tolerance: 1.0e-8
    norm: force
    reference: {force: 8750.0, moment: 17500.0}
    max_norm: 1000.0
output:
  track:
    - {node: 1, dof: uy}
    - {node: 2, dof: ux}
    - {node: 4, dof: ux}
    - {reaction: {node: 3, dof: uy}}
