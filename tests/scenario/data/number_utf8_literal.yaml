# a bad literal of 70 two-byte characters is quoted cut to 61 characters and '...' (start.gps_epoch_s, line 2)
start: {lat_deg: 42.5, lon_deg: -71.0, alt_ft: 23335, speed_fps: 819, heading_deg: 90, gps_epoch_s: éééééééééééééééééééééééééééééééééééééééééééééééééééééééééééééééééééééé}
duration_s: 100
maneuvers: [{type: straight, until_t_s: 100}]
vertical_channel: {k1_per_s: 3.0e-2, k2_per_s2: 3.0e-4, k3_per_s3: 1.0e-6}
gps: {sigma_pr_ft: 20, sigma_prr_fps: 0.45, measurement_interval_s: 5, reselection_interval_s: 300,
      elevation_mask_deg: 5, constellation: {planes: 3, sats_per_plane: 8, inclination_deg: 63,
      period_s: 43200, plane_spacing_deg: 120, phase_step_deg: 15, raan0_deg: 0, u0_deg: 0}}
random: {seed: 1}
error_sources:
  XAy: {model: constant, x0_arcsec: -30}
