title: Three-storey steel moment frame under the El Centro 1940 N-S record
# A 2D example of a building under a recorded ground motion (N, m, kg, s).
# Frame: two bays of 6 m, storeys of 4.0, 3.5 and 3.5 m, fixed bases; every member one elastic
# quartic element (geometric nonlinearity, P-delta included), E = 210 GPa; columns HEB 300-like
# (300 x 19 flanges, 262 x 11 web), beams IPE 400-like (180 x 13.5 flanges, 373 x 8.6 web).
# Masses lumped at the floor nodes (a quarter of a floor at each outer node, a half at the
# inner one): 48 t on the two lower floors, 36 t on the roof; their weights (g = 9.81) are
# applied first as initial loads and held.
# Modes (chord eigen, the same model without loads): T1 = 0.783 s, T2 = 0.240 s, T3 = 0.133 s.
# Damping: Rayleigh elements on every member, stiffness-proportional, a2 = 2 xi / omega1 with
# xi = 5 % at omega1 = 8.019 rad/s (xi = 16 % at mode 2, 30 % at mode 3). Stiffness-
# proportional, not mass-proportional: chord's ground motion is absolute (the supports move),
# and mass-proportional damping would also damp the rigid-body motion of the ground (thesis
# 6.5.3, configs/dynamic/rayleigh_frame_support.yaml).
# Ground motion: the El Centro N-S record (in g, 0.02 s) times 9.81 at the three bases in x;
# Newmark (0.25, 0.5), dt = 0.01 s to 30 s. The storey drifts are the floors' ux minus the
# ground's (node 1's ux, tracked). The members stay elastic: the forces they reach under this
# record are well beyond what such steel sections would carry without yielding.
dimension: 2
materials:
  steel: {type: elastic, E: 210.0e9, nu: 0.3}
sections:
  column: {type: i_section, material: steel, flange_width: 0.300, flange_thickness: 0.019,
           web_depth: 0.262, web_thickness: 0.011}
  beam: {type: i_section, material: steel, flange_width: 0.180, flange_thickness: 0.0135,
         web_depth: 0.373, web_thickness: 0.0086}
nodes:
  1: [0, 0]
  2: [6, 0]
  3: [12, 0]
  11: [0, 4.0]
  12: [6, 4.0]
  13: [12, 4.0]
  21: [0, 7.5]
  22: [6, 7.5]
  23: [12, 7.5]
  31: [0, 11.0]
  32: [6, 11.0]
  33: [12, 11.0]
elements:
  - {type: quartic, section: column, connect: [[1, 11], [2, 12], [3, 13], [11, 21], [12, 22],
                                               [13, 23], [21, 31], [22, 32], [23, 33]]}
  - {type: quartic, section: beam, connect: [[11, 12], [12, 13], [21, 22], [22, 23], [31, 32],
                                             [32, 33]]}
  - {type: lumped_mass, node: 11, mass: 12000}
  - {type: lumped_mass, node: 12, mass: 24000}
  - {type: lumped_mass, node: 13, mass: 12000}
  - {type: lumped_mass, node: 21, mass: 12000}
  - {type: lumped_mass, node: 22, mass: 24000}
  - {type: lumped_mass, node: 23, mass: 12000}
  - {type: lumped_mass, node: 31, mass: 9000}
  - {type: lumped_mass, node: 32, mass: 18000}
  - {type: lumped_mass, node: 33, mass: 9000}
  - {type: rayleigh, section: column, a2: 0.012469,
     connect: [[1, 11], [2, 12], [3, 13], [11, 21], [12, 22], [13, 23], [21, 31], [22, 32],
               [23, 33]]}
  - {type: rayleigh, section: beam, a2: 0.012469,
     connect: [[11, 12], [12, 13], [21, 22], [22, 23], [31, 32], [32, 33]]}
restraints:
  - {nodes: [1, 2, 3], dofs: all}
loads:
  initial:
    - {nodes: [11, 13, 21, 23], dof: uy, force: -117720.0}
    - {nodes: [12, 22], dof: uy, force: -235440.0}
    - {nodes: [31, 33], dof: uy, force: -88290.0}
    - {node: 32, dof: uy, force: -176580.0}
  varying:
    - {nodes: [1, 2, 3], dof: ux, acceleration: 1.0, curve: el_centro}
analysis:
  type: dynamic
  integrator: {type: newmark, beta: 0.25, gamma: 0.5}
  curves:
    el_centro: {file: ../ground-motions/elCentro-1940-NS.AT2, format: peer_at2, scale: 9.81}
  stages:
    - {end: 30.0, steps: 3000}
  solution:
    reference: {force: 1.0e5, moment: 1.0e5}
output:
  track:
    - {node: 1, dof: ux}
    - {node: 11, dof: ux}
    - {node: 21, dof: ux}
    - {node: 31, dof: ux}
    - {acceleration: {node: 1, dof: ux}}
    - {acceleration: {node: 31, dof: ux}}
    - {reaction: {node: 1, dof: ux}}
    - {reaction: {node: 2, dof: ux}}
    - {reaction: {node: 3, dof: ux}}
