title: Cantilever under a cyclic end rotation, Menegotto-Pinto steel (uniform moment)
# A 200 mm cantilever of solid rectangular section 50 (width, z) x 100 (depth, y), four
# `cubic` elements, 20 monitoring layers. The tip rotation is prescribed (its translations
# free), so the member carries a uniform moment M and a uniform curvature kappa = rz/L: the
# tip reaction is the section's moment-curvature law, which test_cantilever_run.cpp checks
# against the layer sum of the closed-form Menegotto-Pinto branches (Filippou et al. 1983).
# Amplitude: 0.025 rad = kappa 1.25e-4 /mm = 5 yield curvatures (eps_y = 250/200000).
# Path: 0 -> +0.025 -> -0.025 -> +0.025 rad (t = 0..1, 1..3, 3..5), 25 steps per unit time.
dimension: 2
materials:
  steel: {type: menegotto_pinto, fy: 250, E: 200000, b: 0.01}
sections:
  bar: {type: rectangular, material: steel, width: 50, depth: 100}
nodes:
  1: [0, 0]
  2: [50, 0]
  3: [100, 0]
  4: [150, 0]
  5: [200, 0]
elements:
  - {type: cubic, section: bar, monitoring_points: 20, connect: [[1, 2], [2, 3], [3, 4], [4, 5]]}
restraints:
  - {node: 1, dofs: all}
  - {node: 5, dofs: [rz]}          # prescribed tip rotation
loads:
  varying:
    - {node: 5, dof: rz, displacement: 0.025, curve: cycles}
analysis:
  type: time_history
  curves:
    cycles: {points: [[0, 0], [1, 1], [3, -1], [5, 1]]}
  stages:
    - {end: 5.0, steps: 125}
  solution:
    iterations: 30
    divergence_check_after: 30
    tolerance: 1.0e-10
    reference: {force: 1000.0, moment: 1.0e6}
output:
  track:
    - {node: 5, dof: rz}
    - {reaction: {node: 5, dof: rz}}
