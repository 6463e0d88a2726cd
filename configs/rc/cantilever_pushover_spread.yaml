title: RC cantilever column pushover with P-delta, one quartic_spread element
# The column of cantilever_column_cyclic.yaml (400 x 400 mm, shear span 1600 mm, 8 bars of
# 20 mm, cover Kent-Scott-Park, core Mander, bars Menegotto-Pinto; units N, mm) pushed
# monotonically to 60 mm (3.75 % drift) under the constant axial load P = 480 kN, with P-delta
# (chord's elements are geometrically nonlinear). One quartic_spread element for the member: it starts
# as an elastic quartic and inserts cubic elements where a fibre first yields (bar fy,
# concrete cracking or 0.2 fc in compression; docs/sections.md); default subdivision pattern
# (10 potential cubics, the smallest 1/18 of the length at each end).
# The pair (cantilever_pushover_spread.yaml, cantilever_pushover_cubic.yaml) checks
# quartic_spread against a fine cubic mesh (tests/integration/test_rc_sections.cpp).
# Measured (docs/sections.md): peak lateral load 155.28 kN at 37.6 mm (0.13 % below the
# 20-element cubic mesh); final mesh 8 cubic elements over the lower half of the column and
# one elastic quartic_spread above; 121.3 kN at 60 mm.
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
  2: [0, 1600]
elements:
  - {id: 1, type: quartic_spread, section: column, nodes: [1, 2]}
restraints:
  - {node: 1, dofs: all}
loads:
  initial:
    - {node: 2, dof: uy, force: -480000.0}   # held throughout
  reference:
    - {node: 2, dof: ux, force: 1000.0}      # load factor = lateral load in kN
analysis:
  type: static
  phases:
    - {control: displacement, node: 2, dof: ux, increment: 0.8, steps: 75}
  solution:
    iterations: 40
    divergence_check_after: 40
    tolerance: 1.0e-7
    reference: {force: 10000.0, moment: 1.0e7}
output:
  track:
    - {node: 2, dof: ux}
    - {reaction: {node: 1, dof: ux}}
    - {reaction: {node: 1, dof: rz}}
