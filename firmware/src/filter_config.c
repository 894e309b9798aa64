/*
 * filter_config.c -- the filter's configuration: the report's defaults
 * (igi_filter_default_config_abi, Table 3-1, Table 2-3, Sections 3.1-3.5) and
 * their field-by-field validation (igi_filter_config_check, called by
 * init).
 */
#include <stddef.h>

#include "igi_internal.h"

#define DEG_PER_HR    IGI_R(4.8481368110953599e-6)    /* 1 deg/hr in rad/s */
#define FT_PER_NMI    IGI_R(6076.115)

static int design_known(igi_design d)
{
    /* the designs compiled in (IGI_DESIGNS, igi/config.h) */
    return (d >= IGI_DESIGN_A) && (d <= IGI_DESIGN_D)
           && (((((unsigned)(IGI_DESIGNS)) >> ((unsigned)d - 1u)) & 1u) != 0u);
}

igi_status igi_filter_default_config_abi(igi_filter_config *cfg, uint32_t abi_signature)
{
    igi_filter_config c;

    /* First: with another layout cfg is storage of another size. */
    if (igi_abi_check(abi_signature) != IGI_OK) {
        return IGI_ERR_ABI;
    }
    if (cfg == NULL) {
        return IGI_ERR_NULL;
    }
    /* the report's design A; D when A is not compiled in, else the first */
#if IGI_HAS_DESIGN_A
    c.design = IGI_DESIGN_A;
#elif IGI_HAS_DESIGN_D
    c.design = IGI_DESIGN_D;
#elif IGI_HAS_DESIGN_B
    c.design = IGI_DESIGN_B;
#else
    c.design = IGI_DESIGN_C;
#endif
    c.linearization = IGI_LIN_BEST_ESTIMATE;
    c.legacy_radius = IGI_LEGACY_R_PRIME_VERTICAL_PLUS_H; /* Section 4.1 [inferred] */
    c.prr_position_terms = 1;
    c.alt_c_model = IGI_ALT_C_RANDOM_WALK;                /* Eq. 3-19, Section 3.4 */
    /* Table 3-1 */
    c.sigma0_dlon_rad = IGI_R(3.94e-4);     /* Table 3-1: 8000 ft of longitude   */
    c.sigma0_dlat_rad = IGI_R(2.905e-4);    /* Table 3-1: 6076 ft of latitude    */
    c.sigma0_dh_ft = IGI_R(1500.0);        /* Table 3-1                         */
    c.sigma0_dve_fps = IGI_R(5.0);          /* Table 3-1                         */
    c.sigma0_dvn_fps = IGI_R(5.0);          /* Table 3-1                         */
    c.sigma0_dvz_fps = IGI_R(1.0);          /* Table 3-1                         */
    c.sigma0_eps_e_rad = IGI_R(2.91e-4);    /* Table 3-1: 1 arc min              */
    c.sigma0_eps_n_rad = IGI_R(2.91e-4);    /* Table 3-1: 1 arc min              */
    c.sigma0_eps_z_rad = IGI_R(5.0e-4);     /* Table 3-1                         */
    c.sigma0_tu_ft = IGI_R(1000.0);        /* Table 3-1                         */
    c.sigma0_tru_fps = IGI_R(10.0);         /* Table 3-1, Eq. 3-3 steady state   */
    c.sigma0_dxf_rps = IGI_R(1.4554e-8);    /* Table 3-1: 0.003 deg/hr           */
    c.sigma0_dyf_rps = IGI_R(1.4554e-8);    /* Table 3-1: 0.003 deg/hr           */
    c.sigma0_dzf_rps = IGI_R(2.42e-8);      /* Table 3-1: 0.005 deg/hr           */
    c.sigma0_daz_fps2 = IGI_R(9.1793e-3);    /* Table 3-1: 285 ug                 */
    /* Design D's ab_x, ab_y: sqrt((50 ug)^2 + (30 arcsec g)^2) = 153.8 ug
     * (Table 2-5: ABx, ABy; XAy, YAx) */
    c.sigma0_abh_fps2 = IGI_R(4.948313868136577e-3);
    /* Design D's c_sp: Table 2-5's sigma, ft/(ft/s)^2 */
    c.sigma0_csp = IGI_R(1.54e-4);
    /* Section 2.2, Table 2-3 */
    c.k1_ps = IGI_R(3.0e-2);                    /* Table 2-3, Eq. 2-2                */
    c.k2_ps2 = IGI_R(3.0e-4);                   /* Table 2-3, Eq. 2-3                */
    c.k3_ps3 = IGI_R(1.0e-6);                   /* Table 2-3, Eq. 3-6                */
    c.earth_radius_ft = IGI_WGS84_A_FT;         /* Table 2-3 R [choice: WGS-84 a]    */
    c.earth_rate_rps = IGI_R(7.2921151467e-5);  /* Table 2-3 Omega (WGS-84)          */
    c.g_fps2 = IGI_R(32.174);                   /* Table 2-3 g (F63)                 */
    /* Section 3.5 */
    c.sigma_pr_ft = IGI_R(20.0);                /* Section 3.5: pseudo-range noise   */
    c.sigma_prr_fps = IGI_R(0.45);              /* Section 3.5: range-rate noise     */
    c.gate_sigma = IGI_R(0.0);                  /* off: the report had no gate       */
    c.sigma_baro_ft = IGI_R(10.0);              /* [choice]: baro reading white noise */
    /* Section 3.1 */
    c.sigma_max_rad = IGI_R(8.73e-4);           /* Eq. 3-1: sigma_max, 3 arc min     */
    c.vel_floor_fps = IGI_R(5.0e-5);            /* Eq. 3-1: second term              */
    c.vel_floor_period_s = IGI_R(0.2);          /* Eq. 3-1: ... per 0.2 s            */
    /* Eq. 3-2: 0.3 deg/hr/g */
    c.sigma_asd_rps_per_fps2 = IGI_R(0.3) * DEG_PER_HR / IGI_G_UNIT_FPS2;
    c.n_abz_fps2sq_ps = (IGI_R(10.0e-6) * IGI_G_UNIT_FPS2) * (IGI_R(10.0e-6) * IGI_G_UNIT_FPS2)
                        / IGI_R(3600.0);        /* Eq. 3-7: (10 ug)^2/hr             */
    c.tilt_q_floor_rad2ps = IGI_R(0.0);         /* off: the report's case unchanged  */
    c.n_tu_ft2ps = IGI_R(1.0);                  /* Fig. 3-1: clock phase, 1 ft^2/s   */
    c.sigma_tru_fps = IGI_R(10.0);              /* Eq. 3-3: clock frequency sigma    */
    c.beta_tru_ps = IGI_R(1.0) / IGI_R(7200.0); /* Eq. 3-3: 2-hr correlation time    */
    c.n_gyro_r2ps3[0] = (IGI_R(0.003) * DEG_PER_HR) * (IGI_R(0.003) * DEG_PER_HR)
                        / IGI_R(3600.0);        /* Section 3.1: (0.003 deg/hr)^2/hr  */
    c.n_gyro_r2ps3[1] = c.n_gyro_r2ps3[0];      /* Section 3.1: y as x               */
    c.n_gyro_r2ps3[2] = (IGI_R(0.005) * DEG_PER_HR) * (IGI_R(0.005) * DEG_PER_HR)
                        / IGI_R(3600.0);        /* Section 3.1: (0.005 deg/hr)^2/hr  */
    /* Sections 3.2-3.4 */
    c.d_alt_ft = IGI_R(250.0) * FT_PER_NMI;     /* Eq. 3-10: 250 n.mi.               */
    c.sigma_alt_ft = IGI_R(500.0);              /* Eq. 3-11: e_po sigma              */
    c.sigma_hsf = IGI_R(0.03);                  /* Eq. 3-13: e_hsf sigma             */
    c.beta_hsf_ps = IGI_R(1.0) / IGI_R(7200.0); /* Eq. 3-12: 2-hr correlation time   */
    c.min_alt_c_ft = IGI_R(1000.0);             /* Eq. 3-27 floor on |h| [choice]    */
    /* Design D (Table 2-5; docs/filter.md) */
    c.n_abh_fps2sq_ps = c.n_abz_fps2sq_ps;      /* ABx, ABy: (10 ug)^2/hr            */
    c.sigma_mis_v_rad = IGI_R(1.4544410433286079e-4); /* XAy, YAx: 30 arcsec         */
    /* XAz, YAz; ASF: off, Eq. 3-1's sigma_max term (D's velocity Q) stands
     * for the error proportional to the horizontal specific force */
    c.sigma_mis_h_rad = IGI_R(0.0);
    c.sigma_gz_fps2 = IGI_R(35.0e-6) * IGI_G_UNIT_FPS2; /* Table 2-5: 35 ug          */
    c.d_gz_ft = IGI_R(60.0) * FT_PER_NMI;       /* Table 2-5: 60 n.mi.               */
    c.sigma_ge_fps2 = IGI_R(26.0e-6) * IGI_G_UNIT_FPS2; /* Table 2-5: 26 ug          */
    c.sigma_gn_fps2 = IGI_R(17.0e-6) * IGI_G_UNIT_FPS2; /* Table 2-5: 17 ug          */
    c.d_gh_ft = IGI_R(10.0) * FT_PER_NMI;       /* Table 2-5: 10 n.mi.               */
    c.max_dt_s = IGI_R(1.0);                    /* [choice]: the host's step is 0.1 s */
    c.max_cycle_s = IGI_R(60.0);                /* [choice]: the stream's cycle is 5 s */

    /* every design's altimeter sigmas, so that a later cfg.design = B or C
     * finds its own */
    (void)igi_alt_a_defaults(&c);
#if IGI_HAS_DESIGN_B
    (void)igi_alt_b_defaults(&c);
#else
    c.sigma0_ebh_ft = IGI_R(860.27);   /* B's, unused in this build */
#endif
#if IGI_HAS_DESIGN_C
    (void)igi_alt_c_defaults(&c);
#else
    c.sigma0_eseff = IGI_R(0.036866);  /* C's, unused in this build */
#endif
    *cfg = c;
    return IGI_OK;
}



/* ---- the checks --------------------------------------------------------- */

#define IGI_CFG_POS    1u   /* must be > 0 (IGI_ERR_NOT_POSITIVE) */
#define IGI_CFG_NONNEG 2u   /* must be >= 0 (IGI_ERR_RANGE)       */
#define IGI_CFG_HAS_HI 4u   /* lo <= v <= hi checked here         */

/* One igi_real field and its bounds (igi/filter.h, "Configuration bounds"):
 * lo <= v <= hi when kind has IGI_CFG_HAS_HI (gate_sigma has no upper
 * bound; max_dt_s, max_cycle_s: check_step_cycle). */
typedef struct cfg_field {
    const char *name;
    igi_real lo;
    igi_real hi;
    uint16_t off;
    uint8_t kind;
} cfg_field;

#define CFG_OFF(m) ((uint16_t)offsetof(igi_filter_config, m))
#define CFG_POS_HI (IGI_CFG_POS | IGI_CFG_HAS_HI)
#define CFG_NONNEG_HI (IGI_CFG_NONNEG | IGI_CFG_HAS_HI)
#define R0 IGI_R(0.0)


/* The initial sigmas: member, state index, designs it belongs to (bit d-1). */
typedef struct cfg_sigma0 {
    const char *name;
    uint16_t off;
    uint8_t state;
    uint8_t designs;
} cfg_sigma0;

#define ALL_DESIGNS 15u
#define DESIGNS_A_D 9u   /* A's altimeter states, which D has too */
static const cfg_sigma0 cfg_sigma0s[] = {
    {"sigma0_dlon_rad", CFG_OFF(sigma0_dlon_rad), (uint8_t)IGI_ST_DLON, ALL_DESIGNS},
    {"sigma0_dlat_rad", CFG_OFF(sigma0_dlat_rad), (uint8_t)IGI_ST_DLAT, ALL_DESIGNS},
    {"sigma0_dh_ft", CFG_OFF(sigma0_dh_ft), (uint8_t)IGI_ST_DH, ALL_DESIGNS},
    {"sigma0_dve_fps", CFG_OFF(sigma0_dve_fps), (uint8_t)IGI_ST_DVE, ALL_DESIGNS},
    {"sigma0_dvn_fps", CFG_OFF(sigma0_dvn_fps), (uint8_t)IGI_ST_DVN, ALL_DESIGNS},
    {"sigma0_dvz_fps", CFG_OFF(sigma0_dvz_fps), (uint8_t)IGI_ST_DVZ, ALL_DESIGNS},
    {"sigma0_eps_e_rad", CFG_OFF(sigma0_eps_e_rad), (uint8_t)IGI_ST_EPS_E, ALL_DESIGNS},
    {"sigma0_eps_n_rad", CFG_OFF(sigma0_eps_n_rad), (uint8_t)IGI_ST_EPS_N, ALL_DESIGNS},
    {"sigma0_eps_z_rad", CFG_OFF(sigma0_eps_z_rad), (uint8_t)IGI_ST_EPS_Z, ALL_DESIGNS},
    {"sigma0_tu_ft", CFG_OFF(sigma0_tu_ft), (uint8_t)IGI_ST_TU, ALL_DESIGNS},
    {"sigma0_tru_fps", CFG_OFF(sigma0_tru_fps), (uint8_t)IGI_ST_TRU, ALL_DESIGNS},
    {"sigma0_dxf_rps", CFG_OFF(sigma0_dxf_rps), (uint8_t)IGI_ST_DXF, ALL_DESIGNS},
    {"sigma0_dyf_rps", CFG_OFF(sigma0_dyf_rps), (uint8_t)IGI_ST_DYF, ALL_DESIGNS},
    {"sigma0_dzf_rps", CFG_OFF(sigma0_dzf_rps), (uint8_t)IGI_ST_DZF, ALL_DESIGNS},
    {"sigma0_daz_fps2", CFG_OFF(sigma0_daz_fps2), (uint8_t)IGI_ST_DAZ, ALL_DESIGNS},
    {"sigma0_epo_ft", CFG_OFF(sigma0_epo_ft), (uint8_t)IGI_ST_A_EPO, DESIGNS_A_D},
    {"sigma0_ehsf", CFG_OFF(sigma0_ehsf), (uint8_t)IGI_ST_A_EHSF, DESIGNS_A_D},
    {"sigma0_ebh_ft", CFG_OFF(sigma0_ebh_ft), (uint8_t)IGI_ST_B_EBH, 2u},
    {"sigma0_eseff", CFG_OFF(sigma0_eseff), (uint8_t)IGI_ST_C_ESEFF, 4u}
#if IGI_HAS_DESIGN_D
    /* D's c_sp; its two accelerometer states share one sigma0 */
    , {"sigma0_csp", CFG_OFF(sigma0_csp), (uint8_t)IGI_ST_D_CSP, 8u},
    {"sigma0_abh_fps2", CFG_OFF(sigma0_abh_fps2), (uint8_t)IGI_ST_D_ABX, 8u},
    {"sigma0_abh_fps2", CFG_OFF(sigma0_abh_fps2), (uint8_t)IGI_ST_D_ABY, 8u}
#endif
};
#define N_CFG_SIGMA0 (sizeof(cfg_sigma0s) / sizeof(cfg_sigma0s[0]))

/* The igi_real member at byte offset off, copied byte by byte (no cast
 * between object pointer types, only to bytes). */
static igi_real cfg_value(const igi_filter_config *c, size_t off)
{
    const unsigned char *src = (const unsigned char *)c;
    igi_real v;
    unsigned char *dst = (unsigned char *)&v;
    size_t i;
    for (i = 0u; i < sizeof(v); ++i) {
        dst[i] = src[off + i];
    }
    return v;
}

static int sigma0_of_design(const cfg_sigma0 *s, igi_design d)
{
    return (s->designs & (unsigned char)(1u << ((unsigned)d - 1u))) != 0u;
}

igi_status igi__sigma0(const igi_filter_config *c, igi_real sigma0[IGI_FILTER_MAX_STATES])
{
    size_t k;
    for (k = 0u; k < (size_t)IGI_FILTER_MAX_STATES; ++k) {
        sigma0[k] = IGI_R(0.0);
    }
    if (!design_known(c->design)) {
        return IGI_ERR_DESIGN;
    }
    for (k = 0u; k < N_CFG_SIGMA0; ++k) {
        if (sigma0_of_design(&cfg_sigma0s[k], c->design) != 0) {
            sigma0[cfg_sigma0s[k].state] = cfg_value(c, cfg_sigma0s[k].off);
        }
    }
    return IGI_OK;
}

/* A variance the kernels will divide by or square: finite and at least the
 * smallest normal number (so 1/v and v*v neither overflow nor lose all
 * precision). */
static int variance_usable(igi_real v)
{
    return IGI_ISFINITE(v) && (v >= IGI_REAL_MIN);
}

/* One pass over the table per kind of check, so that every field's
 * finiteness comes before any field's sign, and so on (init's order):
 * phase 0 finite, 1 positive, 2 non-negative, 3 bounds. */
static igi_status check_fields(const igi_filter_config *c, unsigned phase,
                               igi_config_fault *fault)
{
    /* In the order igi_filter_config_check reports them. */
    static const cfg_field cfg_fields[] = {
        {"k1_ps", R0, IGI_FILTER_MAX_K1_PS, CFG_OFF(k1_ps), CFG_NONNEG_HI},
        {"k2_ps2", R0, IGI_FILTER_MAX_K2_PS2, CFG_OFF(k2_ps2), CFG_NONNEG_HI},
        {"k3_ps3", R0, IGI_FILTER_MAX_K3_PS3, CFG_OFF(k3_ps3), CFG_NONNEG_HI},
        {"earth_radius_ft", IGI_FILTER_MIN_EARTH_RADIUS_FT, IGI_FILTER_MAX_EARTH_RADIUS_FT,
         CFG_OFF(earth_radius_ft), CFG_POS_HI},
        {"earth_rate_rps", R0, IGI_FILTER_MAX_EARTH_RATE_RPS, CFG_OFF(earth_rate_rps),
         CFG_NONNEG_HI},
        {"g_fps2", IGI_FILTER_MIN_G_FPS2, IGI_FILTER_MAX_G_FPS2, CFG_OFF(g_fps2), CFG_POS_HI},
        {"sigma_pr_ft", IGI_FILTER_MIN_SIGMA_PR_FT, IGI_FILTER_MAX_SIGMA_PR_FT,
         CFG_OFF(sigma_pr_ft), CFG_POS_HI},
        {"sigma_prr_fps", IGI_FILTER_MIN_SIGMA_PRR_FPS, IGI_FILTER_MAX_SIGMA_PRR_FPS,
         CFG_OFF(sigma_prr_fps), CFG_POS_HI},
        {"gate_sigma", R0, R0, CFG_OFF(gate_sigma), IGI_CFG_NONNEG},
        {"sigma_baro_ft", IGI_FILTER_MIN_SIGMA_BARO_FT, IGI_FILTER_MAX_SIGMA_BARO_FT,
         CFG_OFF(sigma_baro_ft), CFG_POS_HI},
        {"sigma_max_rad", R0, IGI_FILTER_MAX_SIGMA_MAX_RAD, CFG_OFF(sigma_max_rad),
         CFG_NONNEG_HI},
        {"vel_floor_fps", R0, IGI_FILTER_MAX_VEL_FLOOR_FPS, CFG_OFF(vel_floor_fps),
         CFG_NONNEG_HI},
        {"vel_floor_period_s", IGI_FILTER_MIN_VEL_FLOOR_PERIOD_S,
         IGI_FILTER_MAX_VEL_FLOOR_PERIOD_S, CFG_OFF(vel_floor_period_s), CFG_POS_HI},
        {"sigma_asd_rps_per_fps2", R0, IGI_FILTER_MAX_SIGMA_ASD, CFG_OFF(sigma_asd_rps_per_fps2),
         CFG_NONNEG_HI},
        {"n_abz_fps2sq_ps", R0, IGI_FILTER_MAX_N_ABZ, CFG_OFF(n_abz_fps2sq_ps), CFG_NONNEG_HI},
        {"tilt_q_floor_rad2ps", R0, IGI_FILTER_MAX_TILT_Q_FLOOR, CFG_OFF(tilt_q_floor_rad2ps),
         CFG_NONNEG_HI},
        {"n_tu_ft2ps", R0, IGI_FILTER_MAX_N_TU_FT2PS, CFG_OFF(n_tu_ft2ps), CFG_NONNEG_HI},
        {"sigma_tru_fps", IGI_FILTER_MIN_SIGMA_TRU_FPS, IGI_FILTER_ENV_CLOCK_FPS,
         CFG_OFF(sigma_tru_fps), CFG_NONNEG_HI},
        {"beta_tru_ps", R0, IGI_FILTER_MAX_BETA_PS, CFG_OFF(beta_tru_ps), CFG_NONNEG_HI},
        {"n_gyro_r2ps3[0]", R0, IGI_FILTER_MAX_N_GYRO, CFG_OFF(n_gyro_r2ps3[0]), CFG_NONNEG_HI},
        {"n_gyro_r2ps3[1]", R0, IGI_FILTER_MAX_N_GYRO, CFG_OFF(n_gyro_r2ps3[1]), CFG_NONNEG_HI},
        {"n_gyro_r2ps3[2]", R0, IGI_FILTER_MAX_N_GYRO, CFG_OFF(n_gyro_r2ps3[2]), CFG_NONNEG_HI},
        {"d_alt_ft", IGI_FILTER_MIN_D_ALT_FT, IGI_FILTER_MAX_D_ALT_FT, CFG_OFF(d_alt_ft),
         CFG_POS_HI},
        {"sigma_alt_ft", IGI_FILTER_MIN_SIGMA_ALT_FT, IGI_FILTER_ENV_ALT_FT, CFG_OFF(sigma_alt_ft),
         CFG_NONNEG_HI},
        {"sigma_hsf", IGI_FILTER_MIN_SIGMA_HSF, IGI_FILTER_ENV_HSF, CFG_OFF(sigma_hsf),
         CFG_NONNEG_HI},
        {"beta_hsf_ps", R0, IGI_FILTER_MAX_BETA_PS, CFG_OFF(beta_hsf_ps), CFG_NONNEG_HI},
        {"min_alt_c_ft", IGI_FILTER_MIN_MIN_ALT_C_FT, IGI_FILTER_MAX_MIN_ALT_C_FT,
         CFG_OFF(min_alt_c_ft), CFG_POS_HI},
#if IGI_HAS_DESIGN_D
        /* design D's (checked whatever the design, as the altimeter
         * fields; in a build without D, not at all: nothing reads them) */
        {"n_abh_fps2sq_ps", R0, IGI_FILTER_MAX_N_ABH, CFG_OFF(n_abh_fps2sq_ps), CFG_NONNEG_HI},
        {"sigma_mis_v_rad", R0, IGI_FILTER_MAX_SIGMA_MIS_RAD, CFG_OFF(sigma_mis_v_rad),
         CFG_NONNEG_HI},
        {"sigma_mis_h_rad", R0, IGI_FILTER_MAX_SIGMA_MIS_RAD, CFG_OFF(sigma_mis_h_rad),
         CFG_NONNEG_HI},
        {"sigma_gz_fps2", R0, IGI_FILTER_MAX_SIGMA_GZ_FPS2, CFG_OFF(sigma_gz_fps2),
         CFG_NONNEG_HI},
        {"d_gz_ft", IGI_FILTER_MIN_D_ALT_FT, IGI_FILTER_MAX_D_ALT_FT, CFG_OFF(d_gz_ft),
         CFG_POS_HI},
        {"sigma_ge_fps2", R0, IGI_FILTER_MAX_SIGMA_GZ_FPS2, CFG_OFF(sigma_ge_fps2),
         CFG_NONNEG_HI},
        {"sigma_gn_fps2", R0, IGI_FILTER_MAX_SIGMA_GZ_FPS2, CFG_OFF(sigma_gn_fps2),
         CFG_NONNEG_HI},
        {"d_gh_ft", IGI_FILTER_MIN_D_GH_FT, IGI_FILTER_MAX_D_ALT_FT, CFG_OFF(d_gh_ft),
         CFG_POS_HI},
#endif
        /* the step and cycle ceilings are checked on their own (max_dt_s <= max_cycle_s) */
        {"max_dt_s", R0, R0, CFG_OFF(max_dt_s), IGI_CFG_POS},
        {"max_cycle_s", R0, R0, CFG_OFF(max_cycle_s), IGI_CFG_POS}
    };
    size_t k;
    for (k = 0u; k < (sizeof(cfg_fields) / sizeof(cfg_fields[0])); ++k) {
        const cfg_field *d = &cfg_fields[k];
        const igi_real v = cfg_value(c, d->off);
        if ((phase == 0u) && !IGI_ISFINITE(v)) {
            return igi__fault(fault, IGI_ERR_NONFINITE, d->name, IGI_WHY_NONFINITE, v,
                              igi__not_a_number());
        }
        if ((phase == 1u) && ((d->kind & IGI_CFG_POS) != 0u) && !(v > IGI_R(0.0))) {
            return igi__fault(fault, IGI_ERR_NOT_POSITIVE, d->name, IGI_WHY_NOTPOS, v, IGI_R(0.0));
        }
        if ((phase == 2u) && ((d->kind & IGI_CFG_NONNEG) != 0u) && (v < IGI_R(0.0))) {
            return igi__fault(fault, IGI_ERR_RANGE, d->name, IGI_WHY_NEGATIVE, v, IGI_R(0.0));
        }
        if ((phase == 3u) && ((d->kind & IGI_CFG_HAS_HI) != 0u)) {
            if (v < d->lo) {
                return igi__fault(fault, IGI_ERR_RANGE, d->name, IGI_WHY_BELOW, v, d->lo);
            }
            if (v > d->hi) {
                return igi__fault(fault, IGI_ERR_RANGE, d->name, IGI_WHY_ABOVE, v, d->hi);
            }
        }
    }
    return IGI_OK;
}

/* Phase 0 finite, 1 positive over the design's initial sigmas. */
static igi_status check_sigma0_sign(const igi_filter_config *c, unsigned phase,
                                    igi_config_fault *fault)
{
    size_t k;
    for (k = 0u; k < N_CFG_SIGMA0; ++k) {
        const cfg_sigma0 *d = &cfg_sigma0s[k];
        const igi_real v = cfg_value(c, d->off);
        if (!sigma0_of_design(d, c->design)) {
            continue;
        }
        if ((phase == 0u) && !IGI_ISFINITE(v)) {
            return igi__fault(fault, IGI_ERR_NONFINITE, d->name, IGI_WHY_NONFINITE, v,
                              igi__not_a_number());
        }
        if ((phase == 1u) && !(v > IGI_R(0.0))) {
            return igi__fault(fault, IGI_ERR_NOT_POSITIVE, d->name, IGI_WHY_NOTPOS, v, IGI_R(0.0));
        }
    }
    return IGI_OK;
}

/* The enumerations and the 0/1 flag. */
static igi_status check_enums(const igi_filter_config *c, igi_config_fault *fault)
{
    const igi_real nan = igi__not_a_number();
    if ((c->linearization != IGI_LIN_LEGACY) && (c->linearization != IGI_LIN_BEST_ESTIMATE)) {
        return igi__fault(fault, IGI_ERR_RANGE, "linearization", IGI_WHY_ENUM, nan, nan);
    }
    if ((c->legacy_radius != IGI_LEGACY_R_PRIME_VERTICAL_PLUS_H)
        && (c->legacy_radius != IGI_LEGACY_R_FIXED)) {
        return igi__fault(fault, IGI_ERR_RANGE, "legacy_radius", IGI_WHY_ENUM, nan, nan);
    }
    if ((c->prr_position_terms != 0) && (c->prr_position_terms != 1)) {
        return igi__fault(fault, IGI_ERR_RANGE, "prr_position_terms", IGI_WHY_ENUM, nan, nan);
    }
    if ((c->alt_c_model != IGI_ALT_C_RANDOM_WALK) && (c->alt_c_model != IGI_ALT_C_RANDOM_CONSTANT)) {
        return igi__fault(fault, IGI_ERR_RANGE, "alt_c_model", IGI_WHY_ENUM, nan, nan);
    }
    return IGI_OK;
}

/* The step and cycle ceilings (igi/filter.h): the cycle's first, then the
 * step's, then the step within the cycle. */
static igi_status check_step_cycle(const igi_filter_config *c, igi_config_fault *fault)
{
    if (c->max_cycle_s > IGI_FILTER_MAX_CYCLE_CEIL_S) {
        return igi__fault(fault, IGI_ERR_RANGE, "max_cycle_s", IGI_WHY_ABOVE,
                    c->max_cycle_s, IGI_FILTER_MAX_CYCLE_CEIL_S);
    }
    if (c->max_dt_s > IGI_FILTER_MAX_DT_CEIL_S) {
        return igi__fault(fault, IGI_ERR_RANGE, "max_dt_s", IGI_WHY_ABOVE,
                    c->max_dt_s, IGI_FILTER_MAX_DT_CEIL_S);
    }
    if (c->max_dt_s > c->max_cycle_s) {
        return igi__fault(fault, IGI_ERR_RANGE, "max_dt_s", IGI_WHY_ABOVE_CYCLE, c->max_dt_s,
                    c->max_cycle_s);
    }
    return IGI_OK;
}

/* Each rate of F times max_dt_s at most 1 (filter.h): the baro loop's
 * k1, sqrt(k2), cbrt(k3) (as k2 dt^2, k3 dt^3), the Markov rates and A's
 * v / d_alt at the largest speed.  The rate is named: max_dt_s is the
 * IMU's, the rate the designer's. */
static igi_status check_rates(const igi_filter_config *c, igi_config_fault *fault)
{
    /* 1 plus the rounding of up to three products (a rate set to exactly
     * 1 / max_dt_s in the type passes) */
    const igi_real one = IGI_R(1.0) + IGI_R(4.0) * IGI_REAL_EPS;
    const igi_real dt = c->max_dt_s;
    if (!((c->k1_ps * dt) <= one)) {
        return igi__fault(fault, IGI_ERR_RANGE, "k1_ps", IGI_WHY_RATE,
                    c->k1_ps, one / dt);
    }
    if (!(((c->k2_ps2 * dt) * dt) <= (IGI_FILTER_MAX_K2_DT2 * one))) {
        return igi__fault(fault, IGI_ERR_RANGE, "k2_ps2", IGI_WHY_RATE, c->k2_ps2,
                    IGI_FILTER_MAX_K2_DT2 * one / (dt * dt));
    }
    if (!((((c->k3_ps3 * dt) * dt) * dt) <= one)) {
        return igi__fault(fault, IGI_ERR_RANGE, "k3_ps3", IGI_WHY_RATE,
                    c->k3_ps3, one / (dt * dt * dt));
    }
    if (!((c->beta_tru_ps * dt) <= one)) {
        return igi__fault(fault, IGI_ERR_RANGE, "beta_tru_ps", IGI_WHY_RATE, c->beta_tru_ps,
                          one / dt);
    }
    if (!((c->beta_hsf_ps * dt) <= one)) {
        return igi__fault(fault, IGI_ERR_RANGE, "beta_hsf_ps", IGI_WHY_RATE, c->beta_hsf_ps,
                          one / dt);
    }
    if (!((IGI_FILTER_MAX_SPEED_FPS * dt) <= (one * c->d_alt_ft))) {
        return igi__fault(fault, IGI_ERR_RANGE, "d_alt_ft", IGI_WHY_RATE, c->d_alt_ft,
                    IGI_FILTER_MAX_SPEED_FPS * dt / one);
    }
    return IGI_OK;
}

/* The baro-inertial vertical loop is stable (Eqs. 2-2, 2-3, 3-6): its
 * characteristic polynomial s^3 + k1 s^2 + (k2 - F63) s + k3, F63 <= 2g/R
 * (Table 2-3), passes Routh-Hurwitz with 2g/R: k1 > 0, k2 > 2g/R,
 * k1 (k2 - 2g/R) > k3 (k3 >= 0 is checked with the signs).  The report's
 * gains: 8.9e-6 > 1e-6. */
static igi_status check_loop(const igi_filter_config *c, igi_config_fault *fault)
{
    const igi_real g2r = IGI_R(2.0) * c->g_fps2 / c->earth_radius_ft;
    const igi_real a1 = c->k2_ps2 - g2r;
    if (!(c->k1_ps > IGI_R(0.0))) {
        return igi__fault(fault, IGI_ERR_RANGE, "k1_ps", IGI_WHY_LOOP, c->k1_ps, IGI_R(0.0));
    }
    if (!(a1 > IGI_R(0.0))) {
        return igi__fault(fault, IGI_ERR_RANGE, "k2_ps2", IGI_WHY_LOOP, c->k2_ps2, g2r);
    }
    if (!((c->k1_ps * a1) > c->k3_ps3)) {
        return igi__fault(fault, IGI_ERR_RANGE, "k3_ps3", IGI_WHY_LOOP, c->k3_ps3, c->k1_ps * a1);
    }
    return IGI_OK;
}

/* The variances init and the measurement updates derive (D0, r), in the
 * internal units and in the report's (what get_covariance returns), and
 * sigma0 inside the state envelope. */
static igi_status check_variances(const igi_filter_config *c, igi_config_fault *fault)
{
    igi_real scale[IGI_FILTER_MAX_STATES];
    igi_real env[IGI_FILTER_MAX_STATES];
    size_t n = 0u;
    size_t k;
    (void)igi_model_scales(c->design, &n, scale);   /* design checked first */
    (void)igi_model_envelope(c->design, env);
    for (k = 0u; k < N_CFG_SIGMA0; ++k) {
        const cfg_sigma0 *d = &cfg_sigma0s[k];
        const size_t i = d->state;
        const igi_real v = cfg_value(c, d->off);
        const igi_real s_int = v * scale[i];
        if (!sigma0_of_design(d, c->design)) {
            continue;
        }
        if (s_int > env[i]) {
            return igi__fault(fault, IGI_ERR_RANGE, d->name, IGI_WHY_ENV_HI, v,
                        env[i] / scale[i]);
        }
        if (s_int < IGI_FILTER_MIN_SIGMA0_REL * env[i]) {
            return igi__fault(fault, IGI_ERR_RANGE, d->name, IGI_WHY_ENV_LO, v,
                        IGI_FILTER_MIN_SIGMA0_REL * env[i] / scale[i]);
        }
        if (!variance_usable(s_int * s_int) || !variance_usable(v * v)) {
            return igi__fault(fault, IGI_ERR_RANGE, d->name, IGI_WHY_VARIANCE, v,
                              igi__not_a_number());
        }
    }
    if (!variance_usable(c->sigma_pr_ft * c->sigma_pr_ft)) {
        return igi__fault(fault, IGI_ERR_RANGE, "sigma_pr_ft", IGI_WHY_VARIANCE, c->sigma_pr_ft,
                    igi__not_a_number());
    }
    if (!variance_usable(c->sigma_prr_fps * c->sigma_prr_fps)) {
        return igi__fault(fault, IGI_ERR_RANGE, "sigma_prr_fps", IGI_WHY_VARIANCE, c->sigma_prr_fps,
                    igi__not_a_number());
    }
    if (!variance_usable(c->sigma_baro_ft * c->sigma_baro_ft)) {
        return igi__fault(fault, IGI_ERR_RANGE, "sigma_baro_ft", IGI_WHY_VARIANCE, c->sigma_baro_ft,
                    igi__not_a_number());
    }
    return IGI_OK;
}

igi_status igi_filter_config_check_abi(const igi_filter_config *cfg, igi_config_fault *fault,
                                      uint32_t abi_signature)
{
    /* First: with another layout cfg and fault are storage of another size. */
    if (igi_abi_check(abi_signature) != IGI_OK) {
        return IGI_ERR_ABI;
    }
    return igi__config_check(cfg, fault);
}

igi_status igi__config_check(const igi_filter_config *cfg, igi_config_fault *fault)
{
    const igi_real nan = igi__not_a_number();
    igi_status st;
    unsigned phase;

    if (cfg == NULL) {
        return igi__fault(fault, IGI_ERR_NULL, "cfg", IGI_WHY_NULL, nan, nan);
    }
    if (!design_known(cfg->design)) {
        return igi__fault(fault, IGI_ERR_DESIGN, "design", IGI_WHY_ENUM, nan, nan);
    }
    for (phase = 0u; phase < 2u; ++phase) {
        st = check_sigma0_sign(cfg, phase, fault);
        if (st == IGI_OK) {
            st = check_fields(cfg, phase, fault);
        }
        if (st != IGI_OK) {
            return st;
        }
    }
    st = check_fields(cfg, 2u, fault);
    if (st == IGI_OK) {
        st = check_enums(cfg, fault);
    }
    if (st == IGI_OK) {
        st = check_step_cycle(cfg, fault);
    }
    if (st == IGI_OK) {
        st = check_fields(cfg, 3u, fault);
    }
    if (st == IGI_OK) {
        st = check_rates(cfg, fault);
    }
    if (st == IGI_OK) {
        st = check_loop(cfg, fault);
    }
    if (st == IGI_OK) {
        st = check_variances(cfg, fault);
    }
    if (st == IGI_OK) {
        (void)igi__fault(fault, IGI_OK, NULL, NULL, nan, nan);
    }
    return st;
}
