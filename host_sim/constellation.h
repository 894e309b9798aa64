/*
 * constellation.h -- GPS space segment of the truth simulator (Section 2.3).
 *
 * 24 satellites in circular orbits: 3 planes x 8 satellites 45 deg apart,
 * inclination 63 deg, 12-hour period (radius from GM and the period),
 * planes 120 deg apart in right ascension, Walker 24/3/1 phasing (plane j
 * is advanced 15 deg * j in argument of latitude) [docs/spec/gps.md section 2, choice].
 * Satellite positions and velocities are given in ECEF (earth rotation at
 * SIM_OMEGA_E accounted for; the velocity is the ECEF-frame velocity).
 * Satellite selection: among satellites above the elevation mask, the four
 * of least GDOP over all combinations (the driver calls it every 300 s).
 *
 * Time: the mission time t_s (0 at the start of the run) plus the epoch
 * gives the constellation time; at constellation time 0 the ECEF and ECI
 * axes coincide and satellite k of plane j has argument of latitude
 * u0 + 45 deg k + 15 deg j.
 *
 * Return codes: 0 ok; CONST_ERR_ARG (-1) bad argument (NULL, non-finite,
 * id out of range); CONST_ERR_FEW (-2) fewer than four satellites visible.
 */
#ifndef IGI_SIM_CONSTELLATION_H
#define IGI_SIM_CONSTELLATION_H

#define CONST_NSAT 24
#define CONST_NPLANE 3
#define CONST_PER_PLANE 8
#define CONST_ERR_ARG (-1)
#define CONST_ERR_FEW (-2)

typedef struct constellation_cfg {
    double epoch_s;        /* constellation time at mission t = 0, s */
    double period_s;       /* orbital period, s (43200) */
    double incl_rad;       /* inclination (63 deg) */
    double raan0_rad;      /* right ascension of plane 0 at time 0 */
    double u0_rad;         /* argument of latitude of satellite 0 of plane 0 at time 0 */
    double plane_spacing_rad;  /* RAAN spacing of the planes (120 deg) */
    double phase_step_rad;     /* Walker inter-plane phasing (15 deg) */
    double mask_rad;       /* elevation mask (5 deg) */
} constellation_cfg;

typedef struct constellation {
    constellation_cfg cfg;
    double radius_ft;      /* orbit radius from GM and period */
    double mean_motion_rps;
    double speed_fps;      /* inertial orbital speed */
    /* cos, sin of the inclination and of each plane's right ascension */
    double cos_incl, sin_incl;
    double cos_raan[CONST_NPLANE], sin_raan[CONST_NPLANE];
} constellation;

/* The report's constellation with epoch 0 (defaults listed in the struct). */
void constellation_default_cfg(constellation_cfg *cfg);

/* Build the constellation from cfg.  Returns 0 or CONST_ERR_ARG
 * (NULL, non-positive period, non-finite value). */
int constellation_init(constellation *c, const constellation_cfg *cfg);

/* Position (ft) and ECEF-frame velocity (ft/s) of satellite id (0..23,
 * id = 8 * plane + slot) at mission time t_s.  Either output may be NULL.
 * Returns 0 or CONST_ERR_ARG. */
int constellation_sat_ecef(const constellation *c, int id, double t_s,
                           double pos_ft[3], double vel_fps[3]);

/* Elevation and azimuth (rad, azimuth clockwise from north) of a satellite
 * position seen from a user at geodetic (lat, lon, h); the elevation is
 * measured from the ellipsoid's local horizontal (geodetic up).
 * Either output may be NULL. */
void constellation_el_az(double lat_rad, double lon_rad, double h_ft,
                         const double sat_ft[3], double *el_rad, double *az_rad);

/* Ids of the satellites above the mask at t_s seen from the user, in
 * increasing id order; returns their number (0..24) or CONST_ERR_ARG. */
int constellation_visible(const constellation *c, double t_s, double lat_rad,
                          double lon_rad, double h_ft, int ids[CONST_NSAT]);

/* GDOP of n satellites (n >= 4) seen from user position user_ft (ECEF):
 * sqrt(trace((H^T H)^-1)), H rows [-u^T 1] with u the unit line of sight.
 * Returns 0 or CONST_ERR_ARG (n < 4, NULL, singular geometry). */
int constellation_gdop(const double user_ft[3], const double sat_ft[][3], int n,
                       double *gdop);

/* Select, among the satellites visible at t_s, the four of least GDOP
 * (every combination tried; ties keep the first in lexicographic order of
 * ids).  ids_out in increasing order.  Returns 0, CONST_ERR_ARG or
 * CONST_ERR_FEW (fewer than four visible, or all sets singular). */
int constellation_select(const constellation *c, double t_s, double lat_rad,
                         double lon_rad, double h_ft, int ids_out[4], double *gdop);

#endif /* IGI_SIM_CONSTELLATION_H */
