# a jamming window ending after the mission: jamming[0].end_s, line 14
start:
  lat_deg: 42.5
  lon_deg: -71.0
  alt_ft: 23335
  speed_fps: 819
  heading_deg: 90
  gps_epoch_s: 0
duration_s: 1500
maneuvers:
  - {type: straight, until_t_s: 1500}
jamming:
  - start_s: 685
    end_s: 1600
