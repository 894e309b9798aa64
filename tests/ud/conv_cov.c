/* conv_cov.c -- conventional covariance updates (see conv_cov.h). */
#include "conv_cov.h"

void conv_time_update(size_t n, igi_real *p, size_t ld,
                      const igi_real *phi, size_t ld_phi,
                      size_t np, const igi_real *g, size_t ld_g,
                      const igi_real *q, conv_work *w)
{
    size_t i, j, k;
    for (i = 0U; i < n; ++i) {                 /* A = Phi P */
        for (j = 0U; j < n; ++j) {
            igi_real sum = IGI_R(0.0);
            for (k = 0U; k < n; ++k) {
                sum += phi[i * ld_phi + k] * p[k * ld + j];
            }
            w->a[i][j] = sum;
        }
        for (k = 0U; k < np; ++k) {
            w->gq[i][k] = g[i * ld_g + k] * q[k];
        }
    }
    for (i = 0U; i < n; ++i) {                 /* P = A Phi^T + G Q G^T */
        for (j = i; j < n; ++j) {
            igi_real sum = IGI_R(0.0);
            for (k = 0U; k < n; ++k) {
                sum += w->a[i][k] * phi[j * ld_phi + k];
            }
            for (k = 0U; k < np; ++k) {
                sum += w->gq[i][k] * g[j * ld_g + k];
            }
            p[i * ld + j] = sum;
            p[j * ld + i] = sum;
        }
    }
}

/* ph = P h, s = h^T ph + r, k = ph / s; returns s. */
static igi_real conv_gain(size_t n, const igi_real *p, size_t ld,
                          const igi_real *h, igi_real r, conv_work *w)
{
    igi_real s = r;
    size_t i, j;
    for (i = 0U; i < n; ++i) {
        igi_real sum = IGI_R(0.0);
        for (j = 0U; j < n; ++j) {
            sum += p[i * ld + j] * h[j];
        }
        w->ph[i] = sum;
    }
    for (i = 0U; i < n; ++i) {
        s += h[i] * w->ph[i];
    }
    for (i = 0U; i < n; ++i) {
        w->k[i] = w->ph[i] / s;
    }
    return s;
}

igi_real conv_kalman_update(size_t n, igi_real *p, size_t ld,
                            const igi_real *h, igi_real residual, igi_real r,
                            conv_work *w, igi_real *dx)
{
    const igi_real s = conv_gain(n, p, ld, h, r, w);
    size_t i, j;
    for (i = 0U; i < n; ++i) {
        for (j = 0U; j < n; ++j) {
            p[i * ld + j] -= w->k[i] * w->ph[j];
        }
        dx[i] = w->k[i] * residual;
    }
    return s;
}

igi_real conv_joseph_update(size_t n, igi_real *p, size_t ld,
                            const igi_real *h, igi_real residual, igi_real r,
                            conv_work *w, igi_real *dx)
{
    const igi_real s = conv_gain(n, p, ld, h, r, w);
    size_t i, j;
    for (i = 0U; i < n; ++i) {                 /* M = (I - K h^T) P */
        for (j = 0U; j < n; ++j) {
            w->a[i][j] = p[i * ld + j] - w->k[i] * w->ph[j];
        }
    }
    for (i = 0U; i < n; ++i) {                 /* M h */
        igi_real sum = IGI_R(0.0);
        for (j = 0U; j < n; ++j) {
            sum += w->a[i][j] * h[j];
        }
        w->mh[i] = sum;
    }
    for (i = 0U; i < n; ++i) {                 /* M (I - K h^T)^T + r K K^T */
        const igi_real rk = r * w->k[i];
        for (j = 0U; j < n; ++j) {
            p[i * ld + j] = w->a[i][j] - w->mh[i] * w->k[j] + rk * w->k[j];
        }
        dx[i] = w->k[i] * residual;
    }
    return s;
}
