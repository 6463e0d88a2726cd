title: A bar of an elastic and an elastic–perfectly-plastic layer (user plugin, nested materials)
# Bar along x, L = 2, pulled at node 2 by displacement control to 6 mm (strain 3e-3).
# Layer 1: elastic, E = 200e3, A = 1; layer 2: bilinear, E = 100e3, fy = 150, no hardening,
# A = 2 (yield strain 1.5e-3). Axial force N(ε) = 200e3·ε + 2·min(100e3·ε, 150):
#   ε = 1.5e-3 (step 5): N = 300 + 300 = 600;  ε = 3e-3 (step 10): N = 600 + 300 = 900.
# The reaction at node 1 is −N.
dimension: 2
plugins: [build/liblayered_bar.so]
nodes:
  1: [0, 0]
  2: [2, 0]
elements:
  - id: 1
    type: layered_bar
    nodes: [1, 2]
    layers:
      - {type: elastic, E: 200.0e3}
      - {type: bilinear, E: 100.0e3, fy: 150, hardening: 0}
    areas: [1, 2]
restraints:
  - {node: 1, dofs: all}
  - {node: 2, dofs: [uy, rz]}
loads:
  reference:
    - {node: 2, dof: ux, force: 1}
analysis:
  type: static
  phases:
    - {control: displacement, node: 2, dof: ux, increment: 0.6e-3, steps: 10}
output:
  vtk: false
  plots: false
  report: false
  track:
    - {node: 2, dof: ux}
    - {reaction: {node: 1, dof: ux}}
