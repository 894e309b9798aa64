/*
 * cov_engine.c -- the covariance analysis core (cov_engine.h); the driver
 * that flies a scenario is cov_run.c.
 *
 * The core holds z = [x; y] with y = x_hat - T x, T the coordinate matrix
 * (cov_core_set_T; 0 at the start, so y = x_hat), so that the estimation
 * error e = y is propagated itself: its variance never comes out of the
 * difference of the large variances of x_hat and T x.  In these
 * coordinates (D = Phi - I):
 *   truth step   x <- Phi x + Gamma xi + u,  y <- y - T (D x + Gamma xi + u)
 *                (accumulated over a cycle, cov_acc, and applied at once)
 *   time update  y <- Phi_f y + (Phi_f - I) T x
 *   measurement  y <- y + K ((H_t - h T) x - h y + v)
 *   new T'       y <- y + (T - T') x
 */
#include "cov_engine.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static double *mat_of(const cov_core *c, size_t s)
{
    return c->cmat + s * c->nn * c->nn;
}

void cov_core_free(cov_core *c)
{
    if (c != NULL) {
        free(c->mean);
        free(c->col);
        free(c->cmat);
        free(c->active);
        free(c->pf);
        free(c->w);
        free(c->rowbuf);
        free(c->csr_start);
        free(c->csr_col);
        free(c->csr_val);
        free(c->t);
        free(c->b);
        free(c->q);
        cov_acc_free(&c->own);
        memset(c, 0, sizeof *c);
    }
}

int cov_core_init(cov_core *c, size_t nx, size_t nf, size_t n_col, size_t n_mat)
{
    size_t nn = nx + nf;
    if (c == NULL) {
        return COV_ERR_ARG;
    }
    memset(c, 0, sizeof *c);
    if (nx < 1 || nx > COV_MAX_NX || nf < 1 || nf > COV_MAX_NF || n_mat > COV_MAX_SOURCES ||
        n_col > COV_MAX_SOURCES) {
        return COV_ERR_ARG;
    }
    c->nx = nx;
    c->nf = nf;
    c->nn = nn;
    c->n_col = n_col;
    c->n_mat = n_mat;
    c->mean = calloc(nn, sizeof(double));
    c->col = calloc(n_col > 0 ? n_col * nn : 1, sizeof(double));
    c->cmat = calloc((n_mat + 1) * nn * nn, sizeof(double));
    c->active = calloc((n_mat + 1) * nx, 1);
    c->pf = calloc(nf * nf, sizeof(double));
    c->w = calloc(nx * nn, sizeof(double));
    c->rowbuf = calloc(nn, sizeof(double));
    c->csr_start = calloc(nx + 1, sizeof(int));
    c->csr_col = calloc(nx * nx, sizeof(int));
    c->csr_val = calloc(nx * nx, sizeof(double));
    c->t = calloc(nf * nx, sizeof(double));
    c->b = calloc(nf * nx, sizeof(double));
    c->q = calloc(nn * nf, sizeof(double));
    if (c->mean == NULL || c->col == NULL || c->cmat == NULL || c->active == NULL ||
        c->pf == NULL || c->w == NULL || c->rowbuf == NULL || c->csr_start == NULL ||
        c->csr_col == NULL || c->csr_val == NULL || c->t == NULL || c->b == NULL ||
        c->q == NULL || cov_acc_init(&c->own, nx, n_mat) != COV_OK) {
        cov_core_free(c);
        return COV_ERR_NOMEM;
    }
    return COV_OK;
}

int cov_core_start(cov_core *c, const double *m0, const double *M, size_t ldm,
                   const double *pf0)
{
    double *tot;
    size_t i, j, s;
    if (c == NULL || c->mean == NULL || m0 == NULL || pf0 == NULL ||
        (c->n_col > 0 && (M == NULL || ldm < c->n_col))) {
        return COV_ERR_ARG;
    }
    memset(c->mean, 0, c->nn * sizeof(double));
    memcpy(c->mean, m0, c->nx * sizeof(double));
    memset(c->col, 0, (c->n_col > 0 ? c->n_col * c->nn : 1) * sizeof(double));
    memset(c->cmat, 0, (c->n_mat + 1) * c->nn * c->nn * sizeof(double));
    memset(c->active, 0, (c->n_mat + 1) * c->nx);
    memset(c->t, 0, c->nf * c->nx * sizeof(double));
    tot = mat_of(c, c->n_mat);
    for (s = 0; s < c->n_col; ++s) {
        for (i = 0; i < c->nx; ++i) {
            c->col[s * c->nn + i] = M[i * ldm + s];
        }
    }
    for (i = 0; i < c->nx; ++i) {
        for (j = 0; j < c->nx; ++j) {
            double acc = 0.0;
            for (s = 0; s < c->n_col; ++s) {
                acc += M[i * ldm + s] * M[j * ldm + s];
            }
            tot[i * c->nn + j] = acc;
        }
        c->active[c->n_mat * c->nx + i] = 1;   /* the total: every row */
    }
    memcpy(c->pf, pf0, c->nf * c->nf * sizeof(double));
    return COV_OK;
}

/* ---- y <- F y + E x (time update, change of T) -------------------------- */

/* Apply y' = R z, R = [E, F] (nf x nn, in c->q's companion buffer rf), to
 * the mean, the columns and every matrix. */
static void y_map(cov_core *c, const double *rf)
{
    const size_t nx = c->nx, nf = c->nf, nn = c->nn;
    double tmp[COV_MAX_NF] = {0.0};   /* zeroed: cppcheck cannot see nf <= COV_MAX_NF */
    size_t s, i, j, k;
    for (s = 0; s <= c->n_col; ++s) {
        double *v = s == 0 ? c->mean : c->col + (s - 1) * nn;
        for (i = 0; i < nf; ++i) {
            double acc = 0.0;
            for (k = 0; k < nn; ++k) {
                acc += rf[i * nn + k] * v[k];
            }
            tmp[i] = acc;
        }
        memcpy(v + nx, tmp, nf * sizeof(double));
    }
    for (s = 0; s <= c->n_mat; ++s) {
        double *C = mat_of(c, s);
        /* Q = C R^T (nn x nf); C[x, y] = Q[x]; C[y, y] = R Q */
        for (i = 0; i < nn; ++i) {
            const double *cr = C + i * nn;
            for (j = 0; j < nf; ++j) {
                const double *rr = rf + j * nn;
                double acc = 0.0;
                for (k = 0; k < nn; ++k) {
                    acc += cr[k] * rr[k];
                }
                c->q[i * nf + j] = acc;
            }
        }
        for (i = 0; i < nf; ++i) {
            for (j = 0; j < nf; ++j) {
                const double *rr = rf + i * nn;
                double acc = 0.0;
                for (k = 0; k < nn; ++k) {
                    acc += rr[k] * c->q[k * nf + j];
                }
                tmp[j] = acc;
            }
            memcpy(C + (nx + i) * nn + nx, tmp, nf * sizeof(double));
        }
        for (i = 0; i < nx; ++i) {
            for (j = 0; j < nf; ++j) {
                C[i * nn + nx + j] = c->q[i * nf + j];
                C[(nx + j) * nn + i] = c->q[i * nf + j];
            }
        }
    }
}

int cov_core_set_T(cov_core *c, const double *T, size_t ldt)
{
    double *rf;
    size_t i, j, nn;
    int same = 1;
    if (c == NULL || c->mean == NULL || T == NULL || ldt < c->nx) {
        return COV_ERR_ARG;
    }
    nn = c->nn;
    for (i = 0; i < c->nf && same; ++i) {
        for (j = 0; j < c->nx && same; ++j) {
            same = T[i * ldt + j] == c->t[i * c->nx + j];
        }
    }
    if (same) {
        return COV_OK;
    }
    rf = c->w;   /* [nf][nn] fits in [nx][nn] when nf <= nx, else below */
    if (c->nf > c->nx) {
        return COV_ERR_ARG;
    }
    memset(rf, 0, c->nf * nn * sizeof(double));
    for (i = 0; i < c->nf; ++i) {
        for (j = 0; j < c->nx; ++j) {
            rf[i * nn + j] = c->t[i * c->nx + j] - T[i * ldt + j];   /* T - T' */
        }
        rf[i * nn + c->nx + i] = 1.0;
    }
    y_map(c, rf);
    for (i = 0; i < c->nf; ++i) {
        memcpy(c->t + i * c->nx, T + i * ldt, c->nx * sizeof(double));
    }
    return COV_OK;
}

/* ---- The truth step: accumulated over a cycle, applied at its end ---------
 * Between the filter's time updates x_hat holds and T is fixed, so the
 * steps of a cycle compose: x_end = (I + Dc) x + uc + w, w ~ N(0, Qc_s)
 * per source, Dc = Phi_c - I and uc accumulated step by step
 * (Dc <- D + Dc + D Dc, uc <- uc + D uc + u, Qc <- Phi Qc Phi^T + g g^T, D
 * = Phi - I: no cancellation of I against Phi), and y_end = y - T (Dc x +
 * uc + w).  The accumulation is the truth's alone: one serves the cores of
 * every design. */

void cov_acc_free(cov_acc *a)
{
    if (a != NULL) {
        /* each pointer cleared where it is freed, so a second call frees
         * nothing (the analyzers do not follow the memset) */
        free(a->dc);
        a->dc = NULL;
        free(a->uc);
        a->uc = NULL;
        free(a->qc);
        a->qc = NULL;
        free(a->qact);
        a->qact = NULL;
        free(a->tmp);
        a->tmp = NULL;
        free(a->csr_start);
        a->csr_start = NULL;
        free(a->csr_col);
        a->csr_col = NULL;
        free(a->csr_val);
        a->csr_val = NULL;
        memset(a, 0, sizeof *a);
    }
}

int cov_acc_init(cov_acc *a, size_t nx, size_t n_mat)
{
    if (a == NULL) {
        return COV_ERR_ARG;
    }
    memset(a, 0, sizeof *a);
    if (nx < 1 || nx > COV_MAX_NX || n_mat > COV_MAX_SOURCES) {
        return COV_ERR_ARG;
    }
    a->nx = nx;
    a->n_mat = n_mat;
    a->dc = calloc(nx * nx, sizeof(double));
    a->uc = calloc(nx, sizeof(double));
    a->qc = calloc((n_mat + 1) * nx * nx, sizeof(double));
    a->qact = calloc((n_mat + 1) * nx, 1);
    a->tmp = calloc(nx * nx, sizeof(double));
    a->csr_start = calloc(nx + 1, sizeof(int));
    a->csr_col = calloc(nx * nx, sizeof(int));
    a->csr_val = calloc(nx * nx, sizeof(double));
    if (a->dc == NULL || a->uc == NULL || a->qc == NULL || a->qact == NULL || a->tmp == NULL ||
        a->csr_start == NULL || a->csr_col == NULL || a->csr_val == NULL) {
        cov_acc_free(a);
        return COV_ERR_NOMEM;
    }
    return COV_OK;
}

void cov_acc_reset(cov_acc *a)
{
    if (a != NULL && a->dc != NULL) {
        memset(a->dc, 0, a->nx * a->nx * sizeof(double));
        memset(a->uc, 0, a->nx * sizeof(double));
        memset(a->qc, 0, (a->n_mat + 1) * a->nx * a->nx * sizeof(double));
        memset(a->qact, 0, (a->n_mat + 1) * a->nx);
        a->n_steps = 0;
    }
}

/* Qc_s <- Phi Qc_s Phi^T + sum g g^T on its active rows (s = n_mat: the
 * total, fed by every noise column). */
static void acc_noise(cov_acc *a, size_t s, const double *gamma, size_t ldg, size_t n_noise,
                      const int *noise_mat)
{
    const size_t nx = a->nx;
    unsigned char *act = a->qact + s * nx;
    unsigned char act_new[COV_MAX_NX] = {0};   /* zeroed: every row is set below */
    size_t old_list[COV_MAX_NX] = {0}, new_list[COV_MAX_NX] = {0}, n_old = 0, n_new = 0;
    double *Q = a->qc + s * nx * nx, *W = a->tmp;
    double row[COV_MAX_NX] = {0.0};   /* zeroed: as the lists */
    size_t i, j, p, q;
    int e;
    for (i = 0; i < nx; ++i) {
        act_new[i] = act[i];
        if (act[i]) {
            old_list[n_old++] = i;
        }
    }
    for (i = 0; i < nx; ++i) {
        for (e = a->csr_start[i]; e < a->csr_start[i + 1] && !act_new[i]; ++e) {
            act_new[i] = act[a->csr_col[e]];
        }
        for (j = 0; j < n_noise && !act_new[i]; ++j) {
            if ((s == a->n_mat || (size_t)noise_mat[j] == s) && gamma[i * ldg + j] != 0.0) {
                act_new[i] = 1;
            }
        }
        if (act_new[i]) {
            new_list[n_new++] = i;
        }
    }
    if (n_old > 0) {
        /* W = (I + D)[new, old] Q[old, old] */
        for (p = 0; p < n_new; ++p) {
            const size_t r = new_list[p];
            double *wr = W + p * nx;
            for (q = 0; q < n_old; ++q) {
                wr[old_list[q]] = Q[r * nx + old_list[q]];
            }
            for (e = a->csr_start[r]; e < a->csr_start[r + 1]; ++e) {
                const size_t k = (size_t)a->csr_col[e];
                if (act[k]) {
                    const double v = a->csr_val[e];
                    for (q = 0; q < n_old; ++q) {
                        wr[old_list[q]] += v * Q[k * nx + old_list[q]];
                    }
                }
            }
        }
        /* Q[new, new] = W (I + D)[new, old]^T */
        for (p = 0; p < n_new; ++p) {
            const double *wr = W + p * nx;
            double *qr = Q + new_list[p] * nx;
            for (q = 0; q < n_new; ++q) {
                const size_t r2 = new_list[q];
                double acc = act[r2] ? wr[r2] : 0.0;
                for (e = a->csr_start[r2]; e < a->csr_start[r2 + 1]; ++e) {
                    const size_t k = (size_t)a->csr_col[e];
                    if (act[k]) {
                        acc += wr[k] * a->csr_val[e];
                    }
                }
                row[q] = acc;
            }
            for (q = 0; q < n_new; ++q) {
                qr[new_list[q]] = row[q];
            }
        }
    }
    for (j = 0; j < n_noise; ++j) {
        if (s != a->n_mat && (size_t)noise_mat[j] != s) {
            continue;
        }
        for (p = 0; p < n_new; ++p) {
            const double gp = gamma[new_list[p] * ldg + j];
            if (gp != 0.0) {
                for (q = 0; q < n_new; ++q) {
                    Q[new_list[p] * nx + new_list[q]] += gp * gamma[new_list[q] * ldg + j];
                }
            }
        }
    }
    memcpy(act, act_new, nx);
}

int cov_acc_step(cov_acc *a, const double *phi, size_t ldp, const double *gamma, size_t ldg,
                 size_t n_noise, const int *noise_mat, const double *u)
{
    size_t nx, i, j, s;
    int n = 0, e;
    if (a == NULL || a->dc == NULL || phi == NULL || u == NULL || ldp < a->nx ||
        (n_noise > 0 && (gamma == NULL || noise_mat == NULL || ldg < n_noise))) {
        return COV_ERR_ARG;
    }
    for (j = 0; j < n_noise; ++j) {
        if (noise_mat[j] < 0 || (size_t)noise_mat[j] >= a->n_mat) {
            return COV_ERR_ARG;
        }
    }
    nx = a->nx;
    for (i = 0; i < nx; ++i) {   /* D = Phi - I by rows */
        a->csr_start[i] = n;
        for (j = 0; j < nx; ++j) {
            const double v = i == j ? phi[i * ldp + j] - 1.0 : phi[i * ldp + j];
            if (v != 0.0) {
                a->csr_col[n] = (int)j;
                a->csr_val[n] = v;
                ++n;
            }
        }
    }
    a->csr_start[nx] = n;
    /* Dc <- D + Dc + D Dc; uc <- uc + D uc + u */
    for (i = 0; i < nx; ++i) {
        double *tr = a->tmp + i * nx;
        double du = u[i];
        memcpy(tr, a->dc + i * nx, nx * sizeof(double));
        for (e = a->csr_start[i]; e < a->csr_start[i + 1]; ++e) {
            const size_t k = (size_t)a->csr_col[e];
            const double v = a->csr_val[e];
            const double *dk = a->dc + k * nx;
            tr[k] += v;
            for (j = 0; j < nx; ++j) {
                tr[j] += v * dk[j];
            }
            du += v * a->uc[k];
        }
        a->rowbuf_u[i] = du;
    }
    memcpy(a->dc, a->tmp, nx * nx * sizeof(double));
    for (i = 0; i < nx; ++i) {
        a->uc[i] += a->rowbuf_u[i];
    }
    for (s = 0; s <= a->n_mat; ++s) {
        acc_noise(a, s, gamma, ldg, n_noise, noise_mat);
    }
    a->n_steps++;
    return COV_OK;
}

/* A vector: d = Dc v_x (+ uc); v_x += d; v_y -= T d. */
static void apply_vector(cov_core *c, const cov_acc *a, double *v, int with_u)
{
    const size_t nx = c->nx;
    double d[COV_MAX_NX];
    size_t i, m;
    for (i = 0; i < nx; ++i) {
        const double *dr = a->dc + i * nx;
        double acc = with_u ? a->uc[i] : 0.0;
        for (m = 0; m < nx; ++m) {
            acc += dr[m] * v[m];
        }
        d[i] = acc;
    }
    for (i = 0; i < c->nf; ++i) {
        const double *tr = c->t + i * nx;
        double acc = 0.0;
        for (m = 0; m < nx; ++m) {
            if (tr[m] != 0.0) {
                acc += tr[m] * d[m];
            }
        }
        v[nx + i] -= acc;
    }
    for (i = 0; i < nx; ++i) {
        v[i] += d[i];
    }
}

/* Matrix source s: C <- A C A^T + N Qc_s N^T, A = [[I + Dc, 0], [B, I]],
 * B = -T Dc, N = [I; -T], on the truth rows the source has reached. */
static void apply_matrix(cov_core *c, const cov_acc *a, size_t s)
{
    const size_t nx = c->nx, nf = c->nf, nn = c->nn;
    unsigned char *act = c->active + s * nx;
    const unsigned char *qact = a->qact + s * nx;
    const double *Q = a->qc + s * nx * nx;
    unsigned char act_new[COV_MAX_NX] = {0};   /* zeroed: every row is set below */
    size_t old_list[COV_MAX_NX] = {0}, new_list[COV_MAX_NX] = {0}, n_old = 0, n_new = 0;
    double *C = c->cmat + s * nn * nn;
    double row[COV_MAX_NX] = {0.0};   /* zeroed: as the lists */
    size_t i, j, p, q, l;
    for (i = 0; i < nx; ++i) {
        if (act[i]) {
            old_list[n_old++] = i;
        }
    }
    for (i = 0; i < nx; ++i) {
        int on = act[i] || qact[i];
        for (p = 0; p < n_old && !on; ++p) {
            on = a->dc[i * nx + old_list[p]] != 0.0;
        }
        act_new[i] = (unsigned char)on;
        if (on) {
            new_list[n_new++] = i;
        }
    }
    if (n_old > 0) {
        double *b = c->b;   /* B[:, old] = -T Dc[:, old], [nf][nx] */
        /* 1. W = (I + Dc)[new, old] C[old, (old, y)] */
        for (p = 0; p < n_new; ++p) {
            double *wr = c->w + p * nn;
            const size_t r = new_list[p];
            const double *dr = a->dc + r * nx;
            const double *cr0 = C + r * nn;
            for (q = 0; q < n_old; ++q) {
                wr[old_list[q]] = cr0[old_list[q]];
            }
            for (j = nx; j < nn; ++j) {
                wr[j] = cr0[j];
            }
            for (l = 0; l < n_old; ++l) {
                const size_t k = old_list[l];
                const double v = dr[k];
                const double *cr = C + k * nn;
                if (v == 0.0) {
                    continue;
                }
                for (q = 0; q < n_old; ++q) {
                    wr[old_list[q]] += v * cr[old_list[q]];
                }
                for (j = nx; j < nn; ++j) {
                    wr[j] += v * cr[j];
                }
            }
        }
        for (l = 0; l < nf; ++l) {
            const double *tr = c->t + l * nx;
            for (q = 0; q < n_old; ++q) {
                double acc = 0.0;
                for (i = 0; i < nx; ++i) {
                    if (tr[i] != 0.0) {
                        acc += tr[i] * a->dc[i * nx + old_list[q]];
                    }
                }
                b[l * nx + old_list[q]] = -acc;
            }
        }
        /* 2. C_yy += U + U^T + (B C_xx) B^T, U = B C_xy, from the old C */
        {
            double bx[COV_MAX_NF][COV_MAX_NX] = {{0.0}};   /* zeroed: the analyzer
                                                                cannot see q < n_old */
            for (l = 0; l < nf; ++l) {
                for (q = 0; q < n_old; ++q) {
                    double acc = 0.0;
                    for (p = 0; p < n_old; ++p) {
                        acc += b[l * nx + old_list[p]] * C[old_list[p] * nn + old_list[q]];
                    }
                    bx[l][q] = acc;
                }
            }
            for (l = 0; l < nf; ++l) {
                for (j = 0; j < nf; ++j) {
                    double u_lj = 0.0, u_jl = 0.0, bb = 0.0;
                    for (p = 0; p < n_old; ++p) {
                        const size_t k = old_list[p];
                        u_lj += b[l * nx + k] * C[k * nn + nx + j];
                        u_jl += b[j * nx + k] * C[k * nn + nx + l];
                        bb += bx[l][p] * b[j * nx + k];
                    }
                    c->q[l * nf + j] = u_lj + u_jl + bb;
                }
            }
            for (l = 0; l < nf; ++l) {
                for (j = 0; j < nf; ++j) {
                    C[(nx + l) * nn + nx + j] += c->q[l * nf + j];
                }
            }
        }
        /* 3. C_xy = W_xy + W_xx B^T; 4. C_xx = W_xx (I + Dc)^T */
        for (p = 0; p < n_new; ++p) {
            const double *wr = c->w + p * nn;
            double *cr = C + new_list[p] * nn;
            for (l = 0; l < nf; ++l) {
                double acc = wr[nx + l];
                for (q = 0; q < n_old; ++q) {
                    acc += wr[old_list[q]] * b[l * nx + old_list[q]];
                }
                c->rowbuf[l] = acc;
            }
            for (l = 0; l < nf; ++l) {
                cr[nx + l] = c->rowbuf[l];
                C[(nx + l) * nn + new_list[p]] = c->rowbuf[l];
            }
            for (q = 0; q < n_new; ++q) {
                const size_t r2 = new_list[q];
                const double *d2 = a->dc + r2 * nx;
                double acc = act[r2] ? wr[r2] : 0.0;
                for (l = 0; l < n_old; ++l) {
                    acc += wr[old_list[l]] * d2[old_list[l]];
                }
                row[q] = acc;
            }
            for (q = 0; q < n_new; ++q) {
                cr[new_list[q]] = row[q];
            }
        }
    }
    /* 5. + N Qc N^T: C_xx += Qc, C_xy -= Qc T^T, C_yy += T Qc T^T */
    {
        size_t ql[COV_MAX_NX] = {0}, nq = 0;   /* zeroed: as bx */
        double qt[COV_MAX_NX][COV_MAX_NF] = {{0.0}};
        for (i = 0; i < nx; ++i) {
            if (qact[i]) {
                ql[nq++] = i;
            }
        }
        for (p = 0; p < nq; ++p) {
            for (l = 0; l < nf; ++l) {
                const double *tr = c->t + l * nx;
                double acc = 0.0;
                for (q = 0; q < nq; ++q) {
                    acc += Q[ql[p] * nx + ql[q]] * tr[ql[q]];
                }
                qt[p][l] = acc;   /* (Qc T^T)[p][l] */
            }
        }
        for (p = 0; p < nq; ++p) {
            double *cr = C + ql[p] * nn;
            for (q = 0; q < nq; ++q) {
                cr[ql[q]] += Q[ql[p] * nx + ql[q]];
            }
            for (l = 0; l < nf; ++l) {
                cr[nx + l] -= qt[p][l];
                C[(nx + l) * nn + ql[p]] -= qt[p][l];
            }
        }
        for (l = 0; l < nf && nq > 0; ++l) {
            for (j = 0; j < nf; ++j) {
                double acc = 0.0;
                for (p = 0; p < nq; ++p) {
                    acc += c->t[l * nx + ql[p]] * qt[p][j];
                }
                C[(nx + l) * nn + nx + j] += acc;
            }
        }
    }
    memcpy(act, act_new, nx);
}

int cov_core_apply(cov_core *c, const cov_acc *a)
{
    size_t s;
    if (c == NULL || c->mean == NULL || a == NULL || a->dc == NULL || a->nx != c->nx ||
        a->n_mat != c->n_mat) {
        return COV_ERR_ARG;
    }
    if (a->n_steps == 0) {
        return COV_OK;
    }
    apply_vector(c, a, c->mean, 1);
    for (s = 0; s < c->n_col; ++s) {
        apply_vector(c, a, c->col + s * c->nn, 0);
    }
    for (s = 0; s <= c->n_mat; ++s) {
        apply_matrix(c, a, s);
    }
    return COV_OK;
}

int cov_core_truth_step(cov_core *c, const double *phi, size_t ldp, const double *gamma,
                        size_t ldg, size_t n_noise, const int *noise_mat, const double *u)
{
    int rc;
    if (c == NULL || c->mean == NULL) {
        return COV_ERR_ARG;
    }
    rc = cov_acc_step(&c->own, phi, ldp, gamma, ldg, n_noise, noise_mat, u);
    if (rc == COV_OK) {
        rc = cov_core_apply(c, &c->own);
    }
    cov_acc_reset(&c->own);
    return rc;
}

/* ---- The filter's time update ------------------------------------------- */

int cov_core_time_update(cov_core *c, const double *phi_f, size_t ldp, const double *q_f)
{
    const size_t nx = c != NULL ? c->nx : 0, nf = c != NULL ? c->nf : 0;
    const size_t nn = nx + nf;
    double pt[COV_MAX_NF * COV_MAX_NF];
    double *rf;
    size_t i, j, k;
    if (c == NULL || c->mean == NULL || phi_f == NULL || ldp < nf || q_f == NULL ||
        nf > nx) {
        return COV_ERR_ARG;
    }
    /* R = [(Phi_f - I) T, Phi_f] */
    rf = c->w;
    for (i = 0; i < nf; ++i) {
        for (j = 0; j < nx; ++j) {
            double acc = 0.0;
            for (k = 0; k < nf; ++k) {
                const double fm = phi_f[i * ldp + k] - (i == k ? 1.0 : 0.0);
                acc += fm * c->t[k * nx + j];
            }
            rf[i * nn + j] = acc;
        }
        for (k = 0; k < nf; ++k) {
            rf[i * nn + nx + k] = phi_f[i * ldp + k];
        }
    }
    y_map(c, rf);
    /* the filter's own P_f <- Phi_f P_f Phi_f^T + Q_f */
    for (i = 0; i < nf; ++i) {
        for (j = 0; j < nf; ++j) {
            double acc = 0.0;
            for (k = 0; k < nf; ++k) {
                acc += phi_f[i * ldp + k] * c->pf[k * nf + j];
            }
            pt[i * nf + j] = acc;
        }
    }
    for (i = 0; i < nf; ++i) {
        for (j = 0; j < nf; ++j) {
            double acc = 0.0;
            for (k = 0; k < nf; ++k) {
                acc += pt[i * nf + k] * phi_f[j * ldp + k];
            }
            c->pf[i * nf + j] = acc + (i == j ? q_f[i] : 0.0);
        }
    }
    return COV_OK;
}

/* ---- A measurement ------------------------------------------------------- */

/* g . v, g = [gx, -h] over the vector v (stride between elements). */
static double functional(const cov_core *c, const double *gx, const double *h, const double *v,
                         size_t stride)
{
    double acc = 0.0;
    size_t j;
    for (j = 0; j < c->nx; ++j) {
        if (gx[j] != 0.0) {
            acc += gx[j] * v[j * stride];
        }
    }
    for (j = 0; j < c->nf; ++j) {
        acc -= h[j] * v[(c->nx + j) * stride];
    }
    return acc;
}

int cov_core_measure(cov_core *c, const double *h_t, const double *h, const double *k,
                     double r_filter, double r_truth, int noise_mat)
{
    const size_t nx = c != NULL ? c->nx : 0, nf = c != NULL ? c->nf : 0;
    const size_t nn = nx + nf;
    double kk[COV_MAX_NF], ph[COV_MAX_NF], pt[COV_MAX_NF * COV_MAX_NF], gx[COV_MAX_NX];
    size_t s, i, j, l;
    if (c == NULL || c->mean == NULL || h_t == NULL || h == NULL || noise_mat < 0 ||
        (size_t)noise_mat >= c->n_mat || !(r_truth >= 0.0)) {
        return COV_ERR_ARG;
    }
    for (i = 0; i < nf; ++i) {
        double acc = 0.0;
        for (j = 0; j < nf; ++j) {
            acc += c->pf[i * nf + j] * h[j];
        }
        ph[i] = acc;
    }
    if (k != NULL) {
        memcpy(kk, k, nf * sizeof(double));
    } else {
        double sv = r_filter;
        for (i = 0; i < nf; ++i) {
            sv += h[i] * ph[i];
        }
        if (!(sv > 0.0)) {
            return COV_ERR_NUMERIC;
        }
        for (i = 0; i < nf; ++i) {
            kk[i] = ph[i] / sv;
        }
    }
    /* the residual's x part in these coordinates: H_t - h T */
    for (j = 0; j < nx; ++j) {
        double acc = h_t[j];
        for (i = 0; i < nf; ++i) {
            acc -= h[i] * c->t[i * nx + j];
        }
        gx[j] = acc;
    }
    /* vectors: v_y += K (g . v) */
    for (s = 0; s <= c->n_col; ++s) {
        double *v = s == 0 ? c->mean : c->col + (s - 1) * nn;
        const double w = functional(c, gx, h, v, 1);
        for (i = 0; i < nf; ++i) {
            v[nx + i] += kk[i] * w;
        }
    }
    /* matrices: C + E c^T + c E^T + (g C g^T [+ r]) E E^T, E = [0; K],
     * c = C g^T */
    for (s = 0; s <= c->n_mat; ++s) {
        double *C = mat_of(c, s);
        double *cv = c->rowbuf, sg;
        for (i = 0; i < nn; ++i) {
            cv[i] = functional(c, gx, h, C + i, nn);   /* column i = row i (symmetric) */
        }
        sg = functional(c, gx, h, cv, 1);
        if (s == (size_t)noise_mat || s == c->n_mat) {
            sg += r_truth;
        }
        for (l = 0; l < nf; ++l) {
            double *cr = C + (nx + l) * nn;
            for (i = 0; i < nn; ++i) {
                cr[i] += kk[l] * cv[i];
            }
        }
        for (i = 0; i < nn; ++i) {
            double *cr = C + i * nn + nx;
            for (l = 0; l < nf; ++l) {
                cr[l] += cv[i] * kk[l];
            }
        }
        for (l = 0; l < nf; ++l) {
            for (j = 0; j < nf; ++j) {
                C[(nx + l) * nn + nx + j] += sg * kk[l] * kk[j];
            }
        }
    }
    /* the filter's own P_f, Joseph form with the gain used:
     * A = (I - K h) P; A (I - K h)^T + K R K^T = A - (A h) K^T + K R K^T */
    for (i = 0; i < nf; ++i) {
        for (j = 0; j < nf; ++j) {
            pt[i * nf + j] = c->pf[i * nf + j] - kk[i] * ph[j];
        }
    }
    for (i = 0; i < nf; ++i) {
        double ah = 0.0;
        for (l = 0; l < nf; ++l) {
            ah += pt[i * nf + l] * h[l];
        }
        for (j = 0; j < nf; ++j) {
            c->pf[i * nf + j] = pt[i * nf + j] - ah * kk[j] + kk[i] * r_filter * kk[j];
        }
    }
    return COV_OK;
}

/* ---- Statistics ------------------------------------------------------- */

/* Non-zero entries of row r of G. */
static size_t row_nz(const double *G, size_t ldg, size_t r, size_t nn, size_t *idx, double *val)
{
    size_t j, n = 0;
    for (j = 0; j < nn; ++j) {
        if (G[r * ldg + j] != 0.0) {
            idx[n] = j;
            val[n] = G[r * ldg + j];
            ++n;
        }
    }
    return n;
}

/* g_a C g_b^T for sparse rows. */
static double quad(const double *C, size_t nn, const size_t *ia, const double *va, size_t na,
                   const size_t *ib, const double *vb, size_t nb)
{
    double acc = 0.0;
    size_t a, b;
    for (a = 0; a < na; ++a) {
        const double *cr = C + ia[a] * nn;
        double t = 0.0;
        for (b = 0; b < nb; ++b) {
            t += cr[ib[b]] * vb[b];
        }
        acc += va[a] * t;
    }
    return acc;
}

int cov_core_stats(const cov_core *c, const double *G, size_t ldg, size_t m, double *mean,
                   double *var_src, double *var_tot, double *cov_tot)
{
    static size_t idx[COV_MAX_ROWS][COV_MAX_NX + COV_MAX_NF];
    static double val[COV_MAX_ROWS][COV_MAX_NX + COV_MAX_NF];
    size_t nz[COV_MAX_ROWS];
    size_t nn, r, r2, s, a;
    if (c == NULL || c->mean == NULL || G == NULL || m < 1 || m > COV_MAX_ROWS ||
        ldg < c->nn || mean == NULL || var_tot == NULL) {
        return COV_ERR_ARG;
    }
    nn = c->nn;
    for (r = 0; r < m; ++r) {
        nz[r] = row_nz(G, ldg, r, nn, idx[r], val[r]);
        mean[r] = 0.0;
        for (a = 0; a < nz[r]; ++a) {
            mean[r] += val[r][a] * c->mean[idx[r][a]];
        }
    }
    if (var_src != NULL) {
        for (s = 0; s < c->n_col; ++s) {
            const double *v = c->col + s * nn;
            for (r = 0; r < m; ++r) {
                double y = 0.0;
                for (a = 0; a < nz[r]; ++a) {
                    y += val[r][a] * v[idx[r][a]];
                }
                var_src[s * m + r] = y * y;
            }
        }
        for (s = 0; s < c->n_mat; ++s) {
            const double *C = mat_of(c, s);
            for (r = 0; r < m; ++r) {
                var_src[(c->n_col + s) * m + r] =
                    quad(C, nn, idx[r], val[r], nz[r], idx[r], val[r], nz[r]);
            }
        }
    }
    {
        const double *C = mat_of(c, c->n_mat);
        for (r = 0; r < m; ++r) {
            var_tot[r] = quad(C, nn, idx[r], val[r], nz[r], idx[r], val[r], nz[r]);
        }
        if (cov_tot != NULL) {
            for (r = 0; r < m; ++r) {
                for (r2 = 0; r2 < m; ++r2) {
                    cov_tot[r * m + r2] = r2 == r ? var_tot[r]
                                                  : quad(C, nn, idx[r], val[r], nz[r],
                                                         idx[r2], val[r2], nz[r2]);
                }
            }
        }
    }
    return COV_OK;
}

const double *cov_core_filter_cov(const cov_core *c)
{
    return c != NULL ? c->pf : NULL;
}

const double *cov_core_mean(const cov_core *c)
{
    return c != NULL ? c->mean : NULL;
}

const double *cov_core_column(const cov_core *c, size_t s)
{
    return (c != NULL && s < c->n_col) ? c->col + s * c->nn : NULL;
}
