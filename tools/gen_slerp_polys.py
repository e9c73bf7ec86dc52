#!/usr/bin/env python3
"""Polynomial coefficients for hamilton's trigonometry-free slerp (interpolation.hpp).

Chebyshev interpolation in long double (numpy.longdouble, 64-bit significand on x86-64)
of four functions on the ranges slerp needs, converted to monomials:
  theta^2 / w       in w = |b' - a|^2 on [0, 2], theta = 2 asin(sqrt(w) / 2)  (angle2)
  theta / sin theta in the same w                                          (inv_sinc)
  sin(x) / x        in u = x^2, x in [0, pi/2]                             (sinc)
  cos(x)            in u = x^2, x in [0, pi/2]                             (cos)
Prints the C++ arrays of detail/slerp_tables.hpp (lowest degree first; the degrees used there)
and the largest error of each polynomial as shipped: coefficients rounded to the target
type and evaluated in it, on a dense grid.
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


def estrin(coef, u):
    """Estrin's scheme in the order of hamilton::detail::estrin: the lower half plus
    u^m times the upper half, m the largest power of two below the length."""
    n = len(coef)
    if n == 1:
        return np.zeros_like(u) + coef[0]
    m = 1
    while 2 * m < n:
        m *= 2
    power = u
    k = m
    while k > 1:
        power = power * power
        k //= 2
    return estrin(coef[:m], u) + power * estrin(coef[m:], u)


def angle2_over_w(w):
    """theta^2 / w, theta = 2 asin(sqrt(w) / 2) the angle between unit 4-vectors a chord
    sqrt(w) apart (w = |b - a|^2 = 2 - 2 a.b); its limit 1 at w = 0."""
    z = np.sqrt(w) / 2
    out = np.ones_like(w)
    nz = z > 0
    out[nz] = (np.arcsin(z[nz]) / z[nz]) ** 2
    return out


def theta_over_sin(w):
    """theta / sin(theta) for the same theta (sin(theta) = sqrt(w (1 - w/4)))."""
    z = np.sqrt(w) / 2
    out = np.ones_like(w)
    nz = z > 0
    out[nz] = np.arcsin(z[nz]) / (z[nz] * np.sqrt(1 - z[nz] * z[nz]))
    return out


def cos_of_sqrt(u):
    """cos(x) in u = x^2."""
    return np.cos(np.sqrt(u))


def sin_over_x(u):
    """sin(x) / x in u = x^2, its limit 1 at u = 0."""
    x = np.sqrt(u)
    out = np.ones_like(u)
    nz = x > 0
    out[nz] = np.sin(x[nz]) / x[nz]
    return out


def main():
    # name, function, range of the variable, degree for double, degree for float, error kind
    jobs = [("angle2", angle2_over_w, LD(2), 20, 9, "relative"),
            ("inv_sinc", theta_over_sin, LD(2), 20, 9, "relative"),
            ("sinc", sin_over_x, (PI / 2) ** 2, 8, 5, "relative"),
            ("cos", cos_of_sqrt, (PI / 2) ** 2, 8, 5, "absolute")]
    for ctype, dtype, pick, suffix in (("double", np.float64, 3, ""), ("float", np.float32, 4, "f")):
        print("struct SlerpPolys<%s>:" % ctype)
        for job in jobs:
            name, f, umax, degree, kind = job[0], job[1], job[2], job[pick], job[5]
            coef = cheb_interp(f, umax, degree)
            rounded = coef.astype(dtype)
            # Score the coefficients as shipped, evaluated in the target type.
            grid = np.linspace(LD(0), umax, 20001, dtype=LD)
            exact = f(grid)
            value = estrin(rounded, grid.astype(dtype)).astype(LD)
            err = np.abs(value - exact) if kind == "absolute" else np.abs(value / exact - 1)
            print("  %s (degree %d, max %s error %.2g in %s):" % (name, degree, kind,
                                                                  float(np.max(err)), ctype))
            print("    {" + ", ".join(np.format_float_scientific(c, precision=19, unique=False)
                                      + suffix for c in coef) + "}")


if __name__ == "__main__":
    main()
