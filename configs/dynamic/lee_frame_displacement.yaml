title: Lee's frame under a prescribed displacement history, dynamic (thesis 7.6.1, Appendix B.3.4)
# LEE_DYN_D_5.DAT: as LEE_DYN_F_5.DAT (configs/dynamic/lee_frame_slow_force.yaml: Lee's frame,
# 5 quartic elements, cubic mass 2.1e-6 per unit length, Newmark (0.25, 0.5), 1000 steps to
# 4 s) except the loading: the vertical freedom of node 3 is prescribed through a triangular
# acceleration impulse of 100 (cm/s^2) downwards, peak at 0.25 s, over 0.5 s, so node 3 then
# moves down at a constant 25 cm/s (about 94 at t = 4 s). Node 3's uy is restrained to carry the
# prescribed motion; its reaction is the load the frame carries.
# Thesis (fig. 7.11.f): the load-deflection path agrees with the static one before the
# snap-back (limit of the displacement), then shows high-frequency dynamic response.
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
  - {node: 3, dofs: [uy]}
loads:
  varying:
    - {node: 3, dof: uy, acceleration: -100.0, curve: impulse}
analysis:
  type: dynamic
  integrator: {type: newmark, beta: 0.25, gamma: 0.5}
  curves:
    impulse: {points: [[0, 0], [0.25, 1], [0.5, 0], [4, 0]]}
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
    - {reaction: {node: 3, dof: uy}}
    - {acceleration: {node: 3, dof: uy}}
