#!/usr/bin/env python3
"""40-digit reference arc lengths for tests/geometry_measure.rs (independent of the crate).

Each curve is written down from its definition: Bernstein curves from `C(n,i) tⁱ (1−t)ⁿ⁻ⁱ`,
the sextic α-B and β-B curves from the paper's Definitions 1 and 3 (SPEC.md §2, §3), as
exact rational polynomials; the length ∫₀¹ |p′(t)| dt is integrated by mpmath at 60 digits
with two different rules (tanh-sinh and Gauss–Legendre, split at the given break points,
e.g. a cusp), which must agree to 45 digits. Output: lengths.txt, one curve per line:

    name family param dim x0 y0 [z0] x1 y1 [z1] ... = length

    python3 tests/geometry_measure_support/lengths.py > tests/geometry_measure_support/lengths.txt
"""
from fractions import Fraction as F
from math import comb

import mpmath as mp

mp.mp.dps = 60


# Polynomials as lists of Fractions (coefficient of t^k at index k).
def padd(a, b):
    n = max(len(a), len(b))
    return [(a[i] if i < len(a) else 0) + (b[i] if i < len(b) else 0) for i in range(n)]


def pmul(a, b):
    out = [F(0)] * (len(a) + len(b) - 1)
    for i, x in enumerate(a):
        for j, y in enumerate(b):
            out[i + j] += x * y
    return out


def ppow(a, k):
    out = [F(1)]
    for _ in range(k):
        out = pmul(out, a)
    return out


def pscale(a, c):
    return [c * x for x in a]


def pderiv(a):
    return [k * a[k] for k in range(1, len(a))] or [F(0)]


T = [F(0), F(1)]
S = [F(1), F(-1)]


def bernstein(n):
    return [pscale(pmul(ppow(T, i), ppow(S, n - i)), F(comb(n, i))) for i in range(n + 1)]


def alpha_basis(a):
    """Paper Definition 1 (corrected, SPEC.md §2)."""
    t, s, c = T, S, lambda x: [F(x)]
    b0 = pmul(padd(padd(c(1), pscale(t, -2 * a)), pscale(ppow(t, 2), a)), ppow(s, 2))
    b1 = pmul(pmul(padd(c(2 + 2 * a), pscale(t, -4 * a)), t), ppow(s, 3))
    b2 = pscale(pmul(ppow(t, 2), ppow(s, 4)), 4 + 6 * a)
    b3 = pscale(pmul(ppow(t, 3), ppow(s, 3)), 8 + 12 * a)
    b4 = pscale(pmul(ppow(t, 4), ppow(s, 2)), 4 + 6 * a)
    b5 = pmul(pmul(padd(c(2 - 2 * a), pscale(t, 4 * a)), ppow(t, 3)), s)
    b6 = pmul(padd(c(1 - a), pscale(ppow(t, 2), a)), ppow(t, 2))
    return [b0, b1, b2, b3, b4, b5, b6]


def beta_basis(b):
    """Paper Definition 3 (SPEC.md §3)."""
    t, s, c = T, S, lambda x: [F(x)]
    c0 = pmul(padd(padd(c(1), pscale(t, -2 * b)), pscale(ppow(t, 2), b)), ppow(s, 4))
    c1 = pmul(pmul(padd(c(4 + 2 * b), pscale(t, -6 * b)), t), ppow(s, 4))
    c2 = pscale(pmul(ppow(t, 2), ppow(s, 4)), 10 + 5 * b)
    c3 = pscale(pmul(ppow(t, 3), ppow(s, 3)), F(20))
    c4 = pscale(pmul(ppow(t, 4), ppow(s, 2)), 10 + 5 * b)
    c5 = pmul(pmul(padd(c(4 - 4 * b), pscale(t, 6 * b)), ppow(t, 4)), s)
    c6 = pmul(padd(c(1 - b), pscale(ppow(t, 2), b)), ppow(t, 4))
    return [c0, c1, c2, c3, c4, c5, c6]


def curve(basis, pts):
    dim = len(pts[0])
    return [
        sum_polys([pscale(f, F(p[k])) for f, p in zip(basis, pts)]) for k in range(dim)
    ]


def sum_polys(ps):
    out = [F(0)]
    for p in ps:
        out = padd(out, p)
    return out


def peval(a, t):
    acc = mp.mpf(0)
    for c in reversed(a):
        acc = acc * t + mp.mpf(c.numerator) / c.denominator
    return acc


def length(coords, breaks):
    ds = [pderiv(c) for c in coords]

    def speed(t):
        return mp.sqrt(sum(peval(d, t) ** 2 for d in ds))

    pts = [0] + sorted(breaks) + [1]
    a = mp.quad(speed, pts, method="tanh-sinh", maxdegree=10)
    b = mp.quad(speed, pts, method="gauss-legendre", maxdegree=10)
    assert abs(a - b) < mp.mpf(10) ** -45, (a, b)
    return a


# name, family, parameter (exact), points (exact), break points of the integration
CURVES = [
    ("cubic", "bernstein", F(0), [(0, 0), (30, 90), (70, -40), (100, 20)], []),
    ("cubic_loop", "bernstein", F(0), [(0, 0), (100, 80), (-20, 80), (80, 0)], []),
    (
        "near_cusp",
        "bernstein",
        F(0),
        [(0, 0), (1, 1), (0, 1), (F(1001, 1000), 0)],
        [F(1, 2) + F(k, 10**j) for j in (1, 2, 3, 4) for k in (-1, 1)] + [F(1, 2)],
    ),
    ("cusp", "bernstein", F(0), [(0, 0), (1, 1), (0, 1), (1, 0)], [F(1, 2)]),
    (
        "sextic_alpha",
        "alpha",
        F(1, 4),
        [(0, 0), (10, 25), (25, 30), (40, -5), (55, 10), (70, 40), (80, 0)],
        [],
    ),
    (
        "sextic_beta",
        "beta",
        F(-1, 2),
        [(0, 0), (5, 30), (30, 35), (45, -20), (60, 0), (65, 45), (90, 10)],
        [],
    ),
    (
        "sextic_alpha_3d",
        "alpha",
        F(3, 4),
        [(0, 0, 0), (10, 5, 20), (20, 30, -10), (35, 0, 5), (50, 25, 30), (60, -10, 0), (75, 5, 10)],
        [],
    ),
    (
        "degree12",
        "bernstein",
        F(0),
        [(3 * i, ((i * 37) % 11) * 4 - 20) for i in range(13)],
        [],
    ),
]


def main():
    for name, fam, par, pts, breaks in CURVES:
        if fam == "bernstein":
            basis = bernstein(len(pts) - 1)
        elif fam == "alpha":
            basis = alpha_basis(par)
        else:
            basis = beta_basis(par)
        coords = curve(basis, pts)
        L = length(coords, breaks)
        flat = " ".join(f"{F(c)}" for p in pts for c in p)
        print(f"{name} {fam} {par} {len(pts[0])} {flat} = {mp.nstr(L, 40, strip_zeros=False)}")


main()
