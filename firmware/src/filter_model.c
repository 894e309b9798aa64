/*
 * filter_model.c -- the 15 states common to the four designs: the
 * fundamental matrix F (Table 2-2a with the docs/spec/truth_model.md section 2 fix, Table 2-2b
 * with the design's altimeter states, the gyro-drift 3x3 of Table 2-2c, the
 * clock of Fig. 3-1, Eq. 3-6) and the CIRIS process noise (Eqs. 3-1, 3-2,
 * 3-3, 3-7, gyro random walks; the tilt floor; design D's coupling of its
 * accelerometer states and its Q, docs/filter.md).  Both are produced directly in the internal
 * (scaled) units: F_s = S F S^-1, Q_s = S Q S.
 */
#include "igi_internal.h"

igi_status igi_model_alt_info(igi_design design, size_t *n_alt,
                              igi_real scale[IGI_MAX_ALT_STATES],
                              const char *name[IGI_MAX_ALT_STATES])
{
    switch (design) {
#if IGI_HAS_DESIGN_A
    case IGI_DESIGN_A: return igi_alt_a_info(n_alt, scale, name);
#endif
#if IGI_HAS_DESIGN_B
    case IGI_DESIGN_B: return igi_alt_b_info(n_alt, scale, name);
#endif
#if IGI_HAS_DESIGN_C
    case IGI_DESIGN_C: return igi_alt_c_info(n_alt, scale, name);
#endif
#if IGI_HAS_DESIGN_D
    case IGI_DESIGN_D: return igi_alt_d_info(n_alt, scale, name);
#endif
    default: break;             /* not a design: below */
    }
    return IGI_ERR_DESIGN;
}

igi_status igi_model_alt_terms(const igi_filter_config *cfg, igi_real alt_ft,
                               igi_real speed_fps, igi_alt_terms *t)
{
    switch (cfg->design) {
#if IGI_HAS_DESIGN_A
    case IGI_DESIGN_A: return igi_alt_a_terms(cfg, alt_ft, speed_fps, t);
#endif
#if IGI_HAS_DESIGN_B
    case IGI_DESIGN_B: return igi_alt_b_terms(cfg, alt_ft, speed_fps, t);
#endif
#if IGI_HAS_DESIGN_C
    case IGI_DESIGN_C: return igi_alt_c_terms(cfg, alt_ft, speed_fps, t);
#endif
#if IGI_HAS_DESIGN_D
    case IGI_DESIGN_D: return igi_alt_d_terms(cfg, alt_ft, speed_fps, t);
#endif
    default: break;
    }
    return IGI_ERR_DESIGN;
}

static igi_status model_alt_q(const igi_filter_config *cfg, const igi_cycle *c,
                              igi_real q[IGI_MAX_ALT_STATES])
{
    switch (cfg->design) {
#if IGI_HAS_DESIGN_A
    case IGI_DESIGN_A: return igi_alt_a_q(cfg, c, q);
#endif
#if IGI_HAS_DESIGN_B
    case IGI_DESIGN_B: return igi_alt_b_q(cfg, c, q);
#endif
#if IGI_HAS_DESIGN_C
    case IGI_DESIGN_C: return igi_alt_c_q(cfg, c, q);
#endif
#if IGI_HAS_DESIGN_D
    case IGI_DESIGN_D: return igi_alt_d_q(cfg, c, q);
#endif
    default: break;
    }
    return IGI_ERR_DESIGN;
}

/* State envelope of the common states, internal units (bound x scale). */
static const igi_real common_env[IGI_FILTER_COMMON_STATES] = {
    IGI_FILTER_ENV_LON_RAD * IGI_SCALE_POS_FT_PER_RAD,
    IGI_FILTER_ENV_POS_RAD * IGI_SCALE_POS_FT_PER_RAD,
    IGI_FILTER_ENV_ALT_FT * IGI_SCALE_ONE,
    IGI_FILTER_ENV_VEL_FPS * IGI_SCALE_ONE, IGI_FILTER_ENV_VEL_FPS * IGI_SCALE_ONE,
    IGI_FILTER_ENV_VEL_FPS * IGI_SCALE_ONE,
    IGI_FILTER_ENV_ATT_RAD * IGI_SCALE_ATT_ARCSEC_PER_RAD,
    IGI_FILTER_ENV_ATT_RAD * IGI_SCALE_ATT_ARCSEC_PER_RAD,
    IGI_FILTER_ENV_ATT_RAD * IGI_SCALE_ATT_ARCSEC_PER_RAD,
    IGI_FILTER_ENV_CLOCK_FT * IGI_SCALE_ONE, IGI_FILTER_ENV_CLOCK_FPS * IGI_SCALE_ONE,
    IGI_FILTER_ENV_DRIFT_RPS * IGI_SCALE_DRIFT_MDPH_PER_RPS,
    IGI_FILTER_ENV_DRIFT_RPS * IGI_SCALE_DRIFT_MDPH_PER_RPS,
    IGI_FILTER_ENV_DRIFT_RPS * IGI_SCALE_DRIFT_MDPH_PER_RPS,
    IGI_FILTER_ENV_ACC_FPS2 * IGI_SCALE_ACC_UG_PER_FPS2
};

/* Envelope of a design's altimeter states, internal units (0 past n_alt). */
static igi_status alt_envelope(igi_design design, igi_real env[IGI_MAX_ALT_STATES])
{
    size_t i;
    for (i = 0u; i < IGI_N_ALT; ++i) {
        env[i] = IGI_R(0.0);
    }
    switch (design) {
    case IGI_DESIGN_A:
        env[IGI_ALT_IDX(IGI_ST_A_EPO)] = IGI_FILTER_ENV_ALT_FT * IGI_SCALE_ONE;
        env[IGI_ALT_IDX(IGI_ST_A_EHSF)] = IGI_FILTER_ENV_HSF * IGI_SCALE_MILLI;
        return IGI_OK;
    case IGI_DESIGN_B:
        env[IGI_ALT_IDX(IGI_ST_B_EBH)] = IGI_FILTER_ENV_ALT_FT * IGI_SCALE_ONE;
        env[IGI_ALT_IDX(IGI_ST_ALT1)] = IGI_R(0.0);
        return IGI_OK;
    case IGI_DESIGN_C:
        env[IGI_ALT_IDX(IGI_ST_C_ESEFF)] = IGI_FILTER_ENV_SEFF * IGI_SCALE_MILLI;
        env[IGI_ALT_IDX(IGI_ST_ALT1)] = IGI_R(0.0);
        return IGI_OK;
    case IGI_DESIGN_D:
        env[IGI_ALT_IDX(IGI_ST_D_EPO)] = IGI_FILTER_ENV_ALT_FT * IGI_SCALE_ONE;
        env[IGI_ALT_IDX(IGI_ST_D_EHSF)] = IGI_FILTER_ENV_HSF * IGI_SCALE_MILLI;
        env[IGI_ALT_IDX(IGI_ST_D_CSP)] = IGI_FILTER_ENV_CSP * IGI_SCALE_MICRO;
        env[IGI_ALT_IDX(IGI_ST_D_ABX)] = IGI_FILTER_ENV_ACC_FPS2 * IGI_SCALE_ACC_UG_PER_FPS2;
        env[IGI_ALT_IDX(IGI_ST_D_ABY)] = IGI_FILTER_ENV_ACC_FPS2 * IGI_SCALE_ACC_UG_PER_FPS2;
        return IGI_OK;
    default:
        break;
    }
    return IGI_ERR_DESIGN;
}

igi_status igi_model_envelope(igi_design design, igi_real env[IGI_FILTER_MAX_STATES])
{
    igi_real alt[IGI_MAX_ALT_STATES];
    size_t i;
    igi_status st = alt_envelope(design, alt);
    if (st != IGI_OK) {
        return st;
    }
    for (i = 0u; i < IGI_N_COMMON; ++i) {
        env[i] = common_env[i];
    }
    for (i = 0u; i < IGI_N_ALT; ++i) {
        env[IGI_N_COMMON + i] = alt[i];
    }
    return IGI_OK;
}

int igi__in_envelope(const igi_filter *f, const igi_real x[IGI_FILTER_MAX_STATES])
{
    igi_real alt[IGI_MAX_ALT_STATES];
    size_t i;
    uint32_t ok = 1u;
    if (alt_envelope(f->cfg.design, alt) != IGI_OK) {
        return 0;
    }
    /* !(|x| <= b) also catches NaN; one test per state, no early exit */
    for (i = 0u; i < IGI_N_COMMON; ++i) {
        ok &= (IGI_FABS(x[i]) <= common_env[i]) ? 1u : 0u;
    }
    for (i = IGI_N_COMMON; i < f->n; ++i) {
        ok &= (IGI_FABS(x[i]) <= alt[i - IGI_N_COMMON]) ? 1u : 0u;
    }
    return (int)ok;
}

igi_status igi_model_scales(igi_design design, size_t *n,
                            igi_real scale[IGI_FILTER_MAX_STATES])
{
    static const igi_real common_scale[IGI_FILTER_COMMON_STATES] = {
        IGI_SCALE_POS_FT_PER_RAD, IGI_SCALE_POS_FT_PER_RAD, IGI_SCALE_ONE,
        IGI_SCALE_ONE, IGI_SCALE_ONE, IGI_SCALE_ONE,
        IGI_SCALE_ATT_ARCSEC_PER_RAD, IGI_SCALE_ATT_ARCSEC_PER_RAD,
        IGI_SCALE_ATT_ARCSEC_PER_RAD,
        IGI_SCALE_ONE, IGI_SCALE_ONE,
        IGI_SCALE_DRIFT_MDPH_PER_RPS, IGI_SCALE_DRIFT_MDPH_PER_RPS,
        IGI_SCALE_DRIFT_MDPH_PER_RPS,
        IGI_SCALE_ACC_UG_PER_FPS2
    };
    igi_real alt_scale[IGI_MAX_ALT_STATES];
    const char *names[IGI_MAX_ALT_STATES];
    size_t n_alt = 0u;
    size_t i;
    igi_status st = igi_model_alt_info(design, &n_alt, alt_scale, names);

    if (st != IGI_OK) {
        return st;
    }
    for (i = 0u; i < IGI_N_COMMON; ++i) {
        scale[i] = common_scale[i];
    }
    for (i = 0u; i < IGI_N_ALT; ++i) {
        scale[IGI_N_COMMON + i] = (i < n_alt) ? alt_scale[i] : IGI_SCALE_ONE;
    }
    *n = IGI_N_COMMON + n_alt;
    return IGI_OK;
}

/*
 * Per row of F, the columns [lo, hi) that the put() calls below can touch
 * (Tables 2-2a..c, Fig. 3-1, Eq. 3-6); IGI_NS as hi means "through the last
 * altimeter state of the design".  Only these spans are zeroed and read:
 * F has about 60 nonzeros of 289, and the scratch holding it is shared.
 */
#define ALT_END ((unsigned char)IGI_NS)
#define COL_AFTER(state) ((unsigned char)((size_t)(state) + 1u))

igi_status igi_model_f_spans(size_t n, unsigned char lo[IGI_NS], unsigned char hi[IGI_NS])
{
    static const unsigned char f_span_lo[IGI_FILTER_COMMON_STATES] = {
        IGI_ST_DLAT, IGI_ST_DH, IGI_ST_DH,                 /* dlon, dlat, dh     */
        IGI_ST_DLAT, IGI_ST_DLAT, IGI_ST_DLAT,             /* dve, dvn, dvz      */
        IGI_ST_DH, IGI_ST_DLAT, IGI_ST_DLAT,               /* eps_e, eps_n, eps_z */
        IGI_ST_TRU, IGI_ST_TRU,                            /* tu, tru            */
        0u, 0u, 0u,                                        /* gyro drifts: zero rows */
        IGI_ST_DH                                          /* daz                */
    };
    static const unsigned char f_span_hi[IGI_FILTER_COMMON_STATES] = {
        COL_AFTER(IGI_ST_DVE), COL_AFTER(IGI_ST_DVN), ALT_END,
        COL_AFTER(IGI_ST_EPS_Z), COL_AFTER(IGI_ST_EPS_Z), ALT_END,
        COL_AFTER(IGI_ST_DYF), COL_AFTER(IGI_ST_DYF), COL_AFTER(IGI_ST_DZF),
        COL_AFTER(IGI_ST_TRU), COL_AFTER(IGI_ST_TRU),
        0u, 0u, 0u,
        ALT_END
    };
    size_t i;
    if ((n < IGI_N_COMMON) || (n > IGI_N_MAX)) {
        return IGI_ERR_DIMENSION;
    }
    for (i = 0u; i < IGI_N_COMMON; ++i) {
        lo[i] = f_span_lo[i];
        hi[i] = (f_span_hi[i] == ALT_END) ? (unsigned char)n : f_span_hi[i];
    }
#if IGI_HAS_DESIGN_D
    if (n > (size_t)IGI_ST_D_ABY) {   /* design D: dve, dvn take ab_x, ab_y */
        hi[IGI_ST_DVE] = (unsigned char)n;
        hi[IGI_ST_DVN] = (unsigned char)n;
    }
#endif
    for (i = IGI_N_COMMON; i < n; ++i) {   /* altimeter: diagonal */
        lo[i] = (unsigned char)i;
        hi[i] = (unsigned char)(i + 1u);
    }
    return IGI_OK;
}

/* Scale ratios s_i / s_j of the common states (igi_model_scales), folded
 * at compile time: IEEE division is correctly rounded, so each equals the
 * run-time quotient of the scales it names. */
#define RT_P_1 (IGI_SCALE_POS_FT_PER_RAD / IGI_SCALE_ONE)
#define RT_1_P (IGI_SCALE_ONE / IGI_SCALE_POS_FT_PER_RAD)
#define RT_1_T (IGI_SCALE_ONE / IGI_SCALE_ATT_ARCSEC_PER_RAD)
#define RT_T_1 (IGI_SCALE_ATT_ARCSEC_PER_RAD / IGI_SCALE_ONE)
#define RT_T_P (IGI_SCALE_ATT_ARCSEC_PER_RAD / IGI_SCALE_POS_FT_PER_RAD)
#define RT_T_D (IGI_SCALE_ATT_ARCSEC_PER_RAD / IGI_SCALE_DRIFT_MDPH_PER_RPS)
#define RT_1_G (IGI_SCALE_ONE / IGI_SCALE_ACC_UG_PER_FPS2)
#define RT_G_1 (IGI_SCALE_ACC_UG_PER_FPS2 / IGI_SCALE_ONE)

/* One entry of F dt: (v s_i / s_j) dt with v in report units, rounded in
 * this order (that of F_s = S F S^-1, then times dt). */
static igi_real fdt(igi_real v, igi_real ratio, igi_real dt_s)
{
    return (v * ratio) * dt_s;
}

igi_status igi_model_build_fdt(const igi_filter_config *cfg, size_t n,
                               const igi_real scale[IGI_FILTER_MAX_STATES],
                               igi_real dt_s, igi_real lat_rad, igi_real alt_ft,
                               const igi_real v_enu_fps[3],
                               const igi_real fsp_enu_fps2[3],
                               igi_real wander_rad,
                               igi_real core[IGI_FILTER_PHI_CORE_ROWS][IGI_NS],
                               igi_real diag[IGI_NS], igi_real *tu_tru)
{
    const igi_real r_earth_ft = cfg->earth_radius_ft;
    const igi_real ve = v_enu_fps[0];
    const igi_real vn = v_enu_fps[1];
    const igi_real vz = v_enu_fps[2];
    const igi_real fe = fsp_enu_fps2[0];
    const igi_real fn = fsp_enu_fps2[1];
    const igi_real fz = fsp_enu_fps2[2];
    igi_real *const r_dlon = core[IGI_ST_DLON];
    igi_real *const r_dlat = core[IGI_ST_DLAT];
    igi_real *const r_dh = core[IGI_ST_DH];
    igi_real *const r_dve = core[IGI_ST_DVE];
    igi_real *const r_dvn = core[IGI_ST_DVN];
    igi_real *const r_dvz = core[IGI_ST_DVZ];
    igi_real *const r_epe = core[IGI_ST_EPS_E];
    igi_real *const r_epn = core[IGI_ST_EPS_N];
    igi_real *const r_epz = core[IGI_ST_EPS_Z];
    igi_real *const r_daz = core[IGI_PHI_ROW_DAZ];
    igi_real sl;
    igi_real cl;
    igi_real sa;
    igi_real ca;
    igi_real tl;
    igi_real cl2;
    igi_real speed;
    igi_real rho_e;
    igi_real rho_n;
    igi_real rho_z;
    igi_real om_n;
    igi_real om_z;
    igi_real w_e;
    igi_real w_n;
    igi_real w_z;
    igi_real kz;
    igi_alt_terms alt;
    size_t i;
    igi_status st;

    if ((n < IGI_N_COMMON) || (n > IGI_N_MAX)) {
        return IGI_ERR_DIMENSION;
    }
    st = igi_trig_sincos(lat_rad, &sl, &cl);
    if (st == IGI_OK) {
        st = igi_trig_sincos(wander_rad, &sa, &ca);
    }
    if (st != IGI_OK) {
        return st;
    }
    speed = IGI_SQRT((ve * ve) + (vn * vn) + (vz * vz));
    st = igi_model_alt_terms(cfg, alt_ft, speed, &alt);
    if (st != IGI_OK) {
        return st;
    }

    /* Table 2-3 notation */
    tl = sl / cl;
    cl2 = cl * cl;
    rho_e = -vn / r_earth_ft;
    rho_n = ve / r_earth_ft;
    rho_z = ve * tl / r_earth_ft;
    om_n = cfg->earth_rate_rps * cl;
    om_z = cfg->earth_rate_rps * sl;
    w_e = rho_e;
    w_n = rho_n + om_n;
    w_z = rho_z + om_z;
    kz = vz / r_earth_ft;

    /* Table 2-2a, row 1 (col 2 is rho_z / cos L: docs/spec/truth_model.md section 2) */
    r_dlon[IGI_ST_DLAT] = rho_z / cl * dt_s;
    r_dlon[IGI_ST_DH] = fdt(-rho_n / (r_earth_ft * cl), RT_P_1, dt_s);
    r_dlon[IGI_ST_DVE] = fdt(IGI_R(1.0) / (r_earth_ft * cl), RT_P_1, dt_s);
    /* row 2 */
    r_dlat[IGI_ST_DH] = fdt(rho_e / r_earth_ft, RT_P_1, dt_s);
    r_dlat[IGI_ST_DVN] = fdt(IGI_R(1.0) / r_earth_ft, RT_P_1, dt_s);
    /* row 3; Table 2-2b: delta h_b = sum dhb_k x_alt_k, Eq. 2-2 */
    r_dh[IGI_ST_DH] = -cfg->k1_ps * dt_s;
    r_dh[IGI_ST_DVZ] = dt_s;
    /* row 4 */
    r_dve[IGI_ST_DLAT] = fdt((IGI_R(2.0) * ((om_n * vn) + (om_z * vz)))
                             + ((rho_n * vn) / cl2), RT_1_P, dt_s);          /* F42 */
    r_dve[IGI_ST_DH] = ((rho_z * rho_e) + (rho_n * kz)) * dt_s;             /* F43 */
    r_dve[IGI_ST_DVE] = ((-rho_e * tl) - kz) * dt_s;                        /* F44 */
    r_dve[IGI_ST_DVN] = (w_z + om_z) * dt_s;
    r_dve[IGI_ST_DVZ] = -(w_n + om_n) * dt_s;
    r_dve[IGI_ST_EPS_N] = fdt(-fz, RT_1_T, dt_s);
    r_dve[IGI_ST_EPS_Z] = fdt(fn, RT_1_T, dt_s);
    /* row 5 */
    r_dvn[IGI_ST_DLAT] = fdt((-IGI_R(2.0) * om_n * ve) - ((rho_n * ve) / cl2),
                             RT_1_P, dt_s);                                   /* F52 */
    r_dvn[IGI_ST_DH] = ((rho_n * rho_z) - (rho_e * kz)) * dt_s;             /* F53 */
    r_dvn[IGI_ST_DVE] = (-IGI_R(2.0) * w_z) * dt_s;
    r_dvn[IGI_ST_DVN] = -kz * dt_s;
    r_dvn[IGI_ST_DVZ] = rho_e * dt_s;
    r_dvn[IGI_ST_EPS_E] = fdt(fz, RT_1_T, dt_s);
    r_dvn[IGI_ST_EPS_Z] = fdt(-fe, RT_1_T, dt_s);
    /* row 6; F63 with -k2 of Eq. 2-3 (summed in this order), Eq. 3-6 */
    r_dvz[IGI_ST_DLAT] = fdt(-IGI_R(2.0) * om_z * ve, RT_1_P, dt_s);
    r_dvz[IGI_ST_DH] = (((IGI_R(2.0) * cfg->g_fps2 / r_earth_ft)
                         - ((rho_n * rho_n) + (rho_e * rho_e)))
                        + -cfg->k2_ps2) * dt_s;                               /* F63 */
    r_dvz[IGI_ST_DVE] = (IGI_R(2.0) * w_n) * dt_s;
    r_dvz[IGI_ST_DVN] = (-IGI_R(2.0) * rho_e) * dt_s;
    r_dvz[IGI_ST_EPS_E] = fdt(-fn, RT_1_T, dt_s);
    r_dvz[IGI_ST_EPS_N] = fdt(fe, RT_1_T, dt_s);
    r_dvz[IGI_ST_DAZ] = fdt(IGI_R(-1.0), RT_1_G, dt_s);
    /* row 7; Table 2-2c lower-left 3x3: platform drifts rotated by the wander angle */
    r_epe[IGI_ST_DH] = fdt(-rho_e / r_earth_ft, RT_T_1, dt_s);
    r_epe[IGI_ST_DVN] = fdt(-IGI_R(1.0) / r_earth_ft, RT_T_1, dt_s);
    r_epe[IGI_ST_EPS_N] = w_z * dt_s;
    r_epe[IGI_ST_EPS_Z] = -w_n * dt_s;
    r_epe[IGI_ST_DXF] = fdt(ca, RT_T_D, dt_s);
    r_epe[IGI_ST_DYF] = fdt(-sa, RT_T_D, dt_s);
    /* row 8 */
    r_epn[IGI_ST_DLAT] = fdt(-om_z, RT_T_P, dt_s);
    r_epn[IGI_ST_DH] = fdt(-rho_n / r_earth_ft, RT_T_1, dt_s);
    r_epn[IGI_ST_DVE] = fdt(IGI_R(1.0) / r_earth_ft, RT_T_1, dt_s);
    r_epn[IGI_ST_EPS_E] = -w_z * dt_s;
    r_epn[IGI_ST_EPS_Z] = w_e * dt_s;
    r_epn[IGI_ST_DXF] = fdt(sa, RT_T_D, dt_s);
    r_epn[IGI_ST_DYF] = fdt(ca, RT_T_D, dt_s);
    /* row 9 */
    r_epz[IGI_ST_DLAT] = fdt(w_n + (rho_z * tl), RT_T_P, dt_s);             /* F92 */
    r_epz[IGI_ST_DH] = fdt(-rho_z / r_earth_ft, RT_T_1, dt_s);
    r_epz[IGI_ST_DVE] = fdt(tl / r_earth_ft, RT_T_1, dt_s);
    r_epz[IGI_ST_EPS_E] = w_n * dt_s;
    r_epz[IGI_ST_EPS_N] = -w_e * dt_s;
    r_epz[IGI_ST_DZF] = fdt(IGI_R(1.0), RT_T_D, dt_s);
    /* Eq. 3-6 */
    r_daz[IGI_ST_DH] = fdt(cfg->k3_ps3, RT_G_1, dt_s);

    /* Fig. 3-1: tu' = tru, tru' = -beta tru (both scales 1) */
    *tu_tru = dt_s;
    diag[IGI_ST_TRU] = -cfg->beta_tru_ps * dt_s;

    /* Design D: the platform-frame accelerometer errors rotated to E, N
     * (platform x at wander angle alpha from east, Eq. 2-5) */
#if IGI_HAS_DESIGN_D
    if (cfg->design == IGI_DESIGN_D) {
        r_dve[IGI_ST_D_ABX] = fdt(ca, RT_1_G, dt_s);
        r_dve[IGI_ST_D_ABY] = fdt(-sa, RT_1_G, dt_s);
        r_dvn[IGI_ST_D_ABX] = fdt(sa, RT_1_G, dt_s);
        r_dvn[IGI_ST_D_ABY] = fdt(ca, RT_1_G, dt_s);
    }
#endif

    /* Table 2-2b: the altimeter columns and rows; zero for a state the
     * design lacks (n = 16: column and row IGI_ST_ALT1; D's c_sp: its
     * delta h_b coefficient v^2, no self term; D's ab_x, ab_y: zero
     * delta h_b coefficients and self terms) */
    for (i = 0u; i < IGI_N_ALT; ++i) {
        const size_t k = IGI_N_COMMON + i;
        if (i < alt.n_alt) {
            const igi_real rt_1_k = IGI_SCALE_ONE / scale[k];
            const igi_real rt_g_k = IGI_SCALE_ACC_UG_PER_FPS2 / scale[k];
            r_dh[k] = fdt(cfg->k1_ps * alt.dhb[i], rt_1_k, dt_s);
            r_dvz[k] = fdt(cfg->k2_ps2 * alt.dhb[i], rt_1_k, dt_s);
            r_daz[k] = fdt(-cfg->k3_ps3 * alt.dhb[i], rt_g_k, dt_s);
            diag[k] = alt.self_ps[i] * dt_s;
        } else {
            r_dh[k] = IGI_R(0.0);
            r_dvz[k] = IGI_R(0.0);
            r_daz[k] = IGI_R(0.0);
            diag[k] = IGI_R(0.0);
        }
    }
    return IGI_OK;
}

igi_status igi_model_build_f(const igi_filter_config *cfg, size_t n,
                             const igi_real scale[IGI_FILTER_MAX_STATES],
                             igi_real lat_rad, igi_real alt_ft,
                             const igi_real v_enu_fps[3],
                             const igi_real fsp_enu_fps2[3],
                             igi_real wander_rad,
                             igi_real f_s[IGI_NS][IGI_NS],
                             unsigned char lo[IGI_NS], unsigned char hi[IGI_NS])
{
    /* Columns of F (the pattern of igi_model_build_fdt) per core row of Phi. */
    static const unsigned char f_core_cols[IGI_FILTER_PHI_CORE_ROWS][10] = {
        { IGI_ST_DLAT, IGI_ST_DH, IGI_ST_DVE, 0u, 0u, 0u, 0u, 0u, 0u, 0u },
        { IGI_ST_DH, IGI_ST_DVN, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u },
        { IGI_ST_DH, IGI_ST_DVZ, IGI_ST_ALT0, IGI_ST_ALT1, IGI_ST_ALT2, 0u, 0u, 0u, 0u, 0u },
        { IGI_ST_DLAT, IGI_ST_DH, IGI_ST_DVE, IGI_ST_DVN, IGI_ST_DVZ, IGI_ST_EPS_N,
          IGI_ST_EPS_Z, IGI_ST_D_ABX, IGI_ST_D_ABY, 0u },
        { IGI_ST_DLAT, IGI_ST_DH, IGI_ST_DVE, IGI_ST_DVN, IGI_ST_DVZ, IGI_ST_EPS_E,
          IGI_ST_EPS_Z, IGI_ST_D_ABX, IGI_ST_D_ABY, 0u },
        { IGI_ST_DLAT, IGI_ST_DH, IGI_ST_DVE, IGI_ST_DVN, IGI_ST_EPS_E, IGI_ST_EPS_N,
          IGI_ST_DAZ, IGI_ST_ALT0, IGI_ST_ALT1, IGI_ST_ALT2 },
        { IGI_ST_DH, IGI_ST_DVN, IGI_ST_EPS_N, IGI_ST_EPS_Z, IGI_ST_DXF, IGI_ST_DYF, 0u, 0u, 0u,
          0u },
        { IGI_ST_DLAT, IGI_ST_DH, IGI_ST_DVE, IGI_ST_EPS_E, IGI_ST_EPS_Z, IGI_ST_DXF,
          IGI_ST_DYF, 0u, 0u, 0u },
        { IGI_ST_DLAT, IGI_ST_DH, IGI_ST_DVE, IGI_ST_EPS_E, IGI_ST_EPS_N, IGI_ST_DZF, 0u, 0u, 0u,
          0u },
        { IGI_ST_DH, IGI_ST_ALT0, IGI_ST_ALT1, IGI_ST_ALT2, 0u, 0u, 0u, 0u, 0u, 0u }
    };
    /* the third altimeter column (D's c_sp) is past n for A, B, C */
    static const unsigned char f_core_len[IGI_FILTER_PHI_CORE_ROWS] = {
        3u, 2u, 5u, 9u, 9u, 10u, 6u, 7u, 6u, 4u
    };
    igi_real core[IGI_FILTER_PHI_CORE_ROWS][IGI_NS];
    igi_real diag[IGI_NS];
    igi_real tu_tru = IGI_R(0.0);
    size_t r;
    size_t i;
    size_t j;
    igi_status st = igi_model_f_spans(n, lo, hi);

    if (st != IGI_OK) {
        return st;
    }
    /* F dt with dt = 1 is F: (v s_i / s_j) 1 is exact */
    st = igi_model_build_fdt(cfg, n, scale, IGI_R(1.0), lat_rad, alt_ft, v_enu_fps,
                             fsp_enu_fps2, wander_rad, core, diag, &tu_tru);
    if (st != IGI_OK) {
        return st;
    }
    for (i = 0u; i < n; ++i) {
        for (j = lo[i]; j < hi[i]; ++j) {
            f_s[i][j] = IGI_R(0.0);
        }
    }
    for (i = 0u; i < n; ++i) {
        if (igi__phi_core_row(i, &r) != 0) {
            for (j = 0u; j < f_core_len[r]; ++j) {
                if (f_core_cols[r][j] < n) {
                    f_s[i][f_core_cols[r][j]] = core[r][f_core_cols[r][j]];
                }
            }
        } else if ((i == (size_t)IGI_ST_TRU) || (i >= IGI_N_COMMON)) {
            f_s[i][i] = diag[i];
        } else {
            /* tu (below) and the gyro drifts: no diagonal term */
        }
    }
    f_s[IGI_ST_TU][IGI_ST_TRU] = tu_tru;
    return IGI_OK;
}

igi_status igi_model_q(const igi_filter_config *cfg, size_t n,
                       const igi_real scale[IGI_FILTER_MAX_STATES],
                       const igi_cycle *c, igi_real q_s[IGI_FILTER_MAX_STATES])
{
    igi_real q[IGI_FILTER_MAX_STATES];
    igi_real alt_q[IGI_MAX_ALT_STATES];
    igi_real man;
    igi_real q_vel;
    igi_real q_att;
    size_t i;
    igi_status st = model_alt_q(cfg, c, alt_q);

    if (st != IGI_OK) {
        return st;
    }
    for (i = 0u; i < IGI_N_MAX; ++i) {
        q[i] = IGI_R(0.0);
    }
    man = IGI_R(2.0) * c->speed_fps * c->dvh_fps;  /* 2 v |dv_h| */
    q_vel = (cfg->sigma_max_rad * cfg->sigma_max_rad * man)
          + (cfg->vel_floor_fps * cfg->vel_floor_fps
             * (c->dt_s / cfg->vel_floor_period_s));                   /* Eq. 3-1 */
    q_att = cfg->sigma_asd_rps_per_fps2 * cfg->sigma_asd_rps_per_fps2 * man; /* Eq. 3-2 */

    /* positions: no process noise (Section 3.1) */
    q[IGI_ST_DVE] = q_vel;
    q[IGI_ST_DVN] = q_vel;
    q[IGI_ST_DVZ] = q_vel;
#if IGI_HAS_DESIGN_D
    if (cfg->design == IGI_DESIGN_D) {
        /* D: the horizontal gravity deflections (Table 2-5: sigma_ge,
         * sigma_gn, first-order Markov over d_gh) as the white noise of a
         * Markov process of correlation time tau_h = d_gh / v, capped by
         * the Schuler time 1/omega_s = sqrt(R / g) (the INS's response to a
         * constant deflection is bounded by the Schuler loop): the cap
         * unless v t_s > d_gh, so no division by v = 0 */
        const igi_real t_s = IGI_SQRT(cfg->earth_radius_ft / cfg->g_fps2);
        const igi_real tau_h = ((c->speed_fps * t_s) > cfg->d_gh_ft)
                               ? (cfg->d_gh_ft / c->speed_fps) : t_s;
        q[IGI_ST_DVE] += IGI_R(2.0) * cfg->sigma_ge_fps2 * cfg->sigma_ge_fps2 * tau_h * c->dt_s;
        q[IGI_ST_DVN] += IGI_R(2.0) * cfg->sigma_gn_fps2 * cfg->sigma_gn_fps2 * tau_h * c->dt_s;
    }
#endif
    q[IGI_ST_EPS_E] = q_att;
    q[IGI_ST_EPS_N] = q_att;
    q[IGI_ST_EPS_Z] = q_att;
    {
        /* the tilt floor, level axes (every design).  Off (0) it adds +0
         * to q_att >= +0: the report's Q as it was, bit for bit. */
        const igi_real q_floor = cfg->tilt_q_floor_rad2ps * c->dt_s;
        q[IGI_ST_EPS_E] += q_floor;
        q[IGI_ST_EPS_N] += q_floor;
    }
    q[IGI_ST_TU] = cfg->n_tu_ft2ps * c->dt_s;
    q[IGI_ST_TRU] = IGI_R(2.0) * cfg->beta_tru_ps * cfg->sigma_tru_fps
                    * cfg->sigma_tru_fps * c->dt_s;                    /* Eq. 3-3 */
    q[IGI_ST_DXF] = cfg->n_gyro_r2ps3[0] * c->dt_s;
    q[IGI_ST_DYF] = cfg->n_gyro_r2ps3[1] * c->dt_s;
    q[IGI_ST_DZF] = cfg->n_gyro_r2ps3[2] * c->dt_s;
    q[IGI_ST_DAZ] = cfg->n_abz_fps2sq_ps * c->dt_s;                    /* Eq. 3-7 */
#if IGI_HAS_DESIGN_D
    if (cfg->design == IGI_DESIGN_D) {
        /* D: the vertical gravity disturbance (Table 2-5: sigma_gz over
         * d_gz) as a random walk of the vertical acceleration error */
        q[IGI_ST_DAZ] += IGI_R(2.0) * (c->speed_fps / cfg->d_gz_ft) * cfg->sigma_gz_fps2
                         * cfg->sigma_gz_fps2 * c->dt_s;
    }
#endif
    for (i = IGI_N_COMMON; i < n; ++i) {
        q[i] = alt_q[i - IGI_N_COMMON];
    }
    for (i = 0u; i < IGI_N_MAX; ++i) {
        q_s[i] = (i < n) ? (q[i] * scale[i] * scale[i]) : IGI_R(0.0);
    }
    return IGI_OK;
}
