title: Lee's frame under a slowly increasing force, dynamic (thesis 7.6.1, Appendix B.3.3)
# LEE_DYN_F_5.DAT: Lee's frame of configs/lee_frame_5.yaml (E = 720, rectangular 3 x 2, members
# 120 long, pinned supports, 5 quartic elements) with a cubic mass element of 2.1e-6 per unit
# length on every member. The force at node 3 grows at 1 per second to 4 at t = 4 s (the scan's
# curve point reads "0.I00000E+01": 4, as the text's "force of 4 ton applied over 4 sec"),
# Newmark (0.25, 0.5), 1000 steps of 0.004 s, no damping.
# Thesis (fig. 7.11.e): the dynamic path follows the static one up to the limit load (1.857
# with 5 quartic elements) and then oscillates about the stable post-buckling equilibrium.
dimension: 2
materials:
  steel: {type: elastic, E: 720, nu: 0.3}
sections:
  bar: {type: rectangular, material: steel, width: 3, depth: 2}
nodes:
  1: [0, 0]
  2: [0, 120]
  3: [24, 120]
  4: [120, 120]
  5: [0, 60]
  6: [72, 120]
elements:
  - {id: 1, type: quartic, section: bar, nodes: [1, 5]}
  - {id: 2, type: quartic, section: bar, nodes: [5, 2]}
  - {id: 3, type: quartic, section: bar, nodes: [2, 3]}
  - {id: 4, type: quartic, section: bar, nodes: [3, 6]}
  - {id: 5, type: quartic, section: bar, nodes: [6, 4]}
  - {type: cubic_mass, mass_per_length: 2.1e-6, connect: [[1, 5], [5, 2], [2, 3], [3, 6], [6, 4]]}
restraints:
  - {node: 1, dofs: [ux, uy]}
  - {node: 4, dofs: [ux, uy]}
loads:
  varying:
    - {node: 3, dof: uy, force: -1.0, curve: ramp}
analysis:
  type: dynamic
  integrator: {type: newmark, beta: 0.25, gamma: 0.5}
  curves:
    ramp: {points: [[0, 0], [4, 4]]}
  stages:
    - {end: 4.0, steps: 1000}
  solution:
    iterations: 6
    reformations: 6
    step_reduction: 5
    divergence_check_after: 5
    tolerance: 1.0e-6
    norm: force
    reference: {force: 2.0, moment: 100.0}
    max_norm: 100.0
output:
  track:
    - {node: 3, dof: uy}
    - {node: 3, dof: ux}
    - {node: 2, dof: ux}
    - {velocity: {node: 3, dof: uy}}
    - {reaction: {node: 1, dof: uy}}
