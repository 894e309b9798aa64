/*
 * scenario.h -- one mission of the truth simulator, read from a YAML file.
 *
 * scenario_load() parses the file with libyaml (document API), checks every
 * field and converts the file's human units (deg, arc sec, deg/hr, micro-g,
 * ppm, n.mi.) into the report's units (rad, rad/s, ft/s^2, ft, ...); every
 * value computed from the file (conversions, densities, the worst case of the
 * Section 2.5 equations) is checked to stay within the normal double range.
 * The format is documented in docs/scenario.md.  This is the one reader of
 * the file: the Python tools take what it read as JSON (scenario_json.h,
 * igi-sim --dump-scenario-json).
 *
 * Errors are reported as "FILE:LINE: field 'a.b': what is wrong" and leave
 * the output struct untouched.  The check "an epoch with fewer than four
 * satellites visible" needs the constellation and the trajectory, so it is
 * the driver's: it calls scenario_format_error() with sc->line_gps_epoch to
 * word it the same way.
 *
 * All arrays are fixed size; the struct is large (~100 kB): callers should
 * keep it static or on the heap, not on a small stack.
 */
#ifndef IGI_SIM_SCENARIO_H
#define IGI_SIM_SCENARIO_H

#include <stddef.h>
#include <stdint.h>

#include "igi/filter.h"
#include "sim_types.h"

#define SIM_MAX_MANEUVERS 128
#define SIM_MAX_JAM 8
/* measurements.sigma_baro_ft when absent, ft [choice: a baro altimeter
 * reading's white noise of a few ft; the filters' default sigma_baro_ft
 * is the same] */
#define SIM_DEFAULT_SIGMA_BARO_FT 10.0
#define SIM_PATH_MAX 512
#define SIM_NAME_MAX 128

/* Bound of the standard normal deviates the driver draws initial values
 * with (x0 = sigma0 * N(0,1)): host_sim/rng.c's ziggurat never exceeds
 * R + 53 ln 2 / R = 14.1 (its tail from 53-bit uniforms); 64 leaves room for
 * any generator fed by 64-bit uniforms.  scenario_load() refuses a sigma0
 * whose draws could overflow at this bound. */
#define SIM_DRAW_Z_MAX 64.0

/* Return codes of scenario_load(). */
#define SCN_OK 0
#define SCN_ERR_ARG (-1)      /* NULL argument, errlen 0, path too long */
#define SCN_ERR_IO (-2)       /* file cannot be opened or read */
#define SCN_ERR_SYNTAX (-3)   /* not well-formed YAML */
#define SCN_ERR_INVALID (-4)  /* well-formed, but a field is wrong */

/* --- Trajectory: maneuvers (docs/trajectory.md) ------------------------- */
typedef enum sim_maneuver_kind {
    MAN_STRAIGHT = 0,    /* wings level, holding heading, altitude, speed */
    MAN_SPEED_CHANGE,    /* to speed_fps at up to accel_fps2 */
    MAN_TURN,            /* coordinated turn at bank (or load factor) by a heading change;
                            climbing/descending when it carries an altitude target */
    MAN_PULL,            /* pull-up (n > 1) or push-over (n < 1), wings level, to fpa */
    MAN_CLIMB,           /* climb at flight-path angle fpa to altitude_ft */
    MAN_DIVE,            /* dive at flight-path angle fpa (< 0) to altitude_ft */
    MAN_ZIGZAG,          /* heading reversals +-amplitude about the reference heading */
    MAN_FIGURE_EIGHT     /* a full right (or left) circle, then the opposite one */
} sim_maneuver_kind;

/* One maneuver.  Targets (altitude, speed) are sticky: they stay in force
 * for the following maneuvers until one changes them.  Flags say which
 * optional fields the file gave. */
typedef struct sim_maneuver {
    sim_maneuver_kind kind;
    int line;                   /* line of the maneuver in the file */
    double duration_s;          /* > 0: lasts exactly this long */
    double until_t_s;           /* > 0: lasts until this mission time */
    /* turn / zigzag / figure eight */
    double bank_rad;            /* bank magnitude (from bank_deg or acos(1/load_factor)) */
    int has_heading_change;
    double heading_change_rad;  /* signed, + = right (clockwise seen from above) */
    int has_heading;
    double heading_rad;         /* absolute target heading, from north clockwise */
    int direction;              /* +1 right, -1 left, 0 the shorter way (heading_deg) */
    double amplitude_rad;       /* zigzag: heading offset on each side */
    int swings;                 /* zigzag: number of heading extremes flown */
    /* vertical */
    int has_alt;
    double alt_ft;              /* altitude target (sticky) */
    int has_max_fpa;
    double max_fpa_rad;         /* flight-path limit while capturing altitude_ft */
    double fpa_rad;             /* pull: end flight-path angle; climb/dive: the angle */
    double load_factor;         /* pull: commanded load factor, g */
    int has_n_limits;
    double n_min, n_max;        /* load-factor limits of the vertical autopilot, g */
    /* speed */
    int has_speed;
    double speed_fps;           /* speed target (sticky) */
    int has_accel;
    double accel_fps2;          /* speed change rate limit */
} sim_maneuver;

/* Gains and limits of the point-mass autopilot that flies the maneuvers
 * (all choices; docs/trajectory.md gives the reasoning). */
typedef struct sim_autopilot {
    double roll_tau_s;          /* bank follows its command with this time constant */
    double roll_rate_max_rps;   /* bank rate limit */
    double load_tau_s;          /* load factor follows its command with this time constant */
    double g_onset_max_gps;     /* load factor rate limit, g/s */
    double fpa_tau_s;           /* flight-path angle time constant */
    double speed_tau_s;         /* speed time constant */
    double accel_tau_s;         /* along-track acceleration follows its command with this lag */
    double accel_max_fps2;      /* default speed rate limit */
    double max_fpa_rad;         /* default flight-path limit of altitude capture */
    double n_min, n_max;        /* default load-factor limits, g */
    double hold_bank_max_rad;   /* bank limit of heading hold outside turns */
    double heading_tol_rad;     /* a turn is complete within this heading error */
    double alt_tol_ft;          /* a climb/dive is complete within this altitude error */
    double speed_tol_fps;       /* a speed change is complete within this error */
    double goal_timeout_s;      /* a maneuver without a time must finish within this */
    int substeps;               /* integration steps per output sample */
} sim_autopilot;

/* --- Error sources ------------------------------------------------------ */
/* How a state's initial value is obtained when not given or drawn. */
typedef enum sim_x0_rule {
    SIM_X0_GIVEN = 0,   /* x0 (or draw_x0, or a table) as in sim_source */
    SIM_X0_EQ_2_15,     /* dlat(0)   = -eps_e(0) */
    SIM_X0_EQ_2_16,     /* dlon(0)   =  eps_n(0) / cos L */
    SIM_X0_EQ_2_17,     /* dh(0)     =  e_po + e_hsf h + c_sp v^2 - tau_b v_z */
    SIM_X0_EQ_2_18      /* da_hat(0) =  AB_z + ASF_z g + dg_z + (2g/R) dh(0) */
} sim_x0_rule;

typedef struct sim_jam_window {
    double start_s, end_s;      /* no measurements for start_s <= t < end_s */
    int line;
} sim_jam_window;

/* Windows of the mission's statistics (section "statistics", optional;
 * defaults are the report's: docs/scenario.md). */
#define SIM_MAX_REPORT_TIMES 16
typedef struct sim_stats_windows {
    double pre_jam_start_s;      /* start of the pre-jamming statistics window */
    double alt_min_after_s;      /* start of the "altitude minimum" search     */
    size_t n_report_times;
    double report_times_s[SIM_MAX_REPORT_TIMES]; /* Table 4-1 times, increasing */
} sim_stats_windows;


/* GPS constellation (maps onto constellation_cfg of constellation.h). */
typedef struct sim_constellation_cfg {
    int planes, sats_per_plane;
    double inclination_rad;
    double period_s;
    double plane_spacing_rad;   /* right-ascension spacing of the planes */
    double phase_step_rad;      /* inter-plane phasing in argument of latitude */
    double raan0_rad;           /* right ascension of plane 0 at constellation time 0 */
    double u0_rad;              /* argument of latitude of satellite 0 at time 0 */
} sim_constellation_cfg;

/* Filter configuration fields a scenario may set (filter.sigma_baro_ft,
 * filter.tilt_q_floor_rad2ps, filter.design_d.*; docs/scenario.md), in the
 * order of scenario_filter_key_name. */
enum sim_filter_key {
    SIM_FK_SIGMA_BARO = 0,     /* filter.sigma_baro_ft               */
    SIM_FK_TILT_Q_FLOOR,       /* filter.tilt_q_floor_rad2ps         */
    SIM_FK_D_SIGMA0_ABH,       /* filter.design_d.sigma0_abh_fps2    */
    SIM_FK_D_N_ABH,            /* filter.design_d.n_abh_fps2sq_ps    */
    SIM_FK_D_SIGMA_MIS_V,      /* filter.design_d.sigma_mis_v_rad    */
    SIM_FK_D_SIGMA_MIS_H,      /* filter.design_d.sigma_mis_h_rad    */
    SIM_FK_D_SIGMA_GZ,         /* filter.design_d.sigma_gz_fps2      */
    SIM_FK_D_D_GZ,             /* filter.design_d.d_gz_ft            */
    SIM_FK_D_SIGMA0_CSP,       /* filter.design_d.sigma0_csp         */
    SIM_FK_D_SIGMA_GE,         /* filter.design_d.sigma_ge_fps2      */
    SIM_FK_D_SIGMA_GN,         /* filter.design_d.sigma_gn_fps2      */
    SIM_FK_D_D_GH,             /* filter.design_d.d_gh_ft            */
    SIM_N_FILTER_KEYS
};

/* One of them: the value the file gave and its line. */
typedef struct sim_filter_value {
    int set;                    /* 1: the file (or --set) gave it */
    double value;               /* report units, as given */
    int line;                   /* the key's line */
} sim_filter_value;

typedef struct sim_scenario {
    char path[SIM_PATH_MAX];    /* the file it came from (for messages) */
    char name[SIM_NAME_MAX];

    /* start */
    double lat0_rad, lon0_rad, alt0_ft, speed0_fps, heading0_rad;
    double gps_epoch_s;         /* constellation time at mission t = 0 */
    double duration_s;

    /* trajectory */
    double traj_rate_hz;
    sim_autopilot autopilot;
    size_t n_maneuvers;
    sim_maneuver maneuvers[SIM_MAX_MANEUVERS];

    /* the 54 truth states (Table 2-1 order, enum sim_truth_state) */
    sim_source sources[TS_COUNT];
    sim_x0_rule x0_rule[TS_COUNT];
    int source_line[TS_COUNT];

    /* baro-inertial vertical channel (Eqs. 2-2 to 2-4) */
    double k1_ps, k2_ps2, k3_ps3;

    /* GPS measurements (Section 2.3) */
    double sigma_pr_ft, sigma_prr_fps;
    double meas_interval_s;
    double reselect_interval_s;
    double elev_mask_rad;
    sim_constellation_cfg constellation;
    size_t n_jam;
    sim_jam_window jam[SIM_MAX_JAM];

    /* statistics windows (the report's when the section is absent) */
    sim_stats_windows stats;

    /* filter options */
    int gate_enabled;
    double gate_sigma;          /* reject when |innovation| > gate_sigma * sqrt(variance) */
    igi_linearization linearization; /* the firmware's enum (igi/filter.h) */
    igi_alt_c_model alt_c_model;     /* filter.design_c.scale_factor (igi/filter.h) */
    /* the filter configuration keys of enum sim_filter_key: set = 0 keeps
     * the firmware's default (igi_filter_default_config) */
    sim_filter_value filter_values[SIM_N_FILTER_KEYS];

    /* the baro altimeter reading (measurements.sigma_baro_ft): its white
     * noise, ft (h_baro = h_true + dhb_true + n, docs/scenario.md) */
    double sigma_baro_ft;
    int line_sigma_baro;        /* its value's line (1 when defaulted) */

    uint64_t seed;

    /* lines of fields that later checks (driver, trajectory) report on */
    int line_start, line_gps_epoch, line_constellation, line_elev_mask, line_maneuvers;
    int line_duration;          /* the duration_s value */
    int line_rate_hz;           /* trajectory.rate_hz value (line 1 when defaulted) */
    /* keys that set filter configuration fields (igi-sim words the filter's
     * igi_filter_config_check faults at them) */
    int line_k1, line_k2, line_k3, line_sigma_pr, line_sigma_prr;
} sim_scenario;

/* Parse and check the scenario file at path into *out.
 * On error *out is not modified and err holds "FILE:LINE: field 'x.y': ..."
 * (NUL-terminated, truncated to errlen).
 * Returns SCN_OK, SCN_ERR_ARG (NULL path/out/err, errlen 0, or a path of
 * SIM_PATH_MAX characters or more: refused, not truncated), SCN_ERR_IO,
 * SCN_ERR_SYNTAX or SCN_ERR_INVALID.  The same as
 * scenario_load_with(path, NULL, 0, out, err, errlen). */
int scenario_load(const char *path, sim_scenario *out, char *err, size_t errlen);

/* Most overrides one load takes. */
#define SCN_MAX_SETS 64

/* scenario_load with overrides (igi-sim --set; docs/scenario.md,
 * "Overrides").  Each sets[i] is "KEY=VALUE": KEY a dotted path of mapping
 * keys with [i] (0-based) for list items, as docs/scenario.md spells the
 * fields ("jamming[0].start_s", "error_sources.e_po.sigma_ft"); VALUE a
 * plain YAML scalar that reads as itself (no quotes, comment, anchor, tag,
 * line break; empty = YAML's null).  In order, each set replaces that
 * scalar in the parsed file before the schema reads it, or adds the key
 * (and any mapping missing on the way) when the file does not have it; the
 * schema then checks it as if it were written there, and a fault it finds
 * there is the schema's own "FILE:LINE: field ..." message at the line of
 * the replaced node (an added key: of its mapping) ending in
 * " (set by --set KEY=VALUE)".  A later set of the same KEY wins.
 * A set that is malformed (no '=', an empty key or name, a character other
 * than letters, digits, '_', '.', [i]; a bad index; VALUE not a plain
 * scalar), or whose path does not resolve (through a scalar, a name on a
 * list, an index on a mapping or out of range, a missing list) or ends at
 * a mapping or list, is refused with "--set 'KEY=VALUE': why" and nothing
 * is loaded; the form of every set is checked before the file is read.
 * Returns as scenario_load; SCN_ERR_ARG also for sets NULL while n_sets >
 * 0, a NULL sets[i] or n_sets > SCN_MAX_SETS; SCN_ERR_INVALID for a
 * refused set; SCN_ERR_IO when libyaml runs out of memory. */
int scenario_load_with(const char *path, const char *const *sets, size_t n_sets,
                       sim_scenario *out, char *err, size_t errlen);

/* The scenario file's number rule (docs/scenario.md), for other readers of
 * numbers (the command line): text must be decimal notation (no hex, inf,
 * nan, underscores), its correctly rounded value finite and, unless every
 * mantissa digit is 0, of magnitude >= DBL_MIN.  On success *value is set;
 * otherwise why holds the reason as the file's messages word it ("number
 * '1e-310' is below the smallest normal double ...", NUL-terminated,
 * truncated to whylen) and *value is untouched.
 * Returns SCN_OK, SCN_ERR_INVALID (text refused) or SCN_ERR_ARG (NULL
 * argument or whylen 0). */
int scenario_parse_number(const char *text, double *value, char *why, size_t whylen);

/* Table 2-1 name of a state as the file spells it ("dlon", "XAy", "e_po"),
 * or NULL when state is out of range. */
const char *scenario_state_name(int state);

/* The file's words for the enums (docs/scenario.md), from the tables the
 * reader parses them with: a maneuver type ("figure_eight"), an error
 * source's model ("markov_time"), an initial-value rule ("given",
 * "eq_2_15", ...).  NULL for a value outside the enum. */
const char *scenario_maneuver_name(sim_maneuver_kind kind);
const char *scenario_model_name(sim_source_model model);
const char *scenario_x0_rule_name(sim_x0_rule rule);
/* filter.design_c.scale_factor's word for a model ("random_walk",
 * "random_constant"), NULL outside the enum. */
const char *scenario_alt_c_model_name(igi_alt_c_model model);

/* The dotted scenario key of a filter configuration field
 * ("filter.design_d.d_gz_ft"), NULL for k outside enum sim_filter_key. */
const char *scenario_filter_key_name(int k);

/* Initial values of the 54 states under the scenario's rules: x0[i] is set
 * to drawn[i] for sources with draw_x0 (the caller draws them, with its
 * seeded generator, as sigma0 * N(0,1)), to the first table value for
 * prescribed sources, to sources[i].x0 otherwise; then Eqs. 2-15 to 2-18
 * are applied where x0_rule says so (truth_section_2_5(): in that order,
 * with g = SIM_G_FPS2, R = SIM_R_SPHERE_FT, h and v of the start, v_z = 0).  drawn may be NULL when no
 * source is drawn.  Returns SCN_OK or SCN_ERR_ARG (NULL sc/x0, or drawn
 * NULL while a source needs it). */
int scenario_initial_state(const sim_scenario *sc, const double *drawn, double x0[TS_COUNT]);

/* Format "FILE:LINE: field 'field': what" into err, for checks made after
 * loading (the driver's satellite visibility, the trajectory's goals).
 * Returns the number of characters written (as snprintf, truncated). */
int scenario_format_error(const sim_scenario *sc, int line, const char *field,
                          const char *what, char *err, size_t errlen);

#endif /* IGI_SIM_SCENARIO_H */
