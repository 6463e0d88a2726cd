title: Frame with flexible beam-to-column joints under a recorded ground motion (elastic members)
# Source: thesis 7.6.7.1 and Appendix B.7.1.1 (FRAME_FLEX.DAT), fig. 7.17 (N, m, kg, s).
# A 5 m x 3 m portal, fixed bases; columns I-section flanges 350 x 25, web 350 x 15; beam
# flanges 200 x 25, web 500 x 15; E = 210e9 N/m2 (the members stay elastic here: one quartic
# element per member; the elasto-plastic version, thesis 7.6.7.2, is
# configs/dynamic/joint_frame_spread.yaml). Lumped masses of 300 t at the beam ends, their
# weight 2.943e6 N applied first and held. The beam meets the columns through joint elements
# (B.7: nodes 2-5 and 3-6, stiff axial and shear, 1e12). Their moment-rotation curve is "type 2" in FRAME_FLEX.DAT, with
# constants 1e8, 0.1, 5e5, 1.0, 1e6 that the thesis does not define (5.3.1 describes only
# types 1 and 3) and fig. 7.17.b is not legible; this file reads them as a symmetric
# trilinear asymmetric_cyclic curve: k1 = 1e8 Nm/rad up to 5e5 Nm, then k2 = 0.1 k1 up to
# 1e6 Nm, then k3 = 1e6 Nm/rad. The rigid case is the same file with the joints removed and
# the beam on nodes 2-3 (tests/integration/test_joint.cpp builds it).
# Ground motion: the thesis's San Salvador 1986 record is not public; the El Centro 1940 N-S
# record at 50 % (as the thesis scales its record) is used, Newmark (0.25, 0.5), dt = 0.02 s,
# to t = 5 s as in the thesis.
# Modes (chord eigen without loads; the test checks them against an independent condensed
# stiffness to 1e-4): T1 = 0.5420 s rigid, 0.6498 s with the joints (k1 = 1e8 Nm/rad): the
# joints lengthen the period by 20 %.
dimension: 2
materials:
  steel: {type: elastic, E: 210.0e9, nu: 0.3}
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
  - {id: 1, type: quartic, section: column, nodes: [1, 2]}
  - {id: 2, type: quartic, section: beam, nodes: [5, 6]}
  - {id: 3, type: quartic, section: column, nodes: [4, 3]}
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
