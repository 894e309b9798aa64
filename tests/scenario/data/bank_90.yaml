# a bank of 90 deg or more: maneuvers[1].bank_deg, line 13
start:
  lat_deg: 42.5
  lon_deg: -71.0
  alt_ft: 23335
  speed_fps: 819
  heading_deg: 90
  gps_epoch_s: 0
duration_s: 600
maneuvers:
  - {type: straight, until_t_s: 100}
  - type: turn
    bank_deg: 90
    heading_change_deg: 90
