# a turn does not take fpa_deg: maneuvers[0].fpa_deg, line 14
start:
  lat_deg: 42.5
  lon_deg: -71.0
  alt_ft: 23335
  speed_fps: 819
  heading_deg: 90
  gps_epoch_s: 0
duration_s: 600
maneuvers:
  - type: turn
    bank_deg: 45
    heading_change_deg: 90
    fpa_deg: 10
