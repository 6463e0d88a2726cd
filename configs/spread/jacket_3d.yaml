title: 3D tubular jacket, distributed plasticity with automatic mesh refinement (thesis 3.5.3, representative geometry)
# Thesis 3.5.3, fig. 3.18: a 3D tubular jacket loaded asymmetrically beyond its ultimate
# capacity, parabolic imperfections of L/500 (the OCR's "(11500)") in three compression
# members, 28 elastic quartic elements at the start, at most 10 elasto-plastic cubic elements
# per member (thesis end mesh: 26 quartic + 63 cubic). What the OCR keeps of fig. 3.18.a:
# E = 210000 N/mm2; vertical legs tubular 270 x 6 mm, fy = 300 N/mm2; other members tubular
# 90 x 3 mm, fy = 350 N/mm2. The figure's geometry and load positions are NOT recoverable
# from the OCR, so this GEOMETRY IS REPRESENTATIVE, NOT THE THESIS'S: a four-leg jacket,
# 4 x 4 m in plan, two 4 m bays (vertical legs), horizontals at both upper levels, one
# diagonal per face per bay (zigzag), X plan bracing at both upper levels (28 members); legs
# pinned at the base; lateral loads along x at two top corners, 100 kN at node 21 and 50 kN
# at node 24 (asymmetric: shear and torsion). Imperfect (L/500 along local y, out of the
# face for the diagonals): the diagonals 18 and 21 and the top horizontal 15, the three
# members in most compression in an elastic run. 0.1 % hardening (as the K-frame);
# default subdivision pattern (10 potential cubics per member). Same structure by the
# plastic-hinge route: configs/plastic_hinge/jacket_3d.yaml. Units: N, mm.
# Measured (docs/verification.md): brace 18 buckles at load factor 1.186 (18 mm at node 21),
# ultimate 1.657 (249 kN total) at 62 mm, final mesh 27 quartic + 40 cubic.
dimension: 3
materials:
  leg_steel: {type: bilinear, E: 210000, fy: 300, hardening: 0.001, nu: 0.3}
  brace_steel: {type: bilinear, E: 210000, fy: 350, hardening: 0.001, nu: 0.3}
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
  - {id: 1, type: quartic_spread, section: leg, nodes: [1, 11], orientation: [1, 0, 0], monitoring_points: 12}
  - {id: 2, type: quartic_spread, section: leg, nodes: [2, 12], orientation: [1, 0, 0], monitoring_points: 12}
  - {id: 3, type: quartic_spread, section: leg, nodes: [3, 13], orientation: [1, 0, 0], monitoring_points: 12}
  - {id: 4, type: quartic_spread, section: leg, nodes: [4, 14], orientation: [1, 0, 0], monitoring_points: 12}
  - {id: 5, type: quartic_spread, section: leg, nodes: [11, 21], orientation: [1, 0, 0], monitoring_points: 12}
  - {id: 6, type: quartic_spread, section: leg, nodes: [12, 22], orientation: [1, 0, 0], monitoring_points: 12}
  - {id: 7, type: quartic_spread, section: leg, nodes: [13, 23], orientation: [1, 0, 0], monitoring_points: 12}
  - {id: 8, type: quartic_spread, section: leg, nodes: [14, 24], orientation: [1, 0, 0], monitoring_points: 12}
  - {id: 9, type: quartic_spread, section: brace, nodes: [11, 12], orientation: [0, 0, 1], monitoring_points: 12}
  - {id: 10, type: quartic_spread, section: brace, nodes: [12, 13], orientation: [0, 0, 1], monitoring_points: 12}
  - {id: 11, type: quartic_spread, section: brace, nodes: [13, 14], orientation: [0, 0, 1], monitoring_points: 12}
  - {id: 12, type: quartic_spread, section: brace, nodes: [14, 11], orientation: [0, 0, 1], monitoring_points: 12}
  - {id: 13, type: quartic_spread, section: brace, nodes: [21, 22], orientation: [0, 0, 1], monitoring_points: 12}
  - {id: 14, type: quartic_spread, section: brace, nodes: [22, 23], orientation: [0, 0, 1], monitoring_points: 12}
  - {id: 15, type: quartic_spread, section: brace, nodes: [23, 24], orientation: [0, 0, 1], imperfection: {y: [6.000, 8.000, 6.000]}, monitoring_points: 12}
  - {id: 16, type: quartic_spread, section: brace, nodes: [24, 21], orientation: [0, 0, 1], monitoring_points: 12}
  - {id: 17, type: quartic_spread, section: brace, nodes: [1, 12], orientation: [0, -2000, 0], monitoring_points: 12}
  - {id: 18, type: quartic_spread, section: brace, nodes: [12, 21], orientation: [0, -2000, 0], imperfection: {y: [8.485, 11.314, 8.485]}, monitoring_points: 12}
  - {id: 19, type: quartic_spread, section: brace, nodes: [2, 13], orientation: [2000, 0, 0], monitoring_points: 12}
  - {id: 20, type: quartic_spread, section: brace, nodes: [13, 22], orientation: [2000, 0, 0], monitoring_points: 12}
  - {id: 21, type: quartic_spread, section: brace, nodes: [3, 14], orientation: [0, 2000, 0], imperfection: {y: [8.485, 11.314, 8.485]}, monitoring_points: 12}
  - {id: 22, type: quartic_spread, section: brace, nodes: [14, 23], orientation: [0, 2000, 0], monitoring_points: 12}
  - {id: 23, type: quartic_spread, section: brace, nodes: [4, 11], orientation: [-2000, 0, 0], monitoring_points: 12}
  - {id: 24, type: quartic_spread, section: brace, nodes: [11, 24], orientation: [-2000, 0, 0], monitoring_points: 12}
  - {id: 25, type: quartic_spread, section: brace, nodes: [11, 13], orientation: [0, 0, 1], monitoring_points: 12}
  - {id: 26, type: quartic_spread, section: brace, nodes: [12, 14], orientation: [0, 0, 1], monitoring_points: 12}
  - {id: 27, type: quartic_spread, section: brace, nodes: [21, 23], orientation: [0, 0, 1], monitoring_points: 12}
  - {id: 28, type: quartic_spread, section: brace, nodes: [22, 24], orientation: [0, 0, 1], monitoring_points: 12}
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
    - {control: automatic, kind: translation, sign: load,
       stop: [{node: 21, dof: ux, displacement: {between: [0, 100]}}]}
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
