title: Two-bar truss with a user plugin element
# Symmetric two-bar truss: bars from (±3, 0) to the apex (0, 4), length 5, E·A = 1000.
# Vertical load P at the apex: bar force N = P / (2 sin α) with sin α = 4/5, and the apex
# deflection δ = N·L / (EA · sin α) = P·L / (2 EA sin²α) = 10·5 / (2·1000·0.64) = 0.0390625.
dimension: 2
plugins: [build/libuser_truss.so]
nodes:
  1: [-3, 0]
  2: [3, 0]
  3: [0, 4]
elements:
  - {id: 1, type: user_truss, nodes: [1, 3], E: 1000, A: 1}
  - {id: 2, type: user_truss, nodes: [2, 3], E: 1000, A: 1}
restraints:
  - {nodes: [1, 2], dofs: all}
  - {node: 3, dofs: [rz]}
loads:
  reference:
    - {node: 3, dof: uy, force: -10}
analysis:
  type: static
  phases:
    - {control: load, increment: 1.0, steps: 1}
output:
  track:
    - {node: 3, dof: uy}
    - {reaction: {node: 1, dof: uy}}
