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
 */
#include "ud_internal.h"

/* Validation of every input before anything is computed. */
static igi_status ud_check_time(size_t n, const igi_real *ud,
                                const igi_real *phi, size_t ld_phi,
                                size_t p, const igi_real *g, size_t ld_g,
                                const igi_real *q, const igi_ud_work *work)
{
    igi_status st;
    size_t k;

    if (ud == NULL || phi == NULL || work == NULL ||
        (p > 0U && (g == NULL || q == NULL))) {
        return IGI_ERR_NULL;
    }
    st = igi_ud_check_dim(n);
    if (st != IGI_OK) {
        return st;
    }
    if (ld_phi < n || p > (size_t)IGI_MAX_NOISE || (p > 0U && ld_g < p)) {
        return IGI_ERR_DIMENSION;
    }
    if (igi_ud_check_finite_mat(phi, n, n, ld_phi) != IGI_OK) {
        return IGI_ERR_NONFINITE;
    }
    if (p > 0U) {
        if (igi_ud_check_finite_mat(g, n, p, ld_g) != IGI_OK ||
            igi_ud_check_finite_vec(q, p) != IGI_OK) {
            return IGI_ERR_NONFINITE;
        }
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

igi_status igi_ud_thornton(size_t n, igi_real *ud,
                           const igi_real *phi, size_t ld_phi,
                           size_t p, const igi_real *g, size_t ld_g,
                           const igi_real *q, igi_ud_work *work)
{
    igi_real *stage;
    size_t m;        /* columns of W: n + p */
    size_t i, j, k;
    igi_status st;

    st = ud_check_time(n, ud, phi, ld_phi, p, g, ld_g, q, work);
    if (st != IGI_OK) {
        return st;
    }
    stage = work->ud;
    m = n + p;

    /* W = [Phi U | G], weights [D | q].  (Phi U)_ik = Phi_ik +
     * sum_{l < k} Phi_il U_lk; zero Phi entries (most of a navigation
     * transition matrix) are skipped. */
    for (i = 0U; i < n; ++i) {
        const igi_real *phi_i = phi + i * ld_phi;
        for (k = 0U; k < n; ++k) {
            igi_real sum = phi_i[k];
            size_t l;
            for (l = 0U; l < k; ++l) {
                if (phi_i[l] != IGI_R(0.0)) {
                    sum += phi_i[l] * ud[IGI_UD_IDX(l, k)];
                }
            }
            work->w[i][k] = sum;
        }
        for (k = 0U; k < p; ++k) {
            work->w[i][n + k] = g[i * ld_g + k];
        }
    }
    for (k = 0U; k < n; ++k) {
        work->dw[k] = ud[IGI_UD_IDX(k, k)];
    }
    for (k = 0U; k < p; ++k) {
        work->dw[n + k] = q[k];
    }
    /* Squared weighted norm of each row before orthogonalization: the new
     * P_jj, the scale against which D'_j is judged. */
    for (j = 0U; j < n; ++j) {
        igi_real sum = IGI_R(0.0);
        for (k = 0U; k < m; ++k) {
            sum += work->dw[k] * work->w[j][k] * work->w[j][k];
        }
        work->sig[j] = sum;
    }

    for (j = n; j-- > 0U;) {
        const igi_real *wj = work->w[j];
        igi_real dj = IGI_R(0.0);
        for (k = 0U; k < m; ++k) {
            work->dwv[k] = work->dw[k] * wj[k];
            dj += work->dwv[k] * wj[k];
        }
        /* Row j lies (numerically) in the span of the rows below it: the
         * predicted P would be singular. */
        if (!IGI_ISFINITE(dj) || !(dj >= IGI_REAL_MIN) ||
            !(dj > IGI_UD_MWGS_REL * work->sig[j])) {
            return IGI_ERR_NUMERIC;
        }
        stage[IGI_UD_IDX(j, j)] = dj;
        for (i = 0U; i < j; ++i) {
            igi_real *wi = work->w[i];
            igi_real dot = IGI_R(0.0);
            igi_real uij;
            for (k = 0U; k < m; ++k) {
                dot += wi[k] * work->dwv[k];
            }
            uij = dot / dj;
            stage[IGI_UD_IDX(i, j)] = uij;
            for (k = 0U; k < m; ++k) {
                wi[k] -= uij * wj[k];
            }
        }
    }
    /* An overflowed U_ij would have made row i non-finite and failed the
     * test on D'_i: the staged factors are finite. */
    return igi_ud_copy(ud, stage, IGI_UD_LEN(n));
}
