title: Frame with flexible beam-to-column joints under a recorded ground motion, distributed plasticity (thesis 7.6.7.2)
# Thesis 7.6.7.2 and Appendix B.7.1.1 (FRAME_FLEX.DAT): configs/dynamic/joint_frame_flexible.yaml
# (read its header: geometry, masses, joints, the El Centro 1940 N-S record at 50 % in place of
# the unpublished San Salvador record, Newmark 0.25/0.5, dt = 0.02 s to t = 5 s) with
# elasto-plastic members by the distributed-plasticity route: three quartic_spread elements
# at the start (one per member), refined into cubic elements (30 monitoring points, bilinear
# kinematic steel, E = 2.1e11, fy = 3.0e8 N/m2, no hardening, as the data file) where and
# when yield appears; subdivision pattern 1 2 3 4 5 5 4 3 2 1 of FRAME_FLEX.DAT (the OCR
# drops the last 1; 10 potential cubics per member: the thesis's LUSAS comparison used 30
# elements, "equivalent to the ADAPTIC mesh of potential elasto-plastic cubic elements").
# Measured (docs/verification.md, automatic subdivision): yield at the column bases from
# t = 1.54 s, 6 cubic elements (3 per column base), the beam stays elastic behind its joints.
dimension: 2
materials:
  steel: {type: bilinear, E: 210.0e9, fy: 3.0e8, hardening: 0.0, nu: 0.3}
sections:
  column: {type: i_section, material: steel, flange_width: 0.35, flange_thickness: 0.025,
           web_depth: 0.35, web_thickness: 0.015}
  beam: {type: i_section, material: steel, flange_width: 0.20, flange_thickness: 0.025,
         web_depth: 0.50, web_thickness: 0.015}
nodes:
  1: [0, 0]
  2: [0, 3]
  3: [5, 3]
  4: [5, 0]
  5: [0, 3]
  6: [5, 3]
elements:
  - {id: 1, type: quartic_spread, section: column, nodes: [1, 2], monitoring_points: 30,
     subdivision_pattern: [1, 2, 3, 4, 5, 5, 4, 3, 2, 1]}
  - {id: 2, type: quartic_spread, section: beam, nodes: [5, 6], monitoring_points: 30,
     subdivision_pattern: [1, 2, 3, 4, 5, 5, 4, 3, 2, 1]}
  - {id: 3, type: quartic_spread, section: column, nodes: [4, 3], monitoring_points: 30,
     subdivision_pattern: [1, 2, 3, 4, 5, 5, 4, 3, 2, 1]}
  - {id: 4, type: lumped_mass, node: 2, mass: 300.0e3}
  - {id: 5, type: lumped_mass, node: 3, mass: 300.0e3}
  - {id: 11, type: joint, nodes: [2, 5], orient_node: 3,
     curves: {ux: {type: linear, stiffness: 1.0e12}, uy: {type: linear, stiffness: 1.0e12},
              rz: {type: asymmetric_cyclic, k1_pos: 1.0e8, f1_pos: 5.0e5, k2_pos: 1.0e7,
                   f2_pos: 1.0e6, k3_pos: 1.0e6}}}
  - {id: 12, type: joint, nodes: [3, 6], orient_node: 2,
     curves: {ux: {type: linear, stiffness: 1.0e12}, uy: {type: linear, stiffness: 1.0e12},
              rz: {type: asymmetric_cyclic, k1_pos: 1.0e8, f1_pos: 5.0e5, k2_pos: 1.0e7,
                   f2_pos: 1.0e6, k3_pos: 1.0e6}}}
restraints:
  - {nodes: [1, 4], dofs: all}
loads:
  initial:
    - {nodes: [2, 3], dof: uy, force: -2.943e6}
  varying:
    - {nodes: [1, 4], dof: ux, acceleration: 1.0, curve: ground}
analysis:
  type: dynamic
  integrator: {type: newmark, beta: 0.25, gamma: 0.5}
  curves:
    ground: {file: ../ground-motions/elCentro-1940-NS.AT2, format: peer_at2, scale: 4.905}
  stages:
    - {end: 5.0, steps: 250}
  solution:
    reference: {force: 1.0e6, moment: 1.0e6}
output:
  track:
    - {node: 1, dof: ux}
    - {node: 2, dof: ux}
    - {node: 3, dof: ux}
    - {element: 11, quantity: d_rz}
    - {element: 11, quantity: f_rz}
    - {element: 12, quantity: f_rz}
