#!/usr/bin/env python3
"""Re-derives the cubic mass element of thesis 6.3.2 (eq. 6.8-6.14) used by cubic_mass and
rayleigh (plugins/dynamic_elements/src/mass_matrices.cpp). Run with sympy:

    python3 plugins/dynamic_elements/derivations/cubic_mass.py

Updated Lagrangian local system of the last equilibrium configuration (fig. 6.1): 12 local
freedoms u = (dx1, dy1, dz1, ax1, ay1, az1, dx2, ..., az2) (eq. 6.8); linear axial and cubic
transverse interpolation (eq. 6.9) with az = dv/dx and ay = -dw/dx; mass m per length on the
centroidal line, virtual work (eq. 6.11): M = int m N^T N dx (no torsional inertia).
Then checks eq. 6.14: the global matrix T^T M T depends only on the x-axis direction.
"""
import sympy as sp

x, L, m = sp.symbols("x L m", positive=True)
q = sp.symbols("dx1 dy1 dz1 ax1 ay1 az1 dx2 dy2 dz2 ax2 ay2 az2", real=True)
dx1, dy1, dz1, ax1, ay1, az1, dx2, dy2, dz2, ax2, ay2, az2 = q
s = x / L
H1 = 1 - 3 * s**2 + 2 * s**3          # Hermite cubics on [0, L]
H2 = L * (s - 2 * s**2 + s**3)
H3 = 3 * s**2 - 2 * s**3
H4 = L * (-s**2 + s**3)
u = dx1 + (dx2 - dx1) * s                                  # eq. 6.9, axial
v = H1 * dy1 + H2 * az1 + H3 * dy2 + H4 * az2              # eq. 6.9, x-y plane: v' = az
w = H1 * dz1 - H2 * ay1 + H3 * dz2 - H4 * ay2              # eq. 6.9, x-z plane: w' = -ay

N = sp.Matrix([[sp.diff(f, qi) for qi in q] for f in (u, v, w)])   # 3 x 12
Mloc = sp.simplify((m * N.T * N).applyfunc(lambda e: sp.integrate(sp.expand(e), (x, 0, L))))
Mt = sp.Symbol("M")                                                 # total mass m L (6.12.b)
Mloc = sp.simplify(Mloc.subs(m, Mt / L))
sp.pprint(Mloc)

# eq. 6.12.a entries
expect = {(0, 0): Mt / 3, (0, 6): Mt / 6, (1, 1): 13 * Mt / 35, (1, 5): 11 * Mt * L / 210,
          (2, 4): -11 * Mt * L / 210, (1, 7): 9 * Mt / 70, (1, 11): -13 * Mt * L / 420,
          (5, 5): Mt * L**2 / 105, (5, 11): -Mt * L**2 / 140, (3, 3): 0}
for (i, j), val in expect.items():
    assert sp.simplify(Mloc[i, j] - val) == 0, (i, j, Mloc[i, j], val)

# eq. 6.13-6.14: T = diag(R, R, R, R), R's rows the local axes. Take a general rotation of a
# triad about its own x axis and show the global matrix does not change.
c1, c2, psi = sp.symbols("c1 c2 psi", real=True)
ex = sp.Matrix([sp.cos(c1) * sp.cos(c2), sp.sin(c1) * sp.cos(c2), sp.sin(c2)])
ey0 = sp.Matrix([-sp.sin(c1), sp.cos(c1), 0])
ez0 = ex.cross(ey0)
ey = sp.cos(psi) * ey0 + sp.sin(psi) * ez0
ez = ex.cross(ey)
R = sp.Matrix.vstack(ex.T, ey.T, ez.T)
T = sp.diag(R, R, R, R)
Mg = (T.T * Mloc * T).applyfunc(sp.simplify)
assert all(sp.simplify(sp.diff(e, psi)) == 0 for e in Mg), "depends on the y, z axes"
X = ex * ex.T
I3 = sp.eye(3)
S = sp.Matrix([[0, -ex[2], ex[1]], [ex[2], 0, -ex[0]], [-ex[1], ex[0], 0]])  # S b = ex x b
blocks = {  # eq. 6.14.a, written with X = ex ex^T and S = skew(ex)
    (0, 0): Mt * (sp.Rational(13, 35) * I3 - sp.Rational(4, 105) * X),
    (0, 3): -sp.Rational(11, 210) * Mt * L * S,
    (0, 6): Mt * (sp.Rational(9, 70) * I3 + sp.Rational(4, 105) * X),
    (0, 9): sp.Rational(13, 420) * Mt * L * S,
    (3, 3): Mt * L**2 / 105 * (I3 - X),
    (3, 9): -Mt * L**2 / 140 * (I3 - X),
    (3, 6): sp.Rational(13, 420) * Mt * L * S,
    (6, 9): sp.Rational(11, 210) * Mt * L * S,
}
for (i, j), B in blocks.items():
    D = (Mg[i:i + 3, j:j + 3] - B).applyfunc(sp.simplify)
    assert D == sp.zeros(3, 3), ((i, j), D)
print("eq. 6.12 entries and the x-only global form of eq. 6.14 verified")
