#!/usr/bin/env python3
"""Checks of tools/igi/reference/detmath.py, the machine-independent arithmetic of the
references behind the golden files.

    PYTHONPATH=tools python3 tests/truth/test_detmath.py

Every expected value is computed here independently, in decimal at 80 digits (or exactly
in fractions), never with the C library or BLAS, so that the verdict is the same on any
machine.  Exit status 0 = pass; every failure is printed.
"""
import math
import sys
from decimal import Decimal, localcontext
from fractions import Fraction

import numpy as np

from igi.reference import detmath as dm

failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


def machin_pi(digits):
    """pi = 16 atan(1/5) - 4 atan(1/239), in decimal."""
    with localcontext() as ctx:
        ctx.prec = digits + 10

        def atan_inv(n):
            x = Decimal(1) / n
            x2, term, total, k = x * x, x, x, 1
            while True:
                term = -term * x2
                k += 2
                if abs(term) < Decimal(10) ** (-(digits + 8)):
                    return total
                total += term / k
        return 16 * atan_inv(5) - 4 * atan_inv(239)


def ref_sin_cos(x, digits=80):
    """sin and cos by their Taylor series at `digits` digits, no reduction (|x| <= 40)."""
    with localcontext() as ctx:
        ctx.prec = digits + 30
        d = Decimal(x)
        s = c = Decimal(0)
        term, n = Decimal(1), 0
        while n < 400:
            if n % 4 == 0:
                c += term
            elif n % 4 == 1:
                s += term
            elif n % 4 == 2:
                c -= term
            else:
                s -= term
            n += 1
            term = term * d / n
        return s, c


def test_pi():
    with localcontext() as ctx:
        ctx.prec = 74
        check(+dm._PI == +machin_pi(80), "detmath._PI differs from Machin's formula")


def sample_args():
    """Ordinary arguments and ones next to multiples of pi/2 (cancellation)."""
    xs = [k * 0.0137 - 30.0 for k in range(4000)]
    for k in range(-19, 20):
        near = float(k * Decimal(1.5707963267948966192313216916397514))
        xs += [near, math.nextafter(near, 1e9), math.nextafter(near, -1e9)]
    xs += [1e-300, -2.5e-8, 5e-324]
    return xs


def test_trig_correctly_rounded():
    bad = 0
    for x in sample_args():
        s, c = ref_sin_cos(x)
        for name, got, want in (("sin", dm.sin(x), float(s)), ("cos", dm.cos(x), float(c))):
            if got != want:
                bad += 1
                if bad < 5:
                    print("  %s(%r) = %r, correctly rounded %r" % (name, x, got, want))
        if abs(x) < 1.5 and dm.tan(x) != float(_div(s, c)):
            bad += 1
            print("  tan(%r) = %r" % (x, dm.tan(x)))
    check(bad == 0, "%d sin/cos/tan results not correctly rounded" % bad)


def _div(a, b):
    with localcontext() as ctx:
        ctx.prec = 80
        return a / b


def test_exp_log_pow():
    bad = 0
    with localcontext() as ctx:
        ctx.prec = 80
        for k in range(3000):
            x = k * 0.0731 - 100.0
            if dm.exp(x) != float(Decimal(x).exp()):
                bad += 1
            y = math.ldexp(1.0 + k / 3000.0, k % 64 - 32)
            if dm.log(y) != float(Decimal(y).ln()):
                bad += 1
        # 27^y for y the double nearest 1/3 (not exactly 1/3), at 80 digits
        check(dm.pow(27.0, 1.0 / 3.0) == float((Decimal(1.0 / 3.0) * Decimal(27.0).ln()).exp()),
              "pow(27, 1/3) not correctly rounded")
    check(bad == 0, "%d exp/log results not correctly rounded" % bad)
    for fn, arg in ((dm.log, 0.0), (dm.log, -1.0), (dm.pow, -8.0), (dm.sin, 1e10)):
        try:
            fn(arg, 1.0 / 3.0) if fn is dm.pow else fn(arg)
            check(False, "%s(%r) did not refuse its argument" % (fn.__name__, arg))
        except ValueError as e:
            check("detmath" in str(e), "%s(%r): message %r" % (fn.__name__, arg, str(e)))


def test_arrays_and_squares():
    a = np.array([[0.3, -1.7], [2.9, 1e-5]])
    check(np.array_equal(dm.vsin(a), np.array([[dm.sin(v) for v in r] for r in a])),
          "vsin differs from sin elementwise")
    check(np.array_equal(dm.vcos(a), np.array([[dm.cos(v) for v in r] for r in a])),
          "vcos differs from cos elementwise")
    check(np.array_equal(dm.vexp(a), np.array([[dm.exp(v) for v in r] for r in a])),
          "vexp differs from exp elementwise")
    for x in (1.1, 3.0e-7, -123456.789):
        check(dm.sq(x) == float(Fraction(x) ** 2), "sq(%r) not the rounded square" % x)
        check(dm.cube(x) == (x * x) * x, "cube(%r)" % x)


def test_linear_algebra():
    rs = np.random.RandomState(7)
    a = rs.randint(-9, 10, size=(5, 4)).astype(float)
    b = rs.randint(-9, 10, size=(4, 3)).astype(float)
    x = rs.randint(-9, 10, size=4).astype(float)
    exact = [[sum(int(a[i, k]) * int(b[k, j]) for k in range(4)) for j in range(3)]
             for i in range(5)]
    check(np.array_equal(dm.mm(a, b), np.array(exact, dtype=float)), "mm of integers not exact")
    check(np.array_equal(dm.mv(a, x), np.array([sum(int(a[i, k]) * int(x[k]) for k in range(4))
                                                for i in range(5)], dtype=float)),
          "mv of integers not exact")
    check(dm.dot(x, x) == float(sum(int(v) ** 2 for v in x)), "dot of integers not exact")
    g = [[4.0, 1.0, 0.0, 2.0], [1.0, 3.0, 1.0, 0.0], [0.0, 1.0, 5.0, 1.0], [2.0, 0.0, 1.0, 6.0]]
    gi = dm.inv(g)
    # exact inverse by fractions: residual of the float inverse within 8 ulp of 1
    worst = max(abs(sum(Fraction(g[i][k]) * Fraction(gi[k, j]) for k in range(4))
                    - (1 if i == j else 0)) for i in range(4) for j in range(4))
    check(worst < 8 * 2.0 ** -52, "inv residual %g" % float(worst))
    try:
        dm.inv([[1.0, 2.0], [2.0, 4.0]])
        check(False, "inv of a singular matrix did not raise")
    except ZeroDivisionError:
        pass


def test_normal():
    """The legacy polar method on RandomState's doubles: recomputed here with an 80-digit
    log, and within 4 ulp of numpy's own RandomState.normal (whose log is the C
    library's)."""
    seed = 20240611
    ours = dm.Normal(seed).normal(2000)
    rs = np.random.RandomState(seed)
    want = []
    while len(want) < 2000:
        x1 = 2.0 * float(rs.random_sample()) - 1.0
        x2 = 2.0 * float(rs.random_sample()) - 1.0
        r2 = x1 * x1 + x2 * x2
        if r2 >= 1.0 or r2 == 0.0:
            continue
        with localcontext() as ctx:
            ctx.prec = 80
            f = math.sqrt(-2.0 * float(Decimal(r2).ln()) / r2)
        want += [f * x2, f * x1]
    check(np.array_equal(ours, np.array(want[:2000])), "Normal differs from the polar method")
    npy = np.random.RandomState(seed).normal(size=2000)
    ulps = np.abs(ours - npy) / np.spacing(np.abs(npy))
    check(float(np.max(ulps)) <= 4.0, "Normal is %g ulp from RandomState.normal" % np.max(ulps))
    one = dm.Normal(3)
    check(one.normal() == dm.Normal(3).normal(1)[0], "scalar and array draws differ")


def main():
    for t in (test_pi, test_trig_correctly_rounded, test_exp_log_pow, test_arrays_and_squares,
              test_linear_algebra, test_normal):
        t()
    print("test_detmath: %s" % ("%d failure(s)" % len(failures) if failures else "all passed"))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
