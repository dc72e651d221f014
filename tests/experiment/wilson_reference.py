#!/usr/bin/env python3
"""Reference values of the 95 % Wilson score interval for tests/experiment/report_test.cc.

Independent of the C++ closed form: the bounds are the two roots p of the score equation
(p - k/n)^2 = z^2 p (1 - p) / n, a quadratic in p, solved here with the standard formula; z is
the 0.975 quantile of the standard normal from Python's statistics module.

    python3 tests/experiment/wilson_reference.py
"""
import math
from statistics import NormalDist

Z = NormalDist().inv_cdf(0.975)


def wilson_roots(k, n):
    p_hat = k / n
    z2 = Z * Z
    a = 1 + z2 / n
    b = -(2 * p_hat + z2 / n)
    c = p_hat * p_hat
    d = math.sqrt(b * b - 4 * a * c)
    return (-b - d) / (2 * a), (-b + d) / (2 * a)


CASES = [(81, 263), (15, 148), (0, 20), (1, 29), (1, 3), (0, 1), (1, 1), (5, 5), (0, 5),
         (3, 8), (20, 24), (0, 24)]

if __name__ == "__main__":
    for k, n in CASES:
        lo, hi = wilson_roots(k, n)
        print("    {%d, %d, %.17g, %.17g}," % (k, n, max(lo, 0.0), min(hi, 1.0)))
