"""ud_ref.py -- reference covariance updates for the U-D kernel tests.

Three families, all for P = U D U^T with U unit upper triangular:

* numpy, in any floating dtype (float64 as reference, float32 to preview
  what a single-precision build does): the conventional covariance time
  update Phi P Phi^T + G diag(q) G^T, the simple Kalman measurement update
  and the Joseph form, and the U-D algorithms themselves (modified Cholesky,
  Bierman measurement update, Thornton MWGS time update) written from
  Bierman (1977), Factorization Methods for Discrete Sequential Estimation.
* high precision (decimal, 50 significant digits) conventional updates on
  lists of Decimal, used for every expected value written to tests/golden/:
  they do not depend on BLAS, CPU or numpy version, so regenerating the
  golden files reproduces them byte for byte on any machine.
* small helpers to compare matrices in a scale-free way.
"""
from decimal import Decimal, localcontext

import numpy as np

HP_DIGITS = 50


# --------------------------------------------------------------------------
# Conventional covariance form, numpy
# --------------------------------------------------------------------------
def conv_time_update(P, Phi, G, q, dtype=np.float64):
    """Phi P Phi^T + G diag(q) G^T in dtype."""
    P, Phi, G, q = (np.asarray(a, dtype=dtype) for a in (P, Phi, G, q))
    return Phi @ P @ Phi.T + (G * q) @ G.T


def kalman_update(P, h, r, residual, dtype=np.float64):
    """Simple form P - K h^T P; returns (P', dx, s)."""
    P, h = np.asarray(P, dtype=dtype), np.asarray(h, dtype=dtype)
    ph = P @ h
    s = h @ ph + dtype(r)
    k = ph / s
    return P - np.outer(k, ph), k * dtype(residual), s


def joseph_update(P, h, r, residual, dtype=np.float64):
    """Joseph form (I - K h^T) P (I - K h^T)^T + K r K^T; (P', dx, s)."""
    P, h = np.asarray(P, dtype=dtype), np.asarray(h, dtype=dtype)
    ph = P @ h
    s = h @ ph + dtype(r)
    k = ph / s
    m = P - np.outer(k, h @ P)            # (I - K h^T) P
    mh = m @ h
    return m - np.outer(mh, k) + dtype(r) * np.outer(k, k), k * dtype(residual), s


# --------------------------------------------------------------------------
# U-D algorithms, numpy (same operation order as firmware/src/ud_*.c)
# --------------------------------------------------------------------------
def ud_factor(P, dtype=np.float64):
    """Modified Cholesky P = U diag(d) U^T, last column first."""
    a = np.array(P, dtype=dtype)
    n = a.shape[0]
    u = np.eye(n, dtype=dtype)
    d = np.zeros(n, dtype=dtype)
    for j in range(n - 1, -1, -1):
        d[j] = a[j, j]
        if not d[j] > 0:
            raise ValueError("not positive definite")
        for k in range(j):
            u[k, j] = a[k, j] / d[j]
            a[:k + 1, k] -= u[:k + 1, j] * a[k, j]
    return u, d


def ud_to_cov(u, d):
    return (u * d) @ u.T


def ud_bierman(u, d, h, r, residual, dtype=np.float64):
    """Bierman scalar update; returns (U', d', dx, s)."""
    u, d = np.array(u, dtype=dtype), np.array(d, dtype=dtype)
    h = np.asarray(h, dtype=dtype)
    n = d.size
    f = u.T @ h
    v = d * f
    k = np.zeros(n, dtype=dtype)
    alpha = dtype(r)
    for j in range(n):
        beta = alpha
        alpha = beta + f[j] * v[j]
        d[j] = d[j] * (beta / alpha)
        lam = -f[j] / beta
        uj = u[:j, j].copy()
        u[:j, j] = uj + lam * k[:j]
        k[:j] += v[j] * uj
        k[j] = v[j]
    return u, d, k * (dtype(residual) / alpha), alpha


def ud_thornton(u, d, Phi, G, q, dtype=np.float64):
    """Thornton MWGS time update; returns (U', d')."""
    Phi, G = np.asarray(Phi, dtype=dtype), np.asarray(G, dtype=dtype)
    w = np.hstack([Phi @ np.asarray(u, dtype=dtype), G])
    dw = np.concatenate([np.asarray(d, dtype=dtype), np.asarray(q, dtype=dtype)])
    n = w.shape[0]
    u2 = np.eye(n, dtype=dtype)
    d2 = np.zeros(n, dtype=dtype)
    for j in range(n - 1, -1, -1):
        dwv = dw * w[j]
        d2[j] = dwv @ w[j]
        for i in range(j):
            u2[i, j] = (w[i] @ dwv) / d2[j]
            w[i] -= u2[i, j] * w[j]
    return u2, d2


# --------------------------------------------------------------------------
# High-precision conventional updates (lists of Decimal)
# --------------------------------------------------------------------------
def to_hp(a):
    """float / nested lists / numpy array -> Decimal (exact conversion)."""
    if isinstance(a, (list, tuple, np.ndarray)):
        return [to_hp(x) for x in a]
    return Decimal(float(a))


def to_float(a):
    """Decimal (nested) -> float, correctly rounded."""
    if isinstance(a, list):
        return [to_float(x) for x in a]
    return float(a)


def hp_time_update(P, Phi, G, q):
    """Phi P Phi^T + G diag(q) G^T on Decimal lists."""
    n, p = len(P), len(q)
    with localcontext() as ctx:
        ctx.prec = HP_DIGITS
        a = [[sum(Phi[i][k] * P[k][l] for k in range(n)) for l in range(n)]
             for i in range(n)]
        out = [[sum(a[i][l] * Phi[j][l] for l in range(n)) +
                sum(G[i][m] * q[m] * G[j][m] for m in range(p))
                for j in range(n)] for i in range(n)]
        for i in range(n):           # exact symmetry
            for j in range(i):
                out[i][j] = out[j][i]
        return out


def hp_meas_update(P, h, r, residual):
    """Kalman update on Decimal lists; returns (P', dx, s)."""
    n = len(P)
    with localcontext() as ctx:
        ctx.prec = HP_DIGITS
        ph = [sum(P[i][k] * h[k] for k in range(n)) for i in range(n)]
        s = sum(h[i] * ph[i] for i in range(n)) + r
        out = [[P[i][j] - ph[i] * ph[j] / s for j in range(n)] for i in range(n)]
        for i in range(n):
            for j in range(i):
                out[i][j] = out[j][i]
        dx = [ph[i] * residual / s for i in range(n)]
        return out, dx, s


# --------------------------------------------------------------------------
# Comparison helpers
# --------------------------------------------------------------------------
def scaled_error(P, ref):
    """max |P_ij - ref_ij| / sqrt(ref_ii ref_jj): scale-free element error."""
    P, ref = np.asarray(P, dtype=np.float64), np.asarray(ref, dtype=np.float64)
    s = np.sqrt(np.diag(ref))
    return float(np.max(np.abs(P - ref) / np.outer(s, s)))


def corr_cond(P):
    """2-norm condition number of the correlation matrix of P."""
    P = np.asarray(P, dtype=np.float64)
    s = np.sqrt(np.diag(P))
    return float(np.linalg.cond(P / np.outer(s, s)))


def packed(P):
    """Upper triangle column by column: (i, j), i <= j, at j(j+1)/2 + i."""
    n = len(P)
    return [P[i][j] for j in range(n) for i in range(j + 1)]


def unpacked(v, n):
    out = [[0.0] * n for _ in range(n)]
    for j in range(n):
        for i in range(j + 1):
            out[i][j] = out[j][i] = v[j * (j + 1) // 2 + i]
    return out
