title: Elastic portal frame with Rayleigh damping under a step support acceleration (thesis 6.5.3, case 2)
# Fig. 6.6.a: beam 5 m with a distributed mass of 1000 kg/m (rectangular 75 x 150 mm), two
# massless columns 3 m high (100 x 100 mm), fixed bases, E = 210 GPa. The column height is not
# legible in the thesis scan: 3 m is the height that gives the figure's first circular
# frequency (chord eigen: omega1 = 15.465 rad/s, thesis 15.47; T1 = 0.406 s).
# Case 2, support excitation: a step ground acceleration of 6 m/s^2 at both bases (ramped over
# the first time step), the equivalent of case 1's 30 kN (total mass 5000 kg x 6 m/s^2). The
# bases accelerate towards -x, so the beam drifts towards +x relative to them, as in case 1.
# chord's formulation is absolute: the drift is node2.ux - node1.ux (both tracked).
# Damping 5 % of critical at omega1 = 15.47 rad/s by Rayleigh elements (eq. 6.19):
#   stiffness-proportional (this file): a1 = 0, a2 = 2 xi / omega1 = 0.0064641 s, on every member;
#   mass-proportional variant:          a1 = 2 xi omega1 = 1.547 1/s, a2 = 0, on the massive beam
#     (swap the comment marks of the three rayleigh lines below).
# The thesis (fig. 6.6.d): stiffness-proportional damping gives case 1's drift history (K times a
# rigid-body motion is zero); mass-proportional damping also damps the rigid-body velocity of
# the whole frame (here -6 t m/s), whose damping force a1 m v pushes the drift ever further
# from the static value: it does not settle.
dimension: 2
materials:
  steel: {type: elastic, E: 210.0e9}
sections:
  column: {type: rectangular, material: steel, width: 0.1, depth: 0.1}
  beam: {type: rectangular, material: steel, width: 0.075, depth: 0.15}
nodes:
  1: [0, 0]
  2: [0, 3]
  3: [2.5, 3]
  4: [5, 3]
  5: [5, 0]
elements:
  - {type: quartic, section: column, connect: [[1, 2], [5, 4]]}
  - {type: quartic, section: beam, connect: [[2, 3], [3, 4]]}
  - {type: cubic_mass, mass_per_length: 1000, connect: [[2, 3], [3, 4]]}
  # Rayleigh damping (5 % at omega1 = 15.47 rad/s)
  - {type: rayleigh, section: column, a2: 0.0064641, connect: [[1, 2], [5, 4]]}
  - {type: rayleigh, section: beam, a2: 0.0064641, connect: [[2, 3], [3, 4]]}
  # - {type: rayleigh, mass_per_length: 1000, a1: 1.547, connect: [[2, 3], [3, 4]]}
restraints:
  - {nodes: [1, 5], dofs: all}
loads:
  varying:
    - {nodes: [1, 5], dof: ux, acceleration: -6.0, curve: step}
analysis:
  type: dynamic
  integrator: {type: newmark, beta: 0.25, gamma: 0.5}
  curves:
    step: {points: [[0, 0], [0.005, 1], [100, 1]]}
  stages:
    - {end: 10.0, steps: 2000}
  solution:
    reference: {force: 15000.0, moment: 45000.0}
output:
  track:
    - {node: 2, dof: ux}
    - {node: 4, dof: ux}
    - {node: 1, dof: ux}
    - {velocity: {node: 2, dof: ux}}
    - {velocity: {node: 1, dof: ux}}
    - {acceleration: {node: 1, dof: ux}}
    - {reaction: {node: 1, dof: ux}}
    - {reaction: {node: 5, dof: ux}}
