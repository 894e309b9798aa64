# duration_s must be > 0: line 10
start:
  lat_deg: 42.5
  lon_deg: -71.0
  alt_ft: 23335
  speed_fps: 819
  heading_deg: 90
  gps_epoch_s: 0

duration_s: -5
