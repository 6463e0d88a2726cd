title: 3D tubular jacket, plastic-hinge quartic elements with subdivision (thesis 3.5.3, representative geometry)
# Thesis 3.5.3, fig. 3.18 by the plastic-hinge route (thesis: 28 quartic elements at the
# start, 32 at the end). The structure, loads and imperfections of
# configs/spread/jacket_3d.yaml (REPRESENTATIVE GEOMETRY, NOT THE THESIS'S: the figure's
# dimensions are not in the OCR; see that file's header); quartic_hinge elements with
# `subdivide: true` (split at the worst of 9 abscissas, thesis 3.4.1.1), elastic-perfectly
# plastic (the hinges use fy; no hardening).
# Control: node 21 ux in 0.5 mm steps to 55 mm, then node 14 ux (the top of the second
# compression diagonal, 21) in 0.1 mm steps to node 21 ux = 96 mm. At the ultimate capacity
# diagonal 21 buckles and the jacket SNAPS BACK in node 21 ux (57.1 mm at load factor 1.668,
# back to 55.6 mm at 1.584, then on again): node 21 ux cannot be controlled through it (it
# stopped at 57.6 mm whatever the step, iterations or tolerance); node 14 ux grows through it.
# The automatic control wanders into tiny steps after the first diagonal splits.
# `hinge_suppression: off` at the pinned bases (legs 1-4, diagonals 17, 19, 21, 23): the
# alternating suppression of thesis 3.2.4.3 assumes the two hinges at the node carry about
# the same stress state; a leg (270 x 6, Mp 1.3e8 Nmm) and a diagonal (90 x 3, Mp 8.5e6)
# cannot hinge together, so the diagonal's end hinge, held rigid every other step, went
# 10 % outside the surface (phi = 1.10) and diagonal 21 split late (phi 1.46 at 0.1 L).
# Measured (docs/verification.md): brace 18 splits and buckles at load factor 1.310 (19 mm);
# the load rises to 1.668 at 57.1 mm where diagonal 21 buckles (snap-back above), falls to
# 1.584, rises again to the ultimate 1.679 at 65.3 mm while the tension diagonals yield,
# and falls to 1.621 at 96.1 mm; diagonal 21 splits at 57 mm: 30 quartic elements at the
# end (2 splits), 471 steps, 1411 iterations, no step reduction. Units: N, mm.
dimension: 3
materials:
  leg_steel: {type: bilinear, E: 210000, fy: 300, hardening: 0.0, nu: 0.3}
  brace_steel: {type: bilinear, E: 210000, fy: 350, hardening: 0.0, nu: 0.3}
sections:
  leg: {type: circular_hollow, material: leg_steel, diameter: 270, thickness: 6}
  brace: {type: circular_hollow, material: brace_steel, diameter: 90, thickness: 3}
nodes:
  1: [0, 0, 0]
  2: [4000, 0, 0]
  3: [4000, 4000, 0]
  4: [0, 4000, 0]
  11: [0, 0, 4000]
  12: [4000, 0, 4000]
  13: [4000, 4000, 4000]
  14: [0, 4000, 4000]
  21: [0, 0, 8000]
  22: [4000, 0, 8000]
  23: [4000, 4000, 8000]
  24: [0, 4000, 8000]
elements:
  - {id: 1, type: quartic_hinge, section: leg, nodes: [1, 11], orientation: [1, 0, 0], subdivide: true, hinge_suppression: off}
  - {id: 2, type: quartic_hinge, section: leg, nodes: [2, 12], orientation: [1, 0, 0], subdivide: true, hinge_suppression: off}
  - {id: 3, type: quartic_hinge, section: leg, nodes: [3, 13], orientation: [1, 0, 0], subdivide: true, hinge_suppression: off}
  - {id: 4, type: quartic_hinge, section: leg, nodes: [4, 14], orientation: [1, 0, 0], subdivide: true, hinge_suppression: off}
  - {id: 5, type: quartic_hinge, section: leg, nodes: [11, 21], orientation: [1, 0, 0], subdivide: true}
  - {id: 6, type: quartic_hinge, section: leg, nodes: [12, 22], orientation: [1, 0, 0], subdivide: true}
  - {id: 7, type: quartic_hinge, section: leg, nodes: [13, 23], orientation: [1, 0, 0], subdivide: true}
  - {id: 8, type: quartic_hinge, section: leg, nodes: [14, 24], orientation: [1, 0, 0], subdivide: true}
  - {id: 9, type: quartic_hinge, section: brace, nodes: [11, 12], orientation: [0, 0, 1], subdivide: true}
  - {id: 10, type: quartic_hinge, section: brace, nodes: [12, 13], orientation: [0, 0, 1], subdivide: true}
  - {id: 11, type: quartic_hinge, section: brace, nodes: [13, 14], orientation: [0, 0, 1], subdivide: true}
  - {id: 12, type: quartic_hinge, section: brace, nodes: [14, 11], orientation: [0, 0, 1], subdivide: true}
  - {id: 13, type: quartic_hinge, section: brace, nodes: [21, 22], orientation: [0, 0, 1], subdivide: true}
  - {id: 14, type: quartic_hinge, section: brace, nodes: [22, 23], orientation: [0, 0, 1], subdivide: true}
  - {id: 15, type: quartic_hinge, section: brace, nodes: [23, 24], orientation: [0, 0, 1], imperfection: {y: [6.000, 8.000, 6.000]}, subdivide: true}
  - {id: 16, type: quartic_hinge, section: brace, nodes: [24, 21], orientation: [0, 0, 1], subdivide: true}
  - {id: 17, type: quartic_hinge, section: brace, nodes: [1, 12], orientation: [0, -2000, 0], subdivide: true, hinge_suppression: off}
  - {id: 18, type: quartic_hinge, section: brace, nodes: [12, 21], orientation: [0, -2000, 0], imperfection: {y: [8.485, 11.314, 8.485]}, subdivide: true}
  - {id: 19, type: quartic_hinge, section: brace, nodes: [2, 13], orientation: [2000, 0, 0], subdivide: true, hinge_suppression: off}
  - {id: 20, type: quartic_hinge, section: brace, nodes: [13, 22], orientation: [2000, 0, 0], subdivide: true}
  - {id: 21, type: quartic_hinge, section: brace, nodes: [3, 14], orientation: [0, 2000, 0], imperfection: {y: [8.485, 11.314, 8.485]}, subdivide: true, hinge_suppression: off}
  - {id: 22, type: quartic_hinge, section: brace, nodes: [14, 23], orientation: [0, 2000, 0], subdivide: true}
  - {id: 23, type: quartic_hinge, section: brace, nodes: [4, 11], orientation: [-2000, 0, 0], subdivide: true, hinge_suppression: off}
  - {id: 24, type: quartic_hinge, section: brace, nodes: [11, 24], orientation: [-2000, 0, 0], subdivide: true}
  - {id: 25, type: quartic_hinge, section: brace, nodes: [11, 13], orientation: [0, 0, 1], subdivide: true}
  - {id: 26, type: quartic_hinge, section: brace, nodes: [12, 14], orientation: [0, 0, 1], subdivide: true}
  - {id: 27, type: quartic_hinge, section: brace, nodes: [21, 23], orientation: [0, 0, 1], subdivide: true}
  - {id: 28, type: quartic_hinge, section: brace, nodes: [22, 24], orientation: [0, 0, 1], subdivide: true}
restraints:
  - {node: 1, dofs: [ux, uy, uz]}
  - {node: 2, dofs: [ux, uy, uz]}
  - {node: 3, dofs: [ux, uy, uz]}
  - {node: 4, dofs: [ux, uy, uz]}
loads:
  reference:
    - {node: 21, dof: ux, force: 1.0e5}
    - {node: 24, dof: ux, force: 0.5e5}
analysis:
  type: static
  phases:
    - {control: load, increment: 0.1, steps: 3, sign: keep}
    - {control: displacement, node: 21, dof: ux, increment: 0.5, steps: 104}
    - {control: displacement, node: 14, dof: ux, increment: 0.1, steps: 1000,
       stop: [{node: 21, dof: ux, displacement: {between: [0, 96]}}]}
  solution:
    iterations: 10
    reformations: 10
    step_reduction: 10
    divergence_check_after: 6
    tolerance: 1.0e-6
    norm: force
    reference: {force: 1.0e5, moment: 1.0e7}
    max_norm: 1.0e4
output:
  track:
    - {node: 21, dof: ux}
