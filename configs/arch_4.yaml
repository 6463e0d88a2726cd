title: Shallow elastic arch, 4 quartic elements
# Source: thesis Appendix B.4.2 (ARCH_4.DAT: as ARCH_2.DAT but for the nodes and elements),
# section 7.6.2, fig. 7.12 (Oliver and Onate 1986).
# Data: E = 72395 N/mm2; rectangular section 25.4 (width, along z) x 4.7625 (depth, along y);
# span 863.6 mm, rise 27.69 mm at the crown (node 2); nodes 4 and 5 on the arch as given in
# the appendix; element imperfections 1.3, 1.73, 1.3 mm at 0.25L, 0.5L, 0.75L (upwards);
# both ends fixed; nominal load -100 N at the crown.
# Phase: displacement control of the crown's vertical displacement, -2 mm per step for 25 steps
# (ADAPTIC's -50 is the phase total), keep sign. Solution as ARCH_2.DAT: 4 iterations,
# 4 reformations, n_R = 5, divergence check after 3, force norm 1e-6, references 100 and 1e5,
# max norm 1000.
# Reference: agrees with the 2-element mesh (configs/arch_2.yaml) at the peak; peak (symmetric
# limit point) 159.6 N at 10 mm by shallow-arch (Marguerre) theory on these data. chord:
# 159.5 N at 10 mm (2 elements 164.1 N, 2.9 % higher).
dimension: 2
materials:
  aluminium: {type: elastic, E: 72395, nu: 0.3}
sections:
  bar: {type: rectangular, material: aluminium, width: 25.4, depth: 4.7625}
nodes:
  1: [0, 0]
  2: [431.8, 27.69]
  3: [863.6, 0]
  4: [215.1565, 20.7604]
  5: [648.1135, 20.7604]
elements:
  - {id: 1, type: quartic, section: bar, nodes: [1, 4], imperfection: [1.3, 1.73, 1.3]}
  - {id: 2, type: quartic, section: bar, nodes: [4, 2], imperfection: [1.3, 1.73, 1.3]}
  - {id: 3, type: quartic, section: bar, nodes: [2, 5], imperfection: [1.3, 1.73, 1.3]}
  - {id: 4, type: quartic, section: bar, nodes: [5, 3], imperfection: [1.3, 1.73, 1.3]}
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
    - {node: 4, dof: uy}
    - {node: 5, dof: uy}
    - {reaction: {node: 1, dof: uy}}
