title: Elastic space dome (Remseth 1979), 18 quartic elements, static crown load
# Source: thesis 7.6.5, fig. 7.15 and Appendix B.6 (DOM_DMP.DAT, the dynamic run: its model,
# without the masses, dashpots and harmonic load). Units N, m.
# Data (Appendix B.6.1.1): material 1 elastic E = 0.2069e11 N/m2 (fig. 7.15.a: E = 20690 MN/m2,
# nu = 0.3); section type 1 (rectangular) 0.76 x 1.22: width 0.76 along local z, depth 1.22
# along local y (the order of the thesis's rectangular data, as Lee's frame 3 x 2); element
# type 33 (3D quartic elastic), one element per member.
# Nodes 1-6: supports on a circle of radius 24.38 at z = 0 (restrained in all six freedoms,
# the 36 restraints of B.6); 7-12: ring of radius 12.57 at z = 4.55; 13: crown at z = 6.10.
# Nodes 14-16 (z = 6.10 above nodes 8, 10, 12) are the thesis's non-structural nodes that
# orient the ring members. Element connectivity (NODE1 NODE2 NODE3 = orientation node), read
# from the OCR: members 1-6 support -> ring (i, i+6) oriented by the crown 13; members 7-12
# ring members oriented by the node above one of their ends (14, 15, 16); members 13-18
# ring -> crown oriented by the support below. So every member has local y in the vertical
# plane through it (a meridian plane for 1-6, 13-18) and bends with its 1.22 depth there.
# Load: a vertical crown load at node 13 (the dynamic run's load there is -68.8 MN x curve).
# Analysis: crown displacement control, 0.05 m per step to 2.5 m (fig. 7.15.b's range).
# Reference: fig. 7.15.b (crown load against crown displacement, 0 to 2.5 m; ADAPTIC with one
# quartic per member agrees with Kondoh et al 1986). The OCR keeps no curve values and only
# the vertical axis ticks 0 to 0.8 (in units the OCR lost: 0.8 x 1e8 N = 80 MN is consistent
# with the 68.8 MN dynamic amplitude); chord's numbers are in docs/space-frames.md.
dimension: 3
materials:
  concrete: {type: elastic, E: 2.069e10, nu: 0.3}
sections:
  member: {type: rectangular, material: concrete, width: 0.76, depth: 1.22}
nodes:
  1: [24.38, 0.0, 0.0]
  2: [12.19, 21.115, 0.0]
  3: [-12.19, 21.115, 0.0]
  4: [-24.38, 0.0, 0.0]
  5: [-12.19, -21.115, 0.0]
  6: [12.19, -21.115, 0.0]
  7: [12.57, 0.0, 4.55]
  8: [6.285, 10.885, 4.55]
  9: [-6.285, 10.885, 4.55]
  10: [-12.57, 0.0, 4.55]
  11: [-6.285, -10.885, 4.55]
  12: [6.285, -10.885, 4.55]
  13: [0.0, 0.0, 6.10]
  14: [6.285, 10.885, 6.10]
  15: [-12.57, 0.0, 6.10]
  16: [6.285, -10.885, 6.10]
elements:
  - {id: 1, type: quartic, section: member, nodes: [1, 7], orient_node: 13}
  - {id: 2, type: quartic, section: member, nodes: [2, 8], orient_node: 13}
  - {id: 3, type: quartic, section: member, nodes: [3, 9], orient_node: 13}
  - {id: 4, type: quartic, section: member, nodes: [4, 10], orient_node: 13}
  - {id: 5, type: quartic, section: member, nodes: [5, 11], orient_node: 13}
  - {id: 6, type: quartic, section: member, nodes: [6, 12], orient_node: 13}
  - {id: 7, type: quartic, section: member, nodes: [7, 8], orient_node: 14}
  - {id: 8, type: quartic, section: member, nodes: [8, 9], orient_node: 14}
  - {id: 9, type: quartic, section: member, nodes: [9, 10], orient_node: 15}
  - {id: 10, type: quartic, section: member, nodes: [10, 11], orient_node: 15}
  - {id: 11, type: quartic, section: member, nodes: [11, 12], orient_node: 16}
  - {id: 12, type: quartic, section: member, nodes: [12, 7], orient_node: 16}
  - {id: 13, type: quartic, section: member, nodes: [7, 13], orient_node: 1}
  - {id: 14, type: quartic, section: member, nodes: [8, 13], orient_node: 2}
  - {id: 15, type: quartic, section: member, nodes: [9, 13], orient_node: 3}
  - {id: 16, type: quartic, section: member, nodes: [10, 13], orient_node: 4}
  - {id: 17, type: quartic, section: member, nodes: [11, 13], orient_node: 5}
  - {id: 18, type: quartic, section: member, nodes: [12, 13], orient_node: 6}
restraints:
  - {nodes: [1, 2, 3, 4, 5, 6], dofs: all}
loads:
  reference:
    - {node: 13, dof: uz, force: -1.0e6}   # load factor = crown load in MN
analysis:
  type: static
  phases:
    - {control: displacement, node: 13, dof: uz, increment: -0.05, steps: 50}
  solution:
    iterations: 20
    tolerance: 1.0e-6
    reference: {force: 1.0e6, moment: 1.0e7}
output:
  track:
    - {node: 13, dof: uz}
    - {node: 7, dof: ux}
    - {node: 10, dof: ux}
    - {node: 7, dof: uz}
    - {reaction: {node: 1, dof: uz}}
