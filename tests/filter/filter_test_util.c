/* filter_test_util.c -- see filter_test_util.h */
#include "filter_test_util.h"
#include "igi_internal.h"

#include "geodesy.h"
#include "unity.h"

#include <math.h>

igi_filter_scratch ft_scratch;

igi_real *ft_sigma0(const igi_filter_config *c, size_t idx)
{
    igi_filter_config *m = (igi_filter_config *)(void *)(size_t)c; /* tests only */
    igi_real *common[IGI_FILTER_COMMON_STATES];
    common[IGI_ST_DLON] = &m->sigma0_dlon_rad;
    common[IGI_ST_DLAT] = &m->sigma0_dlat_rad;
    common[IGI_ST_DH] = &m->sigma0_dh_ft;
    common[IGI_ST_DVE] = &m->sigma0_dve_fps;
    common[IGI_ST_DVN] = &m->sigma0_dvn_fps;
    common[IGI_ST_DVZ] = &m->sigma0_dvz_fps;
    common[IGI_ST_EPS_E] = &m->sigma0_eps_e_rad;
    common[IGI_ST_EPS_N] = &m->sigma0_eps_n_rad;
    common[IGI_ST_EPS_Z] = &m->sigma0_eps_z_rad;
    common[IGI_ST_TU] = &m->sigma0_tu_ft;
    common[IGI_ST_TRU] = &m->sigma0_tru_fps;
    common[IGI_ST_DXF] = &m->sigma0_dxf_rps;
    common[IGI_ST_DYF] = &m->sigma0_dyf_rps;
    common[IGI_ST_DZF] = &m->sigma0_dzf_rps;
    common[IGI_ST_DAZ] = &m->sigma0_daz_fps2;
    if (idx < IGI_FILTER_COMMON_STATES) {
        return common[idx];
    }
    if (c->design == IGI_DESIGN_D) {
        return idx == IGI_ST_D_EPO ? &m->sigma0_epo_ft
             : idx == IGI_ST_D_EHSF ? &m->sigma0_ehsf
             : idx == IGI_ST_D_CSP ? &m->sigma0_csp
             : (idx == IGI_ST_D_ABX || idx == IGI_ST_D_ABY) ? &m->sigma0_abh_fps2 : NULL;
    }
    if (c->design == IGI_DESIGN_A) {
        return idx == IGI_ST_A_EPO ? &m->sigma0_epo_ft
             : idx == IGI_ST_A_EHSF ? &m->sigma0_ehsf : NULL;
    }
    if (idx != IGI_ST_ALT0) {
        return NULL;
    }
    return c->design == IGI_DESIGN_B ? &m->sigma0_ebh_ft
         : c->design == IGI_DESIGN_C ? &m->sigma0_eseff : NULL;
}

void ft_nav_default(igi_nav_state *nav)
{
    nav->t_us = 0;
    nav->lat_rad = (igi_real)(42.5 * FT_DEG);
    nav->lon_rad = (igi_real)(-71.0 * FT_DEG);
    nav->alt_ft = IGI_R(23335.0);
    nav->v_enu_fps[0] = IGI_R(819.0);
    nav->v_enu_fps[1] = IGI_R(0.0);
    nav->v_enu_fps[2] = IGI_R(0.0);
    nav->wander_rad = IGI_R(0.0);
}

igi_status ft_init(igi_filter *f, igi_design design, igi_linearization lin,
                   const igi_nav_state *nav)
{
    igi_filter_config cfg;
    igi_status st = igi_filter_default_config(&cfg);
    if (st != IGI_OK) {
        return st;
    }
    cfg.design = design;
    cfg.linearization = lin;
    return igi_filter_init(f, &cfg, nav, &ft_scratch);
}

void ft_step_straight(igi_nav_state *nav, double dt_s, igi_ins_sample *s)
{
    double lat = (double)nav->lat_rad, h = (double)nav->alt_ft, rm, rn;
    ft_radii(lat, &rm, &rn);
    nav->t_us += (int64_t)floor(dt_s * 1.0e6 + 0.5);
    nav->lon_rad = (igi_real)((double)nav->lon_rad
                              + (double)nav->v_enu_fps[0] * dt_s / ((rn + h) * cos(lat)));
    nav->lat_rad = (igi_real)(lat + (double)nav->v_enu_fps[1] * dt_s / (rm + h));
    s->t_us = nav->t_us;
    s->dt_s = (igi_real)dt_s;
    s->lat_rad = nav->lat_rad;
    s->lon_rad = nav->lon_rad;
    s->alt_ft = nav->alt_ft;
    s->v_enu_fps[0] = nav->v_enu_fps[0];
    s->v_enu_fps[1] = nav->v_enu_fps[1];
    s->v_enu_fps[2] = nav->v_enu_fps[2];
    s->dv_enu_fps[0] = IGI_R(0.0);
    s->dv_enu_fps[1] = IGI_R(0.0);
    s->dv_enu_fps[2] = (igi_real)(FT_G * dt_s);
    s->wander_rad = nav->wander_rad;
}

igi_status ft_cycle_straight(igi_filter *f, igi_nav_state *nav, int n, double dt_s)
{
    igi_ins_sample s;
    int k;
    for (k = 0; k < n; ++k) {
        igi_status st;
        ft_step_straight(nav, dt_s, &s);
        st = igi_filter_ins_sample(f, &s);
        if (st != IGI_OK) {
            return st;
        }
    }
    return igi_filter_time_update(f);
}

void ft_radii(double lat, double *rm, double *rn)
{
    geo_radii(lat, rm, rn);
}

void ft_ecef(double lat, double lon, double h, double r[3])
{
    geo_to_ecef(lat, lon, h, r);
}

void ft_enu_axes(double lat, double lon, double e[3], double n[3], double u[3])
{
    static const double ue[3] = {1.0, 0.0, 0.0}, un[3] = {0.0, 1.0, 0.0},
                        uu[3] = {0.0, 0.0, 1.0};
    geo_enu_to_ecef(lat, lon, ue, e);
    geo_enu_to_ecef(lat, lon, un, n);
    geo_enu_to_ecef(lat, lon, uu, u);
}

void ft_sat_at(double lat, double lon, double h, double az, double el,
               double rho_ft, igi_real sat[3])
{
    double r[3], e[3], n[3], u[3];
    int k;
    ft_ecef(lat, lon, h, r);
    ft_enu_axes(lat, lon, e, n, u);
    for (k = 0; k < 3; ++k) {
        double los = cos(el) * sin(az) * e[k] + cos(el) * cos(az) * n[k] + sin(el) * u[k];
        sat[k] = (igi_real)(r[k] + rho_ft * los);
    }
}

double ft_range(const double s[3], double lat, double lon, double h)
{
    double r[3], d0, d1, d2;
    ft_ecef(lat, lon, h, r);
    d0 = s[0] - r[0];
    d1 = s[1] - r[1];
    d2 = s[2] - r[2];
    return sqrt(d0 * d0 + d1 * d1 + d2 * d2);
}

double ft_range_rate(const double s[3], const double vs[3], double lat, double lon,
                     double h, const double v_enu[3])
{
    double r[3], e[3], n[3], u[3], d[3], rho = 0.0, rr = 0.0;
    int k;
    ft_ecef(lat, lon, h, r);
    ft_enu_axes(lat, lon, e, n, u);
    for (k = 0; k < 3; ++k) {
        d[k] = s[k] - r[k];
        rho += d[k] * d[k];
    }
    rho = sqrt(rho);
    for (k = 0; k < 3; ++k) {
        double vu = v_enu[0] * e[k] + v_enu[1] * n[k] + v_enu[2] * u[k];
        rr += d[k] / rho * (vs[k] - vu);
    }
    return rr;
}

double ft_gauss(unsigned long *state)
{
    double sum = 0.0;
    int k;
    for (k = 0; k < 12; ++k) {
        unsigned long x = *state;
        x ^= (x << 13) & 0xFFFFFFFFul;
        x ^= x >> 17;
        x ^= (x << 5) & 0xFFFFFFFFul;
        x &= 0xFFFFFFFFul;
        *state = x;
        sum += (double)x / 4294967296.0;
    }
    return sum - 6.0;
}

void ft_fill_result(igi_meas_result *r)
{
    r->predicted = FT_SENT;
    r->residual = FT_SENT;
    r->innov_var = FT_SENT;
    r->norm_innov = FT_SENT;
    r->accepted = 77;
}

void ft_assert_result_untouched(const igi_meas_result *r)
{
    TEST_ASSERT_TRUE(r->predicted == FT_SENT && r->residual == FT_SENT
                     && r->innov_var == FT_SENT && r->norm_innov == FT_SENT
                     && r->accepted == 77);
}

void ft_fill_reals(igi_real *v, size_t n)
{
    size_t i;
    for (i = 0u; i < n; ++i) {
        v[i] = FT_SENT;
    }
}

void ft_assert_reals_untouched(const igi_real *v, size_t n)
{
    size_t i;
    for (i = 0u; i < n; ++i) {
        TEST_ASSERT_TRUE(v[i] == FT_SENT);
    }
}

void ft_phi_dense(const igi_filter *f, igi_real phi[IGI_FILTER_MAX_STATES][IGI_FILTER_MAX_STATES])
{
    igi__phi_expand(f, phi);
}

igi_real ft_nan(void)
{
    volatile igi_real zero = IGI_R(0.0);
    return zero / zero;
}

igi_real ft_inf(void)
{
    volatile igi_real zero = IGI_R(0.0);
    return IGI_R(1.0) / zero;
}
