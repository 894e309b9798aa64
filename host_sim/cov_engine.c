/*
 * cov_engine.c -- the covariance analysis core (cov_engine.h); the driver
 * that flies a scenario is cov_run.c.
 */
#include "cov_engine.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define IDX(c, i, j) ((i) * (c)->nn + (j))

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
    if (nx < 1 || nx > COV_MAX_NX || nf < 1 || nf > COV_MAX_NF || n_mat > 4096 ||
        n_col > 4096) {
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
    if (c->mean == NULL || c->col == NULL || c->cmat == NULL || c->active == NULL ||
        c->pf == NULL || c->w == NULL || c->rowbuf == NULL || c->csr_start == NULL ||
        c->csr_col == NULL || c->csr_val == NULL) {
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
            tot[IDX(c, i, j)] = acc;
        }
        c->active[c->n_mat * c->nx + i] = 1;   /* the total: every row */
    }
    memcpy(c->pf, pf0, c->nf * c->nf * sizeof(double));
    return COV_OK;
}

/* The step's Phi by rows (non-zero entries only). */
static void build_csr(cov_core *c, const double *phi, size_t ldp)
{
    size_t i, j;
    int n = 0;
    for (i = 0; i < c->nx; ++i) {
        c->csr_start[i] = n;
        for (j = 0; j < c->nx; ++j) {
            const double v = phi[i * ldp + j];
            if (v != 0.0) {
                c->csr_col[n] = (int)j;
                c->csr_val[n] = v;
                ++n;
            }
        }
    }
    c->csr_start[c->nx] = n;
}

/* x part of a vector: v_x <- Phi v_x (+ u). */
static void step_vector(cov_core *c, double *v, const double *u)
{
    double *y = c->rowbuf;
    size_t i;
    int e;
    for (i = 0; i < c->nx; ++i) {
        double acc = 0.0;
        for (e = c->csr_start[i]; e < c->csr_start[i + 1]; ++e) {
            acc += c->csr_val[e] * v[c->csr_col[e]];
        }
        y[i] = u != NULL ? acc + u[i] : acc;
    }
    memcpy(v, y, c->nx * sizeof(double));
}

/* Matrix source s (s = n_mat: the total, fed by every noise column):
 * C <- A C A^T + sum g g^T, A = blockdiag(Phi, I), on its active rows. */
static void step_matrix(cov_core *c, size_t s, const double *gamma, size_t ldg, size_t n_noise,
                        const int *noise_mat)
{
    const size_t nx = c->nx, nn = c->nn;
    unsigned char *act = c->active + s * nx;
    unsigned char act_new[COV_MAX_NX];
    size_t old_list[COV_MAX_NX], new_list[COV_MAX_NX], n_old = 0, n_new = 0;
    double *C = mat_of(c, s);
    size_t i, j, a, b;
    int e;
    for (i = 0; i < nx; ++i) {
        act_new[i] = act[i];
        if (act[i]) {
            old_list[n_old++] = i;
        }
    }
    /* rows reached through Phi, and by the noise */
    for (i = 0; i < nx; ++i) {
        for (e = c->csr_start[i]; e < c->csr_start[i + 1] && !act_new[i]; ++e) {
            act_new[i] = act[c->csr_col[e]];
        }
        for (j = 0; j < n_noise && !act_new[i]; ++j) {
            if ((s == c->n_mat || (size_t)noise_mat[j] == s) && gamma[i * ldg + j] != 0.0) {
                act_new[i] = 1;
            }
        }
        if (act_new[i]) {
            new_list[n_new++] = i;
        }
    }
    if (n_old > 0) {
        /* W = Phi[new, old] C[old, :], on the old rows' columns and x_hat */
        for (a = 0; a < n_new; ++a) {
            double *wr = c->w + a * nn;
            i = new_list[a];
            for (b = 0; b < n_old; ++b) {
                wr[old_list[b]] = 0.0;
            }
            for (j = nx; j < nn; ++j) {
                wr[j] = 0.0;
            }
            for (e = c->csr_start[i]; e < c->csr_start[i + 1]; ++e) {
                const size_t k = (size_t)c->csr_col[e];
                const double v = c->csr_val[e];
                const double *cr = C + k * nn;
                if (!act[k]) {
                    continue;
                }
                for (b = 0; b < n_old; ++b) {
                    wr[old_list[b]] += v * cr[old_list[b]];
                }
                for (j = nx; j < nn; ++j) {
                    wr[j] += v * cr[j];
                }
            }
        }
        /* C[new, new] = W[:, old] Phi[new, old]^T; C[new, f] = W[:, f] */
        for (a = 0; a < n_new; ++a) {
            const double *wr = c->w + a * nn;
            double *cr = C + new_list[a] * nn;
            for (b = 0; b < n_new; ++b) {
                const size_t i2 = new_list[b];
                double acc = 0.0;
                for (e = c->csr_start[i2]; e < c->csr_start[i2 + 1]; ++e) {
                    const size_t k = (size_t)c->csr_col[e];
                    if (act[k]) {
                        acc += wr[k] * c->csr_val[e];
                    }
                }
                c->rowbuf[b] = acc;
            }
            for (b = 0; b < n_new; ++b) {
                cr[new_list[b]] = c->rowbuf[b];
            }
            for (j = nx; j < nn; ++j) {
                cr[j] = wr[j];
                C[j * nn + new_list[a]] = wr[j];
            }
        }
    }
    /* + sum g g^T over the source's noise columns */
    for (j = 0; j < n_noise; ++j) {
        if (s != c->n_mat && (size_t)noise_mat[j] != s) {
            continue;
        }
        for (a = 0; a < n_new; ++a) {
            const double ga = gamma[new_list[a] * ldg + j];
            if (ga == 0.0) {
                continue;
            }
            for (b = 0; b < n_new; ++b) {
                C[new_list[a] * nn + new_list[b]] += ga * gamma[new_list[b] * ldg + j];
            }
        }
    }
    memcpy(act, act_new, nx);
}

int cov_core_truth_step(cov_core *c, const double *phi, size_t ldp, const double *gamma,
                        size_t ldg, size_t n_noise, const int *noise_mat, const double *u)
{
    size_t s, j;
    if (c == NULL || c->mean == NULL || phi == NULL || ldp < c->nx || u == NULL ||
        (n_noise > 0 && (gamma == NULL || noise_mat == NULL || ldg < n_noise))) {
        return COV_ERR_ARG;
    }
    for (j = 0; j < n_noise; ++j) {
        if (noise_mat[j] < 0 || (size_t)noise_mat[j] >= c->n_mat) {
            return COV_ERR_ARG;
        }
    }
    build_csr(c, phi, ldp);
    step_vector(c, c->mean, u);
    for (s = 0; s < c->n_col; ++s) {
        step_vector(c, c->col + s * c->nn, NULL);
    }
    for (s = 0; s <= c->n_mat; ++s) {
        step_matrix(c, s, gamma, ldg, n_noise, noise_mat);
    }
    return COV_OK;
}

/* v_f <- Phi_f v_f for a vector's filter part. */
static void tu_vector(const cov_core *c, double *vf, const double *phi_f, size_t ldp,
                      double *tmp)
{
    size_t i, j;
    for (i = 0; i < c->nf; ++i) {
        double acc = 0.0;
        for (j = 0; j < c->nf; ++j) {
            acc += phi_f[i * ldp + j] * vf[j];
        }
        tmp[i] = acc;
    }
    memcpy(vf, tmp, c->nf * sizeof(double));
}

int cov_core_time_update(cov_core *c, const double *phi_f, size_t ldp, const double *q_f)
{
    const size_t nx = c != NULL ? c->nx : 0, nf = c != NULL ? c->nf : 0;
    const size_t nn = nx + nf;
    double tmp[COV_MAX_NF], pt[COV_MAX_NF * COV_MAX_NF];
    size_t s, i, j, k;
    if (c == NULL || c->mean == NULL || phi_f == NULL || ldp < nf || q_f == NULL) {
        return COV_ERR_ARG;
    }
    tu_vector(c, c->mean + nx, phi_f, ldp, tmp);
    for (s = 0; s < c->n_col; ++s) {
        tu_vector(c, c->col + s * nn + nx, phi_f, ldp, tmp);
    }
    for (s = 0; s <= c->n_mat; ++s) {
        double *C = mat_of(c, s);
        /* C[:, f] <- C[:, f] Phi_f^T (every row), then C[f, :] <- Phi_f C[f, :] */
        for (i = 0; i < nn; ++i) {
            double *cr = C + i * nn + nx;
            for (j = 0; j < nf; ++j) {
                double acc = 0.0;
                for (k = 0; k < nf; ++k) {
                    acc += cr[k] * phi_f[j * ldp + k];
                }
                tmp[j] = acc;
            }
            memcpy(cr, tmp, nf * sizeof(double));
        }
        for (j = 0; j < nn; ++j) {
            for (i = 0; i < nf; ++i) {
                double acc = 0.0;
                for (k = 0; k < nf; ++k) {
                    acc += phi_f[i * ldp + k] * C[(nx + k) * nn + j];
                }
                tmp[i] = acc;
            }
            for (i = 0; i < nf; ++i) {
                C[(nx + i) * nn + j] = tmp[i];
            }
        }
    }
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

/* g . v for the measurement functional g = [h_t, -h] over the vector v. */
static double functional(const cov_core *c, const double *h_t, const double *h, const double *v,
                         size_t stride)
{
    double acc = 0.0;
    size_t j;
    for (j = 0; j < c->nx; ++j) {
        if (h_t[j] != 0.0) {
            acc += h_t[j] * v[j * stride];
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
    double kk[COV_MAX_NF], ph[COV_MAX_NF], pt[COV_MAX_NF * COV_MAX_NF];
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
    /* vectors: v_f += K (g . v) */
    {
        const double w = functional(c, h_t, h, c->mean, 1);
        for (i = 0; i < nf; ++i) {
            c->mean[nx + i] += kk[i] * w;
        }
    }
    for (s = 0; s < c->n_col; ++s) {
        double *v = c->col + s * nn;
        const double w = functional(c, h_t, h, v, 1);
        for (i = 0; i < nf; ++i) {
            v[nx + i] += kk[i] * w;
        }
    }
    /* matrices: C + E c^T + c E^T + (g C g^T [+ r]) E E^T, E = [0; K],
     * c = C g^T */
    for (s = 0; s <= c->n_mat; ++s) {
        double *C = mat_of(c, s);
        double *cv = c->rowbuf, sg = 0.0;
        for (i = 0; i < nn; ++i) {
            cv[i] = functional(c, h_t, h, C + i, nn);   /* column i of C = row i (symmetric) */
        }
        sg = functional(c, h_t, h, cv, 1);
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
     * (I - K h) P (I - K h)^T + K R K^T */
    for (i = 0; i < nf; ++i) {
        for (j = 0; j < nf; ++j) {
            pt[i * nf + j] = c->pf[i * nf + j] - kk[i] * ph[j];   /* (I - K h) P */
        }
    }
    for (i = 0; i < nf; ++i) {
        for (j = 0; j < nf; ++j) {
            double acc = 0.0;
            for (l = 0; l < nf; ++l) {
                acc += pt[i * nf + l] * h[l];
            }
            /* ((I - K h) P)(I - K h)^T = A - (A h) K^T */
            c->rowbuf[j] = pt[i * nf + j] - acc * kk[j] + kk[i] * r_filter * kk[j];
        }
        memcpy(c->pf + i * nf, c->rowbuf, nf * sizeof(double));
    }
    return COV_OK;
}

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

#define COV_MAX_ROWS (COV_MAX_NF + COV_MAX_NX)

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
