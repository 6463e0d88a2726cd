title: Shallow four-bar space truss, snap-through of the apex, pin-jointed quartic members
# A pin-jointed space truss with a closed-form large-displacement answer (no thesis data):
# four identical bars from supports at distance a = 1000 mm on the +-x and +-y axes (z = 0)
# to an apex at height h = 200 mm above the centre; vertical load P at the apex (down),
# followed by apex displacement control through the snap-through to w = 2h (the mirror image
# of the start). Units N, mm.
# Bars: one quartic element each, E = 200000, A = 100 (EA = 2e7 N), I = 1e6, J = 2e6 (a
# tube: the pin-ended Euler load pi^2 EI/L0^2 = 1.9e6 N is 4.9 times the largest bar force,
# 3.88e5 N at the flat position).
# Pin joints: each bar ends at its own apex node (5-8, coincident; the load acts at 5), tied
# to node 5 in translation only by stiff springs (k = 1e10 N/mm: a slip below 1e-5 mm), so
# no moment passes between bars at the apex. Supports restrain the translations and the
# rotation about the bar's radial axis (rx for the bars along x, ry for those along y): that
# only stops the bar spinning about its own axis (a mechanism otherwise); its bending
# rotations at both ends stay free. The bars therefore stay straight: the quartic's strain is
# its chord elongation Delta/L0 (eq. 2.20, no bowing).
# Closed form (symmetric path, apex deflection w downwards): bar length L0 = sqrt(a^2 + h^2),
# L(w) = sqrt(a^2 + (h - w)^2), bar force F = EA (L - L0)/L0; vertical equilibrium at the apex
#   P(w) = 4 EA (L0 - L)(h - w)/(L0 L)      (P positive downwards),
# zero at w = 0, h and 2h; dP/dw = 0 at L^3 = L0 a^2: limit loads +-118420.7 N at w = 85.2856
# and 2h - 85.2856 mm. The load factor is P in kN (nominal load 1000 N down).
dimension: 3
sections:
  bar: {type: elastic, E: 200000, nu: 0.3, A: 100, Iz: 1.0e6, Iy: 1.0e6, J: 2.0e6}
nodes:
  1: [1000.0, 0.0, 0.0]
  2: [0.0, 1000.0, 0.0]
  3: [-1000.0, 0.0, 0.0]
  4: [0.0, -1000.0, 0.0]
  5: [0.0, 0.0, 200.0]
  6: [0.0, 0.0, 200.0]
  7: [0.0, 0.0, 200.0]
  8: [0.0, 0.0, 200.0]
elements:
  - {id: 1, type: quartic, section: bar, nodes: [1, 5]}
  - {id: 2, type: quartic, section: bar, nodes: [2, 6]}
  - {id: 3, type: quartic, section: bar, nodes: [3, 7]}
  - {id: 4, type: quartic, section: bar, nodes: [4, 8]}
  - {type: spring, connect: [[5, 6], [5, 7], [5, 8]], k: [1.0e10, 1.0e10, 1.0e10, 0, 0, 0]}
restraints:
  - {nodes: [1, 3], dofs: [ux, uy, uz, rx]}
  - {nodes: [2, 4], dofs: [ux, uy, uz, ry]}
loads:
  reference:
    - {node: 5, dof: uz, force: -1000.0}
analysis:
  type: static
  phases:
    - {control: displacement, node: 5, dof: uz, increment: -10.0, steps: 40}
  solution:
    iterations: 20
    tolerance: 1.0e-6
    reference: {force: 1000.0, moment: 1.0e6}
output:
  track:
    - {node: 5, dof: uz}
    - {node: 5, dof: ux}
    - {node: 5, dof: uy}
    - {reaction: {node: 1, dof: ux}}
    - {reaction: {node: 1, dof: uz}}
