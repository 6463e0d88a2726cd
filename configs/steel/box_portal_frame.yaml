title: Fixed-base portal frame of box sections to plastic collapse, plastic-hinge quartic elements
# Span 8 m, height 4 m, one rectangular hollow section throughout: box 200 wide (local z) x
# 300 deep (local y, in the frame plane), walls tf = 12 mm (top, bottom) and tw = 10 mm
# (sides); fy = 355 MPa. Plastic modulus (closed form, docs/sections.md):
#   Zp = b d^2/4 - (b - 2tw)(d - 2tf)^2/4 = 1.07208e-3 m^3,  Mp = fy Zp = 380.588 kN m.
# Loads (nominal): H = 285.441 kN sideways at the top of the left column, V = 285.441 kN at
# mid-span (H = V = 6 Mp/(h + L/2)). Simple plastic theory (equal Mp, fixed bases): beam
# mechanism V L/2 = 4 Mp -> lambda = 1.3333; sway H h = 4 Mp -> 1.3333; combined
# H h + V L/2 = 6 Mp -> lambda = 1.0000, which governs: hinges at both bases, under the load
# and at the top of the right column. The box's interaction surface is fitted from its four
# wall rectangles (a doubly symmetric outline: the thesis surface form, fit error < 1 %).
# Axial force and P-delta lower the peak below 1 (as configs/plastic_hinge/portal_frame.yaml).
# Measured (docs/sections.md): peak load factor 0.9765 at 74 mm sway, hinges at both bases,
# under the load and at both top corners.
# Units: N, m.
dimension: 2
materials:
  steel: {type: bilinear, E: 2.1e11, fy: 3.55e8, hardening: 0.0}
sections:
  rhs: {type: box, material: steel, width: 0.2, depth: 0.3, flange_thickness: 0.012,
        web_thickness: 0.010}
nodes:
  1: [0, 0]
  2: [0, 4]
  3: [4, 4]
  4: [8, 4]
  5: [8, 0]
elements:
  - {id: 1, type: quartic_hinge, section: rhs, nodes: [1, 2]}
  - {id: 2, type: quartic_hinge, section: rhs, nodes: [2, 3]}
  - {id: 3, type: quartic_hinge, section: rhs, nodes: [3, 4]}
  - {id: 4, type: quartic_hinge, section: rhs, nodes: [4, 5]}
restraints:
  - {node: 1, dofs: [ux, uy, rz]}
  - {node: 5, dofs: [ux, uy, rz]}
loads:
  reference:
    - {node: 2, dof: ux, force: 2.85441e5}
    - {node: 3, dof: uy, force: -2.85441e5}
analysis:
  type: static
  phases:
    - {control: displacement, node: 2, dof: ux, increment: 0.002, steps: 60}
  solution:
    iterations: 20
    tolerance: 1.0e-7
    norm: force
output:
  track:
    - {node: 2, dof: ux}
    - {node: 3, dof: uy}
    - {element: 1, quantity: F}
    - {element: 4, quantity: F}
