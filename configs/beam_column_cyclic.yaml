title: Fixed-ended tubular beam-column under cyclic axial displacement, cubic elements (multisurface)
# Source: thesis 4.3.2, fig. 4.11 (Mizuno et al. 1987; units N, mm). The OCR of fig. 4.11.a keeps
# a tube "114.3" with "4.3", two spans of 1910 mm, E = 210e3 N/mm2 and a cyclic stress-strain
# curve plotted to 300 N/mm2 over plastic strains 0..0.04; fig. 4.11.b plots the axial force
# against the axial displacement from -40 to +50 mm. Reconstruction: a circular hollow section
# 114.3 x 4.3 fixed at both ends, L = 2 x 1910 = 3820, 12 cubic elements with 24 ring points per
# Gauss section, an initial bow of L/1000 (half sine) to start buckling; the multisurface
# model with the cyclic curve from the start of the analysis, as the thesis does for the
# comparison with Mizuno (weighting w = 1 throughout; the curve points are read off the axis
# ranges, not the lost data). Loading: axial displacement of the right end in cycles of
# growing amplitude -10, +5, -20, +10, -40, +50 mm (static time history, 100 steps each).
dimension: 2
materials:
  steel:
    type: multisurface
    E: 210000
    virgin: [[0, 200], [0.002, 235], [0.005, 255], [0.01, 272], [0.02, 288], [0.03, 296], [0.04, 302]]
    cyclic: [[0, 200], [0.002, 235], [0.005, 255], [0.01, 272], [0.02, 288], [0.03, 296], [0.04, 302]]
    weighting: [[0, 1], [1, 1]]
sections:
  tube: {type: circular_hollow, material: steel, diameter: 114.3, thickness: 4.3}
nodes:
  1: [0, 0]
  2: [318.333, 0.988689]
  3: [636.667, 1.91]
  4: [955, 2.70115]
  5: [1273.33, 3.30822]
  6: [1591.67, 3.68984]
  7: [1910, 3.82]
  8: [2228.33, 3.68984]
  9: [2546.67, 3.30822]
  10: [2865, 2.70115]
  11: [3183.33, 1.91]
  12: [3501.67, 0.988689]
  13: [3820, 4.67815e-16]
elements:
  - {type: cubic, section: tube, monitoring_points: 24, connect: [[1, 2], [2, 3], [3, 4], [4, 5], [5, 6], [6, 7], [7, 8], [8, 9], [9, 10], [10, 11], [11, 12], [12, 13]]}
restraints:
  - {nodes: [1, 13], dofs: all}
loads:
  varying:
    - {node: 13, dof: ux, displacement: 1.0, curve: axial}
analysis:
  type: time_history
  curves:
    axial: {points: [[0, 0], [1, -10], [2, 5], [3, -20], [4, 10], [5, -40], [6, 50]]}
  stages:
    - {end: 6.0, steps: 600}
  solution:
    iterations: 30
    divergence_check_after: 30
    tolerance: 1.0e-8
    reference: {force: 100.0, moment: 1.0e5}
output:
  track:
    - {node: 13, dof: ux}           # axial displacement
    - {node: 7, dof: uy}          # mid-span deflection (buckling)
    - {reaction: {node: 13, dof: ux}}  # axial force
