title: K-frame as a space frame, distributed plasticity with automatic mesh refinement (thesis B.5.2 in 3D)
# configs/spread/k_frame.yaml (K_DIS.DAT) in 3D: the frame in the global x-y plane, the
# out-of-plane freedoms (uz, rx, ry) restrained at the five original nodes; each member's
# local y in the frame's plane (as the 2D elements' local y), so the imperfections are the 2D
# ones. Four 3D quartic_spread elements with the 2D subdivision patterns; yield is checked on
# the tube's outline with the biaxial moments of eq. 3.49 (here the out-of-plane moment stays
# zero); the 3D cubic elements inserted use 3D monitoring points on the ring. The new nodes
# are free out of plane. Expected: the 2D run's path (peak +0.3 % of the experiment's
# 0.523 MN, 6 quartic + 29 cubic elements). Units: N, mm.
dimension: 3
materials:
  diagonal_steel: {type: bilinear, E: 210000, fy: 335, hardening: 0.001, nu: 0.3}
  beam_steel: {type: bilinear, E: 210000, fy: 414, hardening: 0.001, nu: 0.3}
sections:
  diagonal: {type: circular_hollow, material: diagonal_steel, diameter: 101.7, thickness: 3.3}
  beam: {type: circular_hollow, material: beam_steel, diameter: 219.0, thickness: 4.37}
nodes:
  1: [0, 0, 0]
  2: [2790, 0, 0]
  3: [0, 4600, 0]
  4: [1395, 4600, 0]
  5: [2790, 4600, 0]
elements:
  - {id: 1, type: quartic_spread, section: diagonal, nodes: [1, 4], orientation: [-4600, 1395, 0],
     imperfection: {y: [-3.6, -4.8, -3.6]}, monitoring_points: 10,
     subdivision_pattern: [1, 2, 3, 2, 1, 1, 2, 3, 2, 1]}
  - {id: 2, type: quartic_spread, section: diagonal, nodes: [4, 2], orientation: [4600, 1395, 0],
     imperfection: {y: [3.6, 4.8, 3.6]}, monitoring_points: 10,
     subdivision_pattern: [1, 2, 3, 2, 1, 1, 2, 3, 2, 1]}
  - {id: 3, type: quartic_spread, section: beam, nodes: [3, 4], orientation: [0, 1, 0],
     monitoring_points: 10, subdivision_pattern: [1, 2, 3, 4, 5, 5, 4, 3, 2, 1]}
  - {id: 4, type: quartic_spread, section: beam, nodes: [4, 5], orientation: [0, 1, 0],
     monitoring_points: 10, subdivision_pattern: [1, 2, 3, 4, 5, 5, 4, 3, 2, 1]}
restraints:
  - {node: 1, dofs: [ux, uy, uz, rx, ry]}
  - {node: 2, dofs: [ux, uy, uz, rx, ry]}
  - {node: 3, dofs: [ux, uy, uz, rx, ry, rz]}
  - {node: 4, dofs: [uz, rx, ry]}
  - {node: 5, dofs: [ux, uy, uz, rx, ry, rz]}
loads:
  reference:
    - {node: 4, dof: uy, force: -1.0e6}
analysis:
  type: static
  phases:
    - {control: load, increment: 0.04, steps: 25, sign: keep}
    - {control: automatic, kind: translation, sign: load,
       stop: [{node: 4, dof: uy, displacement: {between: [-300, 0]}}]}
  solution:
    iterations: 10
    reformations: 10
    step_reduction: 10
    divergence_check_after: 6
    tolerance: 1.0e-6
    norm: force
    reference: {force: 5.0e5, moment: 1.0e7}
    max_norm: 1.0e4
output:
  track:
    - {node: 4, dof: uy}
    - {element: 1, quantity: F}
    - {element: 2, quantity: F}
