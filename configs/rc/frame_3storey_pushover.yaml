title: Three-storey RC frame, pushover with P-delta (fibre sections, quartic_spread)
# A 2D reinforced-concrete moment frame of three storeys (N, mm, t, s): two bays of 6 m,
# storeys of 3.5 m, fixed bases; columns 400 x 400 (8 bars of 20 mm, as
# cantilever_column_cyclic.yaml), beams 300 x 500 (4 bars of 20 mm top, 3 bottom), cover
# 40 mm to the bar centres; cover concrete Kent-Scott-Park fc = 30 MPa, core Mander fcc = 39
# MPa, bars Menegotto-Pinto fy = 420 MPa. One quartic_spread element per member (15), each
# refining itself into cubic elements where a fibre first yields. Floor masses 36 t (roof 27
# t), lumped a quarter at the outer and a half at the inner nodes; their weights (g = 9.81
# m/s2) applied first as initial loads and held: the columns carry 88 to 353 kN
# (P/(fc Ag) up to 0.07). A representative frame (dimensions chosen here, not a test).
# Pushover: lateral loads in the ratio 1 : 2 : 3 at the floors (inverted triangle, at the
# left column nodes), the roof (node 31) driven to 210 mm (2 % roof drift) in 2 mm steps.
# Checks: base shear in equilibrium with the loads at every step (6 kN per unit load factor).
# Measured (docs/sections.md): peak base shear 345.5 kN (load factor 57.58) at 184 mm roof
# drift, 345.4 kN at 210 mm (P-delta); 111 cubic elements inserted in the 15 members.
dimension: 2
materials:
  cover: {type: concrete, fc: -30, eps_c0: -0.002, eps_cu: -0.0035}
  core: {type: confined_concrete, fc: -30, Ec: 27400, fcc: -39, eps_cu: -0.015}
  rebar: {type: menegotto_pinto, fy: 420, E: 200000, b: 0.01}
sections:
  column: {type: rc_rectangular, width: 400, depth: 400, cover: 40, core_material: core,
           cover_material: cover, steel: rebar, top: {bars: 3, diameter: 20},
           bottom: {bars: 3, diameter: 20}, sides: {bars: 1, diameter: 20},
           core_divisions: [16, 1], cover_divisions: 2}
  beam: {type: rc_rectangular, width: 300, depth: 500, cover: 40, core_material: core,
         cover_material: cover, steel: rebar, top: {bars: 4, diameter: 20},
         bottom: {bars: 3, diameter: 20}, core_divisions: [16, 1], cover_divisions: 2}
nodes:
  1: [0, 0]
  2: [6000, 0]
  3: [12000, 0]
  11: [0, 3500]
  12: [6000, 3500]
  13: [12000, 3500]
  21: [0, 7000]
  22: [6000, 7000]
  23: [12000, 7000]
  31: [0, 10500]
  32: [6000, 10500]
  33: [12000, 10500]
elements:
  - {type: quartic_spread, section: column, connect: [[1, 11], [2, 12], [3, 13], [11, 21], [12, 22],
                                                      [13, 23], [21, 31], [22, 32], [23, 33]]}
  - {type: quartic_spread, section: beam, connect: [[11, 12], [12, 13], [21, 22], [22, 23],
                                                    [31, 32], [32, 33]]}
restraints:
  - {nodes: [1, 2, 3], dofs: all}
loads:
  initial:
    - {nodes: [11, 13, 21, 23], dof: uy, force: -88290.0}
    - {nodes: [12, 22], dof: uy, force: -176580.0}
    - {nodes: [31, 33], dof: uy, force: -66217.5}
    - {node: 32, dof: uy, force: -132435.0}
  reference:   # load factor x 1 kN at each floor: base shear = 6 x load factor kN
    - {node: 11, dof: ux, force: 1000.0}
    - {node: 21, dof: ux, force: 2000.0}
    - {node: 31, dof: ux, force: 3000.0}
analysis:
  type: static
  phases:
    - {control: displacement, node: 31, dof: ux, increment: 2.0, steps: 105}
  solution:
    iterations: 40
    divergence_check_after: 40
    tolerance: 1.0e-7
    reference: {force: 10000.0, moment: 1.0e7}
output:
  track:
    - {node: 11, dof: ux}
    - {node: 21, dof: ux}
    - {node: 31, dof: ux}
    - {reaction: {node: 1, dof: ux}}
    - {reaction: {node: 2, dof: ux}}
    - {reaction: {node: 3, dof: ux}}
