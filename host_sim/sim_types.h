/*
 * sim_types.h -- types shared by the host truth simulator's modules
 * (scenario, trajectory, constellation, truth model, measurements, driver).
 *
 * Units follow the report: feet, seconds, radians, ft/s, ft/s^2, unless a
 * name says otherwise.  The simulator always computes in double, whatever
 * igi_real is in the firmware it drives.
 *
 * The physical constants below are the host side's one copy (host_sim,
 * bench and tests include them); the flight code keeps its own in
 * firmware/include/igi/filter.h, which tests/geodesy checks equal.
 */
#ifndef IGI_SIM_TYPES_H
#define IGI_SIM_TYPES_H

#include <stddef.h>

/* --- Physical constants ------------------------------------------------ */
#define SIM_FT_PER_M        (1.0 / 0.3048)
#define SIM_FT_PER_NMI      6076.115           /* docs/spec/README.md section 1 */
#define SIM_G_FPS2          32.174             /* one g throughout (standard) */
#define SIM_OMEGA_E         7.2921151467e-5    /* WGS-84 earth rate, rad/s */
#define SIM_WGS84_A_FT      (6378137.0 * SIM_FT_PER_M)
#define SIM_WGS84_F         (1.0 / 298.257223563)
#define SIM_WGS84_GM_FT3S2  (3.986004418e14 * SIM_FT_PER_M * SIM_FT_PER_M * SIM_FT_PER_M)
#define SIM_R_SPHERE_FT     SIM_WGS84_A_FT     /* R of Tables 2-2/2-3 */
#define SIM_PI              3.14159265358979323846
#define SIM_DEG             (SIM_PI / 180.0)
#define SIM_ARCSEC          (SIM_DEG / 3600.0)
#define SIM_ARCMIN          (SIM_DEG / 60.0)
#define SIM_UG_FPS2         (1.0e-6 * SIM_G_FPS2)   /* one micro-g */
#define SIM_DEG_PER_HR      (SIM_DEG / 3600.0)      /* deg/hr in rad/s */

/* --- One sample of the true flight path (trajectory.c) ----------------- */
typedef struct sim_traj_sample {
    double t_s;
    double lat_rad, lon_rad, alt_ft;            /* geodetic, WGS-84 */
    double v_enu_fps[3];                        /* east, north, up */
    double speed_fps;                           /* |v| (ground speed incl. vertical) */
    double heading_rad, pitch_rad, bank_rad;    /* heading from north, cw */
    double fsp_enu_fps2[3];                     /* specific force, E-N-U */
    double fsp_plat_fps2[3];                    /* specific force, platform x-y-z */
    double wander_rad;                          /* alpha: platform x from east, ccw */
    double w_plat_rps[3];                       /* platform (E-N-Z frame) inertial rate, x-y-z */
    double dv_plat_fps[3];                      /* integral of fsp_plat over the last step */
} sim_traj_sample;

/* --- The 54 truth states of Table 2-1 (0-based) ------------------------ */
enum sim_truth_state {
    TS_DLON = 0, TS_DLAT, TS_DH, TS_DVE, TS_DVN, TS_DVZ, TS_EPS_E, TS_EPS_N, TS_EPS_Z,
    TS_EHSF,            /* 10 altimeter scale factor error */
    TS_DAHAT,           /* 11 vertical-channel acceleration error variable */
    TS_TU,              /* 12 clock phase, ft */
    TS_BU,              /* 13 clock frequency bias, ft/s */
    TS_DXF, TS_DYF, TS_DZF,                       /* 14-16 */
    TS_DXX, TS_DXY, TS_DYX, TS_DYY, TS_DZY, TS_DZZ,   /* 17-22 g-sensitive */
    TS_DXXY, TS_DYXY, TS_DZYZ,                    /* 23-25 g^2-sensitive */
    TS_GSFX, TS_GSFY, TS_GSFZ,                    /* 26-28 */
    TS_XGY, TS_XGZ, TS_YGX, TS_YGZ, TS_ZGX, TS_ZGY,   /* 29-34 */
    TS_ABX, TS_ABY, TS_ABZ,                       /* 35-37 */
    TS_ASFX, TS_ASFY, TS_ASFZ,                    /* 38-40 */
    TS_XAY, TS_XAZ, TS_YAX, TS_YAZ, TS_ZAX, TS_ZAY,   /* 41-46 */
    TS_EPO,             /* 47 altimeter zero-setting error, ft */
    TS_DGE, TS_DGN, TS_DGZ,                       /* 48-50 */
    TS_AGING,           /* 51 clock aging, ft/s^2 */
    TS_TRU,             /* 52 clock random frequency, ft/s */
    TS_CSP,             /* 53 static-pressure coefficient, ft/(ft/s)^2 */
    TS_TAUB,            /* 54 altimeter lag, s */
    TS_COUNT
};

/* How an error source evolves (Table 2-5). */
typedef enum sim_source_model {
    SRC_CONSTANT = 0,   /* x' = 0 */
    SRC_RANDOM_WALK,    /* x' = w, density q */
    SRC_MARKOV_TIME,    /* x' = -beta x + w, beta fixed (1/s) */
    SRC_MARKOV_DIST,    /* x' = -(v/d) x + w, correlation distance d (ft) */
    SRC_DYNAMIC         /* a navigation/clock state governed by F only */
} sim_source_model;

#define SIM_MAX_TABLE 64

/* One error source as the scenario gives it, in the report's units. */
typedef struct sim_source {
    double x0;                 /* initial value (SI of the report: ft, rad, rad/s, ft/s^2, ...) */
    sim_source_model model;
    double sigma;              /* 1-sigma of a Markov process (same units as x) */
    double beta_ps;            /* SRC_MARKOV_TIME: inverse correlation time, 1/s */
    double corr_dist_ft;       /* SRC_MARKOV_DIST: correlation distance, ft */
    double q_density;          /* SRC_RANDOM_WALK (and clock phase): units^2/s */
    int draw_x0;               /* 1: draw x0 from N(0, sigma0^2) with the seed */
    double sigma0;             /* 1-sigma used when draw_x0 */
    size_t table_len;          /* > 0: realization prescribed as (t, value) */
    double table_t_s[SIM_MAX_TABLE];
    double table_val[SIM_MAX_TABLE];
} sim_source;

#endif /* IGI_SIM_TYPES_H */
