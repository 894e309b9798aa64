"""Quantiles of the chi-square, beta and Student t distributions, the project's own code.

The campaign statistics need three families of quantiles:

* chi-square, for the two-sided 95 % band of an average NEES or NIS over N runs (the sum of
  N independent chi-square(d) variables is chi-square(N d); its band is divided by N), with
  degrees of freedom from 1 to ~1e7;
* beta, for the Clopper-Pearson exact interval of a binomial proportion;
* Student t, for the interval of a paired mean.

Standard library only (math), so that the statistics do not depend on scipy; the tests
compare every function with scipy.stats to ~1e-10 relative.  Methods: the regularized
incomplete gamma function by its power series (x < a + 1) or its continued fraction (modified
Lentz), the regularized incomplete beta function by its continued fraction, both with the
prefactor x^a e^-x / Gamma(a + 1) (resp. the beta prefactor) computed through Stirling's
series for large arguments so that no large logarithms cancel; the inverse by Newton's method
on the smaller tail, kept inside a bisection bracket.
"""

import functools
import math

_LOG_2PI_HALF = 0.5 * math.log(2.0 * math.pi)
_MAX_ITER = 1000000


def _stirling_corr(z):
    """lgamma(z) - ((z - 0.5) log z - z + log sqrt(2 pi)) for z >= 10 (error < 1e-16)."""
    z2 = 1.0 / (z * z)
    return (1.0 / 12.0 - z2 * (1.0 / 360.0 - z2 * (1.0 / 1260.0 - z2 * (
        1.0 / 1680.0 - z2 * (1.0 / 1188.0 - z2 * (691.0 / 360360.0)))))) / z


def _log_gamma_prefactor(a, x):
    """log(x^a e^-x / Gamma(a + 1)), accurate also when a and x are large and close."""
    if a < 10.0:
        return a * math.log(x) - x - math.lgamma(a + 1.0)
    t = (x - a) / a
    # lgamma(a + 1) = log a + lgamma(a) with Stirling's series for lgamma(a).
    return (a * (math.log1p(t) - t) - 0.5 * math.log(a) - _LOG_2PI_HALF
            - _stirling_corr(a))


def gammainc_pq(a, x):
    """(P(a, x), Q(a, x)): the regularized lower and upper incomplete gamma functions.

    The one computed directly (series for x < a + 1, continued fraction otherwise) is
    accurate to a few ulp relative; the other is one minus it."""
    if a <= 0.0 or x < 0.0 or math.isnan(x):
        raise ValueError("gammainc_pq needs a > 0 and x >= 0, got a=%r x=%r" % (a, x))
    if x == 0.0:
        return 0.0, 1.0
    if math.isinf(x):
        return 1.0, 0.0
    lpre = _log_gamma_prefactor(a, x)
    if x < a + 1.0:
        term = 1.0
        s = 1.0
        n = 0
        while n < _MAX_ITER:
            n += 1
            term *= x / (a + n)
            s += term
            if abs(term) < abs(s) * 1e-17:
                break
        p = math.exp(lpre) * s
        return p, 1.0 - p
    # Q = x^a e^-x / Gamma(a) * 1/(x + 1 - a - 1(1 - a)/(x + 3 - a - ...)), modified Lentz.
    tiny = 1e-300
    b = x + 1.0 - a
    c = 1.0 / tiny
    d = 1.0 / b
    h = d
    i = 0
    while i < _MAX_ITER:
        i += 1
        an = -i * (i - a)
        b += 2.0
        d = an * d + b
        if abs(d) < tiny:
            d = tiny
        c = b + an / c
        if abs(c) < tiny:
            c = tiny
        d = 1.0 / d
        delta = d * c
        h *= delta
        if abs(delta - 1.0) < 1e-16:
            break
    q = math.exp(lpre) * a * h
    return 1.0 - q, q


def _log_beta_prefactor(a, b, x):
    """log(x^a (1 - x)^b / B(a, b))."""
    if a >= 10.0 and b >= 10.0:
        s = a + b
        return (a * math.log(x * s / a) + b * math.log1p(-x) + b * math.log(s / b)
                + 0.5 * math.log(a * b / s) - _LOG_2PI_HALF
                + _stirling_corr(s) - _stirling_corr(a) - _stirling_corr(b))
    if b >= 10.0 or a >= 10.0:
        small, big = (a, b) if b >= 10.0 else (b, a)
        # lgamma(big) - lgamma(small + big) by Stirling, without the large logarithms.
        diff = (-(big - 0.5) * math.log1p(small / big) - small * math.log(small + big) + small
                + _stirling_corr(big) - _stirling_corr(small + big))
        return a * math.log(x) + b * math.log1p(-x) - math.lgamma(small) - diff
    return (a * math.log(x) + b * math.log1p(-x)
            + math.lgamma(a + b) - math.lgamma(a) - math.lgamma(b))


def _betacf(a, b, x):
    """The continued fraction of I_x(a, b) (modified Lentz)."""
    tiny = 1e-300
    qab = a + b
    qap = a + 1.0
    qam = a - 1.0
    c = 1.0
    d = 1.0 - qab * x / qap
    if abs(d) < tiny:
        d = tiny
    d = 1.0 / d
    h = d
    m = 0
    while m < _MAX_ITER:
        m += 1
        m2 = 2 * m
        aa = m * (b - m) * x / ((qam + m2) * (a + m2))
        d = 1.0 + aa * d
        if abs(d) < tiny:
            d = tiny
        c = 1.0 + aa / c
        if abs(c) < tiny:
            c = tiny
        d = 1.0 / d
        h *= d * c
        aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2))
        d = 1.0 + aa * d
        if abs(d) < tiny:
            d = tiny
        c = 1.0 + aa / c
        if abs(c) < tiny:
            c = tiny
        d = 1.0 / d
        delta = d * c
        h *= delta
        if abs(delta - 1.0) < 1e-16:
            break
    return h


def betainc_pq(a, b, x):
    """(I_x(a, b), 1 - I_x(a, b)): the regularized incomplete beta function and its
    complement; the one computed directly is accurate to a few ulp relative."""
    if a <= 0.0 or b <= 0.0 or not 0.0 <= x <= 1.0:
        raise ValueError("betainc_pq needs a, b > 0 and 0 <= x <= 1, got %r %r %r" % (a, b, x))
    if x == 0.0:
        return 0.0, 1.0
    if x == 1.0:
        return 1.0, 0.0
    if x < (a + 1.0) / (a + b + 2.0):
        i = math.exp(_log_beta_prefactor(a, b, x)) * _betacf(a, b, x) / a
        return i, 1.0 - i
    ic = math.exp(_log_beta_prefactor(b, a, 1.0 - x)) * _betacf(b, a, 1.0 - x) / b
    return 1.0 - ic, ic


def _invert(tails, pdf, p, lo, hi, x0):
    """The x in [lo, hi] where the distribution function reaches p.

    tails(x) -> (F(x), 1 - F(x)); pdf(x) the density.  Newton's method on the smaller
    tail (F - p for p <= 0.5, else (1 - p) - (1 - F)), falling back to bisection whenever a
    step leaves the bracket; stops when the step is below 1e-15 relative."""
    lower = p <= 0.5
    target = p if lower else 1.0 - p
    x = min(max(x0, lo), hi)
    if not lo < x < hi:
        x = 0.5 * (lo + hi) if math.isfinite(hi) else lo + 1.0
    for _ in range(400):
        f, fc = tails(x)
        r = (f - target) if lower else (target - fc)
        if r == 0.0:
            return x
        if r < 0.0:
            lo = x
        else:
            hi = x
        d = pdf(x)
        step = r / d if d > 0.0 and math.isfinite(d) else math.inf
        xn = x - step
        if not lo < xn < hi:
            xn = 0.5 * (lo + hi) if math.isfinite(hi) else 2.0 * x - lo + 1.0
        if abs(xn - x) <= 1e-15 * abs(x) or hi - lo <= 1e-15 * abs(x):
            return xn
        x = xn
    return x


@functools.lru_cache(maxsize=4096)
def chi2_ppf(p, dof):
    """The p-quantile of the chi-square distribution with dof (> 0) degrees of freedom."""
    if not 0.0 < p < 1.0 or not dof > 0.0:
        raise ValueError("chi2_ppf needs 0 < p < 1 and dof > 0, got p=%r dof=%r" % (p, dof))
    a = 0.5 * dof

    def tails(x):
        return gammainc_pq(a, 0.5 * x)

    def pdf(x):
        if x <= 0.0:
            return 0.0
        y = 0.5 * x
        return 0.5 * math.exp(_log_gamma_prefactor(a, y)) * a / y

    # Wilson-Hilferty start: chi2 ~ dof (1 - 2/(9 dof) + z sqrt(2/(9 dof)))^3.
    z = normal_ppf(p)
    w = 2.0 / (9.0 * dof)
    x0 = dof * max(1.0 - w + z * math.sqrt(w), 0.1) ** 3
    return _invert(tails, pdf, p, 0.0, math.inf, x0)


def normal_ppf(p):
    """The p-quantile of the standard normal distribution (Acklam's rational approximation,
    refined by one Halley step on erfc: ~1e-15)."""
    if not 0.0 < p < 1.0:
        raise ValueError("normal_ppf needs 0 < p < 1, got %r" % p)
    a = (-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
         1.383577518672690e+02, -3.066479806614716e+01, 2.506628277459239e+00)
    b = (-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
         6.680131188771972e+01, -1.328068155288572e+01)
    c = (-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
         -2.549732539343734e+00, 4.374664141464968e+00, 2.938163982698783e+00)
    d = (7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
         3.754408661907416e+00)
    q = min(p, 1.0 - p)
    if q < 0.02425:
        r = math.sqrt(-2.0 * math.log(q))
        x = (((((c[0] * r + c[1]) * r + c[2]) * r + c[3]) * r + c[4]) * r + c[5]) / \
            ((((d[0] * r + d[1]) * r + d[2]) * r + d[3]) * r + 1.0)
    else:
        r = q - 0.5
        s = r * r
        x = (((((a[0] * s + a[1]) * s + a[2]) * s + a[3]) * s + a[4]) * s + a[5]) * r / \
            (((((b[0] * s + b[1]) * s + b[2]) * s + b[3]) * s + b[4]) * s + 1.0)
    # x is the q-quantile (q <= 0.5, x <= 0); Halley step on 0.5 erfc(-x / sqrt 2) = q.
    e = 0.5 * math.erfc(-x / math.sqrt(2.0)) - q
    u = e * math.sqrt(2.0 * math.pi) * math.exp(0.5 * x * x)
    x = x - u / (1.0 + 0.5 * x * u)
    return x if p <= 0.5 else -x


@functools.lru_cache(maxsize=4096)
def beta_ppf(p, a, b):
    """The p-quantile of the beta distribution with shapes a, b (> 0)."""
    if not 0.0 < p < 1.0 or not (a > 0.0 and b > 0.0):
        raise ValueError("beta_ppf needs 0 < p < 1, a, b > 0, got %r %r %r" % (p, a, b))

    def tails(x):
        return betainc_pq(a, b, x)

    def pdf(x):
        if x <= 0.0 or x >= 1.0:
            return 0.0
        return math.exp(_log_beta_prefactor(a, b, x)) / (x * (1.0 - x))

    m = a / (a + b)
    sd = math.sqrt(a * b / ((a + b) ** 2 * (a + b + 1.0)))
    x0 = m + normal_ppf(p) * sd
    if not 0.0 < x0 < 1.0:
        x0 = m
    return _invert(tails, pdf, p, 0.0, 1.0, x0)


@functools.lru_cache(maxsize=4096)
def t_ppf(p, dof):
    """The p-quantile of Student's t distribution with dof (> 0) degrees of freedom.

    For t > 0, P(|T| > t) = I_y(dof/2, 1/2) with y = dof / (dof + t^2), i.e.
    P(|T| <= t) = I_{1-y}(1/2, dof/2): the quantile comes from beta_ppf of 1 - y, which
    keeps its relative precision when dof is large (1 - y small)."""
    if not 0.0 < p < 1.0 or not dof > 0.0:
        raise ValueError("t_ppf needs 0 < p < 1 and dof > 0, got p=%r dof=%r" % (p, dof))
    if p == 0.5:
        return 0.0
    q = p if p > 0.5 else 1.0 - p
    u = beta_ppf(2.0 * q - 1.0, 0.5, 0.5 * dof)   # u = 1 - y = t^2 / (dof + t^2)
    t = math.sqrt(dof * u / (1.0 - u))
    return t if p > 0.5 else -t


def chi2_band95(n_runs, dim):
    """The two-sided 95 % band of an average over n_runs of a chi-square(dim) NEES:
    [chi2_ppf(0.025, n dim) / n, chi2_ppf(0.975, n dim) / n]."""
    k = float(n_runs) * float(dim)
    return [chi2_ppf(0.025, k) / n_runs, chi2_ppf(0.975, k) / n_runs]


def clopper_pearson(k, n, level=0.95):
    """The exact (Clopper-Pearson) two-sided interval of a binomial proportion k/n."""
    if n <= 0 or not 0 <= k <= n:
        raise ValueError("clopper_pearson needs 0 <= k <= n, n > 0, got k=%r n=%r" % (k, n))
    alpha = 1.0 - level
    lo = 0.0 if k == 0 else beta_ppf(0.5 * alpha, float(k), float(n - k + 1))
    hi = 1.0 if k == n else beta_ppf(1.0 - 0.5 * alpha, float(k + 1), float(n - k))
    return [lo, hi]
