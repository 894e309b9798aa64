/*
 * conv_cov.h -- the conventional (full covariance) Kalman filter updates, in
 * igi_real, for the U-D tests and benchmark to compare against.  Test code,
 * not firmware: it validates nothing.
 *
 * Full matrices are row-major with leading dimension ld (>= n).
 */
#ifndef IGI_TEST_CONV_COV_H
#define IGI_TEST_CONV_COV_H

#include "igi/config.h"

typedef struct conv_work {
    igi_real a[IGI_MAX_STATES][IGI_MAX_STATES];  /* Phi P, or (I - K h^T) P */
    igi_real gq[IGI_MAX_STATES][IGI_MAX_NOISE];  /* G diag(q) */
    igi_real ph[IGI_MAX_STATES];                 /* P h */
    igi_real k[IGI_MAX_STATES];                  /* gain */
    igi_real mh[IGI_MAX_STATES];                 /* (I - K h^T) P h */
} conv_work;

/*
 * P <- Phi P Phi^T + G diag(q) G^T.  Computes Phi P in full, then only the
 * upper triangle of the result and mirrors it (so P stays exactly
 * symmetric).  Flops: 2n^3 + n^2 (n + 1) + n (n + 1) p + n p.
 */
void conv_time_update(size_t n, igi_real *p, size_t ld,
                      const igi_real *phi, size_t ld_phi,
                      size_t np, const igi_real *g, size_t ld_g,
                      const igi_real *q, conv_work *w);

/*
 * Simple form: K = P h / s, s = h^T P h + r, P <- P - K (P h)^T over the
 * whole matrix (no symmetrization), dx = K residual.  Returns s.
 * Flops: 4 n^2 + 4 n.
 */
igi_real conv_kalman_update(size_t n, igi_real *p, size_t ld,
                            const igi_real *h, igi_real residual, igi_real r,
                            conv_work *w, igi_real *dx);

/*
 * Joseph form P <- (I - K h^T) P (I - K h^T)^T + K r K^T, as two rank-one
 * corrections (P symmetric on entry, so h^T P = (P h)^T):
 * M = P - K (P h)^T, then P = M - (M h) K^T + r K K^T.  dx = K residual.
 * Returns s.  Flops: 10 n^2 + 5 n.
 */
igi_real conv_joseph_update(size_t n, igi_real *p, size_t ld,
                            const igi_real *h, igi_real residual, igi_real r,
                            conv_work *w, igi_real *dx);

#endif /* IGI_TEST_CONV_COV_H */
