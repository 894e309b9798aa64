/*
 * geodesy.c -- WGS-84 ellipsoid helpers (see geodesy.h).  Double, feet.
 *
 * Constants: WGS-84 (NIMA TR8350.2): a, f, GM, omega from sim_types.h;
 * Somigliana normal gravity with the free-air series to second order in h.
 */
#include "geodesy.h"
#include "sim_types.h"

#include <math.h>

#define GEO_E2 (SIM_WGS84_F * (2.0 - SIM_WGS84_F))          /* first eccentricity^2 */
#define GEO_B_FT (SIM_WGS84_A_FT * (1.0 - SIM_WGS84_F))      /* semi-minor axis */

/* Somigliana constants (TR8350.2 Eq. 4-1): equatorial gravity and k = (b gp)/(a ge) - 1. */
#define GEO_GAMMA_E_FPS2 (9.7803253359 * SIM_FT_PER_M)
#define GEO_SOMIGLIANA_K 0.00193185265241
/* m = omega^2 a^2 b / GM (TR8350.2 Table 3.1). */
#define GEO_M 0.00344978600308

void geo_radii(double lat_rad, double *r_meridian_ft, double *r_prime_ft)
{
    double s = sin(lat_rad);
    double w2 = 1.0 - GEO_E2 * s * s;
    double w = sqrt(w2);
    if (r_meridian_ft != NULL) {
        *r_meridian_ft = SIM_WGS84_A_FT * (1.0 - GEO_E2) / (w2 * w);
    }
    if (r_prime_ft != NULL) {
        *r_prime_ft = SIM_WGS84_A_FT / w;
    }
}

void geo_trig_of(double lat_rad, double lon_rad, geo_trig *t)
{
    t->sl = sin(lat_rad);
    t->cl = cos(lat_rad);
    t->so = sin(lon_rad);
    t->co = cos(lon_rad);
}

void geo_to_ecef_trig(const geo_trig *t, double h_ft, double ecef_ft[3])
{
    /* prime-vertical radius N (geo_radii) */
    double n_ft = SIM_WGS84_A_FT / sqrt(1.0 - GEO_E2 * t->sl * t->sl);
    ecef_ft[0] = (n_ft + h_ft) * t->cl * t->co;
    ecef_ft[1] = (n_ft + h_ft) * t->cl * t->so;
    ecef_ft[2] = (n_ft * (1.0 - GEO_E2) + h_ft) * t->sl;
}

void geo_to_ecef(double lat_rad, double lon_rad, double h_ft, double ecef_ft[3])
{
    geo_trig t;
    geo_trig_of(lat_rad, lon_rad, &t);
    geo_to_ecef_trig(&t, h_ft, ecef_ft);
}

void geo_from_ecef(const double ecef_ft[3], double *lat_rad, double *lon_rad, double *h_ft)
{
    double x = ecef_ft[0], y = ecef_ft[1], z = ecef_ft[2];
    double p = sqrt(x * x + y * y);
    /* Start from Bowring's parametric-latitude estimate, then iterate the
     * fixed point lat = atan2(z, p (1 - e2 N/(N+h))); h from the form that
     * stays well conditioned at the poles: h = p cos + z sin - a w. */
    double u = atan2(z * SIM_WGS84_A_FT, p * GEO_B_FT);
    double ep2 = GEO_E2 / (1.0 - GEO_E2);
    double su = sin(u), cu = cos(u);
    double lat = atan2(z + ep2 * GEO_B_FT * su * su * su,
                       p - GEO_E2 * SIM_WGS84_A_FT * cu * cu * cu);
    double h = 0.0;
    int i;
    for (i = 0; i < 8; ++i) {
        double sl = sin(lat), cl = cos(lat);
        double n_ft = SIM_WGS84_A_FT / sqrt(1.0 - GEO_E2 * sl * sl);
        double lat_new;
        h = p * cl + z * sl - SIM_WGS84_A_FT * sqrt(1.0 - GEO_E2 * sl * sl);
        lat_new = atan2(z, p * (1.0 - GEO_E2 * n_ft / (n_ft + h)));
        if (fabs(lat_new - lat) < 1.0e-15) {
            lat = lat_new;
            break;
        }
        lat = lat_new;
    }
    {
        double sl = sin(lat), cl = cos(lat);
        h = p * cl + z * sl - SIM_WGS84_A_FT * sqrt(1.0 - GEO_E2 * sl * sl);
    }
    if (lat_rad != NULL) {
        *lat_rad = lat;
    }
    if (lon_rad != NULL) {
        *lon_rad = atan2(y, x);
    }
    if (h_ft != NULL) {
        *h_ft = h;
    }
}

void geo_enu_to_ecef_trig(const geo_trig *t, const double enu[3], double ecef[3])
{
    double sl = t->sl, cl = t->cl, so = t->so, co = t->co;
    double e = enu[0], n = enu[1], u = enu[2];
    ecef[0] = -so * e - sl * co * n + cl * co * u;
    ecef[1] = co * e - sl * so * n + cl * so * u;
    ecef[2] = cl * n + sl * u;
}

void geo_enu_to_ecef(double lat_rad, double lon_rad, const double enu[3], double ecef[3])
{
    geo_trig t;
    geo_trig_of(lat_rad, lon_rad, &t);
    geo_enu_to_ecef_trig(&t, enu, ecef);
}

void geo_ecef_to_enu_trig(const geo_trig *t, const double ecef[3], double enu[3])
{
    double sl = t->sl, cl = t->cl, so = t->so, co = t->co;
    double x = ecef[0], y = ecef[1], z = ecef[2];
    enu[0] = -so * x + co * y;
    enu[1] = -sl * co * x - sl * so * y + cl * z;
    enu[2] = cl * co * x + cl * so * y + sl * z;
}

void geo_ecef_to_enu(double lat_rad, double lon_rad, const double ecef[3], double enu[3])
{
    geo_trig t;
    geo_trig_of(lat_rad, lon_rad, &t);
    geo_ecef_to_enu_trig(&t, ecef, enu);
}

double geo_gravity_fps2(double lat_rad, double h_ft)
{
    double s2 = sin(lat_rad) * sin(lat_rad);
    double g0 = GEO_GAMMA_E_FPS2 * (1.0 + GEO_SOMIGLIANA_K * s2) / sqrt(1.0 - GEO_E2 * s2);
    double a = SIM_WGS84_A_FT;
    /* TR8350.2 Eq. 4-3: second-order free-air correction. */
    double fac = 1.0 - 2.0 / a * (1.0 + SIM_WGS84_F + GEO_M - 2.0 * SIM_WGS84_F * s2) * h_ft
                 + 3.0 * h_ft * h_ft / (a * a);
    return g0 * fac;
}
