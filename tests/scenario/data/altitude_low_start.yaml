# start altitude below -1000 ft: start.alt_ft, line 5
start:
  lat_deg: 42.5
  lon_deg: -71.0
  alt_ft: -1500
  speed_fps: 819
  heading_deg: 90
  gps_epoch_s: 0
