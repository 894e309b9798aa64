/*
 * mission_feedback.c -- the closed loop's correction vectors
 * (mission_feedback.h).
 */
#include "mission_feedback.h"

#include <string.h>

#include "mission.h"

/* The rows of F that move c: the INS's navigation block and the clock
 * phase; every other entry of c is a constant correction of a source. */
static const int moving_rows[] = {TS_DLON, TS_DLAT, TS_DH,    TS_DVE,   TS_DVN, TS_DVZ,
                                  TS_EPS_E, TS_EPS_N, TS_EPS_Z, TS_DAHAT, TS_TU};
#define N_MOVING ((int)(sizeof moving_rows / sizeof moving_rows[0]))

void mis_fb_add(double c[TS_COUNT], int d, const igi_feedback *fb, int fault)
{
    double s = fault == MIS_FB_FAULT_SIGN ? -1.0 : 1.0;
    int ie = fault == MIS_FB_FAULT_SWAP_EPS ? TS_EPS_N : TS_EPS_E;
    int in = fault == MIS_FB_FAULT_SWAP_EPS ? TS_EPS_E : TS_EPS_N;
    c[TS_DLAT] += s * (double)fb->dlat_rad;
    c[TS_DLON] += s * (double)fb->dlon_rad;
    c[TS_DH] += s * (double)fb->dalt_ft;
    c[TS_DVE] += s * (double)fb->dve_fps;
    c[TS_DVN] += s * (double)fb->dvn_fps;
    c[TS_DVZ] += s * (double)fb->dvz_fps;
    c[ie] += s * (double)fb->eps_e_rad;
    c[in] += s * (double)fb->eps_n_rad;
    c[TS_EPS_Z] += s * (double)fb->eps_z_rad;
    c[TS_TU] += s * (double)fb->dtu_ft;
    c[TS_BU] += s * (double)fb->dtru_fps;
    if (d == MIS_DESIGN_A || d == MIS_DESIGN_D) {
        /* D's c_sp, ab_x, ab_y are never fed back (the INS takes no airspeed
         * correction of its altimeter and no accelerometer compensation) */
        c[TS_EPO] += s * (double)fb->e_po_ft;
        c[TS_EHSF] += s * (double)fb->e_hsf;
    } else if (d == MIS_DESIGN_B) {
        c[TS_EPO] += s * (double)fb->e_bh_ft;      /* Eq. 4-3: a bias of the baro altitude */
    } else if (fault == MIS_FB_FAULT_SEFF_BIAS) {
        c[TS_EPO] += s * (double)fb->e_seff;
    } else {
        c[TS_EHSF] += s * (double)fb->e_seff;      /* Eq. 4-4: a scale factor */
    }
}

/* out = (rows of) F v, F = (1 - w) f0 + w f1; the other entries 0. */
static void fv(const mis_fb_prop *pr, double w, const double v[TS_COUNT],
               double out[TS_COUNT])
{
    int r, j;
    memset(out, 0, sizeof(double) * TS_COUNT);
    for (r = 0; r < N_MOVING; ++r) {
        const double *a = &pr->f0[(size_t)moving_rows[r] * TS_COUNT];
        const double *b = &pr->f1[(size_t)moving_rows[r] * TS_COUNT];
        double sa = 0.0, sb = 0.0;
        for (j = 0; j < TS_COUNT; ++j) {
            sa += a[j] * v[j];
            sb += b[j] * v[j];
        }
        out[moving_rows[r]] = (1.0 - w) * sa + w * sb;
    }
}

int mis_fb_propagate(mis_fb_prop *pr, const truth_model *tm, const sim_traj_sample *from,
                     const sim_traj_sample *to, double (*c)[TS_COUNT], int n)
{
    double h = to->t_s - from->t_s;
    int i, j, rc;
    if (!pr->f0_valid) {
        rc = truth_fill_F(&tm->p, tm->src, from, pr->f0);
        if (rc != TRUTH_OK) {
            return rc;
        }
    }
    rc = truth_fill_F(&tm->p, tm->src, to, pr->f1);
    if (rc != TRUTH_OK) {
        pr->f0_valid = 0;
        return rc;
    }
    for (i = 0; i < n; ++i) {
        double k1[TS_COUNT], k2[TS_COUNT], k3[TS_COUNT], k4[TS_COUNT], t[TS_COUNT];
        double *v = c[i];
        fv(pr, 0.0, v, k1);
        for (j = 0; j < TS_COUNT; ++j) {
            t[j] = v[j] + 0.5 * h * k1[j];
        }
        fv(pr, 0.5, t, k2);
        for (j = 0; j < TS_COUNT; ++j) {
            t[j] = v[j] + 0.5 * h * k2[j];
        }
        fv(pr, 0.5, t, k3);
        for (j = 0; j < TS_COUNT; ++j) {
            t[j] = v[j] + h * k3[j];
        }
        fv(pr, 1.0, t, k4);
        for (j = 0; j < TS_COUNT; ++j) {
            v[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
        }
    }
    memcpy(pr->f0, pr->f1, sizeof pr->f0);
    pr->f0_valid = 1;
    return TRUTH_OK;
}
