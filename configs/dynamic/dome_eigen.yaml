title: Elastic framed dome, vibration modes (thesis 7.6.5, Appendix B.6)
# DOM_DMP.DAT geometry and masses: 18 members, one 3D quartic element each (6 legs from the
# fixed base ring, radius 24.38 m, to the upper ring, radius 12.57 m at z = 4.55 m; 6 ring
# members; 6 members from the upper ring to the crown at z = 6.1 m), rectangular 0.76 x 1.22 m
# (depth 1.22 m in the vertical plane of each member), E = 2.069e10 N/m^2 (the scan's second
# material property, 2e8, is a yield stress the elastic quartic does not use; the shear modulus
# is not given: nu = 0.3). Lumped masses 56145.3 kg at nodes 7-12 and 84550.9 kg at the crown
# (node 13), no rotary inertia; members massless. The orientation nodes 14-16 are the thesis's
# non-structural nodes.
# Thesis (7.6.5): first period T1 = 0.155 s (the dashpots of dome_dynamic.yaml give 5 % of
# critical at omega = 2 pi / 0.1555 s: c = 2 xi omega M). chord finds that period for the
# axisymmetric mode the crown load excites, mode 6 (T = 0.1554 s, crown uz largest), with the
# antisymmetric pair of modes 4-5 at 0.1556 s; lower come a twisting mode (1, T = 0.469 s: the
# upper ring turning about the vertical axis) and a swaying pair (2-3, T = 0.355 s), which the
# crown load does not excite. Hence modes: 6.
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
  13: [0.0, 0.0, 6.1]
  14: [6.285, 10.885, 6.1]    # orientation only
  15: [-12.57, 0.0, 6.1]      # orientation only
  16: [6.285, -10.885, 6.1]   # orientation only
elements:
  # legs: base ring -> upper ring, local y towards the crown
  - {id: 1, type: quartic, section: member, nodes: [1, 7], orient_node: 13}
  - {id: 2, type: quartic, section: member, nodes: [2, 8], orient_node: 13}
  - {id: 3, type: quartic, section: member, nodes: [3, 9], orient_node: 13}
  - {id: 4, type: quartic, section: member, nodes: [4, 10], orient_node: 13}
  - {id: 5, type: quartic, section: member, nodes: [5, 11], orient_node: 13}
  - {id: 6, type: quartic, section: member, nodes: [6, 12], orient_node: 13}
  # upper ring
  - {id: 7, type: quartic, section: member, nodes: [7, 8], orient_node: 14}
  - {id: 8, type: quartic, section: member, nodes: [8, 9], orient_node: 14}
  - {id: 9, type: quartic, section: member, nodes: [9, 10], orient_node: 15}
  - {id: 10, type: quartic, section: member, nodes: [10, 11], orient_node: 15}
  - {id: 11, type: quartic, section: member, nodes: [11, 12], orient_node: 16}
  - {id: 12, type: quartic, section: member, nodes: [12, 7], orient_node: 16}
  # upper ring -> crown, local y towards the base node below
  - {id: 13, type: quartic, section: member, nodes: [7, 13], orient_node: 1}
  - {id: 14, type: quartic, section: member, nodes: [8, 13], orient_node: 2}
  - {id: 15, type: quartic, section: member, nodes: [9, 13], orient_node: 3}
  - {id: 16, type: quartic, section: member, nodes: [10, 13], orient_node: 4}
  - {id: 17, type: quartic, section: member, nodes: [11, 13], orient_node: 5}
  - {id: 18, type: quartic, section: member, nodes: [12, 13], orient_node: 6}
  # lumped masses
  - {type: lumped_mass, node: 7, mass: 56145.3}
  - {type: lumped_mass, node: 8, mass: 56145.3}
  - {type: lumped_mass, node: 9, mass: 56145.3}
  - {type: lumped_mass, node: 10, mass: 56145.3}
  - {type: lumped_mass, node: 11, mass: 56145.3}
  - {type: lumped_mass, node: 12, mass: 56145.3}
  - {type: lumped_mass, node: 13, mass: 84550.9}
restraints:
  - {nodes: [1, 2, 3, 4, 5, 6], dofs: all}
analysis:
  type: eigen
  modes: 6
