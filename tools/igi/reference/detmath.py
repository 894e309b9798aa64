"""detmath.py -- arithmetic that gives the same bits on every machine, shared by the
numpy references whose output is a committed golden file (truth_ref, filter_ref,
make_stream; ud_ref computes its expected values in decimal already).

A golden file must regenerate byte for byte on any x86-64 or aarch64 machine with the
pinned numpy.  Plain numpy and Python leave three things to the machine:

* BLAS (`@`, np.dot, np.linalg): OpenBLAS picks its kernel for the CPU at run time, and
  the kernels sum in different orders (54 x 54 products differ in 2,031 of 2,916 entries
  between the Haswell and the Sandybridge kernel);
* numpy's array sin/cos/exp: SIMD code chosen by CPU (AVX-512), else the C library's;
* the C library's scalar sin, cos, tan, exp, log (Python's math, numpy's normal
  deviates): glibc picks an FMA or a non-FMA build at run time and they differ in the
  last bit for about 1 input in 1,000 to 2,000 (sin 42, cos 32, exp 23 of 50,000).

The basic IEEE operations (+ - * / and sqrt) are correctly rounded, hence the same
everywhere, when each is one Python operation or one numpy ufunc call (nothing is
contracted into a fused multiply-add).  numpy's float64 add.reduce sums in a fixed
order (pairwise, 8 accumulators, written so that SIMD does not reorder it).  On that
ground this module provides:

* sq, cube: x * x and (x * x) * x instead of x ** 2 and x ** 3 (the C library's pow);
* sin, cos, tan, exp, log, pow: correctly rounded.  Each is evaluated in decimal
  arithmetic (exactly specified, machine independent) to WORK_DIGITS significant digits
  and rounded once to the nearest double; the result is the nearest double to the exact
  value unless that value lies within 10^-(WORK_DIGITS - 2) (relative) of a midpoint
  between two doubles, and is the same on every machine in any case;
* vsin, vcos, vexp: the same elementwise on arrays;
* mm, mv, dot: matrix products as elementwise products and an ordered reduction;
* inv: the inverse of a small matrix by Gauss-Jordan elimination in Python floats;
* Normal: numpy's legacy normal deviates (RandomState.normal, polar method) from the
  same uniform stream, with the log above.
"""
import functools
import math
from decimal import Decimal, localcontext

import numpy as np

WORK_DIGITS = 40          # decimal digits of the series (a double needs 17)
REDUCE_DIGITS = 70        # digits of the reduction x - k pi/2 (cancellation near k pi/2)
MAX_ARG = 1.0e9           # largest |x| for sin/cos/tan (REDUCE_DIGITS keep 60 after it)
# pi to 75 digits (Machin's formula, checked by tests/truth/test_detmath.py)
_PI = Decimal("3.14159265358979323846264338327950288419716939937510582097494459230781640629")
with localcontext() as _ctx:
    _ctx.prec = REDUCE_DIGITS + 10
    _HALF_PI = _PI / 2


def _inv_factorials():
    with localcontext() as ctx:
        ctx.prec = WORK_DIGITS + 5
        out, f = [], Decimal(1)
        for n in range(64):
            if n:
                f *= n
            out.append(1 / f)
        return out


_INV_FACT = _inv_factorials()   # 1/n!, n = 0..63


def _series(r, odd):
    """Taylor series of sin r (odd) or cos r for |r| <= pi/4, in the current context:
    Horner in r^2 over the terms down to 10^-(WORK_DIGITS + 3) of the leading one."""
    rf = abs(float(r))
    n = 1 if odd else 0
    bound = 1.0
    while bound > 10.0 ** (-(WORK_DIGITS + 3)) and n + 2 < 64:
        bound *= rf * rf / ((n + 1) * (n + 2))
        n += 2
    r2 = r * r
    total = _INV_FACT[n]
    for m in range(n - 2, -1 if odd else -2, -2):
        total = _INV_FACT[m] - r2 * total
    return total * r if odd else total


def _reduce(x):
    """(r, q) with x = r + k pi/2, |r| <= pi/4, q = k mod 4; r with WORK_DIGITS digits."""
    if not abs(x) <= MAX_ARG:
        raise ValueError("detmath: argument %r outside |x| <= %g" % (x, MAX_ARG))
    with localcontext() as ctx:
        ctx.prec = REDUCE_DIGITS
        d = Decimal(x)                      # exact
        k = (d / _HALF_PI).to_integral_value()
        r = d - k * _HALF_PI
        ctx.prec = WORK_DIGITS
        return +r, int(k) % 4


def _sin_dec(r, q):
    """sin(r + q pi/2) as a Decimal (current context)."""
    v = _series(r, odd=(q % 2 == 0))        # q 0: sin r, 1: cos r, 2: -sin r, 3: -cos r
    return -v if q >= 2 else v


def _cos_dec(r, q):
    """cos(r + q pi/2) as a Decimal (current context)."""
    v = _series(r, odd=(q % 2 == 1))        # q 0: cos r, 1: -sin r, 2: -cos r, 3: sin r
    return -v if q in (1, 2) else v


@functools.lru_cache(maxsize=1 << 18)
def sin(x):
    """sin x, correctly rounded."""
    if x == 0.0:
        return x
    r, q = _reduce(x)
    with localcontext() as ctx:
        ctx.prec = WORK_DIGITS
        return float(_sin_dec(r, q))


@functools.lru_cache(maxsize=1 << 18)
def cos(x):
    """cos x, correctly rounded."""
    r, q = _reduce(x)
    with localcontext() as ctx:
        ctx.prec = WORK_DIGITS
        return float(_cos_dec(r, q))


@functools.lru_cache(maxsize=1 << 16)
def tan(x):
    """tan x, correctly rounded."""
    if x == 0.0:
        return x
    r, q = _reduce(x)
    with localcontext() as ctx:
        ctx.prec = WORK_DIGITS
        return float(_sin_dec(r, q) / _cos_dec(r, q))


@functools.lru_cache(maxsize=1 << 16)
def exp(x):
    """e^x, correctly rounded (decimal's exp is correctly rounded at its precision)."""
    with localcontext() as ctx:
        ctx.prec = WORK_DIGITS
        return float(Decimal(x).exp())


def log(x):
    """Natural logarithm of x > 0, correctly rounded."""
    if not x > 0.0:
        raise ValueError("detmath.log: argument %r is not > 0" % (x,))
    with localcontext() as ctx:
        ctx.prec = WORK_DIGITS
        return float(Decimal(x).ln())


def pow(x, y):  # the name of the math function it replaces (shadows the builtin)
    """x^y for x > 0, correctly rounded."""
    if not x > 0.0:
        raise ValueError("detmath.pow: base %r is not > 0" % (x,))
    with localcontext() as ctx:
        ctx.prec = WORK_DIGITS
        return float((Decimal(y) * Decimal(x).ln()).exp())


def sq(x):
    """x * x: one correctly rounded product (Python's x ** 2 calls the C library's pow,
    which misrounds about 1 square in 1,000 and differs between its FMA and non-FMA
    builds); works on floats and arrays."""
    return x * x


def cube(x):
    """(x * x) * x, for the same reason as sq."""
    return (x * x) * x


def _elementwise(fn, a):
    a = np.asarray(a, dtype=float)
    return np.array([fn(float(v)) for v in a.ravel()]).reshape(a.shape)


def vsin(a):
    """sin elementwise (correctly rounded) on an array."""
    return _elementwise(sin, a)


def vcos(a):
    """cos elementwise (correctly rounded) on an array."""
    return _elementwise(cos, a)


def vexp(a):
    """exp elementwise (correctly rounded) on an array."""
    return _elementwise(exp, a)


# ---- linear algebra without BLAS --------------------------------------------------------
def mm(a, b):
    """Matrix product a @ b as elementwise products and an ordered reduction (no BLAS)."""
    return np.add.reduce(a[:, :, None] * b[None, :, :], axis=1)


def mv(a, x):
    """Matrix-vector product a @ x without BLAS."""
    return np.add.reduce(a * x[None, :], axis=1)


def dot(a, b):
    """Inner product of two vectors without BLAS."""
    return float(np.add.reduce(a * b))


def inv(a):
    """Inverse of a small square matrix by Gauss-Jordan elimination with partial
    pivoting, in Python floats.  Raises ZeroDivisionError when a pivot is exactly 0."""
    n = len(a)
    m = [[float(a[i][j]) for j in range(n)] + [1.0 if i == j else 0.0 for j in range(n)]
         for i in range(n)]
    for c in range(n):
        p = max(range(c, n), key=lambda i: abs(m[i][c]))
        if m[p][c] == 0.0:
            raise ZeroDivisionError("detmath.inv: singular matrix")
        m[c], m[p] = m[p], m[c]
        piv = m[c][c]
        m[c] = [v / piv for v in m[c]]
        for i in range(n):
            if i != c and m[i][c] != 0.0:
                f = m[i][c]
                m[i] = [v - f * w for v, w in zip(m[i], m[c], strict=True)]
    return np.array([row[n:] for row in m])


# ---- normal deviates --------------------------------------------------------------------
class Normal:
    """numpy's legacy RandomState.normal (Marsaglia's polar method on the Mersenne
    Twister doubles), with the correctly rounded log: the same stream as
    RandomState(seed).normal except where the C library's log is off by one bit."""

    def __init__(self, seed):
        self.rs = np.random.RandomState(seed)
        self.spare = None

    def _one(self):
        if self.spare is not None:
            v, self.spare = self.spare, None
            return v
        while True:
            x1 = 2.0 * float(self.rs.random_sample()) - 1.0
            x2 = 2.0 * float(self.rs.random_sample()) - 1.0
            r2 = x1 * x1 + x2 * x2
            if r2 < 1.0 and r2 != 0.0:
                break
        f = math.sqrt(-2.0 * log(r2) / r2)      # sqrt: IEEE, correctly rounded
        self.spare = f * x1
        return f * x2

    def normal(self, size=None):
        """One deviate (size None) or an array of `size` deviates."""
        if size is None:
            return self._one()
        return np.array([self._one() for _ in range(size)])
