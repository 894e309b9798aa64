# a dive to below -1000 ft: maneuvers[1].altitude_ft, line 13 (the value)
start:
  lat_deg: 42.5
  lon_deg: -71.0
  alt_ft: 5000
  speed_fps: 819
  heading_deg: 90
  gps_epoch_s: 0
duration_s: 600
maneuvers:
  - {type: straight, until_t_s: 100}
  - {type: dive, fpa_deg: -20,
     altitude_ft: -1200}
