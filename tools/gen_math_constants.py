#!/usr/bin/env python3
"""Generate the high-precision constants used by include/hamilton/math.hpp.

Computes pi with Machin's formula and ln 2 as 2 atanh(1/3), in exact integer arithmetic,
and prints
 * the bits of 2/pi as 32-bit words (most significant first),
 * pi/2 and ln 2 as eleven 24-bit pieces (hexadecimal literals).
Run: python3 tools/gen_math_constants.py > /tmp/constants.txt
"""
import sys

BITS = 16640 + 64          # bits of 2/pi that math.hpp needs, plus guard bits
PREC = BITS + 128          # working precision of the integer arithmetic


def arctan_inv(n, prec):
    """arctan(1/n) * 2**prec, truncated, by the alternating Taylor series."""
    total, k = 0, 0
    power = (1 << prec) // n
    n2 = n * n
    while power:
        term = power // (2 * k + 1)
        total += -term if k & 1 else term
        power //= n2
        k += 1
    return total


def pi_fixed(prec):
    # Machin: pi/4 = 4 arctan(1/5) - arctan(1/239)
    guard = 64
    p = 4 * (4 * arctan_inv(5, prec + guard) - arctan_inv(239, prec + guard))
    return p >> guard


def main():
    pi = pi_fixed(PREC)                       # pi * 2**PREC
    two_over_pi = (1 << (2 * PREC + 1)) // pi  # (2/pi) * 2**PREC
    words = []
    for k in range(BITS // 32):
        shift = PREC - 32 * (k + 1)
        words.append((two_over_pi >> shift) & 0xFFFFFFFF)
    out = sys.stdout
    out.write("// %d words of 2/pi\n" % len(words))
    for i in range(0, len(words), 6):
        out.write("    " + ", ".join("0x%08X" % w for w in words[i:i + 6]) + ",\n")


def atanh_inv(n, prec):
    """atanh(1/n) * 2**prec, truncated."""
    total, k = 0, 0
    power = (1 << prec) // n
    n2 = n * n
    while power:
        total += power // (2 * k + 1)
        power //= n2
        k += 1
    return total


def pieces24(value, prec, top_bit):
    """Split value * 2**-prec (top bit at 2**top_bit) into eleven 24-bit pieces."""
    out, rem = [], value
    for i in range(11):
        shift = prec + top_bit + 1 - 24 * (i + 1)
        p = rem >> shift
        out.append("0x%06xp%dL" % (p, shift - prec))
        rem -= p << shift
    return ", ".join(out)


def print_pieces():
    prec = 400
    half_pi = pi_fixed(prec) >> 1
    ln2 = (2 * atanh_inv(3, prec + 64)) >> 64
    sys.stdout.write("half_pi pieces: %s\n" % pieces24(half_pi, prec, 0))
    sys.stdout.write("ln2 pieces: %s\n" % pieces24(ln2, prec, -1))


if __name__ == "__main__":
    print_pieces()
    main()
