title: Elastic framed dome under a harmonic crown load, 5 % damping (thesis 7.6.5, Appendix B.6.1)
# DOM_DMP.DAT geometry and masses: 18 members, one 3D quartic element each (6 legs from the
# fixed base ring, radius 24.38 m, to the upper ring, radius 12.57 m at z = 4.55 m; 6 ring
# members; 6 members from the upper ring to the crown at z = 6.1 m), rectangular 0.76 x 1.22 m
# (depth 1.22 m in the vertical plane of each member), E = 2.069e10 N/m^2 (the scan's second
# material property, 2e8, is a yield stress the elastic quartic does not use; the shear modulus
# is not given: nu = 0.3). Lumped masses 56145.3 kg at nodes 7-12 and 84550.9 kg at the crown
# (node 13), no rotary inertia; members massless. The orientation nodes 14-16 are the thesis's
# non-structural nodes.
# Damping (DOM_DMP.DAT): translational dashpots proportional to the masses, c = 2 xi omega M
# with xi = 5 % at the first axisymmetric mode (thesis: T = 0.155 s; 226827 / 56145.3 = 4.040 =
# 2 x 0.05 x 40.40 rad/s): 226827 N s/m at nodes 7-12, 341586 N s/m at the crown.
# Load: -6.88e7 sin(41.88 t) N vertically at the crown (the thesis gives it as a 200-point
# curve at the step times); Newmark (0.25, 0.5), 200 steps to 0.5 s; solution settings of the
# data file (10 iterations, 5 reformations, step reduction 5, divergence check after 5,
# tolerance 1e-6 on a force norm with references 1e8 N and 1e8 N m, max norm 1000).
# Thesis: fig. 7.15.c (crown displacement history).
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
  # dashpots on the translations (rotations undamped)
  - {type: dashpot, node: 7, c: [226827, 226827, 226827]}
  - {type: dashpot, node: 8, c: [226827, 226827, 226827]}
  - {type: dashpot, node: 9, c: [226827, 226827, 226827]}
  - {type: dashpot, node: 10, c: [226827, 226827, 226827]}
  - {type: dashpot, node: 11, c: [226827, 226827, 226827]}
  - {type: dashpot, node: 12, c: [226827, 226827, 226827]}
  - {type: dashpot, node: 13, c: [341586, 341586, 341586]}
restraints:
  - {nodes: [1, 2, 3, 4, 5, 6], dofs: all}
loads:
  varying:
    - {node: 13, dof: uz, force: -6.88e7, curve: harmonic}
analysis:
  type: dynamic
  integrator: {type: newmark, beta: 0.25, gamma: 0.5}
  curves:
    harmonic: {sine: {omega: 41.88}}
  stages:
    - {end: 0.5, steps: 200}
  solution:
    iterations: 10
    reformations: 5
    step_reduction: 5
    divergence_check_after: 5
    tolerance: 1.0e-6
    norm: force
    reference: {force: 1.0e8, moment: 1.0e8}
    max_norm: 1000.0
output:
  track:
    - {node: 13, dof: uz}
    - {node: 7, dof: uz}
    - {node: 7, dof: ux}
    - {velocity: {node: 13, dof: uz}}
    - {reaction: {node: 1, dof: uz}}
