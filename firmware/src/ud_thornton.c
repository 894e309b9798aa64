/*
 * ud_thornton.c -- time update of U-D factors by modified weighted
 * Gram-Schmidt (Thornton's method).
 *
 * Bierman (1977), Factorization Methods for Discrete Sequential Estimation,
 * ch. VI (Thornton 1976): with W = [Phi U | G] (n x (n+p)) and weights
 * Dw = diag(D, q), the predicted covariance is W Dw W^T.  Orthogonalizing
 * the rows of W against each other in the Dw-weighted inner product, from
 * the last row up (modified Gram-Schmidt), gives W = U' V with V's rows
 * Dw-orthogonal: then D'_j = ||v_j||^2_Dw and U'_ij = <w_i, v_j>_Dw / D'_j.
 * P itself is never formed.
 *
 * Structure used, without changing a single result bit: every term left
 * out is an exact zero (a zero entry times a finite value), and every sum
 * that remains keeps the order of the plain dense loops.
 *  - Phi U is formed from the nonzero entries of each row of Phi only (a
 *    navigation transition matrix is about half zeros).
 *  - With G a selection of states (igi_ud_thornton_sel), the G columns of
 *    states below j hold exact zeros in row j when it is orthogonalized
 *    (see mwgs), so they are left out of its dot products and updates.
 *  - Four rows are orthogonalized against row j together: four independent
 *    sums (each in the one-row order), one load of row j per four rows.
 */
#include "ud_internal.h"

/* The pattern of Phi into work (phi_len, phi_col) and its finiteness
 * check: a zero is finite, every nonzero entry is tested (NaN != 0). */
static igi_status phi_pattern(size_t n, const igi_real *phi, size_t ld_phi,
                              igi_ud_work *work)
{
    size_t i, k;
    for (i = 0U; i < n; ++i) {
        const igi_real *phi_i = phi + i * ld_phi;
        unsigned char len = 0U;
        for (k = 0U; k < n; ++k) {
            if (phi_i[k] != IGI_R(0.0)) {
                if (!IGI_ISFINITE(phi_i[k])) {
                    return IGI_ERR_NONFINITE;
                }
                work->phi_col[i][len] = (unsigned char)k;
                ++len;
            }
        }
        work->phi_len[i] = len;
    }
    return IGI_OK;
}

/* Checks shared by both entry points, in the order of igi_ud_thornton's
 * validation: pointers, n, ld_phi and p; each entry point then checks its
 * own G, Phi (phi_pattern), q and the factors (factors_and_q). */
static igi_status check_args(size_t n, const igi_real *ud, const igi_real *phi,
                            size_t ld_phi, size_t p, const igi_ud_work *work)
{
    igi_status st;
    if (ud == NULL || phi == NULL || work == NULL) {
        return IGI_ERR_NULL;
    }
    st = igi_ud_check_dim(n);
    if (st != IGI_OK) {
        return st;
    }
    if (ld_phi < n || p > (size_t)IGI_MAX_NOISE) {
        return IGI_ERR_DIMENSION;
    }
    return IGI_OK;
}

static igi_status factors_and_q(size_t n, const igi_real *ud, size_t p,
                                const igi_real *q)
{
    igi_status st;
    size_t k;
    if (p > 0U && igi_ud_check_finite_vec(q, p) != IGI_OK) {
        return IGI_ERR_NONFINITE;
    }
    st = igi_ud_check_factors(n, ud);
    if (st != IGI_OK) {
        return st;
    }
    for (k = 0U; k < p; ++k) {
        if (q[k] < IGI_R(0.0)) {
            return IGI_ERR_NOT_POSITIVE;
        }
    }
    return IGI_OK;
}

/* W's first n columns, (Phi U)_ik = Phi_ik + sum_{l < k} Phi_il U_lk over
 * the nonzero Phi_il, l increasing; weights dw[0..n) = D. */
static void form_phi_u(size_t n, const igi_real *ud, const igi_real *phi,
                       size_t ld_phi, igi_ud_work *work)
{
    size_t i, k, s;
    for (i = 0U; i < n; ++i) {
        const igi_real *phi_i = phi + i * ld_phi;
        const unsigned char *col = work->phi_col[i];
        const size_t len = work->phi_len[i];
        size_t below = 0U;                   /* col[0..below) are < k */
        for (k = 0U; k < n; ++k) {
            const igi_real *u_k = ud + IGI_UD_IDX(0U, k);  /* column k of U */
            igi_real sum = phi_i[k];
            for (s = 0U; s < below; ++s) {
                sum += phi_i[col[s]] * u_k[col[s]];
            }
            work->w[i][k] = sum;
            if (below < len && col[below] == k) {
                ++below;
            }
        }
    }
    for (k = 0U; k < n; ++k) {
        work->dw[k] = ud[IGI_UD_IDX(k, k)];
    }
}

/* s[r] += sum_{k0 <= k < k1} a_r[k] v[k] for the four rows a_r, each sum in
 * increasing k. */
static void dot4(const igi_real *a0, const igi_real *a1, const igi_real *a2,
                 const igi_real *a3, const igi_real *v, size_t k0, size_t k1,
                 igi_real s[4])
{
    igi_real s0 = s[0], s1 = s[1], s2 = s[2], s3 = s[3];
    size_t k;
    for (k = k0; k < k1; ++k) {
        const igi_real vk = v[k];
        s0 += a0[k] * vk;
        s1 += a1[k] * vk;
        s2 += a2[k] * vk;
        s3 += a3[k] * vk;
    }
    s[0] = s0;
    s[1] = s1;
    s[2] = s2;
    s[3] = s3;
}

/* a_r[k] -= u[r] x[k], k0 <= k < k1, for the four rows a_r. */
static void sub4(igi_real *a0, igi_real *a1, igi_real *a2, igi_real *a3,
                 const igi_real u[4], const igi_real *x, size_t k0, size_t k1)
{
    const igi_real u0 = u[0], u1 = u[1], u2 = u[2], u3 = u[3];
    size_t k;
    for (k = k0; k < k1; ++k) {
        const igi_real xk = x[k];
        a0[k] -= u0 * xk;
        a1[k] -= u1 * xk;
        a2[k] -= u2 * xk;
        a3[k] -= u3 * xk;
    }
}

/*
 * The orthogonalization of the rows of W (n x m; w, dw, sig and g_lo set)
 * into stage.  Row j is nonzero only in columns [0, n) and [n + g_lo[j], m)
 * when it is processed; the others are left out of its sums and updates.
 * (For a selection G with columns in increasing state order, g_lo[j] counts
 * the inputs of states < j: such a column starts as zero in row j, and row j
 * only ever changes by multiples of rows l > j, which by the same argument
 * are zero there.)  IGI_ERR_NUMERIC as igi_ud_thornton.
 */
static igi_status mwgs(size_t n, size_t m, igi_ud_work *work, igi_real *stage)
{
    igi_real *dwv = work->dwv;
    size_t i, j, k;

    for (j = n; j-- > 0U;) {
        const size_t g0 = n + (size_t)work->g_lo[j];
        igi_real *wj = work->w[j];
        igi_real dj = IGI_R(0.0);
        for (k = 0U; k < n; ++k) {
            dwv[k] = work->dw[k] * wj[k];
            dj += dwv[k] * wj[k];
        }
        for (k = g0; k < m; ++k) {
            dwv[k] = work->dw[k] * wj[k];
            dj += dwv[k] * wj[k];
        }
        /* Row j lies (numerically) in the span of the rows below it: the
         * predicted P would be singular. */
        if (!IGI_ISFINITE(dj) || !(dj >= IGI_REAL_MIN) ||
            !(dj > IGI_UD_MWGS_REL * work->sig[j])) {
            return IGI_ERR_NUMERIC;
        }
        stage[IGI_UD_IDX(j, j)] = dj;
        for (i = 0U; i + 4U <= j; i += 4U) {
            igi_real *w0 = work->w[i], *w1 = work->w[i + 1U];
            igi_real *w2 = work->w[i + 2U], *w3 = work->w[i + 3U];
            igi_real u[4] = { IGI_R(0.0), IGI_R(0.0), IGI_R(0.0), IGI_R(0.0) };
            size_t r;
            dot4(w0, w1, w2, w3, dwv, 0U, n, u);
            dot4(w0, w1, w2, w3, dwv, g0, m, u);
            for (r = 0U; r < 4U; ++r) {
                u[r] = u[r] / dj;
                stage[IGI_UD_IDX(i + r, j)] = u[r];
            }
            sub4(w0, w1, w2, w3, u, wj, 0U, n);
            sub4(w0, w1, w2, w3, u, wj, g0, m);
        }
        for (; i < j; ++i) {
            igi_real *wi = work->w[i];
            igi_real dot = IGI_R(0.0);
            igi_real uij;
            for (k = 0U; k < n; ++k) {
                dot += wi[k] * dwv[k];
            }
            for (k = g0; k < m; ++k) {
                dot += wi[k] * dwv[k];
            }
            uij = dot / dj;
            stage[IGI_UD_IDX(i, j)] = uij;
            for (k = 0U; k < n; ++k) {
                wi[k] -= uij * wj[k];
            }
            for (k = g0; k < m; ++k) {
                wi[k] -= uij * wj[k];
            }
        }
    }
    return IGI_OK;
}

/* Squared weighted norm of row j of W before orthogonalization over its
 * first n columns: the new P_jj (less the noise the caller adds), the scale
 * against which D'_j is judged. */
static igi_real row_norm_phi_u(size_t n, const igi_ud_work *work, size_t j)
{
    igi_real sum = IGI_R(0.0);
    size_t k;
    for (k = 0U; k < n; ++k) {
        sum += work->dw[k] * work->w[j][k] * work->w[j][k];
    }
    return sum;
}

igi_status igi_ud_thornton(size_t n, igi_real *ud,
                           const igi_real *phi, size_t ld_phi,
                           size_t p, const igi_real *g, size_t ld_g,
                           const igi_real *q, igi_ud_work *work)
{
    const size_t m = n + p;      /* columns of W */
    size_t i, k;
    igi_status st;

    if (p > 0U && (g == NULL || q == NULL)) {
        return IGI_ERR_NULL;
    }
    st = check_args(n, ud, phi, ld_phi, p, work);
    if (st != IGI_OK) {
        return st;
    }
    if (p > 0U && ld_g < p) {
        return IGI_ERR_DIMENSION;
    }
    st = phi_pattern(n, phi, ld_phi, work);
    if (st != IGI_OK) {
        return st;
    }
    if (p > 0U && igi_ud_check_finite_mat(g, n, p, ld_g) != IGI_OK) {
        return IGI_ERR_NONFINITE;
    }
    st = factors_and_q(n, ud, p, q);
    if (st != IGI_OK) {
        return st;
    }

    /* W = [Phi U | G], weights [D | q]; G taken as dense. */
    form_phi_u(n, ud, phi, ld_phi, work);
    for (k = 0U; k < p; ++k) {
        work->dw[n + k] = q[k];
    }
    for (i = 0U; i < n; ++i) {
        igi_real sum;
        for (k = 0U; k < p; ++k) {
            work->w[i][n + k] = g[i * ld_g + k];
        }
        sum = row_norm_phi_u(n, work, i);
        for (k = n; k < m; ++k) {
            sum += work->dw[k] * work->w[i][k] * work->w[i][k];
        }
        work->sig[i] = sum;
        work->g_lo[i] = 0U;
    }
    st = mwgs(n, m, work, work->ud);
    if (st != IGI_OK) {
        return st;
    }
    /* An overflowed U_ij would have made row i non-finite and failed the
     * test on D'_i: the staged factors are finite. */
    return igi_ud_copy(ud, work->ud, IGI_UD_LEN(n));
}

igi_status igi_ud_thornton_sel(size_t n, igi_real *ud,
                               const igi_real *phi, size_t ld_phi,
                               size_t p, const size_t *sel, const igi_real *q,
                               igi_ud_work *work)
{
    const size_t m = n + p;      /* columns of W */
    size_t i, k, below;
    igi_status st;

    if (p > 0U && (sel == NULL || q == NULL)) {
        return IGI_ERR_NULL;
    }
    st = check_args(n, ud, phi, ld_phi, p, work);
    if (st != IGI_OK) {
        return st;
    }
    for (k = 0U; k < p; ++k) {
        if (sel[k] >= n || (k > 0U && sel[k] <= sel[k - 1U])) {
            return IGI_ERR_RANGE;
        }
    }
    st = phi_pattern(n, phi, ld_phi, work);
    if (st != IGI_OK) {
        return st;
    }
    st = factors_and_q(n, ud, p, q);
    if (st != IGI_OK) {
        return st;
    }

    /* W = [Phi U | G], weights [D | q], G's column k = e_sel[k].  Row i's
     * weighted norm: its Phi U part plus q of its own input (q * 1 * 1, the
     * other G terms being zeros). */
    form_phi_u(n, ud, phi, ld_phi, work);
    for (k = 0U; k < p; ++k) {
        work->dw[n + k] = q[k];
    }
    below = 0U;                              /* inputs of states < i */
    for (i = 0U; i < n; ++i) {
        work->sig[i] = row_norm_phi_u(n, work, i);
        for (k = 0U; k < p; ++k) {
            work->w[i][n + k] = (sel[k] == i) ? IGI_R(1.0) : IGI_R(0.0);
        }
        work->g_lo[i] = (unsigned char)below;
        if (below < p && sel[below] == i) {
            work->sig[i] += q[below];
            ++below;
        }
    }
    st = mwgs(n, m, work, work->ud);
    if (st != IGI_OK) {
        return st;
    }
    /* As igi_ud_thornton: the staged factors are finite. */
    return igi_ud_copy(ud, work->ud, IGI_UD_LEN(n));
}
