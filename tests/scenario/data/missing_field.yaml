# start has no speed_fps: reported at the key owning the mapping, start: on line 2
start:
  lat_deg: 42.5
  lon_deg: -71.0
  alt_ft: 23335
  heading_deg: 90
  gps_epoch_s: 0
duration_s: 100
