#!/usr/bin/env python3
"""Re-derives the 2D quartic (thesis 2.3) and cubic (Jennings 1968) chord laws used by
chord_beam, and the quartic's pinned-strut buckling load (thesis 2.4.1). Run with sympy:

    python3 plugins/beam/derivations/beam2d.py

Chord system x in [-L/2, L/2]; freedoms measured from the imperfect shape.
"""
import sympy as sp

x, L, t1, t2, t, D, EA, EI, F = sp.symbols("x L theta1 theta2 t Delta EA EI F", real=True)
i1, i2, it = sp.symbols("theta1_i theta2_i t_i", real=True)

# Quartic v(x): v(+-L/2) = 0, v'(-L/2) = theta1, v'(L/2) = theta2, v(0) = t (eq. 2.16.b).
a = sp.symbols("a0:5")
v = sum(a[k] * x**k for k in range(5))
sol = sp.solve([v.subs(x, -L / 2), v.subs(x, L / 2), sp.diff(v, x).subs(x, -L / 2) - t1,
                sp.diff(v, x).subs(x, L / 2) - t2, v.subs(x, 0) - t], a)
vq = sp.expand(v.subs(sol))
v0 = vq.subs({t1: i1, t2: i2, t: it})
print("v =", sp.collect(vq, x))

# Constant axial strain with bowing and imperfection (eq. 2.18, 2.20).
eps = D / L + sp.integrate(sp.diff(vq, x)**2 / 2 + sp.diff(vq, x) * sp.diff(v0, x),
                           (x, -L / 2, L / 2)) / L
print("210 L (L eps - Delta) =", sp.expand((L * eps - D) * 210 * L))

# U = 1/2 EA L eps^2 + 1/2 EI int v''^2; chord forces (eq. 2.25) with F = EA eps.
Ub = sp.integrate(sp.diff(vq, x, 2)**2, (x, -L / 2, L / 2)) * EI / 2
U = EA * L * eps**2 / 2 + Ub
for name, q in (("M1", t1), ("M2", t2), ("F", D), ("T", t)):
    print(name, "=", sp.simplify(sp.diff(U, q).subs(EA, F / eps)))
print("bending Hessian * L/EI =", sp.simplify(sp.hessian(Ub, [t1, t2, t]) * L / EI))

# Condensed bending stiffness of a perfect straight element under compression P (eq. 2.29).
P, p = sp.symbols("P p", positive=True)
K = sp.hessian(Ub, [t1, t2, t]) + F * L * sp.hessian(eps, [t1, t2, t]).subs({i1: 0, i2: 0, it: 0})
K = K.subs(F, -P)
kc = (K[:2, :2] - K[:2, 2] * K[2, :2] / K[2, 2]).applyfunc(sp.simplify)
k11 = sp.factor(sp.simplify(kc[0, 0].subs(P, p * EI / L**2) * L / EI))
k12 = sp.factor(sp.simplify(kc[0, 1].subs(P, p * EI / L**2) * L / EI))
print("quartic k11 L/EI =", k11, "  k12 L/EI =", k12)
print("pinned strut (k11 = k12): p =", sp.solve(sp.numer(sp.together(k11 - k12)), p))

# Cubic (eq. 3.33, 3.35.a): the same energy with the cubic through the end slopes.
b = sp.symbols("b0:4")
vc = sum(b[k] * x**k for k in range(4))
solc = sp.solve([vc.subs(x, -L / 2), vc.subs(x, L / 2), sp.diff(vc, x).subs(x, -L / 2) - t1,
                 sp.diff(vc, x).subs(x, L / 2) - t2], b)
vc = sp.expand(vc.subs(solc))
epsc = D / L + sp.integrate(sp.diff(vc, x)**2 / 2, (x, -L / 2, L / 2)) / L
Uc = EA * L * epsc**2 / 2 + sp.integrate(sp.diff(vc, x, 2)**2, (x, -L / 2, L / 2)) * EI / 2
print("cubic v =", sp.collect(vc, x), "  eps =", sp.expand(epsc))
for name, q in (("M1", t1), ("M2", t2)):
    print("cubic", name, "=", sp.expand(sp.diff(Uc, q).subs(EA, F / epsc)))
