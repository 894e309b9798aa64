# YAML syntax error: the flow sequence opened on line 5 is never closed; libyaml notices on line 6
start:
  lat_deg: 42.5
  lon_deg: -71.0
maneuvers: [{type: straight, until_t_s: 100
duration_s: 100
