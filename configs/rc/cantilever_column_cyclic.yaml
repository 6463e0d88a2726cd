title: RC cantilever column, constant axial load and cyclic lateral displacement (fibre section)
# The classic column test set-up (e.g. the cantilever specimens of the PEER structural
# performance database): a column fixed at its foundation, a constant axial load at the top,
# and a lateral displacement cycled at the top with growing amplitude. Representative
# specimen (dimensions chosen here, not a particular test): 400 x 400 mm, shear span 1600 mm,
# cover 40 mm to the bar centres, 8 bars of 20 mm (3 top, 3 bottom, 1 on each side face),
# axial load P = 0.1 fc Ag = 480 kN. Cover concrete Kent-Scott-Park (fc = 30 MPa), core
# Mander confined concrete (fcc = 39 MPa, eps_cu = 0.015), bars Menegotto-Pinto (fy = 420
# MPa, b = 0.01, R0 = 20, cR1 = 0.925, cR2 = 0.15). Units: N, mm.
# Drift cycles: one full cycle each at 0.5, 1, 2 and 3 % (8, 16, 32, 48 mm). Mesh: 8 cubic
# elements (the fibres are the monitoring points: 2D layers of core,
# cover and bars, each with its own material).
# Drift by displacement control of the top (0.8 mm per step; the lateral load is the load
# factor in kN), so that the softening after the cover crushes can be followed.
# Checks (tests/integration/test_rc_sections.cpp): statics with P-delta at every step, base
# moment = H (L + v) + P u. Measured (docs/sections.md): peak lateral load +162.3 kN at
# +12.8 mm and -156.1 kN at -12.8 mm (base moment 266 kN m: H L 260 + P u 6), then the cover
# crushes and the load settles near 150 kN; pinched loops with stiffness degradation (plot
# docs/images/rc_column_hysteresis.png).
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
  2: [0, 200]
  3: [0, 400]
  4: [0, 600]
  5: [0, 800]
  6: [0, 1000]
  7: [0, 1200]
  8: [0, 1400]
  9: [0, 1600]
elements:
  - {type: cubic, section: column, connect: [[1, 2], [2, 3], [3, 4], [4, 5], [5, 6], [6, 7], [7, 8], [8, 9]]}
restraints:
  - {node: 1, dofs: all}
loads:
  initial:
    - {node: 9, dof: uy, force: -480000.0}   # held throughout
  reference:
    - {node: 9, dof: ux, force: 1000.0}      # load factor = lateral load in kN
analysis:
  type: static
  phases:   # displacement control of the top, 0.8 mm per step
    - {control: displacement, node: 9, dof: ux, increment: 0.8, steps: 10}
    - {control: displacement, node: 9, dof: ux, increment: -0.8, steps: 20}
    - {control: displacement, node: 9, dof: ux, increment: 0.8, steps: 30}
    - {control: displacement, node: 9, dof: ux, increment: -0.8, steps: 40}
    - {control: displacement, node: 9, dof: ux, increment: 0.8, steps: 60}
    - {control: displacement, node: 9, dof: ux, increment: -0.8, steps: 80}
    - {control: displacement, node: 9, dof: ux, increment: 0.8, steps: 100}
    - {control: displacement, node: 9, dof: ux, increment: -0.8, steps: 120}
    - {control: displacement, node: 9, dof: ux, increment: 0.8, steps: 60}
  solution:
    # Refined solves: unrefined, the path parts from the refined one at -20.8 mm (step 229
    # finds another equilibrium), the next step's Newton iterations cycle at every reduction
    # level, phase 6 is cut short and the later drifts miss their targets (59.2 mm against
    # 48; docs/performance.md, "Cost of the refinement").
    refine_solves: true
    iterations: 40
    divergence_check_after: 40
    tolerance: 1.0e-7
    reference: {force: 10000.0, moment: 1.0e7}
output:
  track:
    - {node: 9, dof: ux}
    - {node: 9, dof: uy}
    - {reaction: {node: 1, dof: ux}}
    - {reaction: {node: 1, dof: rz}}
