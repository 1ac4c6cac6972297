#!/usr/bin/env python3
"""Prints the Gauss–Legendre tables of src/geometry/quadrature.rs (40-digit mpmath, rounded
to the nearest f64 by Rust's parser): the positive nodes x_i of P_m and their weights
w_i = 2 / ((1 − x_i²) P_m′(x_i)²), for each rule size m in SIZES (all even).

    python3 tests/geometry_measure_support/gauss_legendre.py
"""
import mpmath as mp

mp.mp.dps = 40
SIZES = [4, 6, 8, 12, 16, 20, 24, 32, 40, 48, 64]


def rule(m):
    out = []
    for k in range(1, m // 2 + 1):
        # Tricomi's initial guess for the k-th largest root, then Newton on P_m.
        x = mp.cos(mp.pi * (k - mp.mpf(1) / 4) / (m + mp.mpf(1) / 2))
        for _ in range(100):
            p = mp.legendre(m, x)
            dp = m * (x * p - mp.legendre(m - 1, x)) / (x * x - 1)
            dx = p / dp
            x -= dx
            if abs(dx) < mp.mpf(10) ** -45:
                break
        dp = m * (x * mp.legendre(m, x) - mp.legendre(m - 1, x)) / (x * x - 1)
        out.append((x, 2 / ((1 - x * x) * dp * dp)))
    return out


for m in SIZES:
    print(f"/// {m}-point rule: positive nodes and their weights.")
    print(f"const GL{m}: [(f64, f64); {m // 2}] = [")
    for x, w in rule(m):
        print(f"    ({mp.nstr(x, 25, strip_zeros=False)}, {mp.nstr(w, 25, strip_zeros=False)}),")
    print("];")
