title: Lee's frame, 3 quartic elements
# Source: thesis Appendix B.3.1 (LEE_STAT_3.DAT and LEE_STAT_3.OUT), section 7.6.1, fig. 7.11.
# Data: E = 720, rectangular section 3 (width, along z) x 2 (depth, along y): A = 6, I = 2;
# members 120 long, one quartic element per member, pinned at both supports; nominal load
# P = -1 at node 3, 24 from the corner.
# Phases as in LEE_STAT_3.DAT: load control 0.1 per step (ADAPTIC's 2.0 is the phase total
# over its 20 steps), keep sign; then automatic displacement control of translations through
# the snap-back until the load factor leaves [-2, 2] or a displacement of node 3 leaves
# [-120, 120]. Solution: 6 iterations, 6 reformations, n_R = 5, divergence check after 5,
# force norm 1e-6 with references 2.0 (force) and 100 (moment), max norm 100.
# Reference: limit load 1.8952 (thesis, 3 elements: LEE_STAT_3.OUT, load control ends at
# level 3 at 1.8952, first automatic step 1.8951791); literature 1.853 (Lee et al. 1968).
# One element per member is too coarse for the severe bending (thesis 7.6.1): compare
# configs/lee_frame_5.yaml.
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
elements:
  - {id: 1, type: quartic, section: bar, nodes: [1, 2]}
  - {id: 2, type: quartic, section: bar, nodes: [2, 3]}
  - {id: 3, type: quartic, section: bar, nodes: [3, 4]}
restraints:
  - {node: 1, dofs: [ux, uy]}
  - {node: 4, dofs: [ux, uy]}
loads:
  reference:
    - {node: 3, dof: uy, force: -1.0}
analysis:
  type: static
  phases:
    - {control: load, increment: 0.1, steps: 20, sign: keep}
    - {control: automatic, kind: translation, sign: load,
       stop: [{load_factor: {between: [-2.0, 2.0]}},
              {node: 3, dof: uy, displacement: {between: [-120, 120]}},
              {node: 3, dof: ux, displacement: {between: [-120, 120]}}]}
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
    - {reaction: {node: 1, dof: uy}}
