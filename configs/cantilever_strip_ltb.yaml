title: Lateral-torsional buckling of a cantilever strip under a tip moment, 4 quartic elements
# Source: thesis 2.4.4, fig. 2.18 (Argyris et al 1978): a thin rectangular cantilever strip
# under a semi-tangential moment M at its tip (about the strong axis) buckles laterally; with
# 4 quartic elements the predicted buckling moment is good, with 1 element it is over-stiff
# (the chord system neglects flexure-torsion coupling within an element). The OCR keeps
# neither the strip's data nor the curves, so the data here are chosen: L = 1 m, depth
# h = 50 mm (vertical, local y), thickness t = 2.5 mm (h/t = 20), steel E = 210 GPa,
# G = E/2.6. Units N, m.
# Section (`elastic` resultants): A = h t, Iz = t h^3/12 (strong axis, bending in the local
# x-y plane, the vertical plane), Iy = h t^3/12 (lateral bending), J = h t^3/3 (thin strip).
# Theory (Argyris et al 1978; derivation in docs/space-frames.md): a cantilever under a
# semi-tangential end moment buckles at Mb = (pi/L) sqrt(E Iy G J) = 53.2747 N m (a
# quasi-tangential one at half that). chord's applied moments are semi-tangential within
# each increment (thesis eq. 2.8): the stiffness at an equilibrium state is that of a
# semi-tangential moment, so the bifurcation is where the tangent at the (perfect, in-plane)
# equilibrium path first has a negative pivot.
# Analysis: static time history, the tip moment M = Mb x t ramped with time t (so t = M/Mb),
# to 0.9 in 9 steps, then in steps of 0.001; the run stops ("static limit point passed",
# exit status 1) at the first state with a negative pivot: the buckling moment.
# Measured (docs/space-frames.md): M/Mb = 1.026 with 4 elements, 1.103 with 1 element
# (cantilever_strip_ltb_1.yaml), 1.006 with 8, 1.000 with 32.
# The thesis's imperfection (lateral out-of-straightness L/1000) is left out: with it the
# static path under many small increments is lost (no convergence) at 0.74-0.98 Mb depending
# on the increment, because a moment held over many increments acts about fixed axes, which
# is not conservative for a cantilever (docs/space-frames.md).
dimension: 3
sections:
  strip: {type: elastic, E: 2.1e11, G: 8.076923076923e10, A: 1.25e-4, Iz: 2.604166666667e-8,
          Iy: 6.510416666667e-11, J: 2.604166666667e-10}
nodes:
  1: [0.0, 0.0, 0.0]
  2: [0.25, 0.0, 0.0]
  3: [0.5, 0.0, 0.0]
  4: [0.75, 0.0, 0.0]
  5: [1.0, 0.0, 0.0]
elements:
  - {type: quartic, section: strip, connect: [[1, 2], [2, 3], [3, 4], [4, 5]]}
restraints:
  - {node: 1, dofs: all}
loads:
  varying:
    - {node: 5, dof: ry, force: 53.2747319693, curve: ramp}   # M = Mb t about +Y (tip down)
analysis:
  type: time_history
  curves:
    ramp: {points: [[0, 0], [2, 2]]}
  stages:
    - {end: 0.9, steps: 9}
    - {end: 1.2, steps: 300}
  solution:
    iterations: 20
    tolerance: 1.0e-8
    reference: {force: 1.0, moment: 53.2747319693}
output:
  track:
    - {node: 5, dof: uz}
    - {node: 5, dof: uy}
    - {node: 5, dof: rx}
    - {node: 5, dof: ry}
