title: Cantilever with tip mass under a harmonic tip force (thesis 6.5.1)
# L = 3 m, 0.1 x 0.1 m section, E = 210 GPa, massless member with M = 1000 kg at the tip,
# P = P' sin(10 t) with P' = 1 kN, Newmark (0.25, 0.5), dt = 0.009 s; no damping.
# Linear SDOF theory: k = 3EI/L^3 = 194444 N/m, omega = sqrt(k/M) = 13.944 rad/s; from rest
# u(t) = (P'/k) / (1 - r^2) (sin 10t - r sin omega t), r = 10/omega.
dimension: 2
materials:
  steel: {type: elastic, E: 210.0e9}
sections:
  square: {type: rectangular, material: steel, width: 0.1, depth: 0.1}
nodes:
  1: [0, 0]
  2: [3, 0]
elements:
  - {id: 1, type: quartic, section: square, nodes: [1, 2]}
  - {id: 2, type: lumped_mass, node: 2, mass: 1000}
restraints:
  - {node: 1, dofs: all}
loads:
  varying:
    - {node: 2, dof: uy, force: 1000.0, curve: harmonic}
analysis:
  type: dynamic
  integrator: {type: newmark, beta: 0.25, gamma: 0.5}
  curves:
    harmonic: {sine: {omega: 10.0}}
  stages:
    - {end: 9.0, steps: 1000}
output:
  track:
    - {node: 2, dof: uy}
    - {velocity: {node: 2, dof: uy}}
