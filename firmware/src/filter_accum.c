/*
 * filter_accum.c -- accumulation at the INS rate between time updates
 * (igi_filter_ins_sample): the transition matrix Phi, the cycle's dt and
 * velocity change (horizontal and, for design D, vertical), and the INS
 * state at the end of the cycle.
 */
#include <string.h>

#include "igi_internal.h"

void igi__cycle_reset(igi_filter *f)
{
    igi__phi_identity(f);
    f->cyc_dt_s = IGI_R(0.0);
    f->cyc_dv_e_fps = IGI_R(0.0);
    f->cyc_dv_n_fps = IGI_R(0.0);
    f->cyc_dv_u_fps = IGI_R(0.0);
    f->cyc_h0_ft = f->nav.alt_ft;
    f->n_pending = 0u;
}

/*
 * The structure the step relies on (igi_model_build_fdt, Tables 2-2a..c,
 * Fig. 3-1, Eq. 3-6).  F dt has nonzero entries only in the core rows
 * (the 9 navigation states and daz), in TRU's diagonal, at (TU, TRU) and
 * in the altimeter diagonal; no column of F is DLON, TU or TRU in a core
 * row.  So A = F dt + (F dt)^2 / 2 has the same shape, and in
 * Phi <- Phi + A Phi the core rows of Phi take, per column j, the terms
 * A_ik Phi_kj over the core states k of A's row (Phi_kj of a non-core
 * k is zero but on the diagonal), then the gyro drift k = j (Phi_jj = 1
 * exactly: drift rows of A are zero), then daz, then the altimeter k = j
 * -- k increasing, the order of the dense loops.  Column DLON is unchanged
 * (A has no DLON column), so are the TU and TRU columns of the core rows
 * (zero).  Every term left out is an exact zero times a finite value, and
 * every term kept that the dense code left out (a zero entry of F, an A
 * entry that is zero) is a zero times a finite value added to a sum that
 * is nonzero or +0 (Phi's entries are never -0: identity, and x + y = -0
 * only for x = y = -0), so every entry of Phi is that of the dense
 * products, zero signs included.
 */

/* The product in groups of three core rows sharing one list of k (a row's
 * list holds every k of its row of A; an extra k is an exact zero of A,
 * harmless as above): k as core rows of Phi (daz: IGI_PHI_ROW_DAZ, whose
 * A entries a_core keeps in A's column IGI_PHI_ROW_DAZ, the TU column,
 * zero in A's core rows; rows3_hi's grp_kpre: those before the gyro
 * drifts in k order).  The daz row (k = DH, DVZ only) is done by daz_row. */
#define N_GROUPS 3u
static const unsigned char grp_rows[N_GROUPS][3] = {
    { IGI_ST_DLON, IGI_ST_DLAT, IGI_ST_DH },
    { IGI_ST_DVE, IGI_ST_DVN, IGI_ST_DVZ },
    { IGI_ST_EPS_E, IGI_ST_EPS_N, IGI_ST_EPS_Z }
};
static const unsigned char grp_k[N_GROUPS][9] = {
    { IGI_ST_DLAT, IGI_ST_DH, IGI_ST_DVE, IGI_ST_DVN, IGI_ST_DVZ, IGI_ST_EPS_E, IGI_ST_EPS_N,
      IGI_ST_EPS_Z, IGI_PHI_ROW_DAZ },
    { IGI_ST_DLAT, IGI_ST_DH, IGI_ST_DVE, IGI_ST_DVN, IGI_ST_DVZ, IGI_ST_EPS_E, IGI_ST_EPS_N,
      IGI_ST_EPS_Z, IGI_PHI_ROW_DAZ },
    { IGI_ST_DLAT, IGI_ST_DH, IGI_ST_DVE, IGI_ST_DVN, IGI_ST_DVZ, IGI_ST_EPS_E, IGI_ST_EPS_N,
      IGI_ST_EPS_Z, 0u }
};
static const unsigned char grp_kn[N_GROUPS] = { 9u, 9u, 8u };

/* Per core row r of F dt, the steps of its row of A: f_k the row of F dt
 * whose pattern is added (the row's own first, then the columns k of
 * F's row that have a row of F, increasing: the drifts' rows are zero),
 * f_kc the column of the factor h = F dt_rk / 2 (column DLON, which F dt
 * lacks, holds 2 for the row's own term: h = 1). */
static const unsigned char f_k[IGI_FILTER_PHI_CORE_ROWS][10] = {
    { IGI_ST_DLON, IGI_ST_DLAT, IGI_ST_DH, IGI_ST_DVE, 0u, 0u, 0u, 0u, 0u, 0u },
    { IGI_ST_DLAT, IGI_ST_DH, IGI_ST_DVN, 0u, 0u, 0u, 0u, 0u, 0u, 0u },
    { IGI_ST_DH, IGI_ST_DH, IGI_ST_DVZ, IGI_ST_ALT0, IGI_ST_ALT1, 0u, 0u, 0u, 0u, 0u },
    { IGI_ST_DVE, IGI_ST_DLAT, IGI_ST_DH, IGI_ST_DVE, IGI_ST_DVN, IGI_ST_DVZ, IGI_ST_EPS_N,
      IGI_ST_EPS_Z, 0u, 0u },
    { IGI_ST_DVN, IGI_ST_DLAT, IGI_ST_DH, IGI_ST_DVE, IGI_ST_DVN, IGI_ST_DVZ, IGI_ST_EPS_E,
      IGI_ST_EPS_Z, 0u, 0u },
    { IGI_ST_DVZ, IGI_ST_DLAT, IGI_ST_DH, IGI_ST_DVE, IGI_ST_DVN, IGI_ST_EPS_E,
      IGI_ST_EPS_N, IGI_ST_DAZ, IGI_ST_ALT0, IGI_ST_ALT1 },
    { IGI_ST_EPS_E, IGI_ST_DH, IGI_ST_DVN, IGI_ST_EPS_N, IGI_ST_EPS_Z, 0u, 0u, 0u, 0u, 0u },
    { IGI_ST_EPS_N, IGI_ST_DLAT, IGI_ST_DH, IGI_ST_DVE, IGI_ST_EPS_E, IGI_ST_EPS_Z, 0u, 0u,
      0u, 0u },
    { IGI_ST_EPS_Z, IGI_ST_DLAT, IGI_ST_DH, IGI_ST_DVE, IGI_ST_EPS_E, IGI_ST_EPS_N, 0u, 0u,
      0u, 0u },
    { IGI_ST_DAZ, IGI_ST_DH, IGI_ST_ALT0, IGI_ST_ALT1, 0u, 0u, 0u, 0u, 0u, 0u }
};
static const unsigned char f_kc[IGI_FILTER_PHI_CORE_ROWS][10] = {
    { 0u, IGI_ST_DLAT, IGI_ST_DH, IGI_ST_DVE, 0u, 0u, 0u, 0u, 0u, 0u },
    { 0u, IGI_ST_DH, IGI_ST_DVN, 0u, 0u, 0u, 0u, 0u, 0u, 0u },
    { 0u, IGI_ST_DH, IGI_ST_DVZ, IGI_ST_ALT0, IGI_ST_ALT1, 0u, 0u, 0u, 0u, 0u },
    { 0u, IGI_ST_DLAT, IGI_ST_DH, IGI_ST_DVE, IGI_ST_DVN, IGI_ST_DVZ, IGI_ST_EPS_N,
      IGI_ST_EPS_Z, 0u, 0u },
    { 0u, IGI_ST_DLAT, IGI_ST_DH, IGI_ST_DVE, IGI_ST_DVN, IGI_ST_DVZ, IGI_ST_EPS_E,
      IGI_ST_EPS_Z, 0u, 0u },
    { 0u, IGI_ST_DLAT, IGI_ST_DH, IGI_ST_DVE, IGI_ST_DVN, IGI_ST_EPS_E, IGI_ST_EPS_N,
      IGI_ST_DAZ, IGI_ST_ALT0, IGI_ST_ALT1 },
    { 0u, IGI_ST_DH, IGI_ST_DVN, IGI_ST_EPS_N, IGI_ST_EPS_Z, 0u, 0u, 0u, 0u, 0u },
    { 0u, IGI_ST_DLAT, IGI_ST_DH, IGI_ST_DVE, IGI_ST_EPS_E, IGI_ST_EPS_Z, 0u, 0u, 0u, 0u },
    { 0u, IGI_ST_DLAT, IGI_ST_DH, IGI_ST_DVE, IGI_ST_EPS_E, IGI_ST_EPS_N, 0u, 0u, 0u, 0u },
    { 0u, IGI_ST_DH, IGI_ST_ALT0, IGI_ST_ALT1, 0u, 0u, 0u, 0u, 0u, 0u }
};
static const unsigned char f_kn[IGI_FILTER_PHI_CORE_ROWS] = {
    4u, 3u, 5u, 8u, 8u, 10u, 5u, 6u, 6u, 4u
};

/*
 * The core rows of A = F dt + (F dt)^2 / 2 into a[r][j] for the 14
 * columns j the product reads (1..8 and 11..16, zeros included), from F
 * dt's core rows fd (read on the pattern of igi_model_build_fdt only; its
 * column DLON, off the pattern, is set to 2 here) and its altimeter
 * diagonal fdiag.  Each column's sum starts at +0, adds
 * 1 * F dt_ij (exact: the dense code's first value), then
 * (F dt_ik / 2) F dt_kj for k increasing: the dense code's terms in its
 * order, the 14 sums held in registers.
 */
static void a_core(igi_real fd[IGI_FILTER_PHI_CORE_ROWS][IGI_NS], const igi_real fdiag[IGI_NS],
                   igi_real a[IGI_FILTER_PHI_CORE_ROWS][IGI_NS])
{
    size_t r;
    size_t t;
    for (r = 0u; r < (size_t)IGI_FILTER_PHI_CORE_ROWS; ++r) {
        igi_real *const fi = fd[r];
        igi_real *const ai = a[r];
        igi_real c1 = IGI_R(0.0);
        igi_real c2 = IGI_R(0.0);
        igi_real c3 = IGI_R(0.0);
        igi_real c4 = IGI_R(0.0);
        igi_real c5 = IGI_R(0.0);
        igi_real c6 = IGI_R(0.0);
        igi_real c7 = IGI_R(0.0);
        igi_real c8 = IGI_R(0.0);
        igi_real c11 = IGI_R(0.0);
        igi_real c12 = IGI_R(0.0);
        igi_real c13 = IGI_R(0.0);
        igi_real c14 = IGI_R(0.0);
        igi_real c15 = IGI_R(0.0);
        igi_real c16 = IGI_R(0.0);
        fi[IGI_ST_DLON] = IGI_R(2.0);
        for (t = 0u; t < f_kn[r]; ++t) {
            const igi_real h = IGI_R(0.5) * fi[f_kc[r][t]];
            switch (f_k[r][t]) {
            case IGI_ST_DLON:
                c1 += h * fd[IGI_ST_DLON][IGI_ST_DLAT];
                c2 += h * fd[IGI_ST_DLON][IGI_ST_DH];
                c3 += h * fd[IGI_ST_DLON][IGI_ST_DVE];
                break;
            case IGI_ST_DLAT:
                c2 += h * fd[IGI_ST_DLAT][IGI_ST_DH];
                c4 += h * fd[IGI_ST_DLAT][IGI_ST_DVN];
                break;
            case IGI_ST_DH:
                c2 += h * fd[IGI_ST_DH][IGI_ST_DH];
                c5 += h * fd[IGI_ST_DH][IGI_ST_DVZ];
                c15 += h * fd[IGI_ST_DH][IGI_ST_ALT0];
                c16 += h * fd[IGI_ST_DH][IGI_ST_ALT1];
                break;
            case IGI_ST_DVE:
                c1 += h * fd[IGI_ST_DVE][IGI_ST_DLAT];
                c2 += h * fd[IGI_ST_DVE][IGI_ST_DH];
                c3 += h * fd[IGI_ST_DVE][IGI_ST_DVE];
                c4 += h * fd[IGI_ST_DVE][IGI_ST_DVN];
                c5 += h * fd[IGI_ST_DVE][IGI_ST_DVZ];
                c7 += h * fd[IGI_ST_DVE][IGI_ST_EPS_N];
                c8 += h * fd[IGI_ST_DVE][IGI_ST_EPS_Z];
                break;
            case IGI_ST_DVN:
                c1 += h * fd[IGI_ST_DVN][IGI_ST_DLAT];
                c2 += h * fd[IGI_ST_DVN][IGI_ST_DH];
                c3 += h * fd[IGI_ST_DVN][IGI_ST_DVE];
                c4 += h * fd[IGI_ST_DVN][IGI_ST_DVN];
                c5 += h * fd[IGI_ST_DVN][IGI_ST_DVZ];
                c6 += h * fd[IGI_ST_DVN][IGI_ST_EPS_E];
                c8 += h * fd[IGI_ST_DVN][IGI_ST_EPS_Z];
                break;
            case IGI_ST_DVZ:
                c1 += h * fd[IGI_ST_DVZ][IGI_ST_DLAT];
                c2 += h * fd[IGI_ST_DVZ][IGI_ST_DH];
                c3 += h * fd[IGI_ST_DVZ][IGI_ST_DVE];
                c4 += h * fd[IGI_ST_DVZ][IGI_ST_DVN];
                c6 += h * fd[IGI_ST_DVZ][IGI_ST_EPS_E];
                c7 += h * fd[IGI_ST_DVZ][IGI_ST_EPS_N];
                c14 += h * fd[IGI_ST_DVZ][IGI_ST_DAZ];
                c15 += h * fd[IGI_ST_DVZ][IGI_ST_ALT0];
                c16 += h * fd[IGI_ST_DVZ][IGI_ST_ALT1];
                break;
            case IGI_ST_EPS_E:
                c2 += h * fd[IGI_ST_EPS_E][IGI_ST_DH];
                c4 += h * fd[IGI_ST_EPS_E][IGI_ST_DVN];
                c7 += h * fd[IGI_ST_EPS_E][IGI_ST_EPS_N];
                c8 += h * fd[IGI_ST_EPS_E][IGI_ST_EPS_Z];
                c11 += h * fd[IGI_ST_EPS_E][IGI_ST_DXF];
                c12 += h * fd[IGI_ST_EPS_E][IGI_ST_DYF];
                break;
            case IGI_ST_EPS_N:
                c1 += h * fd[IGI_ST_EPS_N][IGI_ST_DLAT];
                c2 += h * fd[IGI_ST_EPS_N][IGI_ST_DH];
                c3 += h * fd[IGI_ST_EPS_N][IGI_ST_DVE];
                c6 += h * fd[IGI_ST_EPS_N][IGI_ST_EPS_E];
                c8 += h * fd[IGI_ST_EPS_N][IGI_ST_EPS_Z];
                c11 += h * fd[IGI_ST_EPS_N][IGI_ST_DXF];
                c12 += h * fd[IGI_ST_EPS_N][IGI_ST_DYF];
                break;
            case IGI_ST_EPS_Z:
                c1 += h * fd[IGI_ST_EPS_Z][IGI_ST_DLAT];
                c2 += h * fd[IGI_ST_EPS_Z][IGI_ST_DH];
                c3 += h * fd[IGI_ST_EPS_Z][IGI_ST_DVE];
                c6 += h * fd[IGI_ST_EPS_Z][IGI_ST_EPS_E];
                c7 += h * fd[IGI_ST_EPS_Z][IGI_ST_EPS_N];
                c13 += h * fd[IGI_ST_EPS_Z][IGI_ST_DZF];
                break;
            case IGI_ST_DAZ:
                c2 += h * fd[IGI_PHI_ROW_DAZ][IGI_ST_DH];
                c15 += h * fd[IGI_PHI_ROW_DAZ][IGI_ST_ALT0];
                c16 += h * fd[IGI_PHI_ROW_DAZ][IGI_ST_ALT1];
                break;
            case IGI_ST_ALT0:
                c15 += h * fdiag[IGI_ST_ALT0];
                break;
            default:                            /* IGI_ST_ALT1 */
                c16 += h * fdiag[IGI_ST_ALT1];
                break;
            }
        }
        ai[IGI_ST_DLAT] = c1;
        ai[IGI_ST_DH] = c2;
        ai[IGI_ST_DVE] = c3;
        ai[IGI_ST_DVN] = c4;
        ai[IGI_ST_DVZ] = c5;
        ai[IGI_ST_EPS_E] = c6;
        ai[IGI_ST_EPS_N] = c7;
        ai[IGI_ST_EPS_Z] = c8;
        ai[IGI_ST_DXF] = c11;
        ai[IGI_ST_DYF] = c12;
        ai[IGI_ST_DZF] = c13;
        ai[IGI_PHI_ROW_DAZ] = c14;           /* A(r, daz): see grp_k */
        ai[IGI_ST_ALT0] = c15;
        ai[IGI_ST_ALT1] = c16;
    }
}

/*
 * Three core rows (group g) of Phi + A Phi into m, from A's rows in a:
 * rows3_lo the columns 1..7, rows3_hi column 8, the drifts, daz and the
 * altimeter states; each returns the sum of the entries it wrote (for the
 * finiteness test).  The 21 sums are held in registers and each entry of
 * Phi's row k read serves the three rows.
 */
static igi_real rows3_lo(const igi_filter *f, igi_real a[IGI_FILTER_PHI_CORE_ROWS][IGI_NS],
                         igi_real m[IGI_FILTER_PHI_CORE_ROWS][IGI_NS], size_t g)
{
    const igi_real *const x0 = f->phi_core[grp_rows[g][0]];
    const igi_real *const x1 = f->phi_core[grp_rows[g][1]];
    const igi_real *const x2 = f->phi_core[grp_rows[g][2]];
    const igi_real *const a0 = a[grp_rows[g][0]];
    const igi_real *const a1 = a[grp_rows[g][1]];
    const igi_real *const a2 = a[grp_rows[g][2]];
    igi_real *const o0 = m[grp_rows[g][0]];
    igi_real *const o1 = m[grp_rows[g][1]];
    igi_real *const o2 = m[grp_rows[g][2]];
    igi_real u0_1 = x0[IGI_ST_DLAT];
    igi_real u0_2 = x0[IGI_ST_DH];
    igi_real u0_3 = x0[IGI_ST_DVE];
    igi_real u0_4 = x0[IGI_ST_DVN];
    igi_real u0_5 = x0[IGI_ST_DVZ];
    igi_real u0_6 = x0[IGI_ST_EPS_E];
    igi_real u0_7 = x0[IGI_ST_EPS_N];
    igi_real u1_1 = x1[IGI_ST_DLAT];
    igi_real u1_2 = x1[IGI_ST_DH];
    igi_real u1_3 = x1[IGI_ST_DVE];
    igi_real u1_4 = x1[IGI_ST_DVN];
    igi_real u1_5 = x1[IGI_ST_DVZ];
    igi_real u1_6 = x1[IGI_ST_EPS_E];
    igi_real u1_7 = x1[IGI_ST_EPS_N];
    igi_real u2_1 = x2[IGI_ST_DLAT];
    igi_real u2_2 = x2[IGI_ST_DH];
    igi_real u2_3 = x2[IGI_ST_DVE];
    igi_real u2_4 = x2[IGI_ST_DVN];
    igi_real u2_5 = x2[IGI_ST_DVZ];
    igi_real u2_6 = x2[IGI_ST_EPS_E];
    igi_real u2_7 = x2[IGI_ST_EPS_N];
    igi_real sum;
    size_t t;
    for (t = 0u; t < grp_kn[g]; ++t) {
        const size_t c = grp_k[g][t];
        const igi_real *const pk = f->phi_core[c];
        const igi_real b0 = a0[c];
        const igi_real b1 = a1[c];
        const igi_real b2 = a2[c];
        igi_real v;
        v = pk[IGI_ST_DLAT];
        u0_1 += b0 * v;
        u1_1 += b1 * v;
        u2_1 += b2 * v;
        v = pk[IGI_ST_DH];
        u0_2 += b0 * v;
        u1_2 += b1 * v;
        u2_2 += b2 * v;
        v = pk[IGI_ST_DVE];
        u0_3 += b0 * v;
        u1_3 += b1 * v;
        u2_3 += b2 * v;
        v = pk[IGI_ST_DVN];
        u0_4 += b0 * v;
        u1_4 += b1 * v;
        u2_4 += b2 * v;
        v = pk[IGI_ST_DVZ];
        u0_5 += b0 * v;
        u1_5 += b1 * v;
        u2_5 += b2 * v;
        v = pk[IGI_ST_EPS_E];
        u0_6 += b0 * v;
        u1_6 += b1 * v;
        u2_6 += b2 * v;
        v = pk[IGI_ST_EPS_N];
        u0_7 += b0 * v;
        u1_7 += b1 * v;
        u2_7 += b2 * v;
    }
    o0[IGI_ST_DLAT] = u0_1;
    o0[IGI_ST_DH] = u0_2;
    o0[IGI_ST_DVE] = u0_3;
    o0[IGI_ST_DVN] = u0_4;
    o0[IGI_ST_DVZ] = u0_5;
    o0[IGI_ST_EPS_E] = u0_6;
    o0[IGI_ST_EPS_N] = u0_7;
    o1[IGI_ST_DLAT] = u1_1;
    o1[IGI_ST_DH] = u1_2;
    o1[IGI_ST_DVE] = u1_3;
    o1[IGI_ST_DVN] = u1_4;
    o1[IGI_ST_DVZ] = u1_5;
    o1[IGI_ST_EPS_E] = u1_6;
    o1[IGI_ST_EPS_N] = u1_7;
    o2[IGI_ST_DLAT] = u2_1;
    o2[IGI_ST_DH] = u2_2;
    o2[IGI_ST_DVE] = u2_3;
    o2[IGI_ST_DVN] = u2_4;
    o2[IGI_ST_DVZ] = u2_5;
    o2[IGI_ST_EPS_E] = u2_6;
    o2[IGI_ST_EPS_N] = u2_7;
    sum = (u0_1 + u0_2 + u0_3 + u0_4 + u0_5 + u0_6 + u0_7);
    sum += (u1_1 + u1_2 + u1_3 + u1_4 + u1_5 + u1_6 + u1_7);
    sum += (u2_1 + u2_2 + u2_3 + u2_4 + u2_5 + u2_6 + u2_7);
    return sum;
}

static igi_real rows3_hi(const igi_filter *f, igi_real a[IGI_FILTER_PHI_CORE_ROWS][IGI_NS],
                         igi_real m[IGI_FILTER_PHI_CORE_ROWS][IGI_NS], size_t g)
{
    /* per group: the k before the gyro drifts (all but daz) */
    static const unsigned char grp_kpre[N_GROUPS] = { 8u, 8u, 8u };
    const igi_real *const x0 = f->phi_core[grp_rows[g][0]];
    const igi_real *const x1 = f->phi_core[grp_rows[g][1]];
    const igi_real *const x2 = f->phi_core[grp_rows[g][2]];
    const igi_real *const a0 = a[grp_rows[g][0]];
    const igi_real *const a1 = a[grp_rows[g][1]];
    const igi_real *const a2 = a[grp_rows[g][2]];
    igi_real *const o0 = m[grp_rows[g][0]];
    igi_real *const o1 = m[grp_rows[g][1]];
    igi_real *const o2 = m[grp_rows[g][2]];
    igi_real u0_8 = x0[IGI_ST_EPS_Z];
    igi_real u0_11 = x0[IGI_ST_DXF];
    igi_real u0_12 = x0[IGI_ST_DYF];
    igi_real u0_13 = x0[IGI_ST_DZF];
    igi_real u0_14 = x0[IGI_ST_DAZ];
    igi_real u0_15 = x0[IGI_ST_ALT0];
    igi_real u0_16 = x0[IGI_ST_ALT1];
    igi_real u1_8 = x1[IGI_ST_EPS_Z];
    igi_real u1_11 = x1[IGI_ST_DXF];
    igi_real u1_12 = x1[IGI_ST_DYF];
    igi_real u1_13 = x1[IGI_ST_DZF];
    igi_real u1_14 = x1[IGI_ST_DAZ];
    igi_real u1_15 = x1[IGI_ST_ALT0];
    igi_real u1_16 = x1[IGI_ST_ALT1];
    igi_real u2_8 = x2[IGI_ST_EPS_Z];
    igi_real u2_11 = x2[IGI_ST_DXF];
    igi_real u2_12 = x2[IGI_ST_DYF];
    igi_real u2_13 = x2[IGI_ST_DZF];
    igi_real u2_14 = x2[IGI_ST_DAZ];
    igi_real u2_15 = x2[IGI_ST_ALT0];
    igi_real u2_16 = x2[IGI_ST_ALT1];
    igi_real sum;
    size_t t = 0u;
    size_t pass;
    for (pass = 0u; pass < 2u; ++pass) {
        const size_t end = (pass == 0u) ? grp_kpre[g] : grp_kn[g];
        for (; t < end; ++t) {
            const size_t c = grp_k[g][t];
            const igi_real *const pk = f->phi_core[c];
            const igi_real b0 = a0[c];
            const igi_real b1 = a1[c];
            const igi_real b2 = a2[c];
            igi_real v;
            v = pk[IGI_ST_EPS_Z];
            u0_8 += b0 * v;
            u1_8 += b1 * v;
            u2_8 += b2 * v;
            v = pk[IGI_ST_DXF];
            u0_11 += b0 * v;
            u1_11 += b1 * v;
            u2_11 += b2 * v;
            v = pk[IGI_ST_DYF];
            u0_12 += b0 * v;
            u1_12 += b1 * v;
            u2_12 += b2 * v;
            v = pk[IGI_ST_DZF];
            u0_13 += b0 * v;
            u1_13 += b1 * v;
            u2_13 += b2 * v;
            v = pk[IGI_ST_DAZ];
            u0_14 += b0 * v;
            u1_14 += b1 * v;
            u2_14 += b2 * v;
            v = pk[IGI_ST_ALT0];
            u0_15 += b0 * v;
            u1_15 += b1 * v;
            u2_15 += b2 * v;
            v = pk[IGI_ST_ALT1];
            u0_16 += b0 * v;
            u1_16 += b1 * v;
            u2_16 += b2 * v;
        }
        if (pass == 0u) {               /* k = the drifts: Phi_kk = 1 */
            u0_11 += a0[IGI_ST_DXF];
            u0_12 += a0[IGI_ST_DYF];
            u0_13 += a0[IGI_ST_DZF];
            u1_11 += a1[IGI_ST_DXF];
            u1_12 += a1[IGI_ST_DYF];
            u1_13 += a1[IGI_ST_DZF];
            u2_11 += a2[IGI_ST_DXF];
            u2_12 += a2[IGI_ST_DYF];
            u2_13 += a2[IGI_ST_DZF];
        }
    }
    u0_15 += a0[IGI_ST_ALT0] * f->phi_diag[IGI_ST_ALT0];
    u0_16 += a0[IGI_ST_ALT1] * f->phi_diag[IGI_ST_ALT1];
    u1_15 += a1[IGI_ST_ALT0] * f->phi_diag[IGI_ST_ALT0];
    u1_16 += a1[IGI_ST_ALT1] * f->phi_diag[IGI_ST_ALT1];
    u2_15 += a2[IGI_ST_ALT0] * f->phi_diag[IGI_ST_ALT0];
    u2_16 += a2[IGI_ST_ALT1] * f->phi_diag[IGI_ST_ALT1];
    o0[IGI_ST_EPS_Z] = u0_8;
    o0[IGI_ST_DXF] = u0_11;
    o0[IGI_ST_DYF] = u0_12;
    o0[IGI_ST_DZF] = u0_13;
    o0[IGI_ST_DAZ] = u0_14;
    o0[IGI_ST_ALT0] = u0_15;
    o0[IGI_ST_ALT1] = u0_16;
    o1[IGI_ST_EPS_Z] = u1_8;
    o1[IGI_ST_DXF] = u1_11;
    o1[IGI_ST_DYF] = u1_12;
    o1[IGI_ST_DZF] = u1_13;
    o1[IGI_ST_DAZ] = u1_14;
    o1[IGI_ST_ALT0] = u1_15;
    o1[IGI_ST_ALT1] = u1_16;
    o2[IGI_ST_EPS_Z] = u2_8;
    o2[IGI_ST_DXF] = u2_11;
    o2[IGI_ST_DYF] = u2_12;
    o2[IGI_ST_DZF] = u2_13;
    o2[IGI_ST_DAZ] = u2_14;
    o2[IGI_ST_ALT0] = u2_15;
    o2[IGI_ST_ALT1] = u2_16;
    sum = (u0_8 + u0_11 + u0_12 + u0_13 + u0_14 + u0_15 + u0_16);
    sum += (u1_8 + u1_11 + u1_12 + u1_13 + u1_14 + u1_15 + u1_16);
    sum += (u2_8 + u2_11 + u2_12 + u2_13 + u2_14 + u2_15 + u2_16);
    return sum;
}

#if IGI_HAS_DESIGN_D
/*
 * Design D: its columns c_sp, ab_x, ab_y of A's core rows (a[r][c]), as
 * a_core forms the others: the row's own F dt entry (fd[r][IGI_ST_DLON]
 * holds 2 from a_core: h = 1), then (F dt_rk / 2) F dt_kc for the k of
 * the row's steps whose row of F has the column, k increasing: c_sp's
 * (delta h_b's c_sp v^2, Table 2-2b) are dh, dvz and daz, ab's (Eq. 2-5)
 * dve and dvn.  The k = c term is left out: the three are a random
 * constant and random walks, F dt_cc = 0, and an exact zero added to a sum
 * that is nonzero or +0 changes nothing.  fd's D columns are read only in
 * the rows igi_model_build_fdt writes them in.
 */
static void a_dcols(igi_real fd[IGI_FILTER_PHI_CORE_ROWS][IGI_NS],
                    igi_real a[IGI_FILTER_PHI_CORE_ROWS][IGI_NS])
{
    size_t r;
    size_t t;
    for (r = 0u; r < (size_t)IGI_FILTER_PHI_CORE_ROWS; ++r) {
        const igi_real *const fi = fd[r];
        igi_real cc = IGI_R(0.0);
        igi_real cx = IGI_R(0.0);
        igi_real cy = IGI_R(0.0);
        for (t = 0u; t < f_kn[r]; ++t) {
            const size_t k = f_k[r][t];
            if ((k == (size_t)IGI_ST_DVE) || (k == (size_t)IGI_ST_DVN)) {
                const igi_real h = IGI_R(0.5) * fi[f_kc[r][t]];
                cx += h * fd[k][IGI_ST_D_ABX];
                cy += h * fd[k][IGI_ST_D_ABY];
            } else if ((k == (size_t)IGI_ST_DH) || (k == (size_t)IGI_ST_DVZ)) {
                cc += (IGI_R(0.5) * fi[f_kc[r][t]]) * fd[k][IGI_ST_D_CSP];
            } else if (k == (size_t)IGI_ST_DAZ) {
                cc += (IGI_R(0.5) * fi[f_kc[r][t]]) * fd[IGI_PHI_ROW_DAZ][IGI_ST_D_CSP];
            } else {
                /* no D column in this row of F */
            }
        }
        a[r][IGI_ST_D_CSP] = cc;
        a[r][IGI_ST_D_ABX] = cx;
        a[r][IGI_ST_D_ABY] = cy;
    }
}

/*
 * Design D: its columns c_sp, ab_x, ab_y of the core rows of Phi + A Phi
 * into m: for the nine navigation rows Phi_rj + sum over the core k of
 * the row's group (grp_k, increasing; daz last, after the drifts and
 * before the design states, whose rows of Phi are diagonal: zero in these
 * columns but k = j) of A_rk Phi_kj, then A_rj Phi_jj; for the daz row as
 * daz_row (k = DH, DVZ, then j).  The three columns share each entry of A
 * read.  Returns the sum of the entries written (for the finiteness test).
 */
static igi_real rows_dcols(const igi_filter *f, igi_real a[IGI_FILTER_PHI_CORE_ROWS][IGI_NS],
                           igi_real m[IGI_FILTER_PHI_CORE_ROWS][IGI_NS])
{
    const igi_real pc = f->phi_diag[IGI_ST_D_CSP];
    const igi_real px = f->phi_diag[IGI_ST_D_ABX];
    const igi_real py = f->phi_diag[IGI_ST_D_ABY];
    igi_real sum = IGI_R(0.0);
    size_t g;
    size_t i;
    size_t t;
    for (g = 0u; g < N_GROUPS; ++g) {
        for (i = 0u; i < 3u; ++i) {
            const size_t r = grp_rows[g][i];
            const igi_real *const ar = a[r];
            igi_real uc = f->phi_core[r][IGI_ST_D_CSP];
            igi_real ux = f->phi_core[r][IGI_ST_D_ABX];
            igi_real uy = f->phi_core[r][IGI_ST_D_ABY];
            for (t = 0u; t < grp_kn[g]; ++t) {
                const size_t c = grp_k[g][t];
                const igi_real *const pk = f->phi_core[c];
                const igi_real b = ar[c];
                uc += b * pk[IGI_ST_D_CSP];
                ux += b * pk[IGI_ST_D_ABX];
                uy += b * pk[IGI_ST_D_ABY];
            }
            uc += ar[IGI_ST_D_CSP] * pc;
            ux += ar[IGI_ST_D_ABX] * px;
            uy += ar[IGI_ST_D_ABY] * py;
            m[r][IGI_ST_D_CSP] = uc;
            m[r][IGI_ST_D_ABX] = ux;
            m[r][IGI_ST_D_ABY] = uy;
            sum += (uc + ux) + uy;
        }
    }
    {
        const igi_real *const x = f->phi_core[IGI_PHI_ROW_DAZ];
        const igi_real *const p2 = f->phi_core[IGI_ST_DH];
        const igi_real *const p5 = f->phi_core[IGI_ST_DVZ];
        const igi_real *const ad = a[IGI_PHI_ROW_DAZ];
        igi_real uc = x[IGI_ST_D_CSP] + (ad[IGI_ST_DH] * p2[IGI_ST_D_CSP]);
        igi_real ux = x[IGI_ST_D_ABX] + (ad[IGI_ST_DH] * p2[IGI_ST_D_ABX]);
        igi_real uy = x[IGI_ST_D_ABY] + (ad[IGI_ST_DH] * p2[IGI_ST_D_ABY]);
        uc += ad[IGI_ST_DVZ] * p5[IGI_ST_D_CSP];
        ux += ad[IGI_ST_DVZ] * p5[IGI_ST_D_ABX];
        uy += ad[IGI_ST_DVZ] * p5[IGI_ST_D_ABY];
        uc += ad[IGI_ST_D_CSP] * pc;
        ux += ad[IGI_ST_D_ABX] * px;
        uy += ad[IGI_ST_D_ABY] * py;
        m[IGI_PHI_ROW_DAZ][IGI_ST_D_CSP] = uc;
        m[IGI_PHI_ROW_DAZ][IGI_ST_D_ABX] = ux;
        m[IGI_PHI_ROW_DAZ][IGI_ST_D_ABY] = uy;
        sum += (uc + ux) + uy;
    }
    return sum;
}
#endif /* IGI_HAS_DESIGN_D */

/*
 * The daz row of Phi + A Phi into out (columns 1..16; D's c_sp, ab
 * columns: rows_dcols), from A's row ad:
 * k = DH, then DVZ (A's only navigation columns in this row; its drift
 * entries are zero), then the altimeter k = j.  Returns the sum of the
 * entries written (TU and TRU's are +0).
 */
#define DAZ_ROW_END ((size_t)IGI_ST_ALT1 + 1u)
static igi_real daz_row(const igi_filter *f, const igi_real *ad, igi_real *out)
{
    const igi_real *const x = f->phi_core[IGI_PHI_ROW_DAZ];
    const igi_real *const p2 = f->phi_core[IGI_ST_DH];
    const igi_real *const p5 = f->phi_core[IGI_ST_DVZ];
    const igi_real a2 = ad[IGI_ST_DH];
    const igi_real a5 = ad[IGI_ST_DVZ];
    igi_real sum = IGI_R(0.0);
    size_t j;
    for (j = (size_t)IGI_ST_DLAT; j < DAZ_ROW_END; ++j) {
        igi_real v = x[j] + (a2 * p2[j]);
        v += a5 * p5[j];
        if (j >= IGI_N_COMMON) {
            v += ad[j] * f->phi_diag[j];
        }
        out[j] = v;
        sum += v;
    }
    return sum;
}

/*
 * Phi <- Phi + A Phi with A = F dt + (F dt)^2 / 2, F dt in the scratch's
 * f_dt (core rows, igi_model_build_fdt's pattern), fdiag (TRU and the
 * altimeter diagonal) and fd_tu_tru.  The new core rows go to f_dt (free
 * once A is formed), A to a.  The input and configuration bounds
 * (igi/filter.h) keep every entry of F and Phi finite; the new entries are
 * checked all the same before anything is committed: their sum is finite
 * only if each is (an inf or NaN makes it inf or NaN; the entries not
 * recomputed are those of the committed, finite Phi), and a sum of finite
 * entries that overflows -- entries within a factor 150 of overflow, which
 * the bounds rule out -- is refused too.  IGI_ERR_NUMERIC (Phi unchanged)
 * if it is not finite, else IGI_OK.
 */
static igi_status phi_accumulate(igi_filter *f, const igi_real fdiag[IGI_NS],
                                 igi_real fd_tu_tru)
{
    igi_real (*const fd)[IGI_NS] = f->scratch->u.acc.f_dt;
    igi_real (*const a)[IGI_NS] = f->scratch->u.acc.a;
    igi_real (*const m)[IGI_NS] = f->scratch->u.acc.f_dt;  /* after A is formed */
    igi_real alt_new[IGI_MAX_ALT_STATES];
    const size_t n_alt = f->n - IGI_N_COMMON;
    const igi_real p_tru = f->phi_diag[IGI_ST_TRU];
    igi_real a_tu_tru;
    igi_real a_tru;
    igi_real tu_tru_new;
    igi_real tru_new;
    igi_real sum;
    size_t g;
    size_t r;
    size_t i;

    a_core(fd, fdiag, a);
#if IGI_HAS_DESIGN_D
    if (f->n > (size_t)IGI_ST_D_ABY) {
        a_dcols(fd, a);                 /* design D's c_sp, ab_x, ab_y columns */
    }
#endif
    /* the clock: A(tu, tru), A(tru, tru) */
    a_tu_tru = fd_tu_tru + ((IGI_R(0.5) * fd_tu_tru) * fdiag[IGI_ST_TRU]);
    a_tru = fdiag[IGI_ST_TRU] + ((IGI_R(0.5) * fdiag[IGI_ST_TRU]) * fdiag[IGI_ST_TRU]);
    sum = IGI_R(0.0);
    for (g = 0u; g < N_GROUPS; ++g) {
        sum += rows3_lo(f, a, m, g);
        sum += rows3_hi(f, a, m, g);
    }
#if IGI_HAS_DESIGN_D
    if (f->n > (size_t)IGI_ST_D_ABY) {
        sum += rows_dcols(f, a, m);
    }
#endif
    sum += daz_row(f, a[IGI_PHI_ROW_DAZ], m[IGI_PHI_ROW_DAZ]);
    tu_tru_new = f->phi_tu_tru + (a_tu_tru * p_tru);
    tru_new = p_tru + (a_tru * p_tru);
    sum += tu_tru_new + tru_new;
    for (i = 0u; i < n_alt; ++i) {
        const size_t k = IGI_N_COMMON + i;
        const igi_real d = fdiag[k];
        const igi_real p = f->phi_diag[k];
        alt_new[i] = p + ((d + ((IGI_R(0.5) * d) * d)) * p);
        sum += alt_new[i];
    }
    if (!((sum - sum) == IGI_R(0.0))) {
        return IGI_ERR_NUMERIC;
    }
    /* the changed columns only: DLON, TU and TRU stay as they are, and
     * D's c_sp, ab columns for D only (zero since igi__phi_identity
     * otherwise) */
    for (r = 0u; r < (size_t)IGI_FILTER_PHI_CORE_ROWS; ++r) {
        (void)memcpy(&f->phi_core[r][IGI_ST_DLAT], &m[r][IGI_ST_DLAT],
                     (size_t)IGI_ST_EPS_Z * sizeof(igi_real));
        (void)memcpy(&f->phi_core[r][IGI_ST_DXF], &m[r][IGI_ST_DXF],
                     (DAZ_ROW_END - (size_t)IGI_ST_DXF) * sizeof(igi_real));
#if IGI_HAS_DESIGN_D
        if (f->n > (size_t)IGI_ST_D_ABY) {
            f->phi_core[r][IGI_ST_D_CSP] = m[r][IGI_ST_D_CSP];
            f->phi_core[r][IGI_ST_D_ABX] = m[r][IGI_ST_D_ABX];
            f->phi_core[r][IGI_ST_D_ABY] = m[r][IGI_ST_D_ABY];
        }
#endif
    }
    f->phi_tu_tru = tu_tru_new;
    f->phi_diag[IGI_ST_TRU] = tru_new;
    for (i = 0u; i < n_alt; ++i) {
        f->phi_diag[IGI_N_COMMON + i] = alt_new[i];
    }
    return IGI_OK;
}

/* The step's tag follows the filter's time, and its dt_s is the tags'
 * difference within IGI_FILTER_DT_TOL_US plus the rounding of dt_s, of its
 * product with 1e6 and of the difference in igi_real (2 eps).  The
 * difference is taken in uint64 arithmetic: exact for any t_us > t_prev,
 * even across the whole int64 range. */
static igi_status step_time_check(const igi_filter *f, const igi_ins_sample *s)
{
    igi_real dt_us;
    igi_real tag_us;
    uint64_t diff_us;
    if (!(s->t_us > f->nav.t_us)) {
        return IGI_ERR_ORDER;
    }
    diff_us = (uint64_t)s->t_us - (uint64_t)f->nav.t_us;
    /* dt_s <= max_dt_s <= IGI_FILTER_MAX_DT_CEIL_S (igi__ins_check, before
     * this): a gap of 2^32 us (4,295 s) or more can never match it, so the
     * difference is converted in 32 bits, one instruction on the targets
     * (the 64-bit conversion is a library call that also links the soft
     * float adder, about 1.3 kB of flash on the M4F). */
    if (diff_us > (uint64_t)UINT32_MAX) {
        return IGI_ERR_TIME;
    }
    tag_us = (igi_real)(uint32_t)diff_us;
    dt_us = s->dt_s * IGI_R(1.0e6);
    if (!(IGI_FABS(dt_us - tag_us)
          <= (IGI_FILTER_DT_TOL_US + ((IGI_R(2.0) * IGI_REAL_EPS) * dt_us)))) {
        return IGI_ERR_TIME;
    }
    return IGI_OK;
}

igi_status igi_filter_ins_sample(igi_filter *f, const igi_ins_sample *s)
{
    igi_real fdiag[IGI_NS];
    igi_real fd_tu_tru;
    igi_real fsp[3];
    igi_real dt;
    size_t n;
    size_t k;
    igi_status st;

    if ((f == NULL) || (s == NULL)) {
        return IGI_ERR_NULL;
    }
    st = igi__filter_valid(f);
    if (st != IGI_OK) {
        return st;
    }
    /* the checks that do not depend on the filter's state, then the cycle's
     * length and the time tag */
    st = igi__ins_check(&f->cfg, s, NULL, fsp);    /* fsp: dv / dt, checked */
    if (st != IGI_OK) {
        return st;
    }
    if ((f->cyc_dt_s + s->dt_s) > f->cfg.max_cycle_s) {
        return IGI_ERR_RANGE;
    }
    st = step_time_check(f, s);
    if (st != IGI_OK) {
        return st;
    }

    dt = s->dt_s;
    n = f->n;
    st = igi_model_build_fdt(&f->cfg, n, f->scale, dt, s->lat_rad, s->alt_ft,
                             s->v_enu_fps, fsp, s->wander_rad, f->scratch->u.acc.f_dt,
                             fdiag, &fd_tu_tru);
    if (st != IGI_OK) {
        return st;
    }
    /* A = F dt + (F dt)^2 / 2; Phi <- Phi + A Phi (checked finite first) */
    st = phi_accumulate(f, fdiag, fd_tu_tru);
    if (st != IGI_OK) {
        return st;
    }

    f->cyc_dt_s += dt;
    f->cyc_dv_e_fps += s->dv_enu_fps[0];
    f->cyc_dv_n_fps += s->dv_enu_fps[1];
#if IGI_HAS_DESIGN_D
    f->cyc_dv_u_fps += s->dv_enu_fps[2];   /* D's ab noise (filter_tu.c) */
#endif
    f->n_pending += 1u;
    f->nav.t_us = s->t_us;
    f->nav.lat_rad = s->lat_rad;
    f->nav.lon_rad = s->lon_rad;
    f->nav.alt_ft = s->alt_ft;
    for (k = 0u; k < 3u; ++k) {
        f->nav.v_enu_fps[k] = s->v_enu_fps[k];
    }
    f->nav.wander_rad = s->wander_rad;
    return IGI_OK;
}
