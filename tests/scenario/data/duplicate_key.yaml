# start.lat_deg given twice: line 4 (first at line 3)
start:
  lat_deg: 42.5
  lat_deg: 40.0
