/*
 * geodesy.h -- WGS-84 ellipsoid helpers for the truth simulator (double).
 * Lengths in feet, angles in radians, geodetic latitude.  The host side's
 * one implementation of radii, geodetic <-> ECEF and local axes: the
 * simulator, bench/ and the tests use it (constants: sim_types.h).
 */
#ifndef IGI_GEODESY_H
#define IGI_GEODESY_H

/* Meridian (north-south) and prime-vertical (east-west) radii of curvature, ft. */
void geo_radii(double lat_rad, double *r_meridian_ft, double *r_prime_ft);

/* Geodetic (lat, lon, h) -> ECEF position, ft. */
void geo_to_ecef(double lat_rad, double lon_rad, double h_ft, double ecef_ft[3]);

/* ECEF position -> geodetic (iterative, converged to < 1e-6 ft). */
void geo_from_ecef(const double ecef_ft[3], double *lat_rad, double *lon_rad, double *h_ft);

/* Rotate a vector from local east-north-up at (lat, lon) to ECEF axes, and back. */
void geo_enu_to_ecef(double lat_rad, double lon_rad, const double enu[3], double ecef[3]);
void geo_ecef_to_enu(double lat_rad, double lon_rad, const double ecef[3], double enu[3]);

/* Normal gravity magnitude at (lat, h), ft/s^2 (Somigliana + free-air). */
double geo_gravity_fps2(double lat_rad, double h_ft);

/* The sines and cosines of a geodetic latitude and longitude, computed
 * once for several of the conversions below (the _trig variants give the
 * same results, bit for bit, as the functions taking the angles). */
typedef struct geo_trig {
    double sl, cl;      /* sin, cos of the latitude */
    double so, co;      /* sin, cos of the longitude */
} geo_trig;

void geo_trig_of(double lat_rad, double lon_rad, geo_trig *t);
void geo_to_ecef_trig(const geo_trig *t, double h_ft, double ecef_ft[3]);
void geo_enu_to_ecef_trig(const geo_trig *t, const double enu[3], double ecef[3]);
void geo_ecef_to_enu_trig(const geo_trig *t, const double ecef[3], double enu[3]);

#endif /* IGI_GEODESY_H */
