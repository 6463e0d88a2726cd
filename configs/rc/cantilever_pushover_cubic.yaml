title: RC cantilever column pushover with P-delta, 20 cubic elements (reference mesh)
# The column of cantilever_column_cyclic.yaml (400 x 400 mm, shear span 1600 mm, 8 bars of
# 20 mm, cover Kent-Scott-Park, core Mander, bars Menegotto-Pinto; units N, mm) pushed
# monotonically to 60 mm (3.75 % drift) under the constant axial load P = 480 kN, with P-delta
# (chord's elements are geometrically nonlinear). The reference mesh: 20 cubic elements of 80 mm (each
# Gauss section the fibres of the section). Finer meshes give the same peak (16: 155.07 kN,
# 24: 156.32, 32: 156.10 kN up to where they stop) but localize the softening of the crushed
# concrete in the base element and stop at its snap-back (37 to 44 mm).
# The pair (cantilever_pushover_spread.yaml, cantilever_pushover_cubic.yaml) checks
# quartic_spread against a fine cubic mesh (tests/integration/test_rc_sections.cpp).
# Measured (docs/sections.md): peak lateral load 155.49 kN at 34.4 mm; 119.8 kN
# at 60 mm (P-delta and crushing).
dimension: 2
materials:
  cover: {type: concrete, fc: -30, eps_c0: -0.002, eps_cu: -0.0035}
  core: {type: confined_concrete, fc: -30, Ec: 27400, fcc: -39, eps_cu: -0.015}
  rebar: {type: menegotto_pinto, fy: 420, E: 200000, b: 0.01}
sections:
  column: {type: rc_rectangular, width: 400, depth: 400, cover: 40, core_material: core,
           cover_material: cover, steel: rebar, top: {bars: 3, diameter: 20},
           bottom: {bars: 3, diameter: 20}, sides: {bars: 1, diameter: 20},
           core_divisions: [20, 1], cover_divisions: 2}
nodes:
  1: [0, 0]
  2: [0, 80]
  3: [0, 160]
  4: [0, 240]
  5: [0, 320]
  6: [0, 400]
  7: [0, 480]
  8: [0, 560]
  9: [0, 640]
  10: [0, 720]
  11: [0, 800]
  12: [0, 880]
  13: [0, 960]
  14: [0, 1040]
  15: [0, 1120]
  16: [0, 1200]
  17: [0, 1280]
  18: [0, 1360]
  19: [0, 1440]
  20: [0, 1520]
  21: [0, 1600]
elements:
  - {type: cubic, section: column, connect: [[1, 2], [2, 3], [3, 4], [4, 5], [5, 6], [6, 7], [7, 8], [8, 9], [9, 10], [10, 11], [11, 12], [12, 13], [13, 14], [14, 15], [15, 16], [16, 17], [17, 18], [18, 19], [19, 20], [20, 21]]}
restraints:
  - {node: 1, dofs: all}
loads:
  initial:
    - {node: 21, dof: uy, force: -480000.0}   # held throughout
  reference:
    - {node: 21, dof: ux, force: 1000.0}      # load factor = lateral load in kN
analysis:
  type: static
  phases:
    - {control: displacement, node: 21, dof: ux, increment: 0.8, steps: 75}
  solution:
    iterations: 40
    divergence_check_after: 40
    tolerance: 1.0e-7
    reference: {force: 10000.0, moment: 1.0e7}
output:
  track:
    - {node: 21, dof: ux}
    - {reaction: {node: 1, dof: ux}}
    - {reaction: {node: 1, dof: rz}}
