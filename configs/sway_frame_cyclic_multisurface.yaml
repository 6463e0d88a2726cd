title: Sway frame under constant-amplitude displacement cycling, cubic elements (multisurface)
# Source: thesis 4.3.3, fig. 4.12 (units N, mm). The OCR of fig. 4.12.a keeps "5000", "200",
# "350", "15", "Beam", "Columns" and nothing else legible; the data below are a reconstruction:
# a fixed-base portal of span 5000 and height 3500, beam and columns the same I-section
# (flange 200 x 15, overall depth 350, web 10 thick), bending about the strong axis in the
# frame plane; 8 cubic elements per member, 20 monitoring points per Gauss section (2D layers:
# one per flange, 18 in the web). The beam-level node 9 is moved horizontally by
# +-100 mm (constant amplitude; fig. 4.12.b spans about +-0.15 m) in a static time history:
# a quarter cycle to +100, then three full cycles +100 -> -100 -> +100 (t = 1..5, 5..9,
# 9..13), 25 steps per 100 mm. The sway force is the reaction at node 9.
# Material: the Petersson-Popov multisurface model with the section 4.3.1 curves (the
# material's defaults, after fig. 4.10.a-c). The thesis reports stiffness degradation as
# plasticity accumulates and a CPU time about twice that of the bilinear model
# (sway_frame_cyclic.yaml, same frame and loading).
dimension: 2
materials:
  steel: {type: multisurface, E: 210000}
sections:
  member: {type: i_section, material: steel, flange_width: 200, flange_thickness: 15,
           web_depth: 320, web_thickness: 10}
nodes:
  1: [0, 0]
  2: [0, 437.5]
  3: [0, 875]
  4: [0, 1312.5]
  5: [0, 1750]
  6: [0, 2187.5]
  7: [0, 2625]
  8: [0, 3062.5]
  9: [0, 3500]
  10: [625, 3500]
  11: [1250, 3500]
  12: [1875, 3500]
  13: [2500, 3500]
  14: [3125, 3500]
  15: [3750, 3500]
  16: [4375, 3500]
  17: [5000, 3500]
  18: [5000, 3062.5]
  19: [5000, 2625]
  20: [5000, 2187.5]
  21: [5000, 1750]
  22: [5000, 1312.5]
  23: [5000, 875]
  24: [5000, 437.5]
  25: [5000, 0]
elements:
  - {type: cubic, section: member, monitoring_points: 20, connect: [[1, 2], [2, 3], [3, 4], [4, 5], [5, 6], [6, 7], [7, 8], [8, 9]]}   # left column
  - {type: cubic, section: member, monitoring_points: 20, connect: [[9, 10], [10, 11], [11, 12], [12, 13], [13, 14], [14, 15], [15, 16], [16, 17]]}   # beam
  - {type: cubic, section: member, monitoring_points: 20, connect: [[17, 18], [18, 19], [19, 20], [20, 21], [21, 22], [22, 23], [23, 24], [24, 25]]}   # right column
restraints:
  - {nodes: [1, 25], dofs: all}
  - {node: 9, dofs: [ux]}          # prescribed sway displacement
loads:
  varying:
    - {node: 9, dof: ux, displacement: 100.0, curve: cycles}
analysis:
  type: time_history
  curves:
    cycles: {points: [[0, 0], [1, 1], [3, -1], [5, 1], [7, -1], [9, 1], [11, -1], [13, 1]]}
  stages:
    - {end: 13.0, steps: 325}
  solution:
    iterations: 30
    divergence_check_after: 30   # yield fronts crossing monitoring points make the norm jump
    tolerance: 1.0e-8
    reference: {force: 1000.0, moment: 1.0e6}
output:
  track:
    - {node: 9, dof: ux}
    - {reaction: {node: 9, dof: ux}}
