# start.altitude_ft is not a key (alt_ft is): unknown key on line 5
start:
  lat_deg: 42.5
  lon_deg: -71.0
  altitude_ft: 23335
  speed_fps: 819
  heading_deg: 90
  gps_epoch_s: 0
