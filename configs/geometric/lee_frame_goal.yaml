title: Lee's frame from 3 quartic elements, geometric refinement for the limit load
# configs/lee_frame_3.yaml (thesis Appendix B.3.1) with geometric_refinement {goal: limit_load}
# on every member (docs/geometric-refinement.md, "The limit-load goal"): each member starts as
# one quartic and splits into halves when its limit-load share (the relative change of the
# first limit load its split would make, weighted by the kernel's critical mode) exceeds 0.002,
# until the limit is passed; the local indicator at 0.04 guards the formulation's range.
# Measured: the column splits at load factor 0.8, the long beam at 1.1, the 24 segment never:
# 5 elements at the end (the uniform mesh that reaches 0.1 % has 6); limit load 1.85705
# (converged 1.8557: +0.073 %), the snap-back to the same stop as lee_frame_5.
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
  - {id: 1, type: quartic, section: bar, nodes: [1, 2], geometric_refinement: {goal: limit_load}}
  - {id: 2, type: quartic, section: bar, nodes: [2, 3], geometric_refinement: {goal: limit_load}}
  - {id: 3, type: quartic, section: bar, nodes: [3, 4], geometric_refinement: {goal: limit_load}}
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
