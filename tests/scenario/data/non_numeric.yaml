# start.alt_ft is not a number: line 5
start:
  lat_deg: 42.5
  lon_deg: -71.0
  alt_ft: high
  speed_fps: 819
  heading_deg: 90
  gps_epoch_s: 0
