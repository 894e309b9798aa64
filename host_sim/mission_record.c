/*
 * mission_record.c -- the helpers every mission consumer shares: design
 * names and the truth of each filter state (mission_record.h).
 */
#include "mission_record.h"

#include <math.h>
#include <string.h>

#include "geodesy.h"

static const char *const design_letter[MIS_N_DESIGNS] = {"A", "B", "C", "D"};
static const igi_design design_id[MIS_N_DESIGNS] = {IGI_DESIGN_A, IGI_DESIGN_B,
                                                    IGI_DESIGN_C, IGI_DESIGN_D};

const char *mis_design_letter(int d)
{
    return (d >= 0 && d < MIS_N_DESIGNS) ? design_letter[d] : "?";
}

igi_design mis_design_id(int d)
{
    return (d >= 0 && d < MIS_N_DESIGNS) ? design_id[d] : IGI_DESIGN_A;
}

int mis_design_takes_baro(int d)
{
    return d == MIS_DESIGN_D;
}

int mis_designs_take_baro(const int on[MIS_N_DESIGNS])
{
    int d;
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        if (on[d] && mis_design_takes_baro(d)) {
            return 1;
        }
    }
    return 0;
}

void mis_pos_ft_factors(const sim_traj_sample *s, double *east_per_rad,
                        double *north_per_rad)
{
    double rm, rn;
    geo_radii(s->lat_rad, &rm, &rn);
    *east_per_rad = (rn + s->alt_ft) * cos(s->lat_rad);
    *north_per_rad = rm + s->alt_ft;
}

void mis_filter_truth(int d, const sim_traj_sample *s, const double *x, double baro_ft,
                      double tv[IGI_FILTER_MAX_STATES], double *extra)
{
    double h = s->alt_ft;
    memset(tv, 0, sizeof(double) * IGI_FILTER_MAX_STATES);
    tv[IGI_ST_DLON] = x[TS_DLON];
    tv[IGI_ST_DLAT] = x[TS_DLAT];
    tv[IGI_ST_DH] = x[TS_DH];
    tv[IGI_ST_DVE] = x[TS_DVE];
    tv[IGI_ST_DVN] = x[TS_DVN];
    tv[IGI_ST_DVZ] = x[TS_DVZ];
    tv[IGI_ST_EPS_E] = x[TS_EPS_E];
    tv[IGI_ST_EPS_N] = x[TS_EPS_N];
    tv[IGI_ST_EPS_Z] = x[TS_EPS_Z];
    tv[IGI_ST_TU] = x[TS_TU];                        /* truth 12 */
    tv[IGI_ST_TRU] = x[TS_BU] + x[TS_TRU];           /* truth 13 + 52 */
    tv[IGI_ST_DXF] = x[TS_DXF];                      /* truth 14, 15 */
    tv[IGI_ST_DYF] = x[TS_DYF];
    /* z: the net drift at 1 g (truth 16 + g * truth 22): the filter's
     * single z drift state sees the free-fall drift plus the g-sensitive
     * part of the always-present ~1 g vertical specific force. */
    tv[IGI_ST_DZF] = x[TS_DZF] + SIM_G_FPS2 * x[TS_DZZ];
    /* Eqs. 3-4, 3-5: delta a_z = delta a_hat - (AB_z + g ASF_z + delta g_z) */
    tv[IGI_ST_DAZ] = x[TS_DAHAT] - (x[TS_ABZ] + SIM_G_FPS2 * x[TS_ASFZ] + x[TS_DGZ]);
    *extra = (double)NAN;
    if (d == MIS_DESIGN_A) {
        tv[IGI_ST_A_EPO] = x[TS_EPO];
        tv[IGI_ST_A_EHSF] = x[TS_EHSF];
    } else if (d == MIS_DESIGN_D) {
        /* e_po, e_hsf as A; c_sp: the truth's static-pressure coefficient
         * of Eq. 2-6 (a constant the INS never corrects); ab_x, ab_y: the
         * platform x, y accelerometer errors of Eq. 2-5 (docs/truth_model.md)
         * at the sample's platform-frame specific force */
        const double fx = s->fsp_plat_fps2[0], fy = s->fsp_plat_fps2[1];
        const double fz = s->fsp_plat_fps2[2];
        tv[IGI_ST_D_EPO] = x[TS_EPO];
        tv[IGI_ST_D_EHSF] = x[TS_EHSF];
        tv[IGI_ST_D_CSP] = x[TS_CSP];
        tv[IGI_ST_D_ABX] = x[TS_ABX] + x[TS_ASFX] * fx - x[TS_XAY] * fz + x[TS_XAZ] * fy;
        tv[IGI_ST_D_ABY] = x[TS_ABY] + x[TS_ASFY] * fy + x[TS_YAX] * fz - x[TS_YAZ] * fx;
    } else if (d == MIS_DESIGN_B) {
        tv[IGI_ST_B_EBH] = x[TS_EPO] + x[TS_EHSF] * h;   /* Eq. 4-3 */
        *extra = baro_ft;
    } else {
        tv[IGI_ST_C_ESEFF] = x[TS_EPO] / h + x[TS_EHSF]; /* Eq. 4-4 */
        *extra = baro_ft / h;
    }
}
