title: Buckling of an imperfect truss, 2 quartic elements on the strut
# Source: thesis 2.4.3, fig. 2.17 (compared there with LUSAS and the theoretical buckling load).
# Data (fig. 2.17.a): EI = 3.5e6 N m2 and EA = 4.2e9 N for the members (a 0.2 x 0.1 m rectangle
# at E = 210 GPa, depth 0.1 m in the plane), a 5 m dimension, a horizontal force P, a parabolic
# imperfection of 1/500 of its length in the inclined compression member, modelled by
# 2 quartic elements. The OCR keeps no more of the figure, so the layout is reconstructed as
# the simplest pin-jointed truss it describes: a vertical tie 1-2 (5 m, pinned at node 1) and
# a 45 degree strut 3-2 (L = 5 sqrt 2 = 7.071 m, pinned at node 3) meeting at node 2, where P
# acts along +x; the strut then carries N = sqrt(2) P in compression and the tie P in tension.
# The joint at node 2 is a pin: the strut ends at node 5, coincident with node 2 and tied to
# it in ux and uy only (stiff springs, no rotational coupling). The imperfection puts the mid
# node 4 d0 = L/500 = 0.0141421 m off the chord (outwards) and gives each half the parabola's
# own offsets from its chord, [3 d0/16, d0/4, 3 d0/16] at its 0.25, 0.5, 0.75 points.
# Nominal load: the theoretical buckling load P_cr = pi^2 EI/(sqrt(2) L^2) = 488520.5 N,
# so the load factor is P/P_cr (fig. 2.17.b's vertical axis).
# Phase: displacement control of node 2 ux, 1 mm per step to 50 mm (fig. 2.17.b's range).
# Reference: second-order (amplification) theory of the pinned strut: the mid-span deflection
# from the chord is sum over odd n of a_n (-1)^((n-1)/2) / (1 - N/(n^2 N_cr)), a_n = 32 d0/(n pi)^3
# (the parabola's sine series), N_cr = pi^2 EI/L^2, checked for N/N_cr <= 0.9; N stays below
# N_cr and approaches it (load factor 0.961 at 50 mm).
dimension: 2
materials:
  steel: {type: elastic, E: 2.1e11, nu: 0.3}
sections:
  bar: {type: rectangular, material: steel, width: 0.2, depth: 0.1}
nodes:
  1: [0, 0]
  2: [0, 5]
  3: [5, 0]
  4: [2.5100000000, 2.5100000000]
  5: [0, 5]
elements:
  - {id: 1, type: quartic, section: bar, nodes: [1, 2]}
  - {id: 2, type: quartic, section: bar, nodes: [5, 4], imperfection: [0.0026516504, 0.0035355339, 0.0026516504]}
  - {id: 3, type: quartic, section: bar, nodes: [4, 3], imperfection: [0.0026516504, 0.0035355339, 0.0026516504]}
  - {id: 4, type: spring, nodes: [2, 5], k: [1.0e13, 1.0e13, 0.0]}   # the pin at node 2
restraints:
  - {nodes: [1, 3], dofs: [ux, uy]}
loads:
  reference:
    - {node: 2, dof: ux, force: 488520.494}
analysis:
  type: static
  phases:
    - {control: displacement, node: 2, dof: ux, increment: 0.001, steps: 50, sign: keep}
  solution:
    iterations: 10
    reformations: 10
    step_reduction: 5
    divergence_check_after: 6
    tolerance: 1.0e-8
    norm: force
    reference: {force: 488520.494, moment: 488520.494}
    max_norm: 1000.0
output:
  track:
    - {node: 2, dof: ux}
    - {node: 2, dof: uy}
    - {node: 4, dof: ux}
    - {node: 4, dof: uy}
