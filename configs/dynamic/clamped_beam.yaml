title: Clamped beam under a central step load, half span (thesis 6.5.2)
# Mondkar & Powell (1977) clamped-clamped beam (fig. 6.5.a), in lb, in and s: span 20 in,
# rectangular 1 x 1/8 in section, E = 30e6 psi, mass density 2.5e-4 lb s^2/in^4, a step load of
# 640 lb at mid-span; Newmark (0.25, 0.5), dt = 50 microseconds. The scan of fig. 6.5.a is
# barely legible: these are the problem's data as published (Mondkar & Powell 1977; also Bathe,
# Ramm & Wilson 1975), consistent with what can be read (1/8 in depth, 640 lb, 10 in half span).
# Half the span by symmetry (the thesis's first case): 5 quartic elements of 2 in and a lumped
# mass at each free node, rho A Le = 2.5e-4 x 0.125 x 2 = 6.25e-5 lb s^2/in (half at the
# mid-span node); at mid-span ux and rz are restrained and half the load, 320 lb, is applied.
# The step is ramped over the first time step (the kernel starts from rest with zero
# acceleration). Membrane action governs: the linear (small-deflection) peak would be about
# 2 x PL^3/(192 EI) = 10.9 in; the thesis and Mondkar & Powell reach below 1 in (fig. 6.5.b).
dimension: 2
materials:
  steel: {type: elastic, E: 30.0e6, nu: 0.3}
sections:
  strip: {type: rectangular, material: steel, width: 1.0, depth: 0.125}
nodes:
  1: [0, 0]
  2: [2, 0]
  3: [4, 0]
  4: [6, 0]
  5: [8, 0]
  6: [10, 0]
elements:
  - {type: quartic, section: strip, connect: [[1, 2], [2, 3], [3, 4], [4, 5], [5, 6]]}
  - {type: lumped_mass, node: 2, mass: 6.25e-5}
  - {type: lumped_mass, node: 3, mass: 6.25e-5}
  - {type: lumped_mass, node: 4, mass: 6.25e-5}
  - {type: lumped_mass, node: 5, mass: 6.25e-5}
  - {type: lumped_mass, node: 6, mass: 3.125e-5}
restraints:
  - {node: 1, dofs: all}
  - {node: 6, dofs: [ux, rz]}
loads:
  varying:
    - {node: 6, dof: uy, force: -320.0, curve: step}
analysis:
  type: dynamic
  integrator: {type: newmark, beta: 0.25, gamma: 0.5}
  curves:
    step: {points: [[0, 0], [5.0e-5, 1], [1, 1]]}
  stages:
    - {end: 5.0e-3, steps: 100}
  solution:
    reference: {force: 320.0, moment: 3200.0}
output:
  track:
    - {node: 6, dof: uy}
    - {node: 4, dof: uy}
    - {velocity: {node: 6, dof: uy}}
    - {reaction: {node: 1, dof: ux}}
