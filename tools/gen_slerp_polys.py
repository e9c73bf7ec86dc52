#!/usr/bin/env python3
"""Polynomial coefficients for hamilton's trigonometry-free slerp (interpolation.hpp).

Chebyshev interpolation in long double (numpy.longdouble, 64-bit significand on x86-64)
of three functions on the ranges slerp needs, converted to monomials in u:
  atan(r) / r   as P(u), u = r^2, r in [0, tan(pi/8)]
  sin(x) / x    as S(u), u = x^2, x in [0, pi/2]
  cos(x)        as C(u), u = x^2, x in [0, pi/2]
Prints the coefficients (lowest degree first) and the largest relative error of each
polynomial on a dense grid, for the float and the double degree.
Run: /usr/bin/python3 tools/gen_slerp_polys.py
"""
import numpy as np

LD = np.longdouble
PI = LD("3.14159265358979323846264338327950288")


def cheb_interp(f, umax, degree):
    """Monomial coefficients (in u) of the Chebyshev interpolant of f on [0, umax]."""
    n = degree + 1
    k = np.arange(n, dtype=LD)
    z = np.cos(PI * (k + LD(0.5)) / n)          # nodes on [-1, 1]
    u = (z + 1) * umax / 2
    fu = f(u)
    c = np.zeros(n, dtype=LD)
    for j in range(n):
        c[j] = (2 / LD(n)) * np.sum(fu * np.cos(PI * j * (k + LD(0.5)) / n))
    c[0] /= 2
    # Chebyshev series in z -> monomials in z (exact recurrences, in long double).
    t_prev = np.zeros(n, dtype=LD); t_prev[0] = 1          # T0
    t_cur = np.zeros(n, dtype=LD); t_cur[1] = 1 if n > 1 else 0  # T1
    mono_z = c[0] * t_prev + (c[1] * t_cur if n > 1 else 0)
    for j in range(2, n):
        t_next = np.zeros(n, dtype=LD)
        t_next[1:] = 2 * t_cur[:-1]
        t_next -= t_prev
        mono_z = mono_z + c[j] * t_next
        t_prev, t_cur = t_cur, t_next
    # z = a u + b with a = 2/umax, b = -1: expand sum m_i (a u + b)^i.
    a, b = 2 / LD(umax), LD(-1)
    out = np.zeros(n, dtype=LD)
    power = np.zeros(n, dtype=LD); power[0] = 1               # (a u + b)^0
    for i in range(n):
        out += mono_z[i] * power
        nxt = np.zeros(n, dtype=LD)
        nxt[1:] += a * power[:-1]
        nxt += b * power
        power = nxt
    return out


def horner(coef, u):
    acc = np.zeros_like(u) + coef[-1]
    for c in coef[-2::-1]:
        acc = acc * u + c
    return acc


def atan_over_r(u):
    r = np.sqrt(u)
    out = np.ones_like(u)
    nz = r > 0
    out[nz] = np.arctan(r[nz]) / r[nz]
    return out


def sin_over_x(u):
    x = np.sqrt(u)
    out = np.ones_like(u)
    nz = x > 0
    out[nz] = np.sin(x[nz]) / x[nz]
    return out


def cos_of_sqrt(u):
    return np.cos(np.sqrt(u))


def main():
    tan_pi8 = np.tan(PI / 8)
    jobs = [("atan_r", atan_over_r, tan_pi8 * tan_pi8, (7, 13)),
            ("sinc", sin_over_x, (PI / 2) ** 2, (5, 10)),
            ("cos", cos_of_sqrt, (PI / 2) ** 2, (5, 10))]
    for name, f, umax, degrees in jobs:
        grid = np.linspace(LD(0), umax, 20001, dtype=LD)
        exact = f(grid)
        for deg in degrees:
            coef = cheb_interp(f, umax, deg)
            err = np.max(np.abs(horner(coef, grid) / exact - 1))
            print("%s degree %d: max relative error %.3g" % (name, deg, float(err)))
            print("  {" + ", ".join("%.21LeL" % c if False else repr(float(c)) if False else
                                    np.format_float_scientific(c, precision=20, unique=False)
                                    for c in coef) + "}")


if __name__ == "__main__":
    main()
