title: Lee's frame, 5 quartic elements
# Thesis Appendix B.3.2 (LEE_STAT_5.DAT): E = 720, rectangular 3 x 2 section (A = 6, I = 2),
# members 120 long, pinned at both supports, load P = -1 (nominal) at 24 from the corner.
# Load control (0.1 per step) up to the limit point, then automatic displacement control
# through the snap-back until the load factor leaves [-2, 2] or a displacement of the loaded
# node leaves [-120, 120]. Limit load: 1.853 (literature), 1.857 (thesis, 5 elements).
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
  6: [72, 120]   # the OCR reads 12.0000; 72 (mid-span of 24–120) is the only consistent value
elements:
  - {id: 1, type: quartic, section: bar, nodes: [1, 5]}
  - {id: 2, type: quartic, section: bar, nodes: [5, 2]}
  - {id: 3, type: quartic, section: bar, nodes: [2, 3]}
  - {id: 4, type: quartic, section: bar, nodes: [3, 6]}
  - {id: 5, type: quartic, section: bar, nodes: [6, 4]}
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
